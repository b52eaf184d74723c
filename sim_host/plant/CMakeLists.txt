# The simulated plants that are portable (core/'s rules: no heap, no I/O):
# the kinematic plant, the simulated tracker and the built-in run. They
# build for every target, so the firmware images can run the built-in scene,
# but firmware/ itself does not link them: only the images that run the
# built-in scene do.
add_library(namo_sim_plant STATIC builtin_run.cpp kinematic_plant.cpp sim_plant.cpp sim_tracker.cpp
            templates.cpp)
target_include_directories(namo_sim_plant PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(namo_sim_plant PUBLIC namo_firmware_core namo_port namo_exec namo_common Eigen3::Eigen ccd
                      PRIVATE namo_embedded)
