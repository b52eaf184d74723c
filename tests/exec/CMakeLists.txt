# Portable: the executive with the firmware's simulated plant on the
# compiled-in Figure 1 scene (also under qemu on aarch64).
namo_add_test(exec_test SOURCES executive_test.cpp planning_memory_test.cpp LIBS namo_exec namo_firmware_core)

if(NAMO_TARGET STREQUAL "host")
  # End to end through the host simulator: scenes from data/, the replay
  # determinism check on files, faults.
  namo_add_test(exec_sim_test HOST_ONLY
    SOURCES sim_test.cpp ${PROJECT_SOURCE_DIR}/sim_host/sim/run.cpp
    LIBS namo_port_host namo_firmware_core)
  # The committed firmware tables must equal what the generator writes now.
  add_test(NAME firmware_tables_current
    COMMAND firmware_tables --check --scene data/scenes/figure1_chair.scene.json --name figure1
            --out firmware/generated/figure1_scene.hpp
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(firmware_tables_current PROPERTIES LABELS "host")
endif()
