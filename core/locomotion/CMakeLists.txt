namo_core_library(namo_locomotion
  SOURCES preview_control.cpp clearance.cpp nav_lattice.cpp footsteps.cpp
          walk_generator.cpp balancer.cpp hand_trajectory.cpp
  DEPS namo_common namo_geometry Eigen3::Eigen)
