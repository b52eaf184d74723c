# scene_gen: seeded generator of random NAMO scenes (data/scenes/gen_*) and
# building floors (building.hpp, also used by tools/planner_bench).
if(NAMO_HOST_TOOLS)
  add_library(namo_building_gen STATIC building.cpp)
  target_include_directories(namo_building_gen PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(namo_building_gen PUBLIC namo_planner PRIVATE namo_warnings namo_determinism)
  add_executable(scene_gen scene_gen.cpp)
  target_link_libraries(scene_gen PRIVATE namo_building_gen namo_port_host CLI11::CLI11 namo_warnings namo_determinism)
  set_target_properties(scene_gen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
