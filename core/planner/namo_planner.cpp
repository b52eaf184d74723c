#include "core/planner/namo_planner.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/search/components.hpp"
#include "core/search/convex.hpp"

namespace namo::planner {

using common::Status;
using geometry::Pose2;

Status prepareWorld(const Scene& scene, const NamoSettings& settings, NamoWorkspaceBase& ws,
                    PlannerContext* ctx) {
  NamoFixedState& fx = ws.fixed();
  *ctx = PlannerContext{};
  ctx->scene = &scene;
  ctx->settings = &settings;
  ctx->grid = &ws.grid();
  ctx->buffers = ws.buffers();
  ctx->objects = fx.objects;
  ctx->offset = fx.offset;
  const RobotSpec& r = scene.robot;
  if (!std::isfinite(r.radius) || !(r.radius > 0.0) || !std::isfinite(r.reach) || !(r.reach > 0.0) ||
      !std::isfinite(r.start.x) || !std::isfinite(r.start.y) || !std::isfinite(r.start.yaw) ||
      !isFinite(scene.goal) || !std::isfinite(scene.goalTolerance) ||
      !(scene.goalTolerance >= 0.0) || (scene.goalHasYaw && !std::isfinite(scene.goalYaw))) {
    return Status::kInvalidArgument;
  }
  if (!(settings.manipStep > 0.0) || !std::isfinite(settings.maxManipDistance) ||
      !(settings.contactSpacing > 0.0) || !(settings.standoffStep > 0.0) || !(settings.cellMargin >= 0.0) ||
      !(settings.pathSlack >= 0.0) || !(settings.pathSlack < r.radius) || settings.maxDepth < 0 ||
      static_cast<std::size_t>(settings.maxDepth) > limits::kMaxPlanDepth || settings.maxExpansions < 0 ||
      !std::isfinite(settings.obstacleWeight) || !(settings.obstacleWeight >= 0.0)) {
    return Status::kInvalidArgument;
  }
  const std::size_t count = scene.objects.size();
  if (count > search::kMaxMaskObjects) return Status::kCapacityExceeded;
  ctx->objectCount = count;
  for (std::size_t i = 0; i < count; ++i) {
    const SceneObject& so = scene.objects[i];
    WorldObject& wo = fx.objects[i];
    NAMO_TRY(search::convexHull(so.footprint.data(), so.footprint.size(), wo.hull));
    wo.centroid = search::polygonCentroid(wo.hull.data(), wo.hull.size());
    wo.box = search::aabbOf({wo.hull.data(), wo.hull.size(), {0.0, 0.0}});
    wo.movable = so.movable;
    wo.objectClass = so.objectClass;
    wo.mass = std::isfinite(so.mass) ? so.mass : 0.0;
    wo.zMin = so.zMin;
    wo.zMax = so.zMax;
    fx.offset[i] = Vec2{0.0, 0.0};
  }
  search::GridSpec spec;
  const std::size_t capacity = ctx->buffers.cells < ctx->grid->capacity() ? ctx->buffers.cells
                                                                           : ctx->grid->capacity();
  NAMO_TRY(search::makeGridSpec(scene.bounds, settings.resolution, capacity, &spec));
  NAMO_TRY(ctx->grid->reset(spec));
  ctx->grid->rasterizeBounds(scene.bounds, ctx->cellInflate());
  ctx->staticMask = search::kBoundsMask;
  for (std::size_t i = 0; i < count; ++i) {
    ctx->grid->rasterizeConvex(ctx->ref(i), ctx->cellInflate(), static_cast<int>(i), true);
    if (!fx.objects[i].movable) ctx->staticMask |= search::CellMask{1} << i;
  }
  ctx->budget.used = 0;
  ctx->budget.limit = settings.maxExpansions;
  return search::labelFreeComponents(*ctx->grid, 0, ctx->buffers.labels, ctx->buffers.queue,
                                     &ctx->componentCount);
}

namespace {

class Planner {
 public:
  Planner(const Scene& scene, const NamoSettings& settings, NamoWorkspaceBase& ws, Plan& plan)
      : m_scene(scene), m_set(settings), m_ws(ws), m_fx(ws.fixed()), m_plan(plan) {}

  Status setUp();
  Status solveLevel(std::int32_t depth, Pose2 robot, bool* solved);
  [[nodiscard]] std::int64_t expansions() const { return m_ctx.budget.used; }
  [[nodiscard]] bool depthLimited() const { return m_ctx.depthLimited; }

 private:
  Status relabel() {
    return search::labelFreeComponents(*m_ctx.grid, 0, m_ctx.buffers.labels, m_ctx.buffers.queue,
                                       &m_ctx.componentCount);
  }
  void moveObject(std::int32_t o, Vec2 newOffset) {
    const auto i = static_cast<std::size_t>(o);
    m_ctx.grid->rasterizeConvex(m_ctx.ref(i), m_ctx.cellInflate(), o, false);
    m_ctx.offset[i] = newOffset;
    m_ctx.grid->rasterizeConvex(m_ctx.ref(i), m_ctx.cellInflate(), o, true);
  }
  Status appendNavigate(Pose2 from, std::int32_t fromCell, std::int32_t toCell, Vec2 to,
                        bool toHasYaw, double toYaw);
  Status appendManipulate(const Manipulation& m);
  [[nodiscard]] std::int32_t goalSearchCell() const;
  [[nodiscard]] bool goalAttach(std::uint16_t acc, std::int32_t* cell, Vec2* end) const;

  const Scene& m_scene;
  const NamoSettings& m_set;
  NamoWorkspaceBase& m_ws;
  NamoFixedState& m_fx;
  Plan& m_plan;
  PlannerContext m_ctx;
};

Status Planner::setUp() { return prepareWorld(m_scene, m_set, m_ws, &m_ctx); }

std::int32_t Planner::goalSearchCell() const {
  const search::GridSpec& s = m_ctx.grid->spec();
  const std::int32_t c = s.cellOf(m_scene.goal);
  if (c >= 0 && (m_ctx.grid->mask(c) & m_ctx.staticMask) == 0) return c;
  // The goal's own cell is blocked for good: any cell within the tolerance.
  const double tol = m_scene.goalTolerance;
  const std::int32_t r = static_cast<std::int32_t>(std::ceil(tol / s.resolution)) + 1;
  const std::int32_t gx = static_cast<std::int32_t>(std::floor((m_scene.goal.x - s.origin.x) / s.resolution));
  const std::int32_t gy = static_cast<std::int32_t>(std::floor((m_scene.goal.y - s.origin.y) / s.resolution));
  std::int32_t best = -1;
  double bestD = 1e300;
  for (std::int32_t y = gy - r; y <= gy + r; ++y) {
    for (std::int32_t x = gx - r; x <= gx + r; ++x) {
      if (x < 0 || y < 0 || x >= s.width || y >= s.height) continue;
      const std::int32_t cell = y * s.width + x;
      if ((m_ctx.grid->mask(cell) & m_ctx.staticMask) != 0) continue;
      const double d = norm(s.centre(cell) - m_scene.goal);
      if (d <= tol && d < bestD) {
        bestD = d;
        best = cell;
      }
    }
  }
  return best;
}

bool Planner::goalAttach(std::uint16_t acc, std::int32_t* cell, Vec2* end) const {
  const Vec2 goal = m_scene.goal;
  if (pointClear(m_ctx, goal, -1, m_ctx.pathNeed())) {
    const std::int32_t c = attachPoint(m_ctx, goal, acc, 0, nullptr);
    if (c >= 0) {
      *cell = c;
      *end = goal;
      return true;
    }
  }
  // Goal point itself too close to something: end on a free cell centre
  // within the tolerance.
  const search::GridSpec& s = m_ctx.grid->spec();
  const double tol = m_scene.goalTolerance;
  const std::int32_t r = static_cast<std::int32_t>(std::ceil(tol / s.resolution)) + 1;
  const std::int32_t gx = static_cast<std::int32_t>(std::floor((goal.x - s.origin.x) / s.resolution));
  const std::int32_t gy = static_cast<std::int32_t>(std::floor((goal.y - s.origin.y) / s.resolution));
  std::int32_t best = -1;
  double bestD = 1e300;
  for (std::int32_t y = gy - r; y <= gy + r; ++y) {
    for (std::int32_t x = gx - r; x <= gx + r; ++x) {
      if (x < 0 || y < 0 || x >= s.width || y >= s.height) continue;
      const std::int32_t c = y * s.width + x;
      if (!m_ctx.grid->isFree(c) || m_ctx.buffers.labels[c] != acc) continue;
      const double d = norm(s.centre(c) - goal);
      if (d <= tol - 1e-6 && d < bestD) {
        bestD = d;
        best = c;
      }
    }
  }
  if (best < 0) return false;
  *cell = best;
  *end = s.centre(best);
  return true;
}

Status Planner::appendNavigate(Pose2 from, std::int32_t fromCell, std::int32_t toCell, Vec2 to,
                               bool toHasYaw, double toYaw) {
  search::FreePathQuery q;
  q.start = fromCell;
  q.goal = toCell;
  search::FreePathResult res;
  NAMO_TRY(search::findFreePath(*m_ctx.grid, q, m_ctx.buffers.states, m_ctx.budget, m_ctx.buffers.path,
                                m_ctx.buffers.cells, &res));
  if (!res.found) return Status::kInternal;  // both ends were attached to one component
  const search::GridSpec& s = m_ctx.grid->spec();
  const std::int32_t* cells = m_ctx.buffers.path;
  const auto last = static_cast<std::int32_t>(res.pathLength) + 1;
  auto point = [&](std::int32_t k) {
    if (k == 0) return from.position();
    if (k == last) return to;
    return s.centre(cells[k - 1]);
  };
  PlanStep step;
  step.type = StepType::kNavigate;
  step.firstPose = static_cast<std::uint32_t>(m_plan.poses.size());
  NAMO_TRY(m_plan.poses.pushBack(from));
  const double need = m_ctx.pathNeed();
  double yaw = from.yaw;
  std::int32_t i = 0;
  while (i < last) {
    // Greedy string pulling: extend the segment while it stays exactly clear.
    std::int32_t best = i + 1;
    for (std::int32_t j = i + 2; j <= last; ++j) {
      if (!segmentClear(m_ctx, point(i), point(j), -1, need)) break;
      best = j;
    }
    const Vec2 a = point(i);
    const Vec2 b = point(best);
    const Vec2 d = b - a;
    if (dot(d, d) > 1e-18) yaw = common::datan2(d.y, d.x);
    const double poseYaw = (best == last && toHasYaw) ? toYaw : yaw;
    NAMO_TRY(m_plan.poses.pushBack(Pose2{b.x, b.y, poseYaw}));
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

Status Planner::solveLevel(std::int32_t depth, Pose2 robot, bool* solved) {
  *solved = false;
  NAMO_TRY(relabel());
  const std::int32_t robotCell = attachPoint(m_ctx, robot.position(), 0, 0, nullptr);
  if (robotCell < 0) return Status::kOk;
  const std::uint16_t acc = m_ctx.buffers.labels[robotCell];
  {
    std::int32_t goalCell = -1;
    Vec2 goalEnd;
    if (goalAttach(acc, &goalCell, &goalEnd)) {
      NAMO_TRY(appendNavigate(robot, robotCell, goalCell, goalEnd, m_scene.goalHasYaw, m_scene.goalYaw));
      *solved = true;
      return Status::kOk;
    }
  }
  if (depth >= m_set.maxDepth) {
    m_ctx.depthLimited = true;
    return Status::kOk;
  }
  const std::int32_t searchGoal = goalSearchCell();
  if (searchGoal < 0) return Status::kOk;
  AvoidList& avoid = m_fx.avoid[depth];
  avoid.clear();
  std::int32_t alternatives = m_set.placementsPerPair;
  if (alternatives < 1) alternatives = 1;
  if (alternatives > kMaxPlacementsPerPair) alternatives = kMaxPlacementsPerPair;
  for (;;) {
    // Per level: the recursion below overwrites the other levels' answers.
    HeuristicResult& h = m_fx.heuristic[depth];
    NAMO_TRY(findFirstObstacle(m_ctx, robotCell, searchGoal, acc, avoid, &h));
    if (!h.found || h.direct || h.object < 0) return Status::kOk;
    const AvoidEntry entry{h.object, h.component};
    Vec2 tried[kMaxPlacementsPerPair];
    std::size_t triedCount = 0;
    for (std::int32_t alt = 0; alt < alternatives; ++alt) {
      ManipTarget target;
      target.object = h.object;
      target.targetCell = h.entryCell;
      target.targetLabel = h.component == kGoalComponent ? 0 : static_cast<std::uint16_t>(h.component);
      target.crossing = h.crossing.data();
      target.crossingCount = h.crossing.size();
      target.excludedDirections = tried;
      target.excludedCount = triedCount;
      Manipulation m;
      bool found = false;
      NAMO_TRY(manipSearch(m_ctx, m_fx.manip, robotCell, target, &found, &m));
      if (!found) {
        // The crossing may run through several objects with no free cell
        // between them: then O_i alone never connects C_j. Move it out of
        // its share of the way, the others counted as absent.
        search::CellMask others = 0;
        for (std::int32_t c : h.crossing) others |= m_ctx.grid->mask(c);
        others &= ~m_ctx.staticMask & ~(search::CellMask{1} << h.object);
        if (others == 0) break;
        target.alsoIgnore = others;
        NAMO_TRY(manipSearch(m_ctx, m_fx.manip, robotCell, target, &found, &m));
        if (!found) break;
      }
      const std::size_t stepMark = m_plan.steps.size();
      const std::size_t poseMark = m_plan.poses.size();
      NAMO_TRY(appendNavigate(robot, robotCell, m.grasp.attachCell, m.grasp.torso, true, m.grasp.yaw));
      NAMO_TRY(appendManipulate(m));
      const Vec2 old = m_ctx.offset[m.object];
      moveObject(m.object, old + m.delta);
      const Vec2 end = m.grasp.torso + m.delta;
      bool sub = false;
      NAMO_TRY(solveLevel(depth + 1, Pose2{end.x, end.y, m.grasp.yaw}, &sub));
      if (sub) {
        *solved = true;
        return Status::kOk;
      }
      moveObject(m.object, old);
      NAMO_TRY(m_plan.steps.resize(stepMark));
      NAMO_TRY(m_plan.poses.resize(poseMark));
      NAMO_TRY(relabel());
      tried[triedCount++] = m.delta * (1.0 / norm(m.delta));
    }
    NAMO_TRY(avoid.pushBack(entry));
  }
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
  plan.status = PlanStatus::kError;
  plan.error = Status::kOk;
  plan.steps.clear();
  plan.poses.clear();
  plan.stats = PlanStats{};
  Planner planner(scene, settings, workspace, plan);
  Status status = planner.setUp();
  bool solved = false;
  if (status == Status::kOk) {
    status = planner.solveLevel(0, scene.robot.start, &solved);
  }
  plan.stats.expansions = planner.expansions();
  if (status != Status::kOk) {
    plan.status = PlanStatus::kError;
    plan.error = status;
    plan.steps.clear();
    plan.poses.clear();
    return status;
  }
  if (!solved) {
    plan.steps.clear();
    plan.poses.clear();
  }
  plan.status = solved ? PlanStatus::kSolved : PlanStatus::kNoPlan;
  return Status::kOk;
}

}  // namespace namo::planner
