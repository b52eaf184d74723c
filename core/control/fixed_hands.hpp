// Hands fixed to a workspace path while walking (paper 6.3.1, 6.3.2). Each
// control tick, given the torso (pelvis) pose from the walking layer and the
// world hand targets (the grasped object's path times the grasp offsets,
// plus compliance offsets), the arm angles are re-solved:
//   1. right hand with the torso pitch: chain PELVIS_S -> r_wrist (waist yaw,
//      pitch, roll + 7 arm joints) with waist yaw and roll held, so only the
//      pitch helps the arm;
//   2. left hand in the updated torso: T_pelvis_torso from the new waist
//      angles, then the 7-DOF chain WAIST_R_S -> l_wrist.
// When the balancer moves the torso (a new T_world_pelvis for the same
// tick), rebalance() re-solves with the same targets (6.3.2), again with
// torso roll and yaw held. Solves warm-start from the previous tick.
#pragma once

#include "core/common/status.hpp"
#include "core/control/ik.hpp"
#include "core/control/kinematics.hpp"

namespace namo::control {

struct FixedHandsSettings {
  IkSettings ik = trackingDefaults();
  const char* waistYawJoint = "WAIST_Y";
  const char* waistPitchJoint = "WAIST_P";
  const char* waistRollJoint = "WAIST_R";

  static IkSettings trackingDefaults() {
    IkSettings s;
    s.maxIterations = 30;
    s.iterationsPerAttempt = 30;
    s.maxRestarts = 0;
    return s;
  }
};

// Desired hand frames in the world, and compliance offsets (world frame [m])
// added to their positions before IK.
struct FixedHandsTargets {
  Pose3 T_world_right;
  Pose3 T_world_left;
  Eigen::Vector3d rightOffset_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d leftOffset_world_m = Eigen::Vector3d::Zero();
};

struct FixedHandsOutput {
  JointVector qRight = JointVector::Zero();  // PELVIS_S -> r_wrist order: waist (3) + right arm (7) [rad]
  JointVector qLeft = JointVector::Zero();   // WAIST_R_S -> l_wrist: left arm (7) [rad]
  int iterations = 0;                 // both solves
  double rightPositionError_m = 0.0;
  double leftPositionError_m = 0.0;
  double rightOrientationError_rad = 0.0;
  double leftOrientationError_rad = 0.0;
};

struct FixedHandsWorkspace {
  IkWorkspace ik;
  IkResult result;
};

class FixedHandsController {
 public:
  // The chains must outlive the controller. qRight / qLeft: current joint
  // angles (they seed the first tick and fix the held waist yaw and roll).
  [[nodiscard]] common::Status init(const Chain& pelvisToRight, const Chain& pelvisToWaist,
                                    const Chain& waistToLeft, const JointVector& qRight,
                                    const JointVector& qLeft, const FixedHandsSettings& settings);

  // One control tick. Returns kOk when both hands converged, else the first
  // failing status, right hand first (the output still holds the best
  // in-limit solutions and both hands' errors).
  [[nodiscard]] common::Status tick(const Pose3& T_world_pelvis, const FixedHandsTargets& targets,
                                    FixedHandsWorkspace& workspace, FixedHandsOutput& output);
  // Re-solve for a torso moved by the balancer, with the last targets.
  [[nodiscard]] common::Status rebalance(const Pose3& T_world_pelvis, FixedHandsWorkspace& workspace,
                                         FixedHandsOutput& output);

  [[nodiscard]] const JointVector& qRight() const { return m_qRight; }
  [[nodiscard]] const JointVector& qLeft() const { return m_qLeft; }

 private:
  const Chain* m_right = nullptr;
  const Chain* m_waist = nullptr;
  const Chain* m_left = nullptr;
  FixedHandsSettings m_settings;
  FixedHandsTargets m_targets;
  JointVector m_qRight = JointVector::Zero();
  JointVector m_qLeft = JointVector::Zero();
  std::uint32_t m_heldMask = 0;
  bool m_haveTargets = false;
};

}  // namespace namo::control
