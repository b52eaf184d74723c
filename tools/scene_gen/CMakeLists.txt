# scene_gen: seeded generator of random NAMO scenes (data/scenes/gen_*).
if(NAMO_HOST_TOOLS)
  add_executable(scene_gen scene_gen.cpp)
  target_link_libraries(scene_gen PRIVATE namo_port_host CLI11::CLI11 namo_warnings namo_determinism)
  set_target_properties(scene_gen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
