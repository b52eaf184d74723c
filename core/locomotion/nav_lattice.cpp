#include "core/locomotion/nav_lattice.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/common/king_moves.hpp"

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

  // Cell index of a point, or -1 outside the grid.
  [[nodiscard]] std::int64_t gridIndex(double x, double y) const {
    const std::int64_t i = static_cast<std::int64_t>(std::floor((x - gridOrigin.x) / gridCell));
    const std::int64_t j = static_cast<std::int64_t>(std::floor((y - gridOrigin.y) / gridCell));
    if (i < 0 || j < 0 || i >= gridNx || j >= gridNy) return -1;
    return j * gridNx + i;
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
  // -1 when the state cannot reach the goal.
  [[nodiscard]] std::int32_t heuristic(double x, double y, int yawBin) const {
    double dist = geometry::norm(Vec2{x, y} - query.goal_world) - query.goalTolerance;
    if (grid) {
      const double g = gridBound(x, y);
      if (g < 0.0) return -1;
      dist = std::fmax(dist, g);
    }
    double h = dist > 0.0 ? 1000.0 * dist : 0.0;
    if (query.goalHasYaw) {
      const double yaw = common::wrapAngle(query.start_world.yaw + yawBin * kYawBinRad);
      const double turn = std::fabs(common::wrapAngle(yaw - query.goalYaw)) - query.yawTolerance;
      if (turn > 0.0) h += static_cast<double>(settings.turnCost) * (turn / kYawBinRad);
    }
    return static_cast<std::int32_t>(std::floor(settings.heuristicWeight * h));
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
         query.robotRadius >= 0.0 &&
         (!query.goalHasYaw || (std::isfinite(query.goalYaw) && std::isfinite(query.yawTolerance))) &&
         std::isfinite(settings.cellSize) && settings.cellSize > 0.0 && std::isfinite(settings.gridCellSize) &&
         settings.gridCellSize > 0.0 && std::isfinite(settings.clearanceMargin) &&
         std::isfinite(settings.heuristicWeight) && settings.heuristicWeight >= 1.0 && settings.turnCost >= 0 &&
         settings.rotateCost > 0 && settings.forwardCost >= 200 && settings.backwardCost >= 100 &&
         std::fabs(query.start_world.x) <= 1e4 && std::fabs(query.start_world.y) <= 1e4 &&
         std::fabs(query.goal_world.x) <= 1e4 && std::fabs(query.goal_world.y) <= 1e4;
}

// Clearance, trig tables, hash slots, heuristic grid and the root node.
// kCollision when the start is not clear, kNoSolution when the grid cuts
// it off from the goal.
Status Search::start(std::int32_t* hStart) {
  clearance = query.robotRadius - kClearanceSlack_m + settings.clearanceMargin;
  const Vec2 s0 = query.start_world.position();
  if (!segmentClear(obstacles, s0, s0, clearance)) return Status::kCollision;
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
  for (std::size_t ai = 0; ai < kNavActionCount; ++ai) {
    const NavAction a = navAction(ai);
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
    if (a.kind != NavActionKind::kRotate && !segmentClear(obstacles, Vec2{nx, ny}, Vec2{x, y}, clearance)) continue;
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

void planNavigation(const NavObstacles& obstacles, const NavQuery& query, const NavSettings& settings,
                    NavWorkspaceBase* workspace, NavResult* result) {
  if (result == nullptr) return;
  result->status = Status::kInternal;
  result->expansions = 0;
  result->nodes = 0;
  result->cost = 0;
  result->path.poses_world.clear();
  result->path.actions.clear();
  if (workspace == nullptr || !inputValid(query, settings)) {
    result->status = Status::kInvalidArgument;
    return;
  }
  NavWorkspaceBase& ws = *workspace;
  if (ws.nodeCapacity() == 0 || ws.slotCapacity() < 2 || (ws.slotCapacity() & (ws.slotCapacity() - 1)) != 0) {
    result->status = Status::kInvalidArgument;  // NavWorkspaceN rules these out at compile time
    return;
  }
  Search search{obstacles, query, settings, ws, ws.nodes(), ws.slots(), ws.slotCapacity(),
                log2Of(ws.slotCapacity()), 0.0, 0, false, Vec2{}, 0.0, 0, 0};
  std::int32_t hStart = 0;
  const Status started = search.start(&hStart);
  if (started != Status::kOk) {
    result->status = started;
    return;
  }
  std::size_t expansions = 0;
  std::size_t openPeak = 0;
  std::int32_t goalNode = -1;
  const Status found = search.run(&expansions, &openPeak, &goalNode);
  result->expansions = expansions;
  result->nodes = search.nodeCount;
  result->openPeak = openPeak;
  result->status = found == Status::kOk ? search.reconstruct(goalNode, result) : found;
}

}  // namespace namo::locomotion
