namo_core_library(namo_exec
  SOURCES world_estimate.cpp executive.cpp
  DEPS namo_planner namo_locomotion namo_control namo_perception namo_geometry namo_common Eigen3::Eigen)
