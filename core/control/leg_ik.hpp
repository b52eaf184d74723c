// Leg inverse kinematics: a desired sole pose in the pelvis frame to the six
// joints of one leg (hip pitch, hip roll, hip yaw, knee, ankle roll, ankle
// pitch, as on JVRC-1), allocation-free.
//
// Semi-analytic. The hip's three axes meet in one point and the ankle's two
// in another, so the hip-ankle distance fixes the knee (law of cosines with
// the thigh and shank offsets), the hip seen from the ankle fixes the ankle
// pitch and roll, and the remaining rotation is the hip's Y-X-Z Euler
// angles. That gives up to four exact solutions (knee and ankle pitch each
// have two branches); the one within the joint limits nearest to the seed is
// taken. The closed form ignores the URDF's sub-micrometre offsets between
// axes that should meet (JVRC-1: 1e-16 m); when its answer misses the
// tolerance by a little, it is asked again for the target corrected by the
// miss (a fixed point that also works at full reach, where Newton steps
// stall on the straight knee's singularity).
#pragma once

#include <cstddef>

#include "core/common/side.hpp"
#include "core/common/status.hpp"
#include "core/control/robot_model.hpp"

namespace namo::control {

// Joints of one leg, hip to ankle.
inline constexpr std::size_t kLegDof = 6;

// The URDF names of one leg's joints in chain order: hip pitch (y), hip roll
// (x), hip yaw (z), knee (y), ankle roll (x), ankle pitch (y).
struct LegJointNames {
  const char* joints[kLegDof] = {};
};

// JVRC-1's legs, indexed by common::index(Side).
inline constexpr LegJointNames kJvrc1LegJoints[common::kSideCount] = {
    {{"L_HIP_P", "L_HIP_R", "L_HIP_Y", "L_KNEE", "L_ANKLE_R", "L_ANKLE_P"}},
    {{"R_HIP_P", "R_HIP_R", "R_HIP_Y", "R_KNEE", "R_ANKLE_R", "R_ANKLE_P"}},
};

// Both legs of a RobotModel, prepared once for leg IK (about 4.5 KiB): the
// chain from the pelvis link to each sole's ankle link, its model joint
// indices, the sole offset and the closed form's constants.
class LegModel {
 public:
  // pelvisLink: the base of the leg chains, which must be the model's root
  // frame or fixed to it with the identity (JVRC-1: PELVIS_S). Each leg runs
  // from it to model.sole(side).ankleLink through exactly the named joints,
  // revolute with axes +y, +x, +z, +y, +x, +y and origins without rotation;
  // the hip axes and the ankle axes may miss each other by at most 1e-6 m.
  // kNotFound for an unknown link or joint, kInvalidArgument for another
  // structure. The model must outlive the LegModel.
  [[nodiscard]] static common::Status build(const RobotModel& model, const char* pelvisLink,
                                            const LegJointNames (&names)[common::kSideCount], LegModel& out);

  // One leg: its chain, sole offset and the closed form's constants.
  struct Leg {
    ModelChain chain;
    Pose3 T_ankle_sole;
    Pose3 T_sole_ankle;
    Eigen::Vector3d p_pelvis_hip = Eigen::Vector3d::Zero();  // where the hip axes meet
    Eigen::Vector3d thigh_m = Eigen::Vector3d::Zero();       // hip to knee in the hip yaw frame
    Eigen::Vector3d shank_m = Eigen::Vector3d::Zero();       // knee to ankle in the knee frame
    // |hip - ankle|^2 = kneeBase + 2 kneeAmplitude cos(q_knee - kneePhase)
    double kneeBase_m2 = 0.0;
    double kneeAmplitude_m2 = 0.0;
    double kneePhase_rad = 0.0;
  };

  [[nodiscard]] const Leg& leg(common::Side side) const { return m_legs[common::index(side)]; }
  [[nodiscard]] const ModelChain& chain(common::Side side) const { return leg(side).chain; }
  // Model joint index of leg joint k (0 = hip pitch .. 5 = ankle pitch).
  [[nodiscard]] std::size_t modelJoint(common::Side side, std::size_t k) const {
    return leg(side).chain.modelJoint[k];
  }
  [[nodiscard]] const Pose3& T_ankle_sole(common::Side side) const { return leg(side).T_ankle_sole; }
  // Forward kinematics: T_pelvis_sole for leg joints q (entries 0..5).
  [[nodiscard]] Pose3 T_pelvis_sole(common::Side side, const JointVector& q) const;

 private:
  [[nodiscard]] static common::Status buildLeg(const RobotModel& model, const char* pelvisLink,
                                               const LegJointNames& names, common::Side side, Leg& leg);

  Leg m_legs[common::kSideCount];
};

struct LegIkInput {
  const LegModel& legs;
  common::Side side = common::Side::kLeft;
  Pose3 T_pelvis_sole;     // desired sole frame in the pelvis frame
  bool useSeed = false;    // else settings.nominal_rad
  JointVector seed = JointVector::Zero();  // leg joints 0..5: picks the nearest exact solution
};

struct LegIkSettings {
  // Converged when both FK errors of the answer are below these.
  double positionTolerance_m = 1e-9;
  double orientationTolerance_rad = 1e-9;
  // A solution this far outside a joint limit is taken as at the limit.
  double limitTolerance_rad = 1e-9;
  // Seed when the input gives none: knees bent, hips and ankles pitched to match.
  double nominal_rad[kLegDof] = {-0.35, 0.0, 0.0, 0.7, 0.0, -0.35};
  // Corrected closed-form passes after the first, taken only while both
  // errors are below refineBelow [m] and [rad] (the axis offsets' share;
  // a larger miss is a limit or the reach, which passes do not change).
  int maxRefinements = 3;
  double refineBelow = 1e-3;
};

// One exact solution of the closed form, in chain order [rad].
struct LegIkCandidate {
  double q[kLegDof] = {};
};

struct LegIkWorkspace {
  LegIkCandidate candidates[4];  // knee branch x ankle pitch branch
};

struct LegIkResult {
  JointVector q = JointVector::Zero();        // leg joints 0..5 [rad], always within limits
  std::size_t modelJoint[kLegDof] = {};       // their model joint indices
  double positionError_m = 0.0;               // |p_target - p(q)| of the sole
  double orientationError_rad = 0.0;          // angle of R_target R(q)^T
  int refinements = 0;                        // corrected passes; 0 when the first was exact enough

  // Writes the six angles into a whole-robot joint vector.
  void writeTo(ModelJointVector& q_model) const;
};

// Status: kOk when the answer meets the tolerances; kOutOfRange when the sole
// is out of the leg's reach (too far, too close, or tilted beyond what the
// ankle can take), kJointLimit when every exact solution needs a joint
// beyond its limit; the result then holds the nearest solution clamped to
// the limits, and its errors. kNotConverged when the corrected passes missed;
// kInvalidArgument for non-finite input or bad settings (result reset).
[[nodiscard]] common::Status solveLegIk(const LegIkInput& input, const LegIkSettings& settings,
                                        LegIkWorkspace& workspace, LegIkResult& result);

}  // namespace namo::control
