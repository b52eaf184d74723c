#include "core/control/fixed_hands.hpp"

#include <cstring>

namespace namo::control {

using common::Status;

Status FixedHandsController::init(const Chain& pelvisToRight, const Chain& pelvisToWaist,
                                  const Chain& waistToLeft, const JointVector& qRight,
                                  const JointVector& qLeft, const FixedHandsSettings& settings) {
  m_right = nullptr;
  m_haveTargets = false;
  const std::size_t nw = pelvisToWaist.dof();
  if (nw == 0 || pelvisToRight.dof() <= nw || waistToLeft.dof() == 0) return Status::kInvalidArgument;
  // The right chain must start with the waist chain's joints, in order.
  for (std::size_t i = 0; i < nw; ++i) {
    if (std::strcmp(pelvisToRight.jointName(i), pelvisToWaist.jointName(i)) != 0) return Status::kInvalidArgument;
  }
  // The left chain starts where the waist chain ends (the upper torso).
  if (std::strcmp(pelvisToWaist.tipLink(), waistToLeft.baseLink()) != 0) {
    return Status::kInvalidArgument;
  }
  const common::Result<std::size_t> yaw = pelvisToRight.findJoint(settings.waistYawJoint);
  const common::Result<std::size_t> pitch = pelvisToRight.findJoint(settings.waistPitchJoint);
  const common::Result<std::size_t> roll = pelvisToRight.findJoint(settings.waistRollJoint);
  if (!yaw.ok() || !pitch.ok() || !roll.ok() || yaw.value() >= nw || pitch.value() >= nw || roll.value() >= nw) {
    return Status::kNotFound;
  }
  if (!qRight.head(static_cast<Eigen::Index>(pelvisToRight.dof())).allFinite() ||
      !qLeft.head(static_cast<Eigen::Index>(waistToLeft.dof())).allFinite()) {
    return Status::kInvalidArgument;
  }
  m_right = &pelvisToRight;
  m_waist = &pelvisToWaist;
  m_left = &waistToLeft;
  m_settings = settings;
  m_heldMask = settings.ik.heldMask | (1u << yaw.value()) | (1u << roll.value());
  m_qRight = qRight;
  m_qLeft = qLeft;
  m_right->clampToLimits(m_qRight);
  m_left->clampToLimits(m_qLeft);
  return Status::kOk;
}

Status FixedHandsController::tick(const Pose3& T_world_pelvis, const FixedHandsTargets& targets,
                                  FixedHandsWorkspace& workspace, FixedHandsOutput& output) {
  if (m_right == nullptr) return Status::kInvalidArgument;
  if (!T_world_pelvis.isFinite() || !targets.T_world_right.isFinite() || !targets.T_world_left.isFinite() ||
      !targets.rightOffset_world_m.allFinite() || !targets.leftOffset_world_m.allFinite()) {
    return Status::kInvalidArgument;
  }
  m_targets = targets;
  m_haveTargets = true;
  output = FixedHandsOutput{};
  const Pose3 T_pelvis_world = T_world_pelvis.inverse();

  // 1. Right hand with torso pitch (yaw and roll held at their values).
  IkTarget right;
  right.mode = IkMode::kPose;
  right.T_base_tip.R = T_pelvis_world.R * targets.T_world_right.R;
  right.T_base_tip.p = T_pelvis_world.apply(targets.T_world_right.p + targets.rightOffset_world_m);
  IkSettings s = m_settings.ik;
  s.heldMask = m_heldMask;
  IkResult& r = workspace.result;
  const Status rightStatus = solveIk(IkInput{*m_right, right, m_qRight}, s, workspace.ik, r);
  m_qRight = r.q;
  output.iterations += r.iterations;
  output.rightPositionError_m = r.positionError_m;
  output.rightOrientationError_rad = r.orientationError_rad;

  // 2. Left hand in the updated torso.
  Pose3 T_pelvis_torso;
  m_waist->forwardUnchecked(m_qRight, T_pelvis_torso);  // the first joints are the waist
  const Pose3 T_torso_world = (T_world_pelvis * T_pelvis_torso).inverse();
  IkTarget left;
  left.mode = IkMode::kPose;
  left.T_base_tip.R = T_torso_world.R * targets.T_world_left.R;
  left.T_base_tip.p = T_torso_world.apply(targets.T_world_left.p + targets.leftOffset_world_m);
  s = m_settings.ik;
  const Status leftStatus = solveIk(IkInput{*m_left, left, m_qLeft}, s, workspace.ik, r);
  m_qLeft = r.q;
  output.iterations += r.iterations;
  output.leftPositionError_m = r.positionError_m;
  output.leftOrientationError_rad = r.orientationError_rad;

  output.qRight = m_qRight;
  output.qLeft = m_qLeft;
  if (rightStatus != Status::kOk) return rightStatus;
  return leftStatus;
}

Status FixedHandsController::rebalance(const Pose3& T_world_pelvis, FixedHandsWorkspace& workspace,
                                       FixedHandsOutput& output) {
  if (!m_haveTargets) return Status::kInvalidArgument;
  const FixedHandsTargets targets = m_targets;
  return tick(T_world_pelvis, targets, workspace, output);
}

}  // namespace namo::control
