namo_core_library(namo_exec
  SOURCES arms.cpp body.cpp event.cpp executive.cpp grasp_positioning.cpp leg_odometry.cpp localiser.cpp plan_scene.cpp posture.cpp walk_policy.cpp
          walk_watch.cpp world_estimate.cpp
  DEPS namo_planner namo_locomotion namo_control namo_perception namo_geometry namo_common Eigen3::Eigen)
