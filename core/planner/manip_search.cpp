#include "core/planner/manip_search.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/geometry/hull.hpp"
#include "core/geometry/intersect.hpp"
#include "core/geometry/mesh.hpp"
#include "core/search/components.hpp"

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

// The paper's band of graspable mesh vertices [m] (spec: objects with a mesh).
constexpr double kGraspMinZ_m = 0.5;
constexpr double kGraspMaxZ_m = 1.0;

struct GraspBuilder {
  PlannerContext& ctx;
  const NamoSettings& set;
  ManipWorkspace& ws;
  std::int32_t object;
  std::uint16_t accLabel;
  std::size_t count = 0;

  // The contact for the hand point p on the outline: on a mesh object the
  // nearest mesh vertex 0.5 to 1.0 m high at the object's current place
  // (false when there is none), else p at handHeight within the height.
  bool contactFor(Vec2 p, Contact* c) const {
    const MeshView* m = ctx.scene->meshes == nullptr ? nullptr : &ctx.scene->meshes[object];
    if (m == nullptr || m->count == 0) {
      *c = Contact{p.x, p.y, contactZ(ctx.objects[object], set.handHeight)};
      return true;
    }
    const Vec2 at = ctx.offset[object];
    const geometry::Pose2 T{m->T_world_model.x + at.x, m->T_world_model.y + at.y, m->T_world_model.yaw};
    geometry::Vec3 v;
    if (geometry::nearestBandVertex(m->vertices_model, m->count, geometry::Pose3::fromPose2(T, 0.0), kGraspMinZ_m,
                                    kGraspMaxZ_m, p, &v) != Status::kOk) {
      return false;
    }
    *c = Contact{v.x, v.y, v.z};
    return true;
  }

  // Moves the torso back from `front` (along -heading) until it keeps
  // cellInflate from the object; false when that needs more than maxBack.
  bool standoff(Vec2 front, Vec2 heading, double maxBack, Vec2* torso) const {
    const double need = ctx.cellInflate;
    const geometry::ConvexView ref = ctx.ref(static_cast<std::size_t>(object));
    for (double s = need; s <= maxBack + 1e-12; s += set.standoffStep) {
      const Vec2 p = front - heading * s;
      if (geometry::regionDistance(ref, p) >= need) {
        *torso = p;
        return true;
      }
    }
    return false;
  }

  Status add(const Grasp& g) {
    if (!pointClear(ctx, g.torso, object, ctx.pathNeed + set.graspRoom)) return Status::kOk;
    const double reach = ctx.scene->robot.reach;
    for (std::uint8_t i = 0; i < g.contactCount; ++i) {
      const Vec2 c{g.contacts[i].x, g.contacts[i].y};
      if (norm(c - g.torso) > reach) return Status::kOk;
    }
    // The object is out of the grid during the search: its cells are free
    // but unlabelled, so they never count as Acc(r).
    const std::int32_t cell = attachPoint(ctx, g.torso, accLabel);
    if (cell < 0) return Status::kOk;
    if (count >= limits::kMaxGrasps) return Status::kCapacityExceeded;
    ws.grasps[count] = g;
    ws.grasps[count].attachCell = cell;
    ++count;
    return Status::kOk;
  }

  // Small objects: contacts every contactSpacing along edge a-b, each
  // with every facing heading of the 8.
  Status addSmall(Vec2 a, Vec2 e, double len, Vec2 inward) {
    double kf = std::ceil(len / set.contactSpacing);
    if (kf < 1.0) kf = 1.0;
    const auto k = static_cast<std::int32_t>(kf);
    for (std::int32_t t = 0; t < k; ++t) {
      Contact contact;
      if (!contactFor(a + e * ((t + 0.5) / k), &contact)) return Status::kOk;
      const Vec2 c{contact.x, contact.y};
      for (int d = 0; d < 8; ++d) {
        if (dot(kDirs[d], inward) < 0.5) continue;
        Grasp g;
        if (!standoff(c, kDirs[d], ctx.scene->robot.reach, &g.torso)) continue;
        g.yaw = dirYaw(d);
        g.heading = kDirs[d];
        g.contactCount = 1;
        g.contacts[0] = contact;
        NAMO_TRY(add(g));
      }
    }
    return Status::kOk;
  }

  // Large objects: two hands on edge a-b centred on the centroid's foot.
  Status addLarge(Vec2 a, Vec2 eh, double len, Vec2 inward) {
    const WorldObject& obj = ctx.objects[object];
    const double half = 0.5 * set.handSeparation;
    const Vec2 centroid = obj.centroid + ctx.offset[object];
    const double t = dot(centroid - a, eh);
    if (t - half < 0.02 || t + half > len - 0.02) return Status::kOk;
    const double reach = ctx.scene->robot.reach;
    const double maxBack = reach * reach - half * half;
    if (!(maxBack > 0.0)) return Status::kOk;
    Grasp g;
    if (!standoff(a + eh * t, inward, std::sqrt(maxBack), &g.torso)) return Status::kOk;
    g.yaw = common::datan2(inward.y, inward.x);
    g.heading = inward;
    g.contactCount = 2;
    // Two hands straddling the line of action through the centroid.
    if (!contactFor(a + eh * (t - half), &g.contacts[0]) || !contactFor(a + eh * (t + half), &g.contacts[1])) {
      return Status::kOk;
    }
    const Vec2 c1{g.contacts[0].x, g.contacts[0].y};
    const Vec2 c2{g.contacts[1].x, g.contacts[1].y};
    if (!(dot(c1 - centroid, eh) < 0.0 && dot(c2 - centroid, eh) > 0.0)) return Status::kOk;
    return add(g);
  }

  Status buildAll() {
    const WorldObject& obj = ctx.objects[object];
    const Vec2 offset = ctx.offset[object];
    const std::size_t n = obj.hull.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = obj.hull[i] + offset;
      const Vec2 e = obj.hull[(i + 1) % n] + offset - a;
      const double len = norm(e);
      if (!(len > 1e-9)) continue;
      const Vec2 eh = e * (1.0 / len);
      const Vec2 inward{-eh.y, eh.x};
      NAMO_TRY(obj.objectClass == ObjectClass::kSmall ? addSmall(a, e, len, inward) : addLarge(a, eh, len, inward));
    }
    return Status::kOk;
  }
};

// Exact check of moving the object and the torso by dir * [d0, d1].
bool motionClear(const PlannerContext& ctx, double clearance, std::int32_t object, Vec2 torso, Vec2 dir, double d0,
                 double d1) {
  const geometry::ConvexView ref = ctx.ref(static_cast<std::size_t>(object));
  common::FixedVector<Vec2, limits::kMaxSmallHullInput> swept;
  if (geometry::sweptHull(ref, dir * d0, dir * d1, swept) != Status::kOk) return false;
  const geometry::Box2& b = ctx.scene->bounds;
  for (const Vec2& v : swept) {
    if (geometry::insideDistance(b, v) < clearance) return false;
  }
  const geometry::Box2 sweptBox = geometry::boundingBox(geometry::ConvexView(swept));
  for (std::size_t j = 0; j < ctx.objectCount; ++j) {
    if (static_cast<std::int32_t>(j) == object) continue;
    if (!geometry::overlaps(sweptBox, ctx.box(j), clearance)) continue;
    // -penetrationDepth: the largest separating-axis gap, a lower bound of the distance.
    if (-geometry::penetrationDepth(swept, ctx.ref(j)) < clearance) return false;
  }
  return segmentClear(ctx, torso + dir * d0, torso + dir * d1, object, ctx.pathNeed);
}

// Connectivity of q.start and q.goal (or its region): a short A* dive first
// (open space: a few times the straight-line cells), then the bidirectional
// flood, which refutes at the cost of the smaller side. kOk when connected,
// kNoSolution when not.
Status connectedFast(PlannerContext& ctx, search::FreePathQuery q) {
  const search::GridSpec& s = ctx.grid->spec();
  q.expansionLimit = 4 * (search::octileCost(s, q.start, q.goal) / search::kStraightCost) + 64;
  search::FreePathResult r;
  const Status dive = search::findFreePath(q, *ctx.grid, ctx.buffers.memory, ctx.budget, false, r);
  if (dive != Status::kNoSolution || !r.truncated) return dive;
  return search::cellsConnected(q, *ctx.grid, ctx.buffers.memory, ctx.budget);
}

// Whether some cell of `range` that was covered before the move (label
// kNoComponent) and is free now neighbours a free cell of component comp.
bool freedCellBorders(const PlannerContext& ctx, const search::CellRange& range, std::uint16_t comp) {
  const search::GridSpec& s = ctx.grid->spec();
  const std::uint16_t* labels = ctx.buffers.labels;
  for (std::int32_t j = range.j0; j <= range.j1; ++j) {
    for (std::int32_t i = range.i0; i <= range.i1; ++i) {
      const std::int32_t c = j * s.width + i;
      if (labels[c] != search::kNoComponent || !ctx.grid->isFree(c)) continue;
      const bool borders = !search::forEachNeighbour(s, c, [&](std::int32_t, std::int32_t nb) {
        return !(labels[nb] == comp && ctx.grid->isFree(nb));
      });
      if (borders) return true;
    }
  }
  return false;
}

// Whether a cell of the object's old place or an ignored object's that
// was covered before the move and is free now neighbours component comp.
bool freedBorders(const PlannerContext& ctx, const ManipTarget& t, const search::CellRange& oldPlace,
                  std::uint16_t comp) {
  if (freedCellBorders(ctx, oldPlace, comp)) return true;
  for (std::size_t i = 0; i < t.alsoIgnoreCount; ++i) {
    if (freedCellBorders(ctx, regionCells(ctx, static_cast<std::size_t>(t.alsoIgnore[i])), comp)) return true;
  }
  return false;
}

// A necessary condition of connecting endCell to the target, exact and
// cheap (a few hundred cells against a flood of the smaller side). The
// target's component C and endCell's component A were components before
// the move, so a path from A to C leaves A into, and enters C from, cells
// that were covered then (the object's old place, an ignored object's) and
// are free now: every 8-neighbour of a component's cell that was free is in
// it. Placements that have not yet cleared the doorway fail here.
bool mayConnect(const PlannerContext& ctx, const ManipTarget& t, std::int32_t endCell,
                const search::CellRange& oldPlace) {
  const std::uint16_t* labels = ctx.buffers.labels;
  const std::uint16_t comp = t.targetLabel != 0 ? t.targetLabel : labels[t.targetCell];
  const std::uint16_t from = labels[endCell];
  if (comp == search::kNoComponent || from == comp) return true;
  if (!freedBorders(ctx, t, oldPlace, comp)) return false;
  return from == search::kNoComponent || freedBorders(ctx, t, oldPlace, from);
}

// With the object moved by delta and its C-space region grown by
// walkMargin more: does the torso's end pose join a free cell connected to
// the target cell? kOk yes, kNoSolution no.
Status placementConnects(PlannerContext& ctx, double walkMargin, std::int32_t object, Vec2 delta, Vec2 endTorso,
                         const ManipTarget& target) {
  const auto o = static_cast<std::size_t>(object);
  const search::CellRange oldPlace = regionCells(ctx, o);
  const Vec2 saved = ctx.offset[o];
  ctx.offset[o] = saved + delta;
  const double inflate = ctx.cellInflate + walkMargin;
  ctx.grid->addMovable(ctx.ref(o), inflate, object);
  Status status = Status::kNoSolution;
  if (target.targetLabel != 0 || ctx.grid->isFree(target.targetCell)) {
    const std::int32_t endCell = attachPoint(ctx, endTorso, 0);
    if (endCell >= 0 && mayConnect(ctx, target, endCell, oldPlace)) {
      search::FreePathQuery q;
      q.start = endCell;
      q.goal = target.targetCell;
      q.labels = ctx.buffers.labels;  // labels of the world before the move
      q.goalLabel = target.targetLabel;
      status = connectedFast(ctx, q);
    }
  }
  ctx.grid->removeMovable(ctx.ref(o), inflate, object);
  ctx.offset[o] = saved;
  return status;
}

constexpr double kGravity_mps2 = 9.80665;

// Force [N] of sliding the object: mu m g (defaultMass when the scene gives none).
double slideForce(const WorldObject& o, const NamoSettings& set) {
  const double m = o.mass > 0.0 ? o.mass : set.defaultMass;
  return o.friction * m * kGravity_mps2;
}

// Walking work [J] to grasp g for a walk of `cost` grid units from the
// robot's cell to its attach cell: the grid path, then the straight segment
// from the attach cell's centre to the torso pose.
double walkWorkOf(const PlannerContext& ctx, const NamoSettings& set, const Grasp& g, std::int32_t cost) {
  const search::GridSpec& s = ctx.grid->spec();
  const double metres = cost * (s.resolution / search::kStraightCost) + norm(g.torso - s.centre(g.attachCell));
  return set.walkWorkPerMetre * metres;
}

// The walk to grasp g exactly: A* from the robot's cell through the free
// cells of Acc(r) (the object's own cells are free but unlabelled: the walk
// goes round it) to the grasp's attach cell. Each grasp's walk is computed
// once, when its lower bound (the octile distance) reaches the queue's top.
Status exactWalk(PlannerContext& ctx, const NamoSettings& set, std::int32_t robotCell, ManipWorkspace& ws,
                 std::size_t g) {
  const search::GridSpec& s = ctx.grid->spec();
  const std::uint16_t acc = ctx.buffers.labels[robotCell];
  const std::int32_t goal = ws.grasps[g].attachCell;
  search::SearchMemory& m = ctx.buffers.memory;
  NAMO_TRY(m.begin(static_cast<std::size_t>(s.cellCount())));
  search::OpenList open(m);
  m.setWord(robotCell, search::SearchMemory::pack(0, 0));
  NAMO_TRY(open.push({search::octileCost(s, robotCell, goal), 0, robotCell}));
  const search::Move* moves = search::kingMoves();
  search::OpenList::Entry top;
  while (open.popLive(&top)) {
    if (!ctx.budget.spend()) return Status::kBudgetExhausted;
    const std::int32_t c = top.state;
    if (c == goal) {
      ws.walkWork[g] = walkWorkOf(ctx, set, ws.grasps[g], top.g);
      return Status::kOk;
    }
    m.setWord(c, m.word(c) | search::SearchMemory::kClosedBit);
    Status pushed = Status::kOk;
    (void)search::forEachNeighbour(s, c, [&](std::int32_t k, std::int32_t nb) {
      const std::uint32_t wn = m.word(nb);
      const std::int32_t ng = top.g + moves[k].cost;
      if (search::SearchMemory::closed(wn) || ng >= search::SearchMemory::costOf(wn)) return true;
      if (!ctx.grid->isFree(nb) || ctx.buffers.labels[nb] != acc) return true;
      m.setWord(nb, search::SearchMemory::pack(ng, 0));
      pushed = open.push({ng + search::octileCost(s, nb, goal), ng, nb});
      return pushed == Status::kOk;
    });
    NAMO_TRY(pushed);
  }
  return Status::kInternal;  // every attach cell lies in Acc(r)
}

struct Placements {
  PlannerContext& ctx;
  const NamoSettings& set;
  const ManipTarget& target;
  ManipWorkspace& ws;
  std::size_t pairs = 0;     // (grasp, push or pull)
  std::int32_t steps = 0;    // manipStep increments up to maxManipDistance
  double force = 0.0;        // [N] mu m g
  std::int32_t tried = 0;
  std::size_t queued = 0;    // entries of ws.queue
  double margin = 0.0;       // [m] the opening test's walkMargin

  [[nodiscard]] Vec2 dir(std::size_t p) const {
    const Grasp& g = ws.grasps[p / 2];
    return p % 2 == 0 ? g.heading : -g.heading;
  }
  [[nodiscard]] double moveWork(std::int32_t k) const { return force * (k * set.manipStep); }
  // The pair's walk: exact once it has been at the queue's top, else the bound.
  [[nodiscard]] double walk(std::size_t p) const {
    return ws.walkExact[p] != 0 ? ws.walkWork[p / 2] : ws.walkBound[p / 2];
  }
  [[nodiscard]] double work(std::size_t p, std::int32_t k) const { return walk(p) + moveWork(k); }
  // The queue's order of pairs by their next placement: work, then the
  // displacement, then the pair index (grasp, push before pull).
  [[nodiscard]] bool before(std::size_t a, std::size_t b) const {
    const std::int32_t ka = ws.reachedStep[a] + 1;
    const std::int32_t kb = ws.reachedStep[b] + 1;
    const double wa = work(a, ka);
    const double wb = work(b, kb);
    if (wa != wb) return wa < wb;
    if (ka != kb) return ka < kb;
    return a < b;
  }
  void siftDown(std::size_t i);
  void init(std::size_t grasps);
  void finish(std::size_t p, std::int32_t k, Manipulation& out) const {
    out.object = target.object;
    out.grasp = ws.grasps[p / 2];
    out.delta = dir(p) * (k * set.manipStep);
    out.walkWork = ws.walkWork[p / 2];
    out.moveWork = moveWork(k);
    out.work = out.walkWork + out.moveWork;
    out.placementsTried = tried;
  }
  [[nodiscard]] bool clear(std::size_t p, std::int32_t k) const {
    return motionClear(ctx, set.objectClearance, target.object, ws.grasps[p / 2].torso, dir(p),
                       (k - 1) * set.manipStep, k * set.manipStep);
  }
  // Tries placement (p, k): kOk when it opens the way.
  Status test(std::size_t p, std::int32_t k) {
    ++tried;
    const Vec2 delta = dir(p) * (k * set.manipStep);
    return placementConnects(ctx, margin, target.object, delta, ws.grasps[p / 2].torso + delta, target);
  }
  Status run(Manipulation& out);
};

void Placements::siftDown(std::size_t i) {
  for (;;) {
    std::size_t best = i;
    const std::size_t l = 2 * i + 1;
    if (l < queued && before(ws.queue[l], ws.queue[best])) best = l;
    if (l + 1 < queued && before(ws.queue[l + 1], ws.queue[best])) best = l + 1;
    if (best == i) return;
    const std::uint16_t t = ws.queue[i];
    ws.queue[i] = ws.queue[best];
    ws.queue[best] = t;
    i = best;
  }
}

void Placements::init(std::size_t grasps) {
  pairs = 2 * grasps;
  const double stepsF = std::floor(set.maxManipDistance / set.manipStep + 1e-9);
  steps = stepsF > 30000.0 ? 30000 : static_cast<std::int32_t>(stepsF);
  force = slideForce(ctx.objects[target.object], set);
  queued = 0;
  const search::GridSpec& s = ctx.grid->spec();
  for (std::size_t g = 0; g < grasps; ++g) {
    ws.walkWork[g] = -1.0;
    const std::int32_t octile = search::octileCost(s, target.robotCell, ws.grasps[g].attachCell);
    ws.walkBound[g] = walkWorkOf(ctx, set, ws.grasps[g], octile);
  }
  for (std::size_t p = 0; p < pairs; ++p) {
    ws.walkExact[p] = 0;
    ws.reachedStep[p] = 0;
    for (std::size_t e = 0; e < target.excludedCount; ++e) {
      if (dot(dir(p), target.excludedDirections[e]) > 0.9999) ws.reachedStep[p] = -1;  // never alive
    }
    if (ws.reachedStep[p] == 0 && steps > 0) ws.queue[queued++] = static_cast<std::uint16_t>(p);
  }
  for (std::size_t i = queued / 2; i-- > 0;) siftDown(i);
}

// Pops placements in order of work; the first that opens the way is the
// answer. A pair leaves the queue when its next step is blocked or it has
// reached maxManipDistance; otherwise its key grows and it sinks.
Status Placements::run(Manipulation& out) {
  while (queued > 0) {
    const std::size_t p = ws.queue[0];
    if (ws.walkExact[p] == 0) {  // its key grows from the bound to the walk
      if (ws.walkWork[p / 2] < 0.0) NAMO_TRY(exactWalk(ctx, set, target.robotCell, ws, p / 2));
      ws.walkExact[p] = 1;
      siftDown(0);
      continue;
    }
    const std::int32_t k = ws.reachedStep[p] + 1;
    if (!ctx.budget.spend()) return Status::kBudgetExhausted;
    bool alive = clear(p, k);
    if (alive) {
      ws.reachedStep[p] = static_cast<std::int16_t>(k);
      const Status s = test(p, k);
      if (s == Status::kOk) {
        finish(p, k, out);
        return Status::kOk;
      }
      if (s != Status::kNoSolution) return s;
      alive = k < steps;
    }
    if (!alive) ws.queue[0] = ws.queue[--queued];
    siftDown(0);
  }
  return Status::kNoSolution;
}

// MANIP-SEARCH with the object (and alsoIgnore) out of the grid.
Status searchOutOfGrid(const ManipTarget& t, const NamoSettings& set, PlannerContext& ctx, Manipulation& out) {
  ctx.manip->graspCount = 0;
  // No placement helps unless the target is reachable with the object gone.
  search::FreePathQuery q;
  q.start = t.robotCell;
  q.goal = t.targetCell;
  NAMO_TRY(connectedFast(ctx, q));
  const std::uint16_t acc = ctx.buffers.labels[t.robotCell];
  GraspBuilder builder{ctx, set, *ctx.manip, t.object, acc};
  NAMO_TRY(builder.buildAll());
  ctx.manip->graspCount = builder.count;
  if (builder.count == 0) return Status::kNoSolution;
  // With the walking margin first; when no placement leaves that much room
  // (a tight scene), the least work that opens the way at all.
  const double margins[2] = {set.walkMargin, 0.0};
  Status s = Status::kNoSolution;
  for (int i = 0; i < (set.walkMargin > 0.0 ? 2 : 1) && s == Status::kNoSolution; ++i) {
    Placements pl{ctx, set, t, *ctx.manip};
    pl.margin = margins[i];
    pl.init(builder.count);
    s = pl.run(out);
  }
  return s;
}

// Object (and alsoIgnore) out of the grid around fn, as manipSearch runs.
template <class Fn>
Status withObjectsOut(const ManipTarget& t, PlannerContext& ctx, Fn&& fn) {
  removeFromGrid(ctx, static_cast<std::size_t>(t.object));
  for (std::size_t i = 0; i < t.alsoIgnoreCount; ++i) removeFromGrid(ctx, static_cast<std::size_t>(t.alsoIgnore[i]));
  const Status s = fn();
  for (std::size_t i = t.alsoIgnoreCount; i-- > 0;) addToGrid(ctx, static_cast<std::size_t>(t.alsoIgnore[i]));
  addToGrid(ctx, static_cast<std::size_t>(t.object));
  return s;
}

Status validTarget(const ManipTarget& t, const PlannerContext& ctx) {
  const std::int32_t n = ctx.grid->spec().cellCount();
  if (t.object < 0 || static_cast<std::size_t>(t.object) >= ctx.objectCount || t.robotCell < 0 ||
      t.robotCell >= n || t.targetCell < 0 || t.targetCell >= n || ctx.manip == nullptr) {
    return Status::kInvalidArgument;
  }
  for (std::size_t i = 0; i < t.alsoIgnoreCount; ++i) {
    const std::int32_t o = t.alsoIgnore[i];
    if (o < 0 || static_cast<std::size_t>(o) >= ctx.objectCount || o == t.object || !ctx.objects[o].movable) {
      return Status::kInvalidArgument;
    }
  }
  return Status::kOk;
}

}  // namespace

Status manipSearch(const ManipTarget& t, const NamoSettings& set, PlannerContext& ctx, Manipulation& out) {
  out = Manipulation{};
  NAMO_TRY(validTarget(t, ctx));
  if (!ctx.objects[t.object].movable) return Status::kNoSolution;
  return withObjectsOut(t, ctx, [&] { return searchOutOfGrid(t, set, ctx, out); });
}

Status checkPlacement(const ManipTarget& t, const NamoSettings& set, PlannerContext& ctx, std::size_t grasp,
                      bool pull, std::int32_t steps, PlacementCheck& out) {
  out = PlacementCheck{};
  NAMO_TRY(validTarget(t, ctx));
  if (grasp >= ctx.manip->graspCount || steps < 1) return Status::kInvalidArgument;
  return withObjectsOut(t, ctx, [&]() -> Status {
    Placements pl{ctx, set, t, *ctx.manip};
    pl.margin = set.walkMargin;
    const std::size_t p = 2 * grasp + (pull ? 1 : 0);
    NAMO_TRY(exactWalk(ctx, set, t.robotCell, *ctx.manip, grasp));
    ctx.manip->walkExact[p] = 1;
    pl.force = slideForce(ctx.objects[t.object], set);
    out.work = pl.work(p, steps);
    for (std::int32_t k = 1; k <= steps; ++k) {
      if (!pl.clear(p, k)) return Status::kOk;
    }
    out.motionClear = true;
    const Status s = pl.test(p, steps);
    if (s != Status::kOk && s != Status::kNoSolution) return s;
    out.opens = s == Status::kOk;
    return Status::kOk;
  });
}

}  // namespace namo::planner
