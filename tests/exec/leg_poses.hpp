// Test postures of JVRC-1 from where the pelvis and the soles should be:
// both legs by leg IK, the other joints as given. Shared by the tests of
// the executive's parts and of the kinematic plant (no gtest here).
#pragma once

#include "core/common/side.hpp"
#include "core/common/status.hpp"
#include "core/control/leg_ik.hpp"
#include "core/control/robot_model.hpp"
#include "core/exec/leg_odometry.hpp"

namespace namo::exec::test {

// The executive's pelvis height while walking [m].
inline constexpr double kPelvisHeight_m = 0.72;

// Sets q's leg joints so that FK puts the soles at T_world_sole ([0] left)
// with the pelvis at T_world_pelvis; leg IK's status (the first failure).
[[nodiscard]] inline common::Status setLegs(const control::LegModel& legs, const control::Pose3& T_world_pelvis,
                                            const control::Pose3 (&T_world_sole)[common::kSideCount],
                                            control::ModelJointVector& q) {
  control::LegIkWorkspace ws;
  control::LegIkResult r;
  for (common::Side side : {common::Side::kLeft, common::Side::kRight}) {
    const control::LegIkInput in{legs, side, T_world_pelvis.inverse() * T_world_sole[common::index(side)]};
    NAMO_TRY(control::solveLegIk(in, control::LegIkSettings{}, ws, r));
    r.writeTo(q);
  }
  return common::Status::kOk;
}

// The same for planar poses: the pelvis kPelvisHeight_m (or pelvisZ_m)
// above the floor, each sole flat at its lift [m].
[[nodiscard]] inline common::Status setLegs(const control::LegModel& legs, const geometry::Pose2& pelvis,
                                            const geometry::Pose2 (&soles)[common::kSideCount],
                                            const double (&lift_m)[common::kSideCount],
                                            control::ModelJointVector& q, double pelvisZ_m = kPelvisHeight_m) {
  const control::Pose3 T_world_sole[common::kSideCount] = {flatPose(soles[0], lift_m[0]),
                                                            flatPose(soles[1], lift_m[1])};
  return setLegs(legs, flatPose(pelvis, pelvisZ_m), T_world_sole, q);
}

}  // namespace namo::exec::test
