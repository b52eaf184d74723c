namo_add_benchmark(locomotion_bench SOURCES locomotion_bench.cpp plan_walks.cpp
                   LIBS namo_locomotion namo_exec namo_planner namo_building_gen namo_port_host)
if(TARGET locomotion_bench)
  target_include_directories(locomotion_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(locomotion_bench PRIVATE NAMO_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()
