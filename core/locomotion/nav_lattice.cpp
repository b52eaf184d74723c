#include "core/locomotion/nav_lattice.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/dmath.hpp"
#include "core/common/king_moves.hpp"
#include "core/geometry/polygon.hpp"

namespace namo::locomotion {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

NavAction navAction(std::size_t index) {
  NavAction a;
  if (index == 0) {
    a.kind = NavActionKind::kBackward;
    a.turnBins = 0;
  } else if (index <= 20) {
    a.kind = NavActionKind::kRotate;
    const int i = static_cast<int>(index) - 1;  // 0..19
    a.turnBins = i < 10 ? i - 10 : i - 9;       // -10..-1, 1..10
  } else if (index <= 40) {
    a.kind = NavActionKind::kForward;
    a.turnBins = static_cast<int>(index) - 31;  // -10..9
  }
  return a;
}

Pose2 applyNavAction(const Pose2& from, const NavAction& action) {
  double s = 0.0;
  double c = 0.0;
  common::dsincos(from.yaw, &s, &c);
  Pose2 to = from;
  switch (action.kind) {
    case NavActionKind::kBackward:
      to.x = from.x - kBackwardStep * c;
      to.y = from.y - kBackwardStep * s;
      break;
    case NavActionKind::kRotate:
      break;
    case NavActionKind::kForward:
      to.x = from.x + kForwardStep * c;
      to.y = from.y + kForwardStep * s;
      break;
  }
  to.yaw = common::wrapAngle(from.yaw + action.turnBins * kYawBinRad);
  return to;
}

namespace {

// --- cost-to-go bound ---------------------------------------------------------
// A lower bound on the cost of any action sequence from a pose to the goal,
// in free space (obstacles only take sequences away). Let D be the distance
// the centre still has to cover (|goal - p| - tolerance) and b the bearing
// to the goal. A forward step at heading x moves the centre 0.2 cos(x - b)
// along b, a backward step at most 0.1, so with n forward and k backward
// steps 0.2 n cos(a) + 0.1 k >= D, a the smallest deviation from b of any
// forward step: some forward step is taken within A_n = acos((D - 0.1 k) /
// (0.2 n)) of b. The heading must therefore turn from where it is to that
// arc (and on to the goal yaw, when there is one): at least B bins, each
// costing turnCost, and since one action turns at most 10 bins, at least
// ceil(B / 10) - n rotations in place beyond the forward steps, each
// costing at least min(rotateCost, forwardCost). The bound is the least
// such cost over n and k. Backward steps are costed as if forward steps were
// no dearer than two of them (a relaxation that keeps the enumeration over k
// short). A heading already inside the arc needs no turn before the step:
// then the bound is the plain one (steps plus the turn to the goal yaw),
// found without any arc. With the fewest steps n0 = ceil(D / 0.2), the
// steps are costed between their whole cost and the length's share of it
// (kLengthShare).
constexpr int kMaxTurnBinsPerAction = 10;
constexpr double kBoundEps = 1e-9;  // rounding slack: never round a bound up past an exact value
constexpr double kTwoPi = 2.0 * common::kPi;
// Weight of the length's share in the cost of the fewest steps (below):
// 0.35 expands least over locomotion_bench's walks and queries.
constexpr double kLengthShare = 0.35;

// Circular distance [rad], in [0, pi]; a and b within a few turns of 0.
double angleGap(double a, double b) {
  double d = std::fabs(a - b);
  if (d >= kTwoPi) d = std::fmod(d, kTwoPi);  // exact
  return d > common::kPi ? kTwoPi - d : d;
}

std::int64_t ceilCount(double v) {
  const double c = std::ceil(v - kBoundEps);
  return c > 0.0 ? static_cast<std::int64_t>(c) : 0;
}

// What the bound needs of one state.
struct BoundState {
  double heading = 0.0;    // [rad], in [-pi, pi)
  double cosToGoal = 1.0;  // cos(heading - bearing)
  double bearing = 0.0;    // [rad] towards the goal centre, when hasBearing
  bool hasBearing = false;  // computed only when the heading is off the first arc (CostBound::needsBearing)
  std::int64_t yawBins = 0;  // bins from the heading to the goal yaw's tolerance
  const NavQuery* query = nullptr;
  double goalYaw = 0.0;    // [rad], the query's, wrapped
};

class CostBound {
 public:
  explicit CostBound(const NavSettings& s)
      : m_forward(std::min<std::int64_t>(s.forwardCost, 2 * std::int64_t{s.backwardCost})),
        m_backward(s.backwardCost),
        m_turn(s.turnCost),
        m_carrier(std::min<std::int64_t>(s.rotateCost, m_forward)) {}

  // Least cost to cover `dist` [m] (a path length, or the distance to the
  // goal disc) and reach the goal yaw; aimed: dist is along the bearing, so
  // the heading must turn towards it.
  [[nodiscard]] std::int64_t bound(const BoundState& st, double dist, bool aimed) const {
    std::int64_t best = forwardPart(st, dist, aimed);
    // With k backward steps: total >= forward * dist / 0.2 + k * (backward -
    // forward / 2), which grows with k; stop when it passes the best.
    constexpr std::int64_t kMaxBackSteps = 16;
    const double slope = static_cast<double>(m_backward) - 0.5 * static_cast<double>(m_forward);
    const double floorAll = static_cast<double>(m_forward) * dist / kForwardStep;
    for (std::int64_t k = 1;; ++k) {
      // + 1: forwardPart rounds its share of the length down.
      if (floorAll + static_cast<double>(k) * slope >= static_cast<double>(best) + 1.0) break;
      if (k > kMaxBackSteps) {  // more back steps: no aim needed, the floor above
        best = std::min(best, static_cast<std::int64_t>(std::floor(floorAll + static_cast<double>(k) * slope)));
        break;
      }
      const double left = dist - kBackwardStep * static_cast<double>(k);
      best = std::min(best, m_backward * k + forwardPart(st, left, aimed));
      if (left <= 0.0) break;
    }
    return best;
  }
  // Whether a state this far [m] and this aimed needs its bearing: its
  // heading lies outside the widest arc the bound looks at.
  [[nodiscard]] static bool needsBearing(double dist, double cosToGoal) {
    return dist > 0.0 && cosToGoal < dist / (kForwardStep * static_cast<double>(firstSteps(dist)));
  }

 private:
  [[nodiscard]] static std::int64_t firstSteps(double dist) {
    return std::max<std::int64_t>(1, ceilCount(dist / kForwardStep));
  }
  // Turning `bins` in all, `before` of them before some forward step, with
  // `forwardSteps` forward steps: each action turns at most 10 bins, and a
  // forward step turns after it moves, so at most forwardSteps - 1 of them
  // carry the turn made before one of them; rotations carry the rest.
  [[nodiscard]] std::int64_t turnCost(std::int64_t bins, std::int64_t before, std::int64_t forwardSteps) const {
    const auto actions = [](std::int64_t b) { return (b + kMaxTurnBinsPerAction - 1) / kMaxTurnBinsPerAction; };
    const std::int64_t beforeRotations = forwardSteps > 0 ? actions(before) - (forwardSteps - 1) : 0;
    const std::int64_t rotations = std::max({std::int64_t{0}, actions(bins) - forwardSteps, beforeRotations});
    return m_turn * bins + m_carrier * rotations;
  }
  // Bins from heading x to the goal yaw's tolerance (0 without a goal yaw).
  [[nodiscard]] static double yawGap(const BoundState& st, double x) {
    const NavQuery& q = *st.query;
    return q.goalHasYaw ? std::fmax(0.0, angleGap(x, st.goalYaw) - q.yawTolerance) : 0.0;
  }
  // The least turning cost of a path that takes one of its `forwardSteps`
  // forward steps at a heading x within halfWidth of the bearing: turn from
  // the heading to x, then from x to the goal yaw. The cost grows with both
  // turns and each is piecewise linear in x, so its least value over the arc
  // is at an end of the arc or at a kink: the heading, the edges of the goal
  // yaw's tolerance and their opposites.
  [[nodiscard]] std::int64_t arcTurnCost(const BoundState& st, double halfWidth, std::int64_t forwardSteps) const {
    const NavQuery& q = *st.query;
    // x need not be a lattice heading: a lattice one turns whole bins before
    // it and so at least as much in all.
    const auto via = [&](double x) {
      const double before = angleGap(st.heading, x);
      return turnCost(ceilCount((before + yawGap(st, x)) / kYawBinRad), ceilCount(before / kYawBinRad),
                      forwardSteps);
    };
    std::int64_t best = std::min(via(st.bearing - halfWidth), via(st.bearing + halfWidth));
    double kinks[6] = {st.heading, st.heading + common::kPi};
    std::size_t count = 2;
    if (q.goalHasYaw) {
      for (const double k : {st.goalYaw - q.yawTolerance, st.goalYaw + q.yawTolerance}) {
        kinks[count++] = k;
        kinks[count++] = k + common::kPi;
      }
    }
    for (std::size_t i = 0; i < count; ++i) {
      if (angleGap(kinks[i], st.bearing) <= halfWidth) best = std::min(best, via(kinks[i]));
    }
    return best;
  }
  // Forward steps only (plus rotations) to cover `dist`.
  [[nodiscard]] std::int64_t forwardPart(const BoundState& st, double dist, bool aimed) const {
    if (dist <= 0.0) return turnCost(st.yawBins, 0, 0);
    const std::int64_t n0 = firstSteps(dist);
    // The steps' cost with the least number of them: a blend of their whole
    // cost and the length's share of it (both lower bounds, so the blend is
    // one). Whole steps alone make plateaus 0.2 m wide that the weighted
    // search floods; the share alone loses the count near the goal.
    const double wholeCost = static_cast<double>(m_forward * n0);
    const double shareCost = static_cast<double>(m_forward) * dist / kForwardStep;
    const auto firstCost =
        static_cast<std::int64_t>(std::floor(wholeCost - kLengthShare * (wholeCost - shareCost)));
    const auto stepsCost = [&](std::int64_t n) { return n == n0 ? firstCost : m_forward * n; };
    const auto noTurnBefore = [&](std::int64_t n) { return stepsCost(n) + turnCost(st.yawBins, 0, n); };
    // Without a bearing the plain bound stands: it never exceeds the aimed one.
    if (!aimed || !st.hasBearing || !needsBearing(dist, st.cosToGoal)) return noTurnBefore(n0);
    // More steps widen the arc; three more or beyond cost at least the steps
    // and the turn to the goal yaw they can carry (which grows with n).
    std::int64_t best = noTurnBefore(n0 + 3);
    for (std::int64_t n = n0; n < n0 + 3; ++n) {
      if (noTurnBefore(n) >= best) break;  // so do all later n
      const double c = std::fmin(1.0, dist / (kForwardStep * static_cast<double>(n)));
      const double halfWidth = common::datan2(std::sqrt(1.0 - c * c), c);  // acos(c)
      best = std::min(best, stepsCost(n) + arcTurnCost(st, halfWidth, n));
    }
    return best;
  }

  std::int64_t m_forward;   // per 0.2 m step
  std::int64_t m_backward;  // per 0.1 m step
  std::int64_t m_turn;      // per bin
  std::int64_t m_carrier;   // least cost of an action that carries a turn, beyond its turn cost
};

// The state of a pose at heading `yaw` [rad, wrapped] with cos, sin of it.
BoundState boundState(const Pose2& pose, double cosYaw, double sinYaw, const NavQuery& query, double* dist) {
  const Vec2 toGoal = query.goal_world - pose.position();
  const double norm = geometry::norm(toGoal);
  *dist = norm - query.goalTolerance;
  BoundState st;
  st.heading = pose.yaw;
  st.query = &query;
  st.goalYaw = query.goalHasYaw ? common::wrapAngle(query.goalYaw) : 0.0;
  st.cosToGoal = norm > 0.0 ? (cosYaw * toGoal.x + sinYaw * toGoal.y) / norm : 1.0;
  st.hasBearing = CostBound::needsBearing(*dist, st.cosToGoal);
  if (st.hasBearing) st.bearing = common::datan2(toGoal.y, toGoal.x);
  if (query.goalHasYaw) {
    st.yawBins = ceilCount(std::fmax(0.0, angleGap(pose.yaw, st.goalYaw) - query.yawTolerance) / kYawBinRad);
  }
  return st;
}

constexpr std::int32_t kEmptySlot = -1;
constexpr std::int64_t kCellOffset = 1 << 20;  // cells are 21-bit fields

std::uint64_t makeKey(std::int64_t cx, std::int64_t cy, int yawBin) {
  const std::uint64_t ux = static_cast<std::uint64_t>(cx + kCellOffset) & 0x1FFFFFu;
  const std::uint64_t uy = static_cast<std::uint64_t>(cy + kCellOffset) & 0x1FFFFFu;
  return (ux << 29) | (uy << 8) | static_cast<std::uint64_t>(yawBin);
}

// log2 of a power of two.
unsigned log2Of(std::size_t powerOfTwo) {
  unsigned bits = 0;
  while ((std::size_t{1} << bits) < powerOfTwo) ++bits;
  return bits;
}

// Fibonacci hashing: the top `bits` bits of key * 2^64 / phi (bits >= 1).
std::size_t slotOf(std::uint64_t key, unsigned bits) {
  return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> (64 - bits));
}

// The yaw bin reached from `bin` by turning `turnBins` (|turnBins| < kYawBins).
int turnedBin(int bin, int turnBins) {
  int b = bin + turnBins;
  if (b < 0) b += kYawBins;
  if (b >= kYawBins) b -= kYawBins;
  return b;
}

struct Search {
  const NavObstacles& obstacles;
  const NavQuery& query;
  const NavSettings& settings;
  NavWorkspaceBase& ws;
  CostBound costBound;
  NavWorkspaceBase::Node* nodes = nullptr;
  std::int32_t* slots = nullptr;
  std::size_t slotCount = 0;   // a power of two
  unsigned slotBits = 0;       // log2(slotCount)
  double clearance = 0.0;
  std::size_t nodeCount = 0;
  // Grid heuristic.
  bool grid = false;
  Vec2 gridOrigin;       // world position of cell (0, 0)'s corner
  double gridCell = 0.0;
  std::int64_t gridNx = 0;
  std::int64_t gridNy = 0;
  // NavQuery::taperedExtra_m: the start's and the goal's room beyond
  // clearance, from each obstacle (and the bounds), and the discs of the
  // segment being checked.
  double startRoom[limits::kMaxNavObstacles] = {};
  double goalRoom[limits::kMaxNavObstacles] = {};
  double boundsStartRoom = 0.0;
  double boundsGoalRoom = 0.0;
  mutable double disc[limits::kMaxNavObstacles] = {};

  // Cell index of a point, or -1 outside the grid.
  [[nodiscard]] std::int64_t gridIndex(double x, double y) const {
    const std::int64_t i = static_cast<std::int64_t>(std::floor((x - gridOrigin.x) / gridCell));
    const std::int64_t j = static_cast<std::int64_t>(std::floor((y - gridOrigin.y) / gridCell));
    if (i < 0 || j < 0 || i >= gridNx || j >= gridNy) return -1;
    return j * gridNx + i;
  }
  // The tapered extra [m] for an obstacle whose rooms at the start and the
  // goal are given, at a segment fromStart and fromGoal away from them.
  [[nodiscard]] double taperedExtra(double roomStart, double roomGoal, double fromStart, double fromGoal) const {
    return std::fmin(query.taperedExtra_m,
                     std::fmin(roomStart + query.taperSlope * fromStart, roomGoal + query.taperSlope * fromGoal));
  }
  // Whether segment ab keeps clearance, plus the tapered extra at the
  // segment's points nearest the start and the goal. The taper is per
  // obstacle: a goal beside the object to grasp loosens that object only,
  // not a wall the walk passes on its way (physics: a shoulder touched a
  // wall corner the walk passed 0.30 m from, 0.4 m before a grasp pose
  // 0.39 m from the corner).
  [[nodiscard]] bool segmentKeepsClear(const Vec2& a, const Vec2& b) const {
    if (!(query.taperedExtra_m > 0.0)) return segmentClear(obstacles, a, b, clearance);
    const double fromStart = geometry::distancePointSegment(query.start_world.position(), a, b);
    const double fromGoal = geometry::distancePointSegment(query.goal_world, a, b);
    for (std::size_t i = 0; i < obstacles.obstacles.size(); ++i) {
      disc[i] = clearance + taperedExtra(startRoom[i], goalRoom[i], fromStart, fromGoal);
    }
    const double boundsDisc = clearance + taperedExtra(boundsStartRoom, boundsGoalRoom, fromStart, fromGoal);
    return segmentClearEach(obstacles, a, b, disc, boundsDisc);
  }
  void measureRooms();
  // NavQuery::rotateExtra_m: whether a rotation in place at p is allowed.
  [[nodiscard]] bool rotationClear(const Vec2& p) const {
    if (!(query.rotateExtra_m > 0.0) || geometry::norm(p - query.start_world.position()) < 1e-9) return true;
    return pointClearance(obstacles, p) >= clearance + query.rotateExtra_m;
  }
  // Lower bound on the length still to walk from the grid, [m]; negative
  // when the goal is unreachable from here.
  [[nodiscard]] double gridBound(double x, double y) const {
    const std::int64_t c = gridIndex(x, y);
    if (c < 0) return 0.0;  // outside: no information (cannot happen with bounds)
    const std::int32_t d = ws.gridDistance()[c];
    if (d < 0) return -1.0;
    return d > 1 ? static_cast<double>(d - 1) * gridCell : 0.0;
  }
  void buildGrid();
  bool sizeGrid();
  void markFreeCells(double need);
  void markObstacleCells(double need);
  void floodFromGoal();
  Status start(std::int32_t* hStart);
  Status expand(std::int32_t index, double nx, double ny, bool* capacity);
  Status run(std::size_t* expansions, std::size_t* openPeak, std::int32_t* goalNode);
  Status reconstruct(std::int32_t goalNode, NavResult* result) const;

  [[nodiscard]] std::int64_t cellOf(double v, double origin) const {
    return static_cast<std::int64_t>(std::floor((v - origin) / settings.cellSize));
  }
  [[nodiscard]] std::uint64_t keyOf(double x, double y, int yawBin) const {
    return makeKey(cellOf(x, query.start_world.x), cellOf(y, query.start_world.y), yawBin);
  }
  // -1 when the state cannot reach the goal. Else the larger of the
  // free-space bound (aimed at the goal) and the grid's path length costed
  // the same way without aim (the path bends).
  [[nodiscard]] std::int32_t heuristic(double x, double y, int yawBin) const {
    const Pose2 pose{x, y, common::wrapAngle(query.start_world.yaw + yawBin * kYawBinRad)};
    double dist = 0.0;
    const BoundState st = boundState(pose, ws.cosTable()[yawBin], ws.sinTable()[yawBin], query, &dist);
    const double g = grid ? gridBound(x, y) : 0.0;
    if (g < 0.0) return -1;
    std::int64_t h = costBound.bound(st, dist, true);
    // Unaimed, the bound grows with the length and is below the aimed one.
    if (g > dist) h = std::max(h, costBound.bound(st, g, false));
    return static_cast<std::int32_t>(std::floor(settings.heuristicWeight * static_cast<double>(h)));
  }
  [[nodiscard]] bool isGoal(const NavWorkspaceBase::Node& n, double x, double y) const {
    if (geometry::norm(Vec2{x, y} - query.goal_world) > query.goalTolerance) return false;
    if (!query.goalHasYaw) return true;
    const double yaw = common::wrapAngle(query.start_world.yaw + n.yawBin * kYawBinRad);
    return std::fabs(common::wrapAngle(yaw - query.goalYaw)) <= query.yawTolerance;
  }
  // Position of node i [m]: kept, or replayed from the start along its
  // parent chain with the search's own arithmetic (the bits it was made with).
  void positionOf(std::int32_t i, double* x, double* y) const {
    const Vec2* const kept = ws.positions();
    if (kept != nullptr) {
      *x = kept[i].x;
      *y = kept[i].y;
      return;
    }
    std::int32_t chain[limits::kMaxNavPathPoses];  // node indices, last first
    std::size_t depth = 0;
    for (std::int32_t k = i; nodes[k].parent >= 0 && depth < limits::kMaxNavPathPoses; k = nodes[k].parent) {
      chain[depth++] = k;  // depth < kMaxNavPathPoses by construction
    }
    double px = query.start_world.x;
    double py = query.start_world.y;
    while (depth > 0) {
      const NavWorkspaceBase::Node& n = nodes[chain[--depth]];
      advance(navAction(n.action).kind, nodes[n.parent].yawBin, &px, &py);
    }
    *x = px;
    *y = py;
  }
  // Moves *x, *y [m] by an action of `kind` taken at yaw bin `fromBin`: the
  // one place the search's positions are computed.
  void advance(NavActionKind kind, int fromBin, double* x, double* y) const {
    const double c = ws.cosTable()[fromBin];
    const double s = ws.sinTable()[fromBin];
    switch (kind) {
      case NavActionKind::kBackward:
        *x = *x - kBackwardStep * c;
        *y = *y - kBackwardStep * s;
        break;
      case NavActionKind::kRotate:
        break;
      case NavActionKind::kForward:
        *x = *x + kForwardStep * c;
        *y = *y + kForwardStep * s;
        break;
    }
  }
  // Finds the node of `key` or the empty slot where it goes. False when full.
  [[nodiscard]] bool probe(std::uint64_t key, std::size_t* slot) const {
    std::size_t s = slotOf(key, slotBits);
    for (std::size_t i = 0; i < slotCount; ++i) {
      const std::int32_t idx = slots[s];
      if (idx == kEmptySlot || nodes[idx].key == key) {
        *slot = s;
        return true;
      }
      s = (s + 1) & (slotCount - 1);
    }
    return false;
  }
};

// Cell size and counts that fit the workspace's grid; false without a grid.
bool Search::sizeGrid() {
  grid = false;
  if (!settings.gridHeuristic || !obstacles.hasBounds) return false;
  const geometry::Box2& b = obstacles.bounds_world;
  const double w = b.max.x - b.min.x;
  const double h = b.max.y - b.min.y;
  if (!(w > 0.0) || !(h > 0.0) || !std::isfinite(w) || !std::isfinite(h)) return false;
  double cell = settings.gridCellSize;
  for (;;) {
    gridNx = static_cast<std::int64_t>(std::ceil(w / cell));
    gridNy = static_cast<std::int64_t>(std::ceil(h / cell));
    if (gridNx * gridNy <= static_cast<std::int64_t>(ws.gridCapacity())) break;
    cell *= 1.25;
  }
  gridCell = cell;
  gridOrigin = b.min;
  return true;
}

// -2 (free, not reached yet) where the centre is inside the bounds by need, else -1.
void Search::markFreeCells(double need) {
  const geometry::Box2& b = obstacles.bounds_world;
  std::int32_t* const dist = ws.gridDistance();
  for (std::int64_t j = 0; j < gridNy; ++j) {
    const double cy = gridOrigin.y + (static_cast<double>(j) + 0.5) * gridCell;
    for (std::int64_t i = 0; i < gridNx; ++i) {
      const double cx = gridOrigin.x + (static_cast<double>(i) + 0.5) * gridCell;
      const bool inside = cx - b.min.x >= need && b.max.x - cx >= need && cy - b.min.y >= need &&
                          b.max.y - cy >= need;
      dist[j * gridNx + i] = inside ? -2 : -1;  // -2: free, not reached yet
    }
  }
}

// -1 where the centre is closer than need to an obstacle.
void Search::markObstacleCells(double need) {
  std::int32_t* const dist = ws.gridDistance();
  const double cell = gridCell;
  for (const ConvexObstacle& o : obstacles.obstacles) {
    const std::int64_t i0 = static_cast<std::int64_t>(std::floor((o.box_world.min.x - need - gridOrigin.x) / cell));
    const std::int64_t i1 = static_cast<std::int64_t>(std::floor((o.box_world.max.x + need - gridOrigin.x) / cell));
    const std::int64_t j0 = static_cast<std::int64_t>(std::floor((o.box_world.min.y - need - gridOrigin.y) / cell));
    const std::int64_t j1 = static_cast<std::int64_t>(std::floor((o.box_world.max.y + need - gridOrigin.y) / cell));
    for (std::int64_t j = j0 < 0 ? 0 : j0; j <= j1 && j < gridNy; ++j) {
      for (std::int64_t i = i0 < 0 ? 0 : i0; i <= i1 && i < gridNx; ++i) {
        std::int32_t& d = dist[j * gridNx + i];
        if (d == -1) continue;
        const Vec2 c{gridOrigin.x + (static_cast<double>(i) + 0.5) * cell,
                     gridOrigin.y + (static_cast<double>(j) + 0.5) * cell};
        if (geometry::regionDistance(o.hull_world, c) < need) d = -1;
      }
    }
  }
}

// Goal cells (free cells whose centre is within tolerance + half diagonal
// of the goal: every cell holding a goal-region point) at 0, then a
// breadth-first search with king moves in a fixed neighbour order; cells
// it does not reach are cut off (-1).
void Search::floodFromGoal() {
  std::int32_t* const dist = ws.gridDistance();
  std::int32_t* const queue = ws.gridQueue();
  const std::int64_t n = gridNx * gridNy;
  std::size_t head = 0;
  std::size_t tail = 0;
  const double reach = query.goalTolerance + gridCell * 0.70710678118654757;
  for (std::int64_t c = 0; c < n; ++c) {
    if (dist[c] != -2) continue;
    const Vec2 p{gridOrigin.x + (static_cast<double>(c % gridNx) + 0.5) * gridCell,
                 gridOrigin.y + (static_cast<double>(c / gridNx) + 0.5) * gridCell};
    if (geometry::norm(p - query.goal_world) <= reach) {
      dist[c] = 0;
      queue[tail++] = static_cast<std::int32_t>(c);
    }
  }
  while (head < tail) {
    const std::int32_t c = queue[head++];
    const std::int32_t next = dist[c] + 1;
    (void)common::forEachKingNeighbour(static_cast<std::int32_t>(gridNx), static_cast<std::int32_t>(gridNy), c,
                                       [&](std::int32_t, std::int32_t nb) {
                                         if (dist[nb] == -2) {
                                           dist[nb] = next;
                                           queue[tail++] = nb;
                                         }
                                         return true;
                                       });
  }
  for (std::int64_t c = 0; c < n; ++c) {
    if (dist[c] == -2) dist[c] = -1;  // cut off from the goal
  }
}

void Search::buildGrid() {
  if (!sizeGrid()) return;
  // Free when the centre's clearance reaches clearance - half the diagonal:
  // then every cell that holds a clear point is free.
  const double need = clearance - gridCell * 0.70710678118654757;
  markFreeCells(need);
  markObstacleCells(need);
  floodFromGoal();
  grid = true;
}

bool inputValid(const NavQuery& query, const NavSettings& settings) {
  // The cost floors keep 1000 units per metre, which the heuristic needs;
  // coordinates beyond 10 km would overflow the 21-bit cell fields.
  return std::isfinite(query.start_world.x) && std::isfinite(query.start_world.y) &&
         std::isfinite(query.start_world.yaw) && geometry::isFinite(query.goal_world) &&
         std::isfinite(query.goalTolerance) && query.goalTolerance >= 0.0 && std::isfinite(query.robotRadius) &&
         query.robotRadius >= 0.0 && query.taperedExtra_m >= 0.0 && query.taperedExtra_m <= 1.0 &&
         query.taperSlope > 0.0 && query.taperSlope <= 1.0 && query.rotateExtra_m >= 0.0 && query.rotateExtra_m <= 1.0 &&
         (!query.goalHasYaw || (std::isfinite(query.goalYaw) && std::isfinite(query.yawTolerance))) &&
         std::isfinite(settings.cellSize) && settings.cellSize > 0.0 && std::isfinite(settings.gridCellSize) &&
         settings.gridCellSize > 0.0 && std::isfinite(settings.clearanceMargin) &&
         std::isfinite(settings.heuristicWeight) && settings.heuristicWeight >= 1.0 && settings.turnCost >= 0 &&
         settings.rotateCost > 0 && settings.forwardCost >= 200 && settings.backwardCost >= 100 &&
         std::fabs(query.start_world.x) <= 1e4 && std::fabs(query.start_world.y) <= 1e4 &&
         std::fabs(query.goal_world.x) <= 1e4 && std::fabs(query.goal_world.y) <= 1e4;
}

// NavQuery::taperedExtra_m: the room beyond clearance the start and the goal
// have from each obstacle and from the bounds.
void Search::measureRooms() {
  const Vec2 s0 = query.start_world.position();
  for (std::size_t i = 0; i < obstacles.obstacles.size(); ++i) {
    const geometry::Polygon& hull = obstacles.obstacles[i].hull_world;
    startRoom[i] = std::fmax(0.0, geometry::regionDistance(hull, s0) - clearance);
    goalRoom[i] = std::fmax(0.0, geometry::regionDistance(hull, query.goal_world) - clearance);
  }
  if (obstacles.hasBounds) {
    boundsStartRoom = std::fmax(0.0, geometry::insideDistance(obstacles.bounds_world, s0) - clearance);
    boundsGoalRoom = std::fmax(0.0, geometry::insideDistance(obstacles.bounds_world, query.goal_world) - clearance);
  }
}

// Clearance, trig tables, hash slots, heuristic grid and the root node.
// kCollision when the start is not clear, kNoSolution when the grid cuts
// it off from the goal.
Status Search::start(std::int32_t* hStart) {
  clearance = query.robotRadius - kClearanceSlack_m + settings.clearanceMargin;
  const Vec2 s0 = query.start_world.position();
  if (!segmentClear(obstacles, s0, s0, clearance)) return Status::kCollision;
  if (query.taperedExtra_m > 0.0) measureRooms();
  for (int b = 0; b < kYawBins; ++b) {
    common::dsincos(common::wrapAngle(query.start_world.yaw + b * kYawBinRad), &ws.sinTable()[b], &ws.cosTable()[b]);
  }
  for (std::size_t i = 0; i < ws.slotCapacity(); ++i) slots[i] = kEmptySlot;
  ws.open().clear();
  buildGrid();
  *hStart = heuristic(s0.x, s0.y, 0);
  if (*hStart < 0) return Status::kNoSolution;  // no free-space route to the goal
  NavWorkspaceBase::Node& root = nodes[0];
  root = NavWorkspaceBase::Node{};
  if (ws.positions() != nullptr) ws.positions()[0] = s0;
  root.key = keyOf(s0.x, s0.y, 0);
  std::size_t slot = 0;
  (void)probe(root.key, &slot);
  slots[slot] = 0;
  nodeCount = 1;
  return ws.open().push({*hStart, 0, 0});
}

std::int32_t actionCost(const NavSettings& settings, const NavAction& a) {
  const int turn = a.turnBins < 0 ? -a.turnBins : a.turnBins;
  switch (a.kind) {
    case NavActionKind::kBackward: return settings.backwardCost;
    case NavActionKind::kRotate: return settings.rotateCost + settings.turnCost * turn;
    case NavActionKind::kForward: return settings.forwardCost + settings.turnCost * turn;
  }
  return settings.backwardCost;
}

// The 41 successors of node `index` at (nx, ny). *capacity when the nodes,
// slots or open list ran out.
Status Search::expand(std::int32_t index, double nx, double ny, bool* capacity) {
  const NavWorkspaceBase::Node n = nodes[index];
  const std::uint16_t depth = static_cast<std::uint16_t>(n.depth + 1);
  const bool turnHere = rotationClear(Vec2{nx, ny});
  for (std::size_t ai = 0; ai < kNavActionCount; ++ai) {
    const NavAction a = navAction(ai);
    if (a.kind == NavActionKind::kRotate && !turnHere) continue;
    double x = nx;
    double y = ny;
    advance(a.kind, n.yawBin, &x, &y);
    const int b = turnedBin(n.yawBin, a.turnBins);
    const std::int32_t g = n.g + actionCost(settings, a);
    const std::uint64_t key = keyOf(x, y, b);
    std::size_t slot = 0;
    if (!probe(key, &slot)) {
      *capacity = true;
      return Status::kOk;
    }
    std::int32_t idx = slots[slot];
    if (idx != kEmptySlot && (nodes[idx].closed != 0 || nodes[idx].g <= g)) continue;
    if (a.kind != NavActionKind::kRotate && !segmentKeepsClear(Vec2{nx, ny}, Vec2{x, y})) {
      continue;
    }
    const std::int32_t h = heuristic(x, y, b);
    if (h < 0) continue;  // cut off from the goal
    if (idx == kEmptySlot) {
      if (nodeCount >= ws.nodeCapacity()) {
        *capacity = true;
        return Status::kOk;
      }
      idx = static_cast<std::int32_t>(nodeCount++);
      slots[slot] = idx;
    }
    NavWorkspaceBase::Node& m = nodes[idx];
    if (ws.positions() != nullptr) ws.positions()[idx] = Vec2{x, y};
    m.depth = depth;
    m.key = key;
    m.g = g;
    m.parent = index;
    m.yawBin = static_cast<std::int16_t>(b);
    m.action = static_cast<std::uint8_t>(ai);
    m.closed = 0;
    if (ws.open().push({g + h, g, idx}) != Status::kOk) {
      *capacity = true;
      return Status::kOk;
    }
  }
  return Status::kOk;
}

// Best-first until a goal node comes out: kOk with *goalNode, kNoSolution,
// kBudgetExhausted or kCapacityExceeded.
Status Search::run(std::size_t* expansions, std::size_t* openPeak, std::int32_t* goalNode) {
  NavWorkspaceBase::OpenList& open = ws.open();
  *openPeak = open.size();
  NavWorkspaceBase::OpenEntry top;
  while (open.pop(&top) == Status::kOk) {
    NavWorkspaceBase::Node& n = nodes[top.node];
    if (n.closed != 0 || top.g != n.g) continue;  // stale entry
    double nx = 0.0;
    double ny = 0.0;
    positionOf(top.node, &nx, &ny);
    if (isGoal(n, nx, ny)) {
      *goalNode = top.node;
      return Status::kOk;
    }
    if (*expansions >= settings.expansionBudget) return Status::kBudgetExhausted;
    n.closed = 1;
    ++*expansions;
    // A path holds at most kMaxNavPathPoses poses: deeper nodes could never
    // be returned, so none is made.
    if (static_cast<std::size_t>(n.depth) + 2 > limits::kMaxNavPathPoses) continue;
    bool capacity = false;
    NAMO_TRY(expand(top.node, nx, ny, &capacity));
    if (open.size() > *openPeak) *openPeak = open.size();
    if (capacity) return Status::kCapacityExceeded;
  }
  return Status::kNoSolution;
}

// The path to goalNode: yaws from the nodes, positions replayed from the
// start with the search's own arithmetic (as positionOf does).
Status Search::reconstruct(std::int32_t goalNode, NavResult* result) const {
  std::size_t count = 0;
  for (std::int32_t i = goalNode; i >= 0; i = nodes[i].parent) ++count;
  if (count > limits::kMaxNavPathPoses) return Status::kCapacityExceeded;
  NavPath& path = result->path;
  (void)path.poses_world.resize(count);
  (void)path.actions.resize(count - 1);
  std::size_t k = count;
  for (std::int32_t i = goalNode; i >= 0; i = nodes[i].parent) {
    --k;
    const NavWorkspaceBase::Node& n = nodes[i];
    path.poses_world[k].yaw = common::wrapAngle(query.start_world.yaw + n.yawBin * kYawBinRad);
    if (k > 0) path.actions[k - 1] = n.action;
  }
  double x = query.start_world.x;
  double y = query.start_world.y;
  int bin = 0;
  for (k = 0; k < count; ++k) {
    if (k > 0) {
      const NavAction a = navAction(path.actions[k - 1]);
      advance(a.kind, bin, &x, &y);
      bin = turnedBin(bin, a.turnBins);
    }
    path.poses_world[k].x = x;
    path.poses_world[k].y = y;
  }
  result->cost = nodes[goalNode].g;
  return Status::kOk;
}

}  // namespace

std::int32_t navFreeSpaceBound(const Pose2& from_world, const NavQuery& query, const NavSettings& settings) {
  Pose2 pose = from_world;
  pose.yaw = common::wrapAngle(pose.yaw);
  double s = 0.0;
  double c = 0.0;
  common::dsincos(pose.yaw, &s, &c);
  double dist = 0.0;
  const BoundState st = boundState(pose, c, s, query, &dist);
  return static_cast<std::int32_t>(CostBound(settings).bound(st, dist, true));
}

Status planNavigation(const NavInput& input, const NavSettings& settings, NavWorkspaceBase& ws,
                      NavResult& result) {
  result.expansions = 0;
  result.nodes = 0;
  result.openPeak = 0;
  result.cost = 0;
  result.path.poses_world.clear();
  result.path.actions.clear();
  if (!inputValid(input.query, settings)) return Status::kInvalidArgument;
  if (ws.nodeCapacity() == 0 || ws.slotCapacity() < 2 || (ws.slotCapacity() & (ws.slotCapacity() - 1)) != 0) {
    return Status::kInvalidArgument;  // NavWorkspaceN rules these out at compile time
  }
  Search search{input.obstacles, input.query, settings, ws, CostBound(settings), ws.nodes(), ws.slots(), ws.slotCapacity(),
                log2Of(ws.slotCapacity()), 0.0, 0, false, Vec2{}, 0.0, 0, 0};
  std::int32_t hStart = 0;
  NAMO_TRY(search.start(&hStart));
  std::size_t expansions = 0;
  std::size_t openPeak = 0;
  std::int32_t goalNode = -1;
  const Status found = search.run(&expansions, &openPeak, &goalNode);
  result.expansions = expansions;
  result.nodes = search.nodeCount;
  result.openPeak = openPeak;
  NAMO_TRY(found);
  return search.reconstruct(goalNode, &result);
}

}  // namespace namo::locomotion
