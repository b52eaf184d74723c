# namo_control: whole-body control (kinematics, the robot model, IK, leg IK,
# whole-body placement, grasping, fixed-hand walking, compliance).
# Add sources to this list (one per line).
set(NAMO_CONTROL_SOURCES
  kinematics.cpp
  robot_model.cpp
  ik.cpp
  leg_ik.cpp
  whole_body.cpp
  compliance.cpp
  grasp.cpp
  torso_positioning.cpp
  fixed_hands.cpp
)
namo_core_library(namo_control SOURCES ${NAMO_CONTROL_SOURCES}
  DEPS namo_geometry namo_common Eigen3::Eigen)
