namo_add_benchmark(locomotion_bench SOURCES locomotion_bench.cpp LIBS namo_locomotion)
if(TARGET locomotion_bench)
  target_include_directories(locomotion_bench PRIVATE ${PROJECT_SOURCE_DIR})
endif()
