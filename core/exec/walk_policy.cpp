#include "core/exec/walk_policy.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/geometry/hull.hpp"

namespace namo::exec {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

namespace {

// WalkSettings::taperExtraClearance: the extra clearance grows by 0.15 m
// per m away from the start and the goal, so it is full 0.67 m from a start
// or goal with 10 cm less room. 0.25 was too steep for the lattice's
// 15 deg turns: along a wall to a goal 0.33 m off it with the wall's yaw,
// no path in 42,635 expansions (0.15: 548; measured before turns in place
// were restricted, which also rule that walk out: walk_policy_test frees
// its yaw).
constexpr double kTaperSlope = 0.15;

// What the lattice counts as clear: radius - slack + margin.
double clearDisc(double radius_m, double margin_m) { return radius_m - locomotion::kClearanceSlack_m + margin_m; }

Status query(const WalkInput& in, const Pose2& start, double radius_m, double margin_m, const WalkSettings& s,
             WalkWorkspace& ws, WalkResult& result, double taperedExtra_m = 0.0) {
  locomotion::NavQuery q;
  q.start_world = start;
  q.goal_world = in.target_world.position();
  q.robotRadius = radius_m;
  q.goalTolerance = in.goalTolerance_m;
  q.goalHasYaw = in.goalHasYaw;
  q.goalYaw = in.target_world.yaw;
  q.yawTolerance = in.yawTolerance_rad;
  q.taperedExtra_m = taperedExtra_m;
  q.rotateExtra_m = s.turnWhereExtraFits ? taperedExtra_m : 0.0;
  q.taperSlope = kTaperSlope;
  locomotion::NavSettings nav = s.nav;
  nav.clearanceMargin = margin_m;
  const Status status = locomotion::planNavigation({*in.obstacles, q}, nav, ws.nav, ws.navResult);
  ++result.queries;
  result.expansions += static_cast<std::int64_t>(ws.navResult.expansions);
  return status;
}

// Step 1: back steps while they gain room. Returns the clearance [m] of the
// path's last pose.
double retreat(const WalkInput& in, const WalkSettings& s, bool fromInside, WalkResult& result) {
  const locomotion::NavObstacles& obs = *in.obstacles;
  Pose2 at = in.start_world;
  double clearance = locomotion::pointClearance(obs, at.position());
  if (!in.retreatFirst) return clearance;
  double backClear = clearDisc(in.robotRadius_m - s.escapeShrink_m, s.nav.clearanceMargin);
  if (fromInside) backClear = std::fmin(backClear, clearance - 0.001);
  const int steps = static_cast<int>(std::floor(s.retreat_m / locomotion::kBackwardStep + 1e-9));
  const locomotion::NavAction back = locomotion::navAction(0);
  for (int k = 0; k < steps; ++k) {
    const Pose2 next = locomotion::applyNavAction(at, back);
    // Only while it gains room: backing towards a wall would not help.
    const double nextClearance = locomotion::pointClearance(obs, next.position());
    if (!(nextClearance > clearance) || !locomotion::segmentClear(obs, at.position(), next.position(), backClear)) {
      break;
    }
    if (result.path_world.pushBack(next) != Status::kOk) break;
    clearance = nextClearance;
    at = next;
  }
  return clearance;
}

// The extra clearance a walk tries first without WalkSettings::taperExtraClearance:
// the preferred one cut to the room beyond the plain disc that the start and
// the goal have (1 mm to spare): a goal beside the next object to grasp
// leaves none.
double roomAtEnds(const WalkInput& in, double startClearance, const WalkSettings& s) {
  const double base = in.robotRadius_m - locomotion::kClearanceSlack_m + 0.001 + s.nav.clearanceMargin;
  const double goalRoom = locomotion::pointClearance(*in.obstacles, in.target_world.position()) - base;
  return std::fmin(s.preferredExtraClearance_m, std::fmin(startClearance - base, goalRoom));
}

// Step 2: the lattice from the path's last pose with the plain disc, first
// with more clearance: the full extra, then half of it (a doorway a little
// narrower), then none. Tapered (WalkSettings::taperExtraClearance), the
// full preferred extra away from the start and the goal; else on the whole
// walk, cut to their room.
Status roomyWalk(const WalkInput& in, double startClearance, const WalkSettings& s, WalkWorkspace& ws,
                 WalkResult& result) {
  const Pose2 start = result.path_world[result.path_world.size() - 1];
  const bool taper = s.taperExtraClearance;
  const double extra = taper ? s.preferredExtraClearance_m : roomAtEnds(in, startClearance, s);
  result.margin_m = s.nav.clearanceMargin;
  for (double tryExtra = extra; tryExtra > 0.005; tryExtra *= 0.5) {
    const double margin_m = taper ? s.nav.clearanceMargin : s.nav.clearanceMargin + tryExtra;
    if (query(in, start, in.robotRadius_m, margin_m, s, ws, result, taper ? tryExtra : 0.0) == Status::kOk) {
      result.margin_m = s.nav.clearanceMargin + tryExtra;
      return Status::kOk;
    }
  }
  return query(in, start, in.robotRadius_m, s.nav.clearanceMargin, s, ws, result);
}

// Step 3a: from a start inside the plain disc, the shortest straight walk
// out of it (0.1 m steps at the start's heading, 16 directions, at most
// kEscapeSteps), every step clear by the escape disc. Ties: the most
// clearance, then the lowest direction index. True with the steps appended
// and *clearance the clearance where they end.
constexpr int kEscapeSteps = 3;
constexpr int kEscapeDirections = 16;
bool escapeSteps(const WalkInput& in, const WalkSettings& s, double* clearance, WalkResult& result) {
  const locomotion::NavObstacles& obs = *in.obstacles;
  const Pose2 start = result.path_world[result.path_world.size() - 1];
  const double startClearance = locomotion::pointClearance(obs, start.position());
  const double plain = clearDisc(in.robotRadius_m, s.nav.clearanceMargin) + 0.001;
  const double escape = std::fmin(clearDisc(in.robotRadius_m - s.escapeShrink_m, s.nav.clearanceMargin),
                                  startClearance - 0.001);
  for (int n = 1; n <= kEscapeSteps; ++n) {
    int best = -1;
    double bestClearance = plain;
    Vec2 bestStep;
    for (int k = 0; k < kEscapeDirections; ++k) {
      double sn = 0.0;
      double cs = 0.0;
      common::dsincos(start.yaw + 2.0 * common::kPi * k / kEscapeDirections, &sn, &cs);
      const Vec2 step{locomotion::kBackwardStep * cs, locomotion::kBackwardStep * sn};
      const Vec2 end = start.position() + step * static_cast<double>(n);
      const double c = locomotion::pointClearance(obs, end);
      if (c > bestClearance && locomotion::segmentClear(obs, start.position(), end, escape)) {
        best = k;
        bestClearance = c;
        bestStep = step;
      }
    }
    if (best < 0) continue;
    for (int i = 1; i <= n; ++i) {
      const Vec2 p = start.position() + bestStep * static_cast<double>(i);
      if (result.path_world.pushBack({p.x, p.y, start.yaw}) != Status::kOk) return false;
    }
    *clearance = bestClearance;
    return true;
  }
  return false;
}

// Steps 2 and 3: the plain lattice; from inside its disc, escape steps and
// the plain lattice from there, else the lattice with the smaller disc (the
// whole walk with it passed a chair at 0.276 m: figure4 heavy seed 6).
Status latticeWalk(const WalkInput& in, double startClearance, const WalkSettings& s, WalkWorkspace& ws,
                   WalkResult& result) {
  Status status = roomyWalk(in, startClearance, s, ws, result);
  if (status != Status::kCollision || !(s.escapeShrink_m > 0.0)) return status;
  const std::size_t before = result.path_world.size();
  double clearance = 0.0;
  if (escapeSteps(in, s, &clearance, result)) {
    status = roomyWalk(in, clearance, s, ws, result);
    if (status == Status::kOk) return status;
    (void)result.path_world.resize(before);
  }
  const Pose2 start = result.path_world[before - 1];
  status = query(in, start, in.robotRadius_m - s.escapeShrink_m, s.nav.clearanceMargin, s, ws, result);
  result.margin_m = s.nav.clearanceMargin - s.escapeShrink_m;
  return status;
}

// straightWhenClear: the target ahead along the start heading, at its yaw,
// on a segment clear of the plain disc.
bool straightAhead(const WalkInput& in, const WalkSettings& s) {
  const Pose2& a = in.start_world;
  const Vec2 d = in.target_world.position() - a.position();
  const double len = geometry::norm(d);
  if (!s.straightWhenClear || !(len > 1e-6)) return false;
  if (in.goalHasYaw && !(std::fabs(common::wrapAngle(in.target_world.yaw - a.yaw)) <= in.yawTolerance_rad)) {
    return false;
  }
  double sy = 0.0;
  double cy = 0.0;
  common::dsincos(a.yaw, &sy, &cy);
  const double kCos8Deg = 0.990268;  // straightWalk's forward cone
  if (!((d.x * cy + d.y * sy) / len >= kCos8Deg)) return false;
  return locomotion::segmentClear(*in.obstacles, a.position(), in.target_world.position(),
                                  clearDisc(in.robotRadius_m, s.nav.clearanceMargin));
}

// The roomiest (most clearance) of the points r and 2 r from centre in 8
// directions from yaw0, when roomier than *best (ties: the first, nearer
// then lower angle); true with *best and *p set to it.
bool roomiestAround(const locomotion::NavObstacles& obs, Vec2 centre, double yaw0, double r, double* best, Vec2* p) {
  bool found = false;
  for (int k = 0; k < 16; ++k) {
    double sy = 0.0;
    double cy = 0.0;
    common::dsincos(yaw0 + 0.25 * common::kPi * (k % 8), &sy, &cy);
    const double d = k < 8 ? r : 2.0 * r;
    const Vec2 q = centre + Vec2{cy * d, sy * d};
    const double c = locomotion::pointClearance(obs, q);
    if (c > *best) {
      *best = c;
      *p = q;
      found = true;
    }
  }
  return found;
}

// approachBackoff_m: the roomiest point (most clearance) among those that
// far and twice as far from the target in 8 directions, when roomier than
// the target; the roomy lattice to it (any heading), then the plain lattice
// from there to the target (the query the caller appends). Else, or
// without a path either way, the lattice to the target itself.
Status viaRoomyWaypoint(const WalkInput& in, double startClearance, const WalkSettings& s, WalkWorkspace& ws,
                        WalkResult& result) {
  if (in.exactTarget && s.approachBackoff_m > 0.0) {
    const locomotion::NavObstacles& obs = *in.obstacles;
    const std::size_t before = result.path_world.size();
    WalkInput leg = in;
    leg.goalHasYaw = false;
    double best = locomotion::pointClearance(obs, in.target_world.position());
    Vec2 p;
    const bool found = roomiestAround(obs, in.target_world.position(), in.target_world.yaw + common::kPi,
                                      s.approachBackoff_m, &best, &p);
    if (found) leg.target_world = {p.x, p.y, in.target_world.yaw};
    if (found && latticeWalk(leg, startClearance, s, ws, result) == Status::kOk) {
      const double margin = result.margin_m;
      const locomotion::NavPath& first = ws.navResult.path;
      for (std::size_t i = 1; i < first.poses_world.size(); ++i) NAMO_TRY(result.path_world.pushBack(first.poses_world[i]));
      const Pose2 via = result.path_world[result.path_world.size() - 1];
      if (query(in, via, in.robotRadius_m, s.nav.clearanceMargin, s, ws, result) == Status::kOk) {
        result.margin_m = margin;  // the roomy part's; the last leg keeps the plain margin
        return Status::kOk;
      }
    }
    (void)result.path_world.resize(before);
  }
  return latticeWalk(in, startClearance, s, ws, result);
}

// goalRoomShift_m: the roomiest of the points that far and half as far from
// a goal with less room than the preferred extra (ties: the first, nearer
// then lower angle); true with the input aimed at it.
bool shiftToRoom(const WalkSettings& s, WalkInput& in) {
  if (in.exactTarget || !(s.goalRoomShift_m > 0.0)) return false;
  const locomotion::NavObstacles& obs = *in.obstacles;
  const Vec2 goal = in.target_world.position();
  double best = locomotion::pointClearance(obs, goal);
  if (!(best < clearDisc(in.robotRadius_m, s.nav.clearanceMargin) + s.preferredExtraClearance_m)) return false;
  Vec2 p;
  if (!roomiestAround(obs, goal, 0.0, 0.5 * s.goalRoomShift_m, &best, &p)) return false;
  in.target_world.x = p.x;
  in.target_world.y = p.y;
  return true;
}

bool validSettings(const WalkSettings& s, const WalkInput& in) {
  return in.obstacles != nullptr && s.retreat_m >= 0.0 && s.retreat_m <= 1.0 && s.goalRoomShift_m >= 0.0 &&
         s.goalRoomShift_m <= 0.1 &&
         s.preferredExtraClearance_m >= 0.0 && s.preferredExtraClearance_m <= 0.5 && s.escapeShrink_m >= 0.0 &&
         s.escapeShrink_m < in.robotRadius_m && s.approachBackoff_m >= 0.0 && s.approachBackoff_m <= 0.5;
}

}  // namespace

Status footprintHull(const common::VectorBase<Vec2>& footprint, const Pose2& T, geometry::Polygon& hull) {
  Vec2 pts[limits::kMaxFootprintVertices];
  if (footprint.size() > limits::kMaxFootprintVertices) return Status::kCapacityExceeded;
  for (std::size_t k = 0; k < footprint.size(); ++k) pts[k] = T.apply(footprint[k]);
  return geometry::convexHull(pts, footprint.size(), hull);
}

Status buildNavObstacles(const planner::Scene& scene, const Pose2* motion, std::int32_t skip,
                         locomotion::NavObstacles& out) {
  out.obstacles.clear();
  out.hasBounds = true;
  out.bounds_world = scene.bounds;
  Status first = Status::kOk;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (static_cast<std::int32_t>(i) == skip) continue;
    const planner::SceneObject& o = scene.objects[i];
    geometry::Polygon hull;
    Status s = footprintHull(o.footprint, o.movable && motion != nullptr ? motion[i] : Pose2{}, hull);
    if (s == Status::kOk) s = locomotion::addConvexObstacle(&out, hull);
    if (s != Status::kOk && first == Status::kOk) first = s;
  }
  return first;
}

Status straightWalk(const Pose2& from, const Vec2& d, common::VectorBase<Pose2>& out) {
  out.clear();
  if (!(std::isfinite(from.x) && std::isfinite(from.y) && std::isfinite(from.yaw) && std::isfinite(d.x) &&
        std::isfinite(d.y))) {
    return Status::kInvalidArgument;
  }
  const double len = geometry::norm(d);
  double s = 0.0;
  double c = 0.0;
  common::dsincos(from.yaw, &s, &c);
  const bool forward = len > 0.0 && (d.x * c + d.y * s) / len > 0.99;
  const double maxStep = forward ? locomotion::kForwardStep : locomotion::kBackwardStep;
  const double steps = std::ceil(len / maxStep - 1e-9);
  if (!(steps < static_cast<double>(out.capacity()))) return Status::kCapacityExceeded;
  const int n = steps < 1.0 ? 1 : static_cast<int>(steps);
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    NAMO_TRY(out.pushBack({from.x + t * d.x, from.y + t * d.y, from.yaw}));
  }
  return Status::kOk;
}

Status retreatWalk(const WalkInput& in_given, const WalkSettings& s, WalkResult& result) {
  result = WalkResult{};
  WalkInput in = in_given;
  in.retreatFirst = true;
  if (!validSettings(s, in)) return Status::kInvalidArgument;
  NAMO_TRY(result.path_world.pushBack(in.start_world));
  (void)retreat(in, s, true, result);
  return Status::kOk;
}

Status solveWalk(const WalkInput& given, const WalkSettings& s, WalkWorkspace& ws, WalkResult& result) {
  result = WalkResult{};
  if (!validSettings(s, given)) return Status::kInvalidArgument;
  WalkInput in = given;
  const bool shifted = shiftToRoom(s, in);
  if (!in.retreatFirst && straightAhead(in, s)) {
    NAMO_TRY(straightWalk(in.start_world, in.target_world.position() - in.start_world.position(), result.path_world));
    result.margin_m = s.nav.clearanceMargin;
    if (in.exactTarget && std::fabs(common::wrapAngle(in.target_world.yaw - in.start_world.yaw)) > 1e-9) {
      NAMO_TRY(result.path_world.pushBack(in.target_world));
    }
    return Status::kOk;
  }
  NAMO_TRY(result.path_world.pushBack(in.start_world));
  const double clearance = retreat(in, s, false, result);
  // A shifted goal is no grasp: no roomy waypoint before it.
  NAMO_TRY(shifted ? latticeWalk(in, clearance, s, ws, result) : viaRoomyWaypoint(in, clearance, s, ws, result));
  const locomotion::NavPath& lattice = ws.navResult.path;
  // poses_world[0] is the lattice's start, already the path's last pose.
  for (std::size_t i = 1; i < lattice.poses_world.size(); ++i) NAMO_TRY(result.path_world.pushBack(lattice.poses_world[i]));
  if (in.exactTarget) {
    const Pose2 end = result.path_world[result.path_world.size() - 1];
    if (geometry::norm(end.position() - in.target_world.position()) > 1e-6 ||
        std::fabs(common::wrapAngle(end.yaw - in.target_world.yaw)) > 1e-9) {
      NAMO_TRY(result.path_world.pushBack(in.target_world));
    }
  }
  return Status::kOk;
}

}  // namespace namo::exec
