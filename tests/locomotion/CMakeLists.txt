namo_add_test(locomotion_test
  SOURCES preview_control_test.cpp nav_lattice_test.cpp clearance_test.cpp footsteps_test.cpp
          walk_generator_test.cpp balancer_test.cpp hand_trajectory_test.cpp
          determinism_test.cpp
  LIBS namo_locomotion)
