# Portable: the executive with the kinematic plant (sim_host/plant) on the
# compiled-in Figure 1 scene (also under qemu on aarch64).
namo_add_test(exec_test SOURCES executive_test.cpp planning_memory_test.cpp LIBS namo_exec namo_firmware_core namo_sim_plant)
# The executive's parts one by one, without the plant (portable, fast).
namo_add_test(exec_parts_test
  SOURCES localiser_test.cpp walk_policy_test.cpp body_test.cpp posture_test.cpp leg_odometry_test.cpp
          arms_test.cpp walk_watch_test.cpp grasp_positioning_test.cpp
  LIBS namo_exec)

if(NAMO_SIM_HOST)
  # End to end through the host simulator: scenes from data/, the replay
  # determinism check on files, faults. Under qemu (aarch64, about 8x
  # slower) only the Figure 1 run and its replay, whose hash both targets
  # check against one constant.
  if(NAMO_TARGET STREQUAL "host")
    set(_sim_filter "*")
  else()
    set(_sim_filter "Sim.Figure1ReachesTheGoalAndReplaysBitIdentically")
  endif()
  namo_add_test(exec_sim_test FILTER ${_sim_filter} SOURCES sim_test.cpp LIBS namo_sim)
  # The replan input on mesh scenes against the scene files `namo plan` loads.
  namo_add_test(exec_plan_scene_test HOST_ONLY SOURCES plan_scene_test.cpp LIBS namo_sim)

  # The acceptance line of `namo replay` through the program itself: `namo
  # sim` writes a run directory, `namo replay` exits 0 only when its hash
  # equals the live run's. Pictures are asked for: builds without cairo
  # must say they skip them and still write the rest.
  set(_run_dir ${CMAKE_CURRENT_BINARY_DIR}/namo_cli_figure1)
  add_test(NAME namo_cli_sim
    COMMAND namo sim data/scenes/figure1_chair.scene.json -o ${_run_dir} --plant kinematic --force --seed 11 --quiet
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME namo_cli_replay COMMAND namo replay ${_run_dir} --quiet)
  set_tests_properties(namo_cli_sim PROPERTIES FIXTURES_SETUP namo_cli_figure1 LABELS ${NAMO_TARGET})
  set_tests_properties(namo_cli_replay PROPERTIES FIXTURES_REQUIRED namo_cli_figure1 LABELS ${NAMO_TARGET})
  # The host stage's physics run directories (Figure 1 seed 1, Figure 4
  # seed 2, below) replayed by this target's `namo replay`: the firmware
  # recomputes every command from the recorded sensors and tracker frames and
  # must give the host's live hash bit for bit. The README's test command
  # runs the host stage first; alone, these report the missing directory.
  if(NOT NAMO_TARGET STREQUAL "host")
    foreach(_run figure1_mujoco figure4_mujoco)
      set(_host_run ${PROJECT_SOURCE_DIR}/build/host/tests/exec/namo_cli_${_run})
      add_test(NAME namo_cli_replay_host_${_run} COMMAND namo replay ${_host_run} --quiet)
      set_tests_properties(namo_cli_replay_host_${_run} PROPERTIES REQUIRED_FILES ${_host_run}/hash.txt
                           LABELS ${NAMO_TARGET})
    endforeach()
  endif()
endif()

if(NAMO_HAVE_MUJOCO AND TARGET namo)
  # Figure 1 in physics reaches the goal with no fall and no collision
  # (exit 0; a free hand on a movable object counts as one), and the run
  # replays bit for bit without physics: the firmware replays the recorded
  # sensors and tracker frames. Seeds 1-12 are all clean since the walk to
  # the goal aims where it has room (before: 9; seed 1 clean since the arms
  # take the next grasp's posture and the walks to a grasp stand 3 cm back).
  set(_mj_dir ${CMAKE_CURRENT_BINARY_DIR}/namo_cli_figure1_mujoco)
  add_test(NAME namo_cli_sim_mujoco
    COMMAND namo sim data/scenes/figure1_chair.scene.json --plant mujoco -o ${_mj_dir} --force --seed 1 --quiet
            --no-pictures
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME namo_cli_replay_mujoco COMMAND namo replay ${_mj_dir} --quiet)
  set_tests_properties(namo_cli_sim_mujoco PROPERTIES FIXTURES_SETUP namo_cli_figure1_mujoco LABELS host
                       FAIL_REGULAR_EXPRESSION "fell at")
  set_tests_properties(namo_cli_replay_mujoco PROPERTIES FIXTURES_REQUIRED namo_cli_figure1_mujoco LABELS host)
  # The README's main job (tools/run_main.sh): Figure 4 in physics, seed 2,
  # table then chair, clean (one of 4 clean seeds of 1-12), and its replay.
  set(_mj4_dir ${CMAKE_CURRENT_BINARY_DIR}/namo_cli_figure4_mujoco)
  add_test(NAME namo_cli_sim_mujoco_figure4
    COMMAND namo sim data/scenes/figure4_table_chair.scene.json --plant mujoco -o ${_mj4_dir} --force --seed 2
            --quiet --no-pictures
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME namo_cli_replay_mujoco_figure4 COMMAND namo replay ${_mj4_dir} --quiet)
  set_tests_properties(namo_cli_sim_mujoco_figure4 PROPERTIES FIXTURES_SETUP namo_cli_figure4_mujoco LABELS host
                       FAIL_REGULAR_EXPRESSION "fell at")
  set_tests_properties(namo_cli_replay_mujoco_figure4 PROPERTIES FIXTURES_REQUIRED namo_cli_figure4_mujoco
                       LABELS host)
  # The walks start where the feet stand (Executive::replantFeet): with the
  # swap fault, seed 3's three carries let the planted feet run 17 cm from
  # the soles and the run ended out_of_range 0.153 m from the goal after both
  # final walks. The goal reached is the test, not the exit code (since the
  # yaw planting and the tucked arms the run is clean, exit 0; before, a free
  # hand touched the chair, exit 5).
  add_test(NAME namo_cli_sim_mujoco_swap_goal
    COMMAND namo sim data/scenes/figure1_chair.scene.json --plant mujoco --fault swap
            -o ${CMAKE_CURRENT_BINARY_DIR}/namo_cli_figure1_mujoco_swap --force --seed 3 --quiet --no-pictures
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(namo_cli_sim_mujoco_swap_goal PROPERTIES PASS_REGULAR_EXPRESSION "figure1_chair: goal reached"
                       LABELS host)
endif()

if(NAMO_TARGET STREQUAL "host")
  # The committed firmware tables must equal what the generator writes now.
  add_test(NAME firmware_tables_current
    COMMAND firmware_tables --check --scene data/scenes/figure1_chair.scene.json --name figure1
            --out firmware/generated/figure1_scene.hpp
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(firmware_tables_current PROPERTIES LABELS "host")
endif()
