#include "core/planner/scene_check.hpp"

#include <cmath>

#include "core/geometry/hull.hpp"
#include "core/geometry/intersect.hpp"
#include "core/geometry/polygon.hpp"

namespace namo::planner {

using common::Status;
using geometry::Vec2;

const char* toString(SceneIssueKind kind) {
  switch (kind) {
    case SceneIssueKind::kNone: return "ok";
    case SceneIssueKind::kNonFinite: return "not a finite number";
    case SceneIssueKind::kOutOfRange: return "value out of range";
    case SceneIssueKind::kBadBounds: return "bounds are empty (min >= max)";
    case SceneIssueKind::kRobotOutsideBounds: return "robot does not fit inside the bounds";
    case SceneIssueKind::kGoalOutsideBounds: return "goal is outside the bounds";
    case SceneIssueKind::kTooFewVertices: return "footprint needs at least 3 points";
    case SceneIssueKind::kDegenerateFootprint: return "footprint has no area";
    case SceneIssueKind::kBadHeight: return "height has zmin > zmax";
    case SceneIssueKind::kEmptyId: return "empty or unterminated name";
    case SceneIssueKind::kDuplicateId: return "duplicate object id";
    case SceneIssueKind::kObjectsOverlap: return "objects overlap at the start";
    case SceneIssueKind::kRobotInsideObject: return "robot starts inside an object";
    case SceneIssueKind::kCapacity: return "capacity exceeded";
    case SceneIssueKind::kReachBelowRadius: return "reach is below the robot radius";
    case SceneIssueKind::kObjectOutsideBounds: return "object lies wholly outside the bounds";
    case SceneIssueKind::kGoalBlocked: return "goal lies inside or against a static object";
  }
  return "unknown";
}

namespace {

SceneIssue issue(Status status, SceneIssueKind kind, const char* field, std::int32_t object = -1,
                 std::int32_t vertex = -1, double value = 0.0) {
  SceneIssue r;
  r.status = status;
  r.kind = kind;
  r.field = field;
  r.object = object;
  r.vertex = vertex;
  r.value = value;
  return r;
}

// kNone when v is finite and within +-limit.
SceneIssueKind numberKind(double v, double limit) {
  if (!std::isfinite(v)) return SceneIssueKind::kNonFinite;
  if (std::fabs(v) > limit) return SceneIssueKind::kOutOfRange;
  return SceneIssueKind::kNone;
}

bool nameOk(const Name& n) {
  if (n.text[0] == '\0') return false;
  for (char c : n.text) {
    if (c == '\0') return true;
  }
  return false;
}

bool sameName(const Name& a, const Name& b) {
  for (std::size_t i = 0; i < limits::kMaxIdLength; ++i) {
    if (a.text[i] != b.text[i]) return false;
    if (a.text[i] == '\0') return true;
  }
  return true;
}

// Area [m^2] of a ccw convex hull inside the bounds.
Status areaInsideBounds(const common::VectorBase<Vec2>& hull, const geometry::Box2& b, SceneCheckWorkspace& ws,
                        double* area) {
  common::FixedVector<Vec2, 4> box;
  (void)box.pushBack(b.min);
  (void)box.pushBack({b.max.x, b.min.y});
  (void)box.pushBack(b.max);
  (void)box.pushBack({b.min.x, b.max.y});
  return geometry::convexIntersectionArea(hull, box, ws.clipA, ws.clipB, area);
}

#define NAMO_TRY_SCENE(expr, object)                                                          \
  do {                                                                                        \
    const Status s_ = (expr);                                                                 \
    if (s_ != Status::kOk) return issue(s_, SceneIssueKind::kCapacity, "objects[].footprint", (object)); \
  } while (0)

#define NAMO_SCENE_NUMBER(expr, field, limit, object, vertex)                          \
  do {                                                                                 \
    const double v_ = (expr);                                                          \
    const SceneIssueKind k_ = numberKind(v_, (limit));                                 \
    if (k_ != SceneIssueKind::kNone)                                                   \
      return issue(Status::kInvalidArgument, k_, (field), (object), (vertex), v_);     \
  } while (0)

// Names, capacities and the scene-wide numbers: every later test assumes
// finite, moderate values.
SceneIssue checkHeader(const Scene& scene, const SceneCheckSettings& settings) {
  const double lim = settings.maxCoordinate;
  if (!nameOk(scene.name)) return issue(Status::kInvalidArgument, SceneIssueKind::kEmptyId, "name");
  if (scene.objects.size() > limits::kMaxObjects) {
    return issue(Status::kCapacityExceeded, SceneIssueKind::kCapacity, "objects");
  }
  NAMO_SCENE_NUMBER(scene.bounds.min.x, "bounds[0]", lim, -1, -1);
  NAMO_SCENE_NUMBER(scene.bounds.min.y, "bounds[1]", lim, -1, -1);
  NAMO_SCENE_NUMBER(scene.bounds.max.x, "bounds[2]", lim, -1, -1);
  NAMO_SCENE_NUMBER(scene.bounds.max.y, "bounds[3]", lim, -1, -1);
  NAMO_SCENE_NUMBER(scene.robot.start.x, "robot.pose[0]", lim, -1, -1);
  NAMO_SCENE_NUMBER(scene.robot.start.y, "robot.pose[1]", lim, -1, -1);
  NAMO_SCENE_NUMBER(scene.robot.start.yaw, "robot.pose[2]", lim, -1, -1);
  NAMO_SCENE_NUMBER(scene.robot.radius, "robot.radius", lim, -1, -1);
  NAMO_SCENE_NUMBER(scene.robot.reach, "robot.reach", lim, -1, -1);
  NAMO_SCENE_NUMBER(scene.goal.x, "goal[0]", lim, -1, -1);
  NAMO_SCENE_NUMBER(scene.goal.y, "goal[1]", lim, -1, -1);
  if (scene.goalHasYaw) NAMO_SCENE_NUMBER(scene.goalYaw, "goal[2]", lim, -1, -1);
  NAMO_SCENE_NUMBER(scene.goalTolerance, "goal_tolerance", lim, -1, -1);
  if (!(scene.robot.radius > 0.0)) {
    return issue(Status::kInvalidArgument, SceneIssueKind::kOutOfRange, "robot.radius", -1, -1,
                 scene.robot.radius);
  }
  if (!(scene.robot.reach > 0.0)) {
    return issue(Status::kInvalidArgument, SceneIssueKind::kOutOfRange, "robot.reach", -1, -1,
                 scene.robot.reach);
  }
  // A grasp point lies on an object's outline, which the torso keeps about
  // its radius away from: a shorter reach can never grasp anything.
  if (scene.robot.reach < scene.robot.radius) {
    return issue(Status::kInvalidArgument, SceneIssueKind::kReachBelowRadius, "robot.reach", -1, -1,
                 scene.robot.reach);
  }
  if (scene.goalTolerance < 0.0) {
    return issue(Status::kInvalidArgument, SceneIssueKind::kOutOfRange, "goal_tolerance", -1, -1,
                 scene.goalTolerance);
  }
  if (!(scene.bounds.min.x < scene.bounds.max.x) || !(scene.bounds.min.y < scene.bounds.max.y)) {
    return issue(Status::kInvalidArgument, SceneIssueKind::kBadBounds, "bounds");
  }
  return SceneIssue{};
}

// Object i on its own: id, numbers, hull (into ws.hulls[i]), inside the bounds.
SceneIssue checkObject(const Scene& scene, std::int32_t i, SceneCheckWorkspace& ws,
                       const SceneCheckSettings& settings) {
  const double lim = settings.maxCoordinate;
  const SceneObject& o = scene.objects[static_cast<std::size_t>(i)];
  if (!nameOk(o.id)) return issue(Status::kInvalidArgument, SceneIssueKind::kEmptyId, "objects[].id", i);
  for (std::int32_t j = 0; j < i; ++j) {
    if (sameName(o.id, scene.objects[static_cast<std::size_t>(j)].id)) {
      SceneIssue r = issue(Status::kInvalidArgument, SceneIssueKind::kDuplicateId, "objects[].id", i);
      r.other = j;
      return r;
    }
  }
  if (o.footprint.size() > limits::kMaxFootprintVertices) {
    return issue(Status::kCapacityExceeded, SceneIssueKind::kCapacity, "objects[].footprint", i);
  }
  if (o.footprint.size() < 3) {
    return issue(Status::kInvalidArgument, SceneIssueKind::kTooFewVertices, "objects[].footprint", i, -1,
                 static_cast<double>(o.footprint.size()));
  }
  for (std::size_t k = 0; k < o.footprint.size(); ++k) {
    const auto vk = static_cast<std::int32_t>(k);
    NAMO_SCENE_NUMBER(o.footprint[k].x, "objects[].footprint", lim, i, vk);
    NAMO_SCENE_NUMBER(o.footprint[k].y, "objects[].footprint", lim, i, vk);
  }
  NAMO_SCENE_NUMBER(o.zMin, "objects[].height", lim, i, 0);
  NAMO_SCENE_NUMBER(o.zMax, "objects[].height", lim, i, 1);
  if (o.zMin > o.zMax) return issue(Status::kInvalidArgument, SceneIssueKind::kBadHeight, "objects[].height", i);
  NAMO_SCENE_NUMBER(o.mass, "objects[].mass", settings.maxMass, i, -1);
  if (o.mass < 0.0) {
    return issue(Status::kInvalidArgument, SceneIssueKind::kOutOfRange, "objects[].mass", i, -1, o.mass);
  }
  const Status hs = geometry::convexHull(o.footprint.data(), o.footprint.size(), ws.hulls[i]);
  if (hs == Status::kDegenerate) {
    return issue(Status::kDegenerate, SceneIssueKind::kDegenerateFootprint, "objects[].footprint", i);
  }
  if (hs == Status::kInvalidArgument) return issue(hs, SceneIssueKind::kNonFinite, "objects[].footprint", i);
  if (hs != Status::kOk) return issue(hs, SceneIssueKind::kCapacity, "objects[].footprint", i);
  const double area = geometry::signedArea(ws.hulls[i]);
  if (!(area >= settings.minFootprintArea)) {
    return issue(Status::kDegenerate, SceneIssueKind::kDegenerateFootprint, "objects[].footprint", i, -1, area);
  }
  // Walls may reach past the bounds; an object with nothing inside is a
  // mistake (a wrong transform or unit), never part of the room.
  double inside = 0.0;
  NAMO_TRY_SCENE(areaInsideBounds(ws.hulls[i], scene.bounds, ws, &inside), i);
  if (!(inside > settings.overlapArea)) {
    return issue(Status::kInvalidArgument, SceneIssueKind::kObjectOutsideBounds, "objects[].footprint", i, -1,
                 inside);
  }
  return SceneIssue{};
}

// The robot's start and the goal against the bounds and the hulls.
SceneIssue checkStartAndGoal(const Scene& scene, const SceneCheckWorkspace& ws, const SceneCheckSettings& settings) {
  const Vec2 start = scene.robot.start.position();
  const double need = scene.robot.radius - settings.clearanceTolerance;
  const geometry::Box2& b = scene.bounds;
  const double dStart = geometry::insideDistance(b, start);
  if (!(dStart > 0.0) || dStart < need) {
    return issue(Status::kInvalidArgument, SceneIssueKind::kRobotOutsideBounds, "robot.pose", -1, -1, dStart);
  }
  // The torso ends within goalTolerance of the goal, at least `need` from
  // the bounds and from static objects (plan rule 2): a goal closer than
  // need - goalTolerance to either can never be reached.
  const double dGoal = geometry::insideDistance(b, scene.goal);
  if (!(dGoal > 0.0) || dGoal + scene.goalTolerance < need) {
    return issue(Status::kInvalidArgument, SceneIssueKind::kGoalOutsideBounds, "goal", -1, -1, dGoal);
  }
  const std::int32_t n = static_cast<std::int32_t>(scene.objects.size());
  for (std::int32_t i = 0; i < n; ++i) {
    if (scene.objects[static_cast<std::size_t>(i)].movable) continue;
    const double d = geometry::regionDistance(ws.hulls[i], scene.goal);
    if (d + scene.goalTolerance < need) {
      return issue(Status::kInvalidArgument, SceneIssueKind::kGoalBlocked, "goal", i, -1, d);
    }
  }

  for (std::int32_t i = 0; i < n; ++i) {
    const double di = geometry::regionDistance(ws.hulls[i], start);
    if (di < need) return issue(Status::kCollision, SceneIssueKind::kRobotInsideObject, "robot.pose", i, -1, di);
  }
  return SceneIssue{};
}

SceneIssue checkOverlaps(const Scene& scene, SceneCheckWorkspace& ws, const SceneCheckSettings& settings) {
  const std::int32_t n = static_cast<std::int32_t>(scene.objects.size());
  for (std::int32_t i = 0; i < n; ++i) {
    const auto& hi = ws.hulls[i];
    const geometry::Box2 bi = geometry::boundingBox(geometry::ConvexView(hi));
    for (std::int32_t j = i + 1; j < n; ++j) {
      const auto& hj = ws.hulls[j];
      const geometry::Box2 bj = geometry::boundingBox(geometry::ConvexView(hj));
      if (bj.min.x >= bi.max.x || bj.max.x <= bi.min.x || bj.min.y >= bi.max.y || bj.max.y <= bi.min.y) continue;
      double area = 0.0;
      NAMO_TRY_SCENE(geometry::convexIntersectionArea(hi, hj, ws.clipA, ws.clipB, &area), i);
      if (area > settings.overlapArea) {
        SceneIssue r = issue(Status::kCollision, SceneIssueKind::kObjectsOverlap, "objects", i, -1, area);
        r.other = j;
        return r;
      }
    }
  }
  return SceneIssue{};
}

}  // namespace

SceneIssue checkScene(const Scene& scene, SceneCheckWorkspace& ws, const SceneCheckSettings& settings) {
  SceneIssue r = checkHeader(scene, settings);
  if (!r.ok()) return r;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(scene.objects.size()); ++i) {
    r = checkObject(scene, i, ws, settings);
    if (!r.ok()) return r;
  }
  r = checkStartAndGoal(scene, ws, settings);
  if (!r.ok()) return r;
  return checkOverlaps(scene, ws, settings);
}

#undef NAMO_SCENE_NUMBER
#undef NAMO_TRY_SCENE

}  // namespace namo::planner
