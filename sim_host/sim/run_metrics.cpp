#include "sim_host/sim/run_metrics.hpp"

#include <cmath>
#include <cstdio>

#include "core/common/dmath.hpp"
#include "core/geometry/hull.hpp"

namespace namo::sim_host {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

namespace {

constexpr double kDegPerRad = 180.0 / common::kPi;

double seconds(std::int64_t us) { return 1e-6 * static_cast<double>(us); }

// The pose with its position at the object's footprint centroid moved by
// the motion, its yaw the motion's.
Pose2 objectPose(const planner::SceneObject& object, const Pose2& motion_world) {
  const Vec2 c = motion_world.apply(geometry::centroid(object.footprint));
  return {c.x, c.y, motion_world.yaw};
}

}  // namespace

Status supportPolygon(const control::RobotModel& model, const exec::ExecCommand& c, geometry::Polygon* polygon_world) {
  polygon_world->clear();
  // World from odometry: the command gives the torso in both.
  const Pose2 T_world_odom = c.T_world_torso.compose(c.T_odom_torso.inverse());
  Vec2 corners[8];
  std::size_t n = 0;
  for (std::size_t s = 0; s < common::kSideCount; ++s) {
    if (c.footLift[s] != 0.0) continue;  // swinging
    const control::SoleFrame& sole = model.sole(static_cast<common::Side>(s));
    const Pose2 T_world_sole = T_world_odom.compose(c.T_odom_foot[s]);
    Vec2 corners_sole[4];
    sole.corners(corners_sole);
    for (const Vec2 corner : corners_sole) corners[n++] = T_world_sole.apply(corner);
  }
  if (n == 0) return Status::kOk;
  return geometry::convexHull(corners, n, *polygon_world);
}

RunMetrics runMetrics(const control::RobotModel& model, const std::vector<TrajRow>& rows) {
  RunMetrics m;
  double sumSq = 0.0;
  geometry::Polygon support;
  for (const TrajRow& r : rows) {
    if (r.live && (m.maxTiltUs < 0 || r.trueTilt > m.maxTilt_rad)) {
      m.maxTilt_rad = r.trueTilt;
      m.maxTiltUs = r.c.timeUs;
    }
    if (!r.c.zmpValid || supportPolygon(model, r.c, &support) != Status::kOk || support.size() < 3) continue;
    // signedDistance is negative inside: the margin is its opposite.
    const double margin = -geometry::signedDistance(support, r.c.zmpMeasured_world);
    if (!std::isfinite(margin)) continue;
    const double referenceMargin = -geometry::signedDistance(support, r.c.zmpReference_world);
    if (m.zmpTicks == 0 || margin < m.minZmpMargin_m) {
      m.minZmpMargin_m = margin;
      m.minZmpMarginUs = r.c.timeUs;
    }
    if (m.zmpTicks == 0 || referenceMargin < m.minReferenceMargin_m) m.minReferenceMargin_m = referenceMargin;
    if (margin < 0.0) ++m.zmpOutsideTicks;
    const Vec2 e = r.c.zmpMeasured_world - r.c.zmpReference_world;
    sumSq += e.x * e.x + e.y * e.y;
    ++m.zmpTicks;
  }
  if (m.zmpTicks > 0) m.rmsZmpError_m = std::sqrt(sumSq / static_cast<double>(m.zmpTicks));
  return m;
}

std::vector<PlannedPlacement> planPlacements(const planner::Plan& plan,
                                             const std::vector<Pose2>& estimatedMotion_world) {
  std::vector<Pose2> motion = estimatedMotion_world;  // moved along as the plan's steps move them
  std::vector<PlannedPlacement> out;
  for (const planner::PlanStep& step : plan.steps) {
    PlannedPlacement p;
    const bool valid = step.type == planner::StepType::kManipulate && step.object >= 0 &&
                       static_cast<std::size_t>(step.object) < motion.size() && step.poseCount > 0 &&
                       step.firstPose + step.poseCount <= plan.poses.size();
    if (valid) {
      const Pose2& a = plan.poses[step.firstPose];
      const Pose2& b = plan.poses[step.firstPose + step.poseCount - 1];
      Pose2& m = motion[static_cast<std::size_t>(step.object)];
      m = b.compose(a.inverse()).compose(m);
      p.object = step.object;
      p.motion_world = m;
    }
    out.push_back(p);
  }
  return out;
}

PlacementError placementError(const planner::SceneObject& object, const PlannedPlacement& planned,
                              const Pose2& trueMotion_world) {
  PlacementError e;
  e.object = planned.object;
  e.stepEnded = planned.stepEnded;
  e.truth = objectPose(object, trueMotion_world);
  e.planned = objectPose(object, planned.motion_world);
  e.distance_m = geometry::norm(e.truth.position() - e.planned.position());
  e.yaw_rad = std::fabs(common::wrapAngle(e.truth.yaw - e.planned.yaw));
  return e;
}

std::string describeZmp(const RunMetrics& m) {
  char buf[320];
  if (m.zmpTicks == 0) return "zmp: no tick with the feet carrying the robot";
  std::snprintf(buf, sizeof buf,
                "zmp over %lld ticks with the feet loaded: smallest margin to the support polygon %.4f m at %.3f s "
                "(measured ZMP; negative: outside), outside in %lld ticks; RMS error measured vs reference %.4f m; "
                "reference's smallest margin %.4f m",
                static_cast<long long>(m.zmpTicks), m.minZmpMargin_m, seconds(m.minZmpMarginUs),
                static_cast<long long>(m.zmpOutsideTicks), m.rmsZmpError_m, m.minReferenceMargin_m);
  return buf;
}

std::string describeTilt(const RunMetrics& m) {
  if (m.maxTiltUs < 0) return "torso tilt: unknown (no plant truth)";
  char buf[160];
  std::snprintf(buf, sizeof buf, "torso tilt: largest %.2f deg (%.4f rad) at %.3f s (true pelvis from upright)",
                m.maxTilt_rad * kDegPerRad, m.maxTilt_rad, seconds(m.maxTiltUs));
  return buf;
}

std::string describePlacement(const planner::Scene& scene, const PlacementError& e) {
  const char* id = e.object >= 0 && static_cast<std::size_t>(e.object) < scene.objects.size()
                       ? scene.objects[static_cast<std::size_t>(e.object)].id.text
                       : "?";
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "object %s final pose: true x %.4f y %.4f yaw %.4f rad; planned x %.4f y %.4f yaw %.4f rad; "
                "error %.4f m %.4f rad%s",
                id, e.truth.x, e.truth.y, e.truth.yaw, e.planned.x, e.planned.y, e.planned.yaw, e.distance_m,
                e.yaw_rad, e.stepEnded ? "" : " (its manipulation did not end)");
  return buf;
}

}  // namespace namo::sim_host
