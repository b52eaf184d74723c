#include "core/exec/grasp_positioning.hpp"

#include <cmath>

#include "core/common/dmath.hpp"

namespace namo::exec {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

namespace {

bool finitePose(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

bool validInput(const GraspPositioningInput& in, const GraspPositioningSettings& s) {
  return in.obstacles != nullptr && finitePose(in.T_world_torsoPlanned) && finitePose(in.T_world_torso) &&
         geometry::isFinite(in.p_world_contactPlanned) && geometry::isFinite(in.p_world_contact) &&
         std::isfinite(in.robotRadius_m) && in.robotRadius_m > 0.0 && std::isfinite(in.clearanceMargin_m) &&
         in.stepsTaken >= 0 && std::isfinite(s.regionHalf_m) && s.regionHalf_m >= 0.0 &&
         std::isfinite(s.yawTolerance_rad) && s.yawTolerance_rad >= 0.0 && s.maxSteps >= 0 &&
         std::isfinite(s.maxStep_m) && s.maxStep_m > 0.0;
}

// The clearance the step keeps: the lattice's plain disc, or less where the
// start or the planned grasp pose (the planner's standoff) has less; never
// less than rule 2's radius - slack.
double stepClearance(const GraspPositioningInput& in, const Pose2& plannedNow) {
  const locomotion::NavObstacles& obs = *in.obstacles;
  const double plain = in.robotRadius_m - locomotion::kClearanceSlack_m + in.clearanceMargin_m;
  const double have = std::fmin(locomotion::pointClearance(obs, in.T_world_torso.position()),
                                locomotion::pointClearance(obs, plannedNow.position()));
  const double need = std::fmin(plain, have - 0.001);  // 1 mm: the heading kept puts it a little off the plan's
  return std::fmax(need, in.robotRadius_m - locomotion::kClearanceSlack_m);
}

bool pathClear(const GraspPositioningInput& in, const common::VectorBase<Pose2>& path, double clearance) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!locomotion::segmentClear(*in.obstacles, path[i - 1].position(), path[i].position(), clearance)) return false;
  }
  return true;
}

}  // namespace

const char* toString(GraspAdjust adjust) {
  switch (adjust) {
    case GraspAdjust::kInRegion: return "in_region";
    case GraspAdjust::kStep: return "step";
    case GraspAdjust::kLimit: return "limit";
    case GraspAdjust::kBlocked: return "blocked";
  }
  return "?";
}

Status solveGraspPositioning(const GraspPositioningInput& in, const GraspPositioningSettings& s,
                             GraspPositioningWorkspace& ws, GraspPositioningResult& result) {
  result = GraspPositioningResult{};
  common::VectorBase<Pose2>& path = ws.path_world;
  path.clear();
  if (!validInput(in, s)) return Status::kInvalidArgument;
  // The plan's region: where its contact sits in its grasp pose.
  const Vec2 centre = in.T_world_torsoPlanned.inverse().apply(in.p_world_contactPlanned);
  control::TorsoPositioningSettings ts;
  ts.region = {centre.x - s.regionHalf_m, centre.x + s.regionHalf_m, centre.y - s.regionHalf_m,
               centre.y + s.regionHalf_m};
  ts.yawTolerance_rad = s.yawTolerance_rad;
  result.error_torso = in.T_world_torso.inverse().apply(in.p_world_contact) - centre;
  result.yawError_rad = common::wrapAngle(in.T_world_torsoPlanned.yaw - in.T_world_torso.yaw);
  if (control::contactInRegion(in.T_world_torso, in.p_world_contact, ts.region) &&
      std::fabs(result.yawError_rad) <= s.yawTolerance_rad) {
    return Status::kOk;
  }
  double sn = 0.0;
  double cs = 0.0;
  common::dsincos(in.T_world_torsoPlanned.yaw, &sn, &cs);
  control::SecondStep step;
  NAMO_TRY(control::planSecondStep({in.T_world_torso, in.p_world_contact, {cs, sn}}, ts, step));
  result.T_world_target = step.T_world_final;
  if (in.stepsTaken >= s.maxSteps) {
    result.adjust = GraspAdjust::kLimit;
    return Status::kOk;
  }
  const Vec2 d = step.T_world_final.position() - in.T_world_torso.position();
  result.adjust = GraspAdjust::kBlocked;
  if (geometry::norm(d) > s.maxStep_m) return Status::kOk;
  NAMO_TRY(straightWalk(in.T_world_torso, d, path));
  path[path.size() - 1].yaw = step.T_world_final.yaw;
  // The planned grasp pose where the object is now (moved as the contact).
  Pose2 plannedNow = in.T_world_torsoPlanned;
  plannedNow.x += in.p_world_contact.x - in.p_world_contactPlanned.x;
  plannedNow.y += in.p_world_contact.y - in.p_world_contactPlanned.y;
  // A start already inside (an estimate of the object off by a few cm) may
  // walk out: the path keeps what the start has, the end the full need.
  const double need = stepClearance(in, plannedNow);
  const double startClear = locomotion::pointClearance(*in.obstacles, in.T_world_torso.position());
  if (locomotion::pointClearance(*in.obstacles, step.T_world_final.position()) < need ||
      !pathClear(in, path, std::fmin(need, startClear - 0.001))) {
    path.clear();
    return Status::kOk;
  }
  result.adjust = GraspAdjust::kStep;
  return Status::kOk;
}

}  // namespace namo::exec
