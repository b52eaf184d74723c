// Inverse kinematics of one Chain by damped least squares (Levenberg-
// Marquardt form of the Jacobian pseudo-inverse): each iteration solves
//   dq = J^T (J J^T + lambda^2 I)^-1 e
// with lambda^2 = errorDamping * |e|^2 + minDamping, plus extra damping when
// J J^T comes close to singular. Joints stay inside their limits (the step is
// clamped and joints pinned at a limit are removed from the solve), held
// joints keep their seed value. Deterministic restarts from pseudo-random
// in-limit configurations escape local minima; the iteration cap counts all
// attempts. Allocation-free; the Workspace is a few hundred bytes.
#pragma once

#include <cstdint>

#include "core/common/status.hpp"
#include "core/control/kinematics.hpp"

namespace namo::control {

enum class IkMode : std::uint8_t {
  kPosition = 0,  // tip origin only (3 constraints)
  kPose = 1,      // tip origin and orientation (6 constraints)
};

// Desired tip frame in the chain's base frame (T_base_tip). In kPosition mode
// the rotation is ignored.
struct IkTarget {
  Pose3 T_base_tip;
  IkMode mode = IkMode::kPose;
};

struct IkSettings {
  int maxIterations = 400;              // cap over all attempts
  int iterationsPerAttempt = 20;        // then restart from a new configuration
  int maxRestarts = 20;                 // 0 = single attempt from the seed
  double positionTolerance_m = 1e-6;    // converged when both errors are below
  double orientationTolerance_rad = 1e-5;
  // Orientation rows are scaled by this length [m] so 1 rad weighs like it.
  double orientationWeight_m = 0.3;
  double minDamping = 1e-10;            // lambda^2 floor [m^2]
  double errorDamping = 0.05;           // lambda^2 += errorDamping * |e|^2 (LM)
  // Extra damping near singularities: when the smallest pivot of J J^T
  // (~ squared smallest singular value, [m^2]) falls below singularPivot,
  // lambda^2 += singularDamping * (1 - pivot / singularPivot)^2.
  double singularPivot = 1e-6;
  double singularDamping = 1e-6;
  double maxJointStep = 1.2;            // per iteration, infinity norm [rad] or [m]
  // An attempt stalls when its best weighted error has not dropped by
  // stallFactor within stallIterations iterations. These defaults (with the
  // 1.2 rad step cap) give >= 99.9 % success from a mid-range seed on the
  // JVRC-1 arms with ~12 iterations (7-DOF pose) and ~6.5 (10-DOF pose).
  int stallIterations = 5;
  double stallFactor = 0.95;
  std::uint32_t heldMask = 0;           // bit i set: joint i held at its seed value
  std::uint64_t restartSeed = 0x9E3779B97F4A7C15ull;  // deterministic restarts
};

// Scratch space for one solve (owned by the caller, reused across calls).
struct IkWorkspace {
  Jacobian J = Jacobian::Zero();
  Pose3 T_base_tip;
  JointVector q = JointVector::Zero();
  JointVector bestQ = JointVector::Zero();
  JointVector dq = JointVector::Zero();
};

// What to solve: the chain (outlives the call), the target and the seed
// (clamped to the limits first; held joints keep its value).
struct IkInput {
  const Chain& chain;
  IkTarget target = {};
  JointVector seed = JointVector::Zero();
};

struct IkResult {
  JointVector q = JointVector::Zero();  // best configuration found (always within limits)
  int iterations = 0;                   // all attempts
  int restarts = 0;
  double positionError_m = 0.0;         // |p_target - p(q)|
  double orientationError_rad = 0.0;    // angle of R_target R(q)^T (0 in kPosition mode)
};

// Solves from input.seed. Status: kOk converged; kNotConverged when the cap
// was hit (result holds the best configuration, e.g. for unreachable
// targets); kInvalidArgument for non-finite input, bad settings or a held
// mask naming joints beyond dof() (result reset).
[[nodiscard]] common::Status solveIk(const IkInput& input, const IkSettings& settings, IkWorkspace& workspace,
                                     IkResult& result);

// The pose error used by the solver: e = [p_target - p; log(R_target R^T)]
// in the base frame [m, rad].
[[nodiscard]] Eigen::Matrix<double, 6, 1> poseError(const Pose3& target, const Pose3& current);

}  // namespace namo::control
