namo_add_benchmark(geometry_bench SOURCES geometry_bench.cpp LIBS namo_geometry)
if(TARGET geometry_bench)
  target_include_directories(geometry_bench PRIVATE ${PROJECT_SOURCE_DIR})
endif()
