#include "core/planner/manip_search.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/search/convex.hpp"

namespace namo::planner {

using common::Status;

namespace {

constexpr double kS = 0.70710678118654752440;
// The 8 world directions; exact unit vectors so a path along one of them
// has exactly the heading the checker expects.
constexpr Vec2 kDirs[8] = {{1.0, 0.0}, {kS, kS},   {0.0, 1.0},  {-kS, kS},
                           {-1.0, 0.0}, {-kS, -kS}, {0.0, -1.0}, {kS, -kS}};

double dirYaw(int k) {
  const int kk = k <= 4 ? k : k - 8;
  return kk * (common::kPi / 4.0);
}

double contactZ(const WorldObject& o, double handHeight) {
  double z = handHeight;
  if (z > o.zMax) z = o.zMax;
  if (z < o.zMin) z = o.zMin;
  return z;
}

struct GraspBuilder {
  PlannerContext& ctx;
  ManipWorkspace& ws;
  std::int32_t object;
  std::uint16_t accLabel;
  std::size_t count = 0;

  // Moves the torso back from `front` (along -heading) until it keeps
  // cellInflate from the object; false when that needs more than maxBack.
  bool standoff(Vec2 front, Vec2 heading, double maxBack, Vec2* torso) const {
    const double need = ctx.cellInflate();
    const search::ConvexRef ref = ctx.ref(static_cast<std::size_t>(object));
    for (double s = need; s <= maxBack + 1e-12; s += ctx.settings->standoffStep) {
      const Vec2 p = front - heading * s;
      if (search::distanceToConvex(ref, p) >= need) {
        *torso = p;
        return true;
      }
    }
    return false;
  }

  Status add(const Grasp& g) {
    if (!pointClear(ctx, g.torso, object, ctx.pathNeed())) return Status::kOk;
    const double reach = ctx.scene->robot.reach;
    for (std::uint8_t i = 0; i < g.contactCount; ++i) {
      const Vec2 c{g.contacts[i].x, g.contacts[i].y};
      if (norm(c - g.torso) > reach) return Status::kOk;
    }
    const std::int32_t cell = attachPoint(ctx, g.torso, accLabel, 0, nullptr);
    if (cell < 0) return Status::kOk;
    if (count >= limits::kMaxGrasps) return Status::kCapacityExceeded;
    ws.grasps[count] = g;
    ws.grasps[count].attachCell = cell;
    ++count;
    return Status::kOk;
  }
};

// Exact check of moving the object and the torso by dir * [d0, d1].
bool motionClear(const PlannerContext& ctx, std::int32_t object, Vec2 torso, Vec2 dir, double d0,
                 double d1) {
  const double clr = ctx.settings->objectClearance;
  const search::ConvexRef ref = ctx.ref(static_cast<std::size_t>(object));
  common::FixedVector<Vec2, search::kMaxHullPoints> swept;
  if (search::sweptHull(ref, dir * d0, dir * d1, swept) != Status::kOk) return false;
  const geometry::Box2& b = ctx.scene->bounds;
  for (const Vec2& v : swept) {
    if (v.x - b.min.x < clr || b.max.x - v.x < clr || v.y - b.min.y < clr || b.max.y - v.y < clr) {
      return false;
    }
  }
  const search::ConvexRef sweptRef{swept.data(), swept.size(), {0.0, 0.0}};
  const search::Aabb sweptBox = search::aabbOf(sweptRef);
  for (std::size_t j = 0; j < ctx.objectCount; ++j) {
    if (static_cast<std::int32_t>(j) == object) continue;
    const search::Aabb box{ctx.objects[j].box.min + ctx.offset[j], ctx.objects[j].box.max + ctx.offset[j]};
    if (!search::aabbOverlap(sweptBox, box, clr)) continue;
    if (search::convexGap(sweptRef, ctx.ref(j)) < clr) return false;
  }
  return segmentClear(ctx, torso + dir * d0, torso + dir * d1, object, ctx.pathNeed());
}

bool coversCrossing(const PlannerContext& ctx, std::int32_t object, Vec2 delta, const ManipTarget& t) {
  search::ConvexRef ref = ctx.ref(static_cast<std::size_t>(object));
  ref.offset = ref.offset + delta;
  const search::Aabb box = search::aabbOf(ref);
  const double inflate = ctx.cellInflate();
  const search::GridSpec& s = ctx.grid->spec();
  for (std::size_t i = 0; i < t.crossingCount; ++i) {
    const Vec2 c = s.centre(t.crossing[i]);
    if (c.x < box.min.x - inflate || c.x > box.max.x + inflate || c.y < box.min.y - inflate ||
        c.y > box.max.y + inflate) {
      continue;
    }
    if (search::distanceToConvex(ref, c) <= inflate) return true;
  }
  return false;
}

// Connectivity of q.start and q.goal (or its region): a short A* dive first
// (open space: a few times the straight-line cells), then the bidirectional
// flood, which refutes at the cost of the smaller side.
Status connectedFast(PlannerContext& ctx, search::FreePathQuery q, bool* connected) {
  const search::GridSpec& s = ctx.grid->spec();
  q.expansionLimit = 4 * (search::octileCost(s, q.start, q.goal) / search::kStraightCost) + 64;
  search::FreePathResult r;
  NAMO_TRY(search::findFreePath(*ctx.grid, q, ctx.buffers.states, ctx.budget, nullptr, 0, &r));
  if (!r.truncated) {
    *connected = r.found;
    return Status::kOk;
  }
  return search::cellsConnected(*ctx.grid, q, ctx.buffers.marks, ctx.buffers.queue, ctx.budget, connected);
}

// With the object moved by delta: does the torso's end pose join a free cell
// connected to the target cell?
Status placementConnects(PlannerContext& ctx, std::int32_t object, Vec2 delta, Vec2 endTorso,
                         const ManipTarget& target, bool* ok) {
  const std::int32_t targetCell = target.targetCell;
  *ok = false;
  const auto o = static_cast<std::size_t>(object);
  const Vec2 saved = ctx.offset[o];
  ctx.offset[o] = saved + delta;
  search::ExtraObstacle extra;
  extra.poly = ctx.ref(o);
  extra.inflate = ctx.cellInflate();
  extra.range = search::cellRange(ctx.grid->spec(), search::aabbOf(extra.poly), extra.inflate);
  const search::CellMask ignore = (search::CellMask{1} << object) | target.alsoIgnore;
  Status status = Status::kOk;
  if (target.targetLabel != 0 || !extra.covers(ctx.grid->spec(), targetCell)) {
    const std::int32_t endCell = attachPoint(ctx, endTorso, 0, ignore, &extra);
    if (endCell >= 0) {
      search::FreePathQuery q;
      q.start = endCell;
      q.goal = targetCell;
      q.ignore = ignore;
      q.extra = &extra;
      q.labels = ctx.buffers.labels;  // labels of the world before the move
      q.goalLabel = target.targetLabel;
      bool connected = false;
      status = connectedFast(ctx, q, &connected);
      *ok = status == Status::kOk && connected;
    }
  }
  ctx.offset[o] = saved;
  return status;
}

}  // namespace

Status manipSearch(PlannerContext& ctx, ManipWorkspace& ws, std::int32_t robotCell,
                   const ManipTarget& target, bool* found, Manipulation* out) {
  *found = false;
  const std::int32_t object = target.object;
  if (object < 0 || static_cast<std::size_t>(object) >= ctx.objectCount) return Status::kInvalidArgument;
  const WorldObject& obj = ctx.objects[object];
  if (!obj.movable) return Status::kOk;
  const search::CellMask bit = search::CellMask{1} << object;

  // No placement helps unless the target is reachable with the object gone.
  {
    search::FreePathQuery q;
    q.start = robotCell;
    q.goal = target.targetCell;
    q.ignore = bit | target.alsoIgnore;
    bool connected = false;
    NAMO_TRY(connectedFast(ctx, q, &connected));
    if (!connected) return Status::kOk;
  }

  const NamoSettings& set = *ctx.settings;
  GraspBuilder builder{ctx, ws, object, ctx.buffers.labels[robotCell]};
  const Vec2 offset = ctx.offset[object];
  const std::size_t n = obj.hull.size();
  const double reach = ctx.scene->robot.reach;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = obj.hull[i] + offset;
    const Vec2 b = obj.hull[(i + 1) % n] + offset;
    const Vec2 e = b - a;
    const double len = norm(e);
    if (!(len > 1e-9)) continue;
    const Vec2 eh = e * (1.0 / len);
    const Vec2 inward{-eh.y, eh.x};
    if (obj.objectClass == ObjectClass::kSmall) {
      double kf = std::ceil(len / set.contactSpacing);
      if (kf < 1.0) kf = 1.0;
      const auto k = static_cast<std::int32_t>(kf);
      for (std::int32_t t = 0; t < k; ++t) {
        const Vec2 c = a + e * ((t + 0.5) / k);
        for (int d = 0; d < 8; ++d) {
          if (dot(kDirs[d], inward) < 0.5) continue;
          Grasp g;
          if (!builder.standoff(c, kDirs[d], reach, &g.torso)) continue;
          g.yaw = dirYaw(d);
          g.heading = kDirs[d];
          g.contactCount = 1;
          g.contacts[0] = Contact{c.x, c.y, contactZ(obj, set.handHeight)};
          NAMO_TRY(builder.add(g));
        }
      }
    } else {
      const double half = 0.5 * set.handSeparation;
      const Vec2 centroid = obj.centroid + offset;
      const double t = dot(centroid - a, eh);
      if (t - half < 0.02 || t + half > len - 0.02) continue;
      const Vec2 foot = a + eh * t;
      const double maxBack = reach * reach - half * half;
      if (!(maxBack > 0.0)) continue;
      Grasp g;
      if (!builder.standoff(foot, inward, std::sqrt(maxBack), &g.torso)) continue;
      g.yaw = common::datan2(inward.y, inward.x);
      g.heading = inward;
      g.contactCount = 2;
      const Vec2 c1 = a + eh * (t - half);
      const Vec2 c2 = a + eh * (t + half);
      const double z = contactZ(obj, set.handHeight);
      g.contacts[0] = Contact{c1.x, c1.y, z};
      g.contacts[1] = Contact{c2.x, c2.y, z};
      NAMO_TRY(builder.add(g));
    }
  }
  const std::size_t pairs = 2 * builder.count;
  if (pairs == 0) return Status::kOk;
  for (std::size_t p = 0; p < pairs; ++p) {
    ws.reachedStep[p] = 0;
    const Grasp& g = ws.grasps[p / 2];
    const Vec2 dir = p % 2 == 0 ? g.heading : -g.heading;
    for (std::size_t e = 0; e < target.excludedCount; ++e) {
      if (dot(dir, target.excludedDirections[e]) > 0.9999) ws.reachedStep[p] = -1;  // never alive
    }
  }
  const double stepsF = std::floor(set.maxManipDistance / set.manipStep + 1e-9);
  const std::int32_t steps = stepsF > 30000.0 ? 30000 : static_cast<std::int32_t>(stepsF);
  double mass = obj.mass;
  if (mass < 1.0) mass = 1.0;

  auto finish = [&](std::size_t p, std::int32_t k, std::int32_t tried) {
    const Grasp& g = ws.grasps[p / 2];
    const Vec2 dir = p % 2 == 0 ? g.heading : -g.heading;
    out->object = object;
    out->grasp = g;
    out->delta = dir * (k * set.manipStep);
    out->work = k * set.manipStep * mass;
    out->placementsTried = tried;
    *found = true;
  };

  std::int32_t tried = 0;
  // Pass 1: placements clear of the crossing, in order of work.
  for (std::int32_t k = 1; k <= steps; ++k) {
    bool any = false;
    for (std::size_t p = 0; p < pairs; ++p) {
      if (ws.reachedStep[p] != k - 1) continue;
      const Grasp& g = ws.grasps[p / 2];
      const Vec2 dir = p % 2 == 0 ? g.heading : -g.heading;
      if (!ctx.budget.spend()) return Status::kBudgetExhausted;
      if (!motionClear(ctx, object, g.torso, dir, (k - 1) * set.manipStep, k * set.manipStep)) continue;
      ws.reachedStep[p] = static_cast<std::int16_t>(k);
      any = true;
      const Vec2 delta = dir * (k * set.manipStep);
      if (coversCrossing(ctx, object, delta, target)) continue;
      ++tried;
      bool ok = false;
      NAMO_TRY(placementConnects(ctx, object, delta, g.torso + delta, target, &ok));
      if (ok) {
        finish(p, k, tried);
        return Status::kOk;
      }
    }
    if (!any) break;
  }
  // Pass 2: the placements that still cover the crossing.
  for (std::int32_t k = 1; k <= steps; ++k) {
    bool any = false;
    for (std::size_t p = 0; p < pairs; ++p) {
      if (ws.reachedStep[p] < k) continue;
      any = true;
      const Grasp& g = ws.grasps[p / 2];
      const Vec2 dir = p % 2 == 0 ? g.heading : -g.heading;
      const Vec2 delta = dir * (k * set.manipStep);
      if (!coversCrossing(ctx, object, delta, target)) continue;
      ++tried;
      bool ok = false;
      NAMO_TRY(placementConnects(ctx, object, delta, g.torso + delta, target, &ok));
      if (ok) {
        finish(p, k, tried);
        return Status::kOk;
      }
    }
    if (!any) break;
  }
  return Status::kOk;
}

}  // namespace namo::planner
