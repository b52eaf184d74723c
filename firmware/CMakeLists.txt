# Firmware: the loop and self test (portable), and one image per target.
# The images run the built-in scene after the self test, so they link the
# simulated plant (sim_host/plant); the firmware's own code does not.
add_library(namo_firmware_core STATIC main_loop.cpp selftest.cpp)
target_include_directories(namo_firmware_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(namo_firmware_core PUBLIC namo_port namo_exec namo_common Eigen3::Eigen ccd
                      PRIVATE namo_embedded)

if(NAMO_TARGET STREQUAL "cortex-m7")
  add_subdirectory(cortex_m7)
else()
  add_executable(namo_firmware host/main.cpp)
  target_link_libraries(namo_firmware PRIVATE namo_firmware_core namo_sim_plant namo_embedded)
  target_link_options(namo_firmware PRIVATE -Wl,--gc-sections)
endif()
