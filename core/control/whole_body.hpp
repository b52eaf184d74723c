// Whole-body placement: the pelvis (x, y) such that the whole-body centre of
// mass (URDF masses, arms as commanded and point loads included) is where
// the walking pattern generator wants it, with both legs from leg IK.
//
// The preview-control cart is the whole-body COM: given its desired (x, y)
// in the world, the pelvis yaw and height, both sole poses in the world and
// the other joints, a short Broyden (secant Jacobian) iteration moves the
// pelvis until the COM is within tolerance. Each iterate solves both legs
// (solveLegIk), then whole-body FK and the COM. The first step assumes the
// COM moves by (1 - feetBoundMass / total mass) times the pelvis motion
// (the feet, shanks and part of the thighs stay behind); the secant updates
// correct that.
#pragma once

#include <Eigen/Core>

#include "core/common/side.hpp"
#include "core/common/status.hpp"
#include "core/control/leg_ik.hpp"
#include "core/control/robot_model.hpp"

namespace namo::control {

struct WholeBodyInput {
  const RobotModel& model;
  const LegModel& legs;  // built from `model`
  Eigen::Vector2d com_world_m = Eigen::Vector2d::Zero();  // desired whole-body COM (x, y)
  double pelvisYaw_rad = 0.0;
  double pelvisHeight_m = 0.8;                   // pelvis origin z in the world
  Pose3 T_world_sole[common::kSideCount] = {};   // by common::index(Side)
  // Every model joint: the non-leg ones as commanded (used as given); the
  // leg entries seed leg IK (the nearest exact solution is taken).
  ModelJointVector q = ModelJointVector::Zero();
  PointLoads loads = {};                         // e.g. half a carried object at each hand
  bool usePelvisGuess = false;                   // else the pelvis starts under the COM
  // e.g. last tick's pelvis plus the COM target's motion since (then one or
  // two iterates suffice).
  Eigen::Vector2d pelvisGuess_world_m = Eigen::Vector2d::Zero();
};

struct WholeBodySettings {
  double comTolerance_m = 1e-5;  // |COM_xy - desired| at convergence
  int maxIterations = 10;        // COM evaluations
  // The mass that stays with the feet when the pelvis moves, for the first
  // step's d COM / d pelvis = 1 - feetBoundMass_kg / (total mass with
  // loads). JVRC-1, measured by finite differences standing at 0.75-0.80 m:
  // slopes 0.84 (62.4 kg) and 0.87 (77.4 kg, 15 kg carried), both 10 kg.
  double feetBoundMass_kg = 10.0;
  LegIkSettings leg;
};

struct WholeBodyWorkspace {
  LinkPoses poses;
  LegIkWorkspace leg;
  LegIkResult legResult;
};

struct WholeBodyResult {
  Pose3 T_world_pelvis;
  ModelJointVector q = ModelJointVector::Zero();  // input joints with both legs from leg IK
  Eigen::Vector3d com_world_m = Eigen::Vector3d::Zero();  // achieved, loads included
  double comError_m = 0.0;       // |com_world_m.xy - desired|
  double totalMass_kg = 0.0;     // links plus loads
  int iterations = 0;            // COM evaluations (each: both legs, FK, COM)
  double solePositionError_m[common::kSideCount] = {};      // leg IK's errors at the answer
  double soleOrientationError_rad[common::kSideCount] = {};
};

// Status: kOk when the COM is within tolerance and both legs are exact;
// a leg's status (left first) when its IK fails at the answer (kOutOfRange,
// kJointLimit, ...); kNotConverged when the iteration cap is reached; the
// COM's status for bad loads (kOutOfRange, kInvalidArgument);
// kInvalidArgument for non-finite input or bad settings. The result holds
// the last iterate in every case but kInvalidArgument.
[[nodiscard]] common::Status solveWholeBody(const WholeBodyInput& input, const WholeBodySettings& settings,
                                            WholeBodyWorkspace& workspace, WholeBodyResult& result);

}  // namespace namo::control
