#include "core/planner/namo_planner.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/search/components.hpp"
#include "core/geometry/hull.hpp"

namespace namo::planner {

using common::Status;
using geometry::Pose2;

namespace {

bool robotAndGoalValid(const Scene& scene) {
  const RobotSpec& r = scene.robot;
  return std::isfinite(r.radius) && r.radius > 0.0 && std::isfinite(r.reach) && r.reach > 0.0 &&
         std::isfinite(r.start.x) && std::isfinite(r.start.y) && std::isfinite(r.start.yaw) && isFinite(scene.goal) &&
         std::isfinite(scene.goalTolerance) && scene.goalTolerance >= 0.0 &&
         (!scene.goalHasYaw || std::isfinite(scene.goalYaw));
}

// Entering an obstacle costs at most 100 m of path: costs stay well inside
// the searches' 26 bits.
constexpr double kMaxObstacleWeight = 100.0;  // [m]

bool settingsValid(const NamoSettings& s, double radius) {
  return s.manipStep > 0.0 && std::isfinite(s.maxManipDistance) && s.contactSpacing > 0.0 && s.standoffStep > 0.0 &&
         s.cellMargin >= 0.0 && s.pathSlack >= 0.0 && s.pathSlack < radius && s.maxDepth >= 0 &&
         static_cast<std::size_t>(s.maxDepth) <= limits::kMaxPlanDepth && s.maxExpansions >= 0 &&
         std::isfinite(s.obstacleWeight) && s.obstacleWeight >= 0.0 && s.obstacleWeight <= kMaxObstacleWeight &&
         std::isfinite(s.cellMargin) && std::isfinite(s.pathSlack) && std::isfinite(s.objectClearance) &&
         std::isfinite(s.walkWorkPerMetre) && s.walkWorkPerMetre >= 0.0 && std::isfinite(s.defaultMass) &&
         s.defaultMass >= 0.0 && std::isfinite(s.walkMargin) && s.walkMargin >= 0.0 && s.graspRoom >= 0.0 &&
         s.graspRoom <= 1.0;
}

Status setUpObjects(const Scene& scene, NamoFixedState& fx) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& so = scene.objects[i];
    WorldObject& wo = fx.objects[i];
    NAMO_TRY(geometry::convexHull(so.footprint.data(), so.footprint.size(), wo.hull));
    wo.centroid = geometry::centroid(wo.hull);
    wo.box = geometry::boundingBox(geometry::ConvexView(wo.hull));
    wo.movable = so.movable;
    wo.objectClass = so.objectClass;
    wo.mass = std::isfinite(so.mass) ? so.mass : 0.0;
    wo.friction = std::isfinite(so.friction) && so.friction >= 0.0F ? static_cast<double>(so.friction) : 0.1;
    wo.zMin = so.zMin;
    wo.zMax = so.zMax;
    fx.offset[i] = Vec2{0.0, 0.0};
  }
  return Status::kOk;
}

}  // namespace

Status prepareWorld(const Scene& scene, const NamoSettings& settings, NamoWorkspaceBase& ws, PlannerContext* ctx) {
  NamoFixedState& fx = ws.fixed();
  *ctx = PlannerContext{};
  ctx->scene = &scene;
  ctx->manip = &fx.manip;
  ctx->grid = &ws.grid();
  ctx->buffers = ws.buffers();
  ctx->buffers.memory.reset();  // the context's copy starts counting searches afresh
  ctx->objects = fx.objects;
  ctx->offset = fx.offset;
  if (!robotAndGoalValid(scene) || !settingsValid(settings, scene.robot.radius)) return Status::kInvalidArgument;
  ctx->cellInflate = scene.robot.radius + settings.cellMargin;
  ctx->pathNeed = scene.robot.radius - settings.pathSlack;
  ctx->attachCells = settings.attachCells;
  ctx->objectCount = scene.objects.size();
  NAMO_TRY(setUpObjects(scene, fx));
  search::GridSpec spec;
  const std::size_t capacity = ctx->buffers.cells < ctx->grid->capacity() ? ctx->buffers.cells : ctx->grid->capacity();
  NAMO_TRY(search::makeGridSpec(scene.bounds, settings.resolution, capacity, &spec));
  NAMO_TRY(ctx->grid->reset(spec));
  ctx->grid->rasterizeBounds(scene.bounds, ctx->cellInflate);
  for (std::size_t i = 0; i < ctx->objectCount; ++i) {
    if (fx.objects[i].movable) {
      addToGrid(*ctx, i);
    } else {
      ctx->grid->addStatic(ctx->ref(i), ctx->cellInflate);
    }
  }
  ctx->budget.used = 0;
  ctx->budget.limit = settings.maxExpansions;
  return relabelAll(*ctx);
}

namespace {

class Planner {
 public:
  Planner(const Scene& scene, const NamoSettings& settings, NamoWorkspaceBase& ws, Plan& plan)
      : m_scene(scene), m_set(settings), m_ws(ws), m_fx(ws.fixed()), m_plan(plan) {}

  Status setUp();
  // kOk when the plan from here is complete, kNoSolution when this branch
  // fails, or an error.
  Status solveLevel(std::int32_t depth, Pose2 robot);
  // solveLevel(0) from the scene's start, moved out first when it sits
  // inside pathNeed; kCollision when it cannot be (never kNoSolution).
  Status solveFromStart();
  [[nodiscard]] std::int64_t expansions() const { return m_ctx.budget.used; }

 private:
  Status moveObject(std::int32_t o, Vec2 newOffset);
  Status tryPair(std::int32_t depth, Pose2 robot, std::int32_t robotCell, const HeuristicResult& h);
  Status descend(std::int32_t depth, Pose2 robot, std::int32_t robotCell, const Manipulation& m);
  void collectCrossedWith(const HeuristicResult& h);
  Status appendNavigate(Pose2 from, std::int32_t fromCell, std::int32_t toCell, Vec2 to, bool toHasYaw,
                        double toYaw);
  Status appendManipulate(const Manipulation& m);
  [[nodiscard]] std::int32_t goalSearchCell() const;
  [[nodiscard]] std::int32_t nearestCellNearGoal(bool freeInAcc, std::uint16_t acc) const;
  [[nodiscard]] bool goalAttach(std::uint16_t acc, std::int32_t* cell, Vec2* end) const;

  const Scene& m_scene;
  const NamoSettings& m_set;
  NamoWorkspaceBase& m_ws;
  NamoFixedState& m_fx;
  Plan& m_plan;
  PlannerContext m_ctx;
  std::int32_t m_searchGoal = -1;  // the heuristic's goal cell (static only, fixed per plan)
  std::uint32_t m_world = 0;       // counts moves: the world the crossings were computed for
  std::uint32_t m_crossingsWorld = ~0U;
  bool m_startMoved = false;  // the plan's first pose is the scene's start, then the moved-out one
};

Status Planner::setUp() {
  NAMO_TRY(prepareWorld(m_scene, m_set, m_ws, &m_ctx));
  m_searchGoal = goalSearchCell();
  if (m_searchGoal < 0) return Status::kOk;
  // Computed once: it depends on the statics and the goal only, and every
  // level's heuristic search reuses it.
  return search::staticDistanceField(m_searchGoal, *m_ctx.grid, m_ctx.buffers.memory, m_ctx.budget,
                                     m_ctx.buffers.goalDistance);
}

Status Planner::moveObject(std::int32_t o, Vec2 newOffset) {
  ++m_world;
  const auto i = static_cast<std::size_t>(o);
  search::CellRange r = regionCells(m_ctx, i);
  removeFromGrid(m_ctx, i);
  m_ctx.offset[i] = newOffset;
  addToGrid(m_ctx, i);
  const search::CellRange b = regionCells(m_ctx, i);
  if (b.i0 < r.i0) r.i0 = b.i0;
  if (b.j0 < r.j0) r.j0 = b.j0;
  if (b.i1 > r.i1) r.i1 = b.i1;
  if (b.j1 > r.j1) r.j1 = b.j1;
  return relabelAround(m_ctx, r);
}

// The cell nearest the goal within the tolerance that is not static
// (freeInAcc false) or free and in Acc(r) (true); ties by cell index; -1.
std::int32_t Planner::nearestCellNearGoal(bool freeInAcc, std::uint16_t acc) const {
  const search::GridSpec& s = m_ctx.grid->spec();
  const Vec2 goal = m_scene.goal;
  const double tol = m_scene.goalTolerance;
  const double within = freeInAcc ? tol - 1e-6 : tol;
  const std::int32_t r = static_cast<std::int32_t>(std::ceil(tol / s.resolution)) + 1;
  const std::int32_t gx = static_cast<std::int32_t>(std::floor((goal.x - s.origin.x) / s.resolution));
  const std::int32_t gy = static_cast<std::int32_t>(std::floor((goal.y - s.origin.y) / s.resolution));
  std::int32_t best = -1;
  double bestD = 1e300;
  for (std::int32_t y = gy - r; y <= gy + r; ++y) {
    for (std::int32_t x = gx - r; x <= gx + r; ++x) {
      if (x < 0 || y < 0 || x >= s.width || y >= s.height) continue;
      const std::int32_t c = y * s.width + x;
      const bool ok = freeInAcc ? (m_ctx.grid->isFree(c) && m_ctx.buffers.labels[c] == acc)
                                : !m_ctx.grid->isStatic(c);
      if (!ok) continue;
      const double d = norm(s.centre(c) - goal);
      if (d <= within && d < bestD) {
        bestD = d;
        best = c;
      }
    }
  }
  return best;
}

std::int32_t Planner::goalSearchCell() const {
  const std::int32_t c = m_ctx.grid->spec().cellOf(m_scene.goal);
  if (c >= 0 && !m_ctx.grid->isStatic(c)) return c;
  // The goal's own cell is blocked for good: any cell within the tolerance.
  return nearestCellNearGoal(false, 0);
}

bool Planner::goalAttach(std::uint16_t acc, std::int32_t* cell, Vec2* end) const {
  const Vec2 goal = m_scene.goal;
  if (pointClear(m_ctx, goal, -1, m_ctx.pathNeed)) {
    const std::int32_t c = attachPoint(m_ctx, goal, acc);
    if (c >= 0) {
      *cell = c;
      *end = goal;
      return true;
    }
  }
  // Goal point itself too close to something: end on a free cell centre
  // within the tolerance.
  const std::int32_t best = nearestCellNearGoal(true, acc);
  if (best < 0) return false;
  *cell = best;
  *end = m_ctx.grid->spec().centre(best);
  return true;
}

Status Planner::appendNavigate(Pose2 from, std::int32_t fromCell, std::int32_t toCell, Vec2 to, bool toHasYaw,
                               double toYaw) {
  search::FreePathQuery q;
  q.start = fromCell;
  q.goal = toCell;
  q.potential = m_searchGoal >= 0 ? m_ctx.buffers.goalDistance : nullptr;
  search::FreePathResult res;
  const Status found = search::findFreePath(q, *m_ctx.grid, m_ctx.buffers.memory, m_ctx.budget, true, res);
  if (found == Status::kNoSolution) return Status::kInternal;  // both ends were attached to one component
  NAMO_TRY(found);
  const search::GridSpec& s = m_ctx.grid->spec();
  const auto last = static_cast<std::int32_t>(res.pathLength) + 1;
  auto point = [&](std::int32_t k) {
    if (k == 0) return from.position();
    if (k == last) return to;
    return s.centre(res.path[k - 1]);
  };
  PlanStep step;
  step.type = StepType::kNavigate;
  step.firstPose = static_cast<std::uint32_t>(m_plan.poses.size());
  if (m_startMoved && m_plan.poses.empty()) NAMO_TRY(m_plan.poses.pushBack(m_scene.robot.start));
  NAMO_TRY(m_plan.poses.pushBack(from));
  double yaw = from.yaw;
  std::int32_t i = 0;
  while (i < last) {
    // Greedy string pulling: extend the segment while it stays exactly clear.
    std::int32_t best = i + 1;
    for (std::int32_t j = i + 2; j <= last; ++j) {
      if (!segmentClear(m_ctx, point(i), point(j), -1, m_ctx.pathNeed)) break;
      best = j;
    }
    const Vec2 d = point(best) - point(i);
    if (dot(d, d) > 1e-18) yaw = common::datan2(d.y, d.x);
    const double poseYaw = (best == last && toHasYaw) ? toYaw : yaw;
    NAMO_TRY(m_plan.poses.pushBack(Pose2{point(best).x, point(best).y, poseYaw}));
    i = best;
  }
  step.poseCount = static_cast<std::uint32_t>(m_plan.poses.size()) - step.firstPose;
  return m_plan.steps.pushBack(step);
}

Status Planner::appendManipulate(const Manipulation& m) {
  PlanStep step;
  step.type = StepType::kManipulate;
  step.object = m.object;
  step.contactCount = m.grasp.contactCount;
  step.contacts[0] = m.grasp.contacts[0];
  step.contacts[1] = m.grasp.contacts[1];
  step.firstPose = static_cast<std::uint32_t>(m_plan.poses.size());
  const Vec2 a = m.grasp.torso;
  const Vec2 b = a + m.delta;
  NAMO_TRY(m_plan.poses.pushBack(Pose2{a.x, a.y, m.grasp.yaw}));
  NAMO_TRY(m_plan.poses.pushBack(Pose2{b.x, b.y, m.grasp.yaw}));
  step.poseCount = 2;
  return m_plan.steps.pushBack(step);
}

// The movable objects other than O_i whose regions cover the crossing.
void Planner::collectCrossedWith(const HeuristicResult& h) {
  common::FixedVector<std::int32_t, limits::kMaxObjects>& out = m_fx.crossedWith;
  out.clear();
  auto add = [&](std::int32_t o) {
    if (o == h.object || !m_ctx.objects[o].movable) return;
    for (std::int32_t e : out) {
      if (e == o) return;
    }
    (void)out.pushBack(o);  // at most objectCount entries
  };
  const search::GridSpec& s = m_ctx.grid->spec();
  for (std::int32_t c : h.crossing) {
    const std::int32_t sole = m_ctx.grid->soleMovable(c);
    if (sole >= 0) {
      add(sole);
      continue;
    }
    if (m_ctx.grid->movableCount(c) == 0) continue;
    const Vec2 p = s.centre(c);
    for (std::size_t i = 0; i < m_ctx.objectCount; ++i) {
      if (!geometry::overlaps({p, p}, m_ctx.box(i), m_ctx.cellInflate)) continue;
      if (search::coversCell(s, m_ctx.ref(i), m_ctx.cellInflate, c)) add(static_cast<std::int32_t>(i));
    }
  }
}

Status Planner::descend(std::int32_t depth, Pose2 robot, std::int32_t robotCell, const Manipulation& m) {
  const std::size_t stepMark = m_plan.steps.size();
  const std::size_t poseMark = m_plan.poses.size();
  NAMO_TRY(appendNavigate(robot, robotCell, m.grasp.attachCell, m.grasp.torso, true, m.grasp.yaw));
  NAMO_TRY(appendManipulate(m));
  const Vec2 old = m_ctx.offset[m.object];
  NAMO_TRY(moveObject(m.object, old + m.delta));
  const Vec2 end = m.grasp.torso + m.delta;
  const Status sub = solveLevel(depth + 1, Pose2{end.x, end.y, m.grasp.yaw});
  if (sub != Status::kNoSolution) return sub;
  NAMO_TRY(moveObject(m.object, old));
  NAMO_TRY(m_plan.steps.resize(stepMark));
  NAMO_TRY(m_plan.poses.resize(poseMark));
  return Status::kNoSolution;
}

// Up to placementsPerPair placements of (O_i, C_j), each in a direction not
// tried before, each followed by the search below it.
Status Planner::tryPair(std::int32_t depth, Pose2 robot, std::int32_t robotCell, const HeuristicResult& h) {
  std::int32_t alternatives = m_set.placementsPerPair;
  if (alternatives < 1) alternatives = 1;
  if (alternatives > kMaxPlacementsPerPair) alternatives = kMaxPlacementsPerPair;
  Vec2 tried[kMaxPlacementsPerPair];
  std::size_t triedCount = 0;
  for (std::int32_t alt = 0; alt < alternatives; ++alt) {
    ManipTarget target;
    target.robotCell = robotCell;
    target.object = h.object;
    target.targetCell = h.entryCell;
    // Labels may have been renumbered by the tries before: C_j by its cell.
    target.targetLabel = h.component == kGoalComponent ? 0 : m_ctx.buffers.labels[h.entryCell];
    target.crossing = h.crossing.data();
    target.crossingCount = h.crossing.size();
    target.excludedDirections = tried;
    target.excludedCount = triedCount;
    Manipulation m;
    Status s = manipSearch(target, m_set, m_ctx, m);
    if (s == Status::kNoSolution) {
      // The crossing may run through several objects with no free cell
      // between them: then O_i alone never connects C_j. Move it out of
      // its share of the way, the others counted as absent.
      collectCrossedWith(h);
      if (m_fx.crossedWith.empty()) return Status::kNoSolution;
      target.alsoIgnore = m_fx.crossedWith.data();
      target.alsoIgnoreCount = m_fx.crossedWith.size();
      s = manipSearch(target, m_set, m_ctx, m);
    }
    NAMO_TRY(s);  // kNoSolution ends the pair too
    const Status sub = descend(depth, robot, robotCell, m);
    if (sub != Status::kNoSolution) return sub;
    tried[triedCount++] = m.delta * (1.0 / norm(m.delta));
  }
  return Status::kNoSolution;
}

Status Planner::solveLevel(std::int32_t depth, Pose2 robot) {
  const std::int32_t robotCell = attachPoint(m_ctx, robot.position(), 0);
  if (robotCell < 0) return Status::kNoSolution;
  {
    std::int32_t goalCell = -1;
    Vec2 goalEnd;
    if (goalAttach(m_ctx.buffers.labels[robotCell], &goalCell, &goalEnd)) {
      return appendNavigate(robot, robotCell, goalCell, goalEnd, m_scene.goalHasYaw, m_scene.goalYaw);
    }
  }
  if (depth >= m_set.maxDepth) {
    m_ctx.depthLimited = true;
    return Status::kNoSolution;
  }
  if (m_searchGoal < 0) return Status::kNoSolution;
  AvoidList& avoid = m_fx.avoid[depth];
  avoid.clear();
  for (;;) {
    // Per level: the recursion below overwrites the other levels' answers.
    HeuristicResult& h = m_fx.heuristic[depth];
    if (m_crossingsWorld != m_world) {
      NAMO_TRY(search::crossingField(m_searchGoal, *m_ctx.grid, m_ctx.buffers.memory, m_ctx.budget,
                                     m_ctx.buffers.crossings));
      m_crossingsWorld = m_world;
    }
    const HeuristicQuery q{robotCell, m_searchGoal, m_ctx.buffers.labels[robotCell], &avoid};
    NAMO_TRY(findFirstObstacle(q, m_set, m_ctx, h));  // kNoSolution: no pair left
    if (h.direct || h.object < 0) return Status::kNoSolution;
    const Status s = tryPair(depth, robot, robotCell, h);
    if (s != Status::kNoSolution) return s;
    NAMO_TRY(avoid.pushBack({h.object, h.component == kGoalComponent ? -1 : h.entryCell}));
  }
}

Status Planner::solveFromStart() {
  Pose2 start = m_scene.robot.start;
  if (!pointClear(m_ctx, start.position(), -1, m_ctx.pathNeed)) {
    // At most twice the checker's slack: the scene checker lets the start
    // sit kClearanceSlack_m inside the radius, pathNeed is less than that.
    Vec2 out;
    const double keep = m_scene.robot.radius - geometry::kClearanceSlack_m;
    if (!moveOutToClearance(m_ctx, start.position(), keep, 2.0 * geometry::kClearanceSlack_m, &out)) {
      return Status::kCollision;
    }
    start = Pose2{out.x, out.y, start.yaw};
    m_startMoved = true;
  }
  return solveLevel(0, start);
}

}  // namespace

double resolutionToFit(const geometry::Box2& bounds, double resolution, std::size_t cells) {
  const double w = bounds.max.x - bounds.min.x;
  const double h = bounds.max.y - bounds.min.y;
  if (!std::isfinite(w) || !std::isfinite(h) || !(resolution > 0.0)) return resolution;
  double res = resolution;
  for (int i = 0; i < 200 && std::ceil(w / res) * std::ceil(h / res) > static_cast<double>(cells); ++i) {
    res = resolution + 0.005 * (i + 1);
  }
  return res;
}

Status planNamo(const Scene& scene, const NamoSettings& settings, NamoWorkspaceBase& workspace, Plan& plan) {
  plan.steps.clear();
  plan.poses.clear();
  plan.stats = PlanStats{};
  Planner planner(scene, settings, workspace, plan);
  Status status = planner.setUp();
  if (status == Status::kOk) status = planner.solveFromStart();
  plan.stats.expansions = planner.expansions();
  if (status != Status::kOk) {
    plan.steps.clear();
    plan.poses.clear();
  }
  return status;
}

}  // namespace namo::planner
