#include "core/planner/plan_check.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/geometry/hull.hpp"
#include "core/geometry/intersect.hpp"
#include "core/geometry/mesh.hpp"
#include "core/geometry/polygon.hpp"

namespace namo::planner {

using geometry::Pose2;
using geometry::Vec2;

const char* toString(PlanViolation v) {
  switch (v) {
    case PlanViolation::kNone: return "ok";
    case PlanViolation::kNoSteps: return "a solved plan has steps";
    case PlanViolation::kEmptyPath: return "path needs [x, y, yaw] poses";
    case PlanViolation::kBadPoseRange: return "path poses outside the plan's pose pool";
    case PlanViolation::kUnknownObject: return "unknown object";
    case PlanViolation::kDiscontinuous: return "step does not start where the previous one ended";
    case PlanViolation::kTooCloseToBounds: return "torso too close to the bounds";
    case PlanViolation::kTooCloseToObject: return "torso too close to an object";
    case PlanViolation::kContactOffOutline: return "contact not on the object's outline";
    case PlanViolation::kContactOutOfReach: return "contact out of reach";
    case PlanViolation::kContactOffMesh: return "contact not at a mesh vertex 0.5 to 1.0 m high";
    case PlanViolation::kStaticObject: return "the object is static";
    case PlanViolation::kObjectLeavesBounds: return "held object leaves the bounds";
    case PlanViolation::kObjectCollides: return "held object runs into another object";
    case PlanViolation::kYawChanges: return "yaw changes while holding the object";
    case PlanViolation::kNoMotion: return "the manipulation does not move";
    case PlanViolation::kNotStraight: return "the path is not straight";
    case PlanViolation::kWrongContactCount: return "wrong number of contacts for the object's class";
    case PlanViolation::kSmallNotAlongHeading: return "a small object is moved by walking forward or backward";
    case PlanViolation::kSmallHeadingNotOf8: return "heading is not one of the 8 directions";
    case PlanViolation::kLargeNotPerpendicular: return "motion is not perpendicular to the contact line";
    case PlanViolation::kLargeCentroidOffLine: return "the object's centroid is off the line of action";
    case PlanViolation::kGoalMissed: return "the plan does not end at the goal";
  }
  return "unknown";
}

PlanRule ruleOf(PlanViolation v) {
  switch (v) {
    case PlanViolation::kNone: return PlanRule::kNone;
    case PlanViolation::kNoSteps:
    case PlanViolation::kEmptyPath:
    case PlanViolation::kBadPoseRange:
    case PlanViolation::kUnknownObject: return PlanRule::kFormat;
    case PlanViolation::kDiscontinuous: return PlanRule::kContinuity;
    case PlanViolation::kTooCloseToBounds:
    case PlanViolation::kTooCloseToObject: return PlanRule::kClearance;
    case PlanViolation::kContactOffOutline:
    case PlanViolation::kContactOffMesh:
    case PlanViolation::kContactOutOfReach: return PlanRule::kContact;
    case PlanViolation::kStaticObject:
    case PlanViolation::kObjectLeavesBounds:
    case PlanViolation::kObjectCollides: return PlanRule::kHeldObject;
    case PlanViolation::kYawChanges:
    case PlanViolation::kNoMotion:
    case PlanViolation::kNotStraight:
    case PlanViolation::kWrongContactCount:
    case PlanViolation::kSmallNotAlongHeading:
    case PlanViolation::kSmallHeadingNotOf8:
    case PlanViolation::kLargeNotPerpendicular:
    case PlanViolation::kLargeCentroidOffLine: return PlanRule::kActionSpace;
    case PlanViolation::kGoalMissed: return PlanRule::kGoal;
  }
  return PlanRule::kFormat;
}

namespace {

using Hull = PlanCheckWorkspace::Hull;

double dist(Vec2 a, Vec2 b) { return geometry::norm(b - a); }

// Number of sub-steps of a segment of length d (namo_check.py: max(1, ceil(d / STEP))).
std::int64_t subSteps(double d, double step) {
  const double n = std::ceil(d / step);
  if (!(n >= 1.0)) return 1;
  if (n > 1.0e7) return 10000000;  // paths are checked in bounded time
  return static_cast<std::int64_t>(n);
}

// Visits the torso positions every `step` along the polyline, then its last
// vertex; stops at the first f() returning false. Returns false then.
template <class F>
bool forEachSample(const Pose2* path, std::size_t count, double step, F&& f) {
  if (count == 1) return f(path[0].position());
  for (std::size_t i = 0; i + 1 < count; ++i) {
    const Pose2& a = path[i];
    const Pose2& b = path[i + 1];
    const std::int64_t n = subSteps(dist(a.position(), b.position()), step);
    const double nd = static_cast<double>(n);
    for (std::int64_t k = 0; k < n; ++k) {
      const double kd = static_cast<double>(k);
      if (!f(Vec2{a.x + (b.x - a.x) * kd / nd, a.y + (b.y - a.y) * kd / nd})) return false;
    }
  }
  return f(path[count - 1].position());
}

// Same, interpolating full poses (yaw linearly, as namo_check.py).
template <class F>
bool forEachDensePose(const Pose2* path, std::size_t count, double step, F&& f) {
  for (std::size_t i = 0; i + 1 < count; ++i) {
    const Pose2& a = path[i];
    const Pose2& b = path[i + 1];
    const std::int64_t n = subSteps(dist(a.position(), b.position()), step);
    const double nd = static_cast<double>(n);
    for (std::int64_t k = 0; k < n; ++k) {
      const double kd = static_cast<double>(k);
      if (!f(Pose2{a.x + (b.x - a.x) * kd / nd, a.y + (b.y - a.y) * kd / nd,
                   a.yaw + (b.yaw - a.yaw) * kd / nd})) {
        return false;
      }
    }
  }
  return f(path[count - 1]);
}

struct Checker {
  const Scene& scene;
  const Plan& plan;
  PlanCheckWorkspace& ws;
  const PlanCheckSettings& s;
  PlanCheckResult r;

  bool fail(PlanViolation v, std::int32_t step, Vec2 where = {}, double value = 0.0, double limit = 0.0) {
    r.violation = v;
    r.step = step;
    r.where = where;
    r.value = value;
    r.limit = limit;
    return false;
  }

  // Rule 2 at q against the bounds and objects; `only` >= 0 tests just that
  // object, `skip` >= 0 leaves that one out.
  bool clear(Vec2 q, std::int32_t step, std::int32_t only, std::int32_t skip) {
    const double need = scene.robot.radius - s.clearanceTolerance;
    const geometry::Box2& b = scene.bounds;
    const bool inside = q.x > b.min.x && q.x < b.max.x && q.y > b.min.y && q.y < b.max.y;
    const double d = geometry::insideDistance(b, q);
    if (!inside || d < need) {
      r.boundsHit = true;
      return fail(PlanViolation::kTooCloseToBounds, step, q, inside ? d : 0.0, need);
    }
    const auto n = static_cast<std::int32_t>(scene.objects.size());
    for (std::int32_t i = 0; i < n; ++i) {
      if (only >= 0 && i != only) continue;
      if (i == skip) continue;
      const double di = geometry::regionDistance(ws.hulls[i], q);
      if (di < need) {
        r.object = i;
        return fail(PlanViolation::kTooCloseToObject, step, q, di, need);
      }
    }
    return true;
  }

  bool action(std::int32_t si, const PlanStep& st, const Pose2* path, std::size_t count, const Hull& shape,
              ObjectClass cls) {
    const double yaw = path[0].yaw;
    for (std::size_t k = 0; k < count; ++k) {
      const double dy = std::fabs(common::wrapAngle(path[k].yaw - yaw));
      if (dy > s.yawTolerance) return fail(PlanViolation::kYawChanges, si, path[k].position(), dy, s.yawTolerance);
    }
    const Vec2 a = path[0].position();
    const Vec2 b = path[count - 1].position();
    const double length = dist(a, b);
    if (length < 1.0e-6) return fail(PlanViolation::kNoMotion, si, a, length, 1.0e-6);
    for (std::size_t k = 0; k < count; ++k) {
      const double d = geometry::distancePointSegment(path[k].position(), a, b);
      if (d > s.lineTolerance) return fail(PlanViolation::kNotStraight, si, path[k].position(), d, s.lineTolerance);
    }
    const double heading = common::datan2(b.y - a.y, b.x - a.x);
    if (cls == ObjectClass::kSmall) {
      if (st.contactCount != 1) return fail(PlanViolation::kWrongContactCount, si, a, st.contactCount, 1.0);
      const double off = std::fabs(common::wrapAngle(heading - yaw));
      const double back = std::fabs(common::kPi - off);
      const double m = off < back ? off : back;
      if (m > s.angleTolerance) return fail(PlanViolation::kSmallNotAlongHeading, si, a, m, s.angleTolerance);
      const double quarter = common::kPi / 4.0;
      const double k = yaw / quarter;
      const double e = std::fabs(k - std::round(k)) * quarter;
      if (e > s.angleTolerance) return fail(PlanViolation::kSmallHeadingNotOf8, si, a, yaw, s.angleTolerance);
    } else {
      if (st.contactCount != 2) return fail(PlanViolation::kWrongContactCount, si, a, st.contactCount, 2.0);
      const double cx = st.contacts[1].x - st.contacts[0].x;
      const double cy = st.contacts[1].y - st.contacts[0].y;
      double sh = 0.0;
      double ch = 0.0;
      common::dsincos(heading, &sh, &ch);
      double len = std::sqrt(cx * cx + cy * cy);
      if (len < 1.0e-9) len = 1.0e-9;
      const double cosine = std::fabs(cx * ch + cy * sh) / len;
      const double limit = common::dsin(s.angleTolerance);
      if (cosine > limit) return fail(PlanViolation::kLargeNotPerpendicular, si, a, cosine, limit);
      const Vec2 c = geometry::centroid(shape);
      // Distance from the centroid to the line of action through a.
      const double d = std::fabs(geometry::cross(Vec2{ch, sh}, c - a));
      if (d > s.centroidTolerance) return fail(PlanViolation::kLargeCentroidOffLine, si, a, d, s.centroidTolerance);
    }
    return true;
  }

  // Rule 3's place of a contact: at a mesh vertex 0.5 to 1.0 m high on a
  // mesh object (the mesh moved as the object was), else on the outline.
  bool contactOnObject(std::int32_t sidx, std::int32_t oi, const Contact& c, const Hull& shape) {
    const Vec2 cp{c.x, c.y};
    const MeshView* m = scene.meshes == nullptr ? nullptr : &scene.meshes[oi];
    if (m != nullptr && m->count > 0) {
      const Pose2 T = ws.moved[oi].compose(m->T_world_model);
      const double tol = s.vertexTolerance;
      const double d = geometry::bandVertexDistance(m->vertices_model, m->count, geometry::Pose3::fromPose2(T, 0.0),
                                                    0.5 - tol, 1.0 + tol, {c.x, c.y, c.z});
      return d <= tol || fail(PlanViolation::kContactOffMesh, sidx, cp, d, tol);
    }
    const double d = std::fabs(geometry::signedDistance(shape, cp));
    return d <= s.contactTolerance || fail(PlanViolation::kContactOffOutline, sidx, cp, d, s.contactTolerance);
  }

  static void transform(const Hull& in, const Pose2& t, Hull& out) {
    out.clear();
    for (const Vec2& p : in) (void)out.pushBack(t.apply(p));  // same capacity
  }

  // Rules 3, 2 (at the grasp and along the way), 5 and 4 for one
  // manipulation; the held object's hull moves with it when it passes.
  bool manipulate(std::int32_t sidx, const PlanStep& st, const Pose2* path, std::size_t count) {
    const auto n = static_cast<std::int32_t>(scene.objects.size());
    const std::int32_t oi = st.object;
    if (oi < 0 || oi >= n) return fail(PlanViolation::kUnknownObject, sidx, path[0].position());
    r.object = oi;
    const SceneObject& obj = scene.objects[static_cast<std::size_t>(oi)];
    if (!obj.movable) return fail(PlanViolation::kStaticObject, sidx, path[0].position());
    const Hull& shape = ws.hulls[oi];
    for (std::uint8_t c = 0; c < st.contactCount && c < 2; ++c) {
      const Vec2 cp{st.contacts[c].x, st.contacts[c].y};
      r.contact = c;
      if (!contactOnObject(sidx, oi, st.contacts[c], shape)) return false;
      const double reach = dist(cp, path[0].position());
      if (reach > scene.robot.reach) return fail(PlanViolation::kContactOutOfReach, sidx, cp, reach, scene.robot.reach);
    }
    r.contact = -1;
    r.atGrasp = true;
    if (!clear(path[0].position(), sidx, oi, -1)) return false;
    r.atGrasp = false;
    if (!action(sidx, st, path, count, shape, obj.objectClass)) return false;
    r.object = -1;
    if (!forEachSample(path, count, s.sampleStep, [&](Vec2 q) { return clear(q, sidx, -1, oi); })) return false;
    if (!heldObjectClear(sidx, oi, path, count)) return false;
    const Pose2 delta = path[count - 1].compose(path[0].inverse());
    transform(shape, delta, ws.placed);
    ws.hulls[oi] = ws.placed;
    ws.moved[oi] = delta.compose(ws.moved[oi]);
    ++r.moved;
    return true;
  }

  // Rule 4: the held object stays in the bounds and off every other object.
  bool heldObjectClear(std::int32_t sidx, std::int32_t oi, const Pose2* path, std::size_t count) {
    const auto n = static_cast<std::int32_t>(scene.objects.size());
    const Hull& shape = ws.hulls[oi];
    const Pose2 startInv = path[0].inverse();
    const geometry::Box2& b = scene.bounds;
    const double slack = s.boundsSlack;
    return forEachDensePose(path, count, s.sampleStep, [&](const Pose2& p) {
      transform(shape, p.compose(startInv), ws.placed);
      for (const Vec2& v : ws.placed) {
        if (!(v.x >= b.min.x - slack && v.x <= b.max.x + slack && v.y >= b.min.y - slack && v.y <= b.max.y + slack)) {
          r.object = oi;
          return fail(PlanViolation::kObjectLeavesBounds, sidx, p.position());
        }
      }
      for (std::int32_t k = 0; k < n; ++k) {
        if (k == oi) continue;
        double area = 0.0;
        if (geometry::convexIntersectionArea(ws.placed, ws.hulls[k], ws.clipA, ws.clipB, &area) != common::Status::kOk) {
          area = 0.0;
        }
        if (area > s.overlapArea) {
          r.object = oi;
          r.other = k;
          return fail(PlanViolation::kObjectCollides, sidx, p.position(), area, s.overlapArea);
        }
      }
      return true;
    });
  }

  bool run() {
    const auto n = static_cast<std::int32_t>(scene.objects.size());
    for (std::int32_t i = 0; i < n; ++i) {
      const auto& fp = scene.objects[static_cast<std::size_t>(i)].footprint;
      if (geometry::convexHull(fp.data(), fp.size(), ws.hulls[i]) != common::Status::kOk) ws.hulls[i].clear();
      ws.moved[i] = Pose2{};
    }
    if (plan.steps.empty()) return fail(PlanViolation::kNoSteps, -1);
    Vec2 prev = scene.robot.start.position();
    for (std::size_t si = 0; si < plan.steps.size(); ++si) {
      const auto sidx = static_cast<std::int32_t>(si);
      const PlanStep& st = plan.steps[si];
      if (st.poseCount == 0) return fail(PlanViolation::kEmptyPath, sidx);
      if (static_cast<std::size_t>(st.firstPose) + st.poseCount > plan.poses.size()) {
        return fail(PlanViolation::kBadPoseRange, sidx);
      }
      const Pose2* path = plan.poses.data() + st.firstPose;
      const std::size_t count = st.poseCount;
      const double jump = dist(prev, path[0].position());
      if (jump > s.positionTolerance) {
        return fail(PlanViolation::kDiscontinuous, sidx, path[0].position(), jump, s.positionTolerance);
      }
      if (st.type == StepType::kNavigate) {
        if (!forEachSample(path, count, s.sampleStep, [&](Vec2 q) { return clear(q, sidx, -1, -1); })) return false;
      } else if (!manipulate(sidx, st, path, count)) {
        return false;
      }
      prev = path[count - 1].position();
    }
    const double dg = dist(prev, scene.goal);
    if (dg > scene.goalTolerance) return fail(PlanViolation::kGoalMissed, -1, prev, dg, scene.goalTolerance);
    r.steps = static_cast<std::int32_t>(plan.steps.size());
    return true;
  }
};

}  // namespace

PlanCheckResult checkPlan(const Scene& scene, const Plan& plan, PlanCheckWorkspace& workspace,
                          const PlanCheckSettings& settings) {
  Checker c{scene, plan, workspace, settings, PlanCheckResult{}};
  if (c.run()) {
    PlanCheckResult ok;
    ok.steps = c.r.steps;
    ok.moved = c.r.moved;
    return ok;
  }
  return c.r;
}

}  // namespace namo::planner
