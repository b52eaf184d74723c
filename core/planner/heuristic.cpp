#include "core/planner/heuristic.hpp"

#include "core/search/components.hpp"

namespace namo::planner {

using common::Status;
using search::CellMask;

namespace {

int lowestBit(CellMask m) {
  for (int i = 0; i < 63; ++i) {
    if ((m >> i) & 1U) return i;
  }
  return -1;
}

int popCount(CellMask m) {
  int n = 0;
  while (m != 0) {
    m &= m - 1;
    ++n;
  }
  return n;
}

bool avoided(const AvoidList& avoid, std::int32_t object, std::int32_t component) {
  for (const AvoidEntry& e : avoid) {
    if (e.object == object && e.component == component) return true;
  }
  return false;
}

}  // namespace

Status findFirstObstacle(PlannerContext& ctx, std::int32_t startCell, std::int32_t goalCell,
                         std::uint16_t accLabel, const AvoidList& avoid, HeuristicResult* result) {
  result->found = false;
  result->direct = false;
  result->object = -1;
  result->component = kGoalComponent;
  result->entryCell = -1;
  result->exitCell = -1;
  result->crossing.clear();
  const search::OccupancyGridBase& grid = *ctx.grid;
  const search::GridSpec& s = grid.spec();
  const std::int32_t n = s.cellCount();
  search::SearchArrays& a = ctx.buffers.states;
  if (a.capacity < 2 * static_cast<std::size_t>(n)) return Status::kCapacityExceeded;
  if (startCell < 0 || startCell >= n || goalCell < 0 || goalCell >= n) return Status::kInvalidArgument;
  const CellMask hard = ctx.staticMask;
  if ((grid.mask(startCell) & hard) != 0 || (grid.mask(goalCell) & hard) != 0) return Status::kOk;
  const std::uint16_t* labels = ctx.buffers.labels;
  std::uint8_t* first = ctx.buffers.firstObject;
  const double weightCells = ctx.settings->obstacleWeight / s.resolution;
  const std::int32_t weight =
      weightCells > 1e6 ? 1000000 * search::kStraightCost
                        : static_cast<std::int32_t>(weightCells * search::kStraightCost + 0.5);

  for (std::int32_t i = 0; i < 2 * n; ++i) {
    a.g[i] = search::kInfiniteCost;
    a.pos[i] = -1;
  }
  search::StateHeap heap(a);
  const std::int32_t s0 = 2 * startCell;
  a.g[s0] = 0;
  a.f[s0] = search::octileCost(s, startCell, goalCell);
  a.parent[s0] = -1;
  first[startCell] = 0xff;
  heap.pushOrDecrease(s0);
  const std::int32_t w = s.width;
  const std::int32_t h = s.height;

  auto relax = [&](std::int32_t from, std::int32_t to, std::int32_t cost) {
    const std::int32_t ng = a.g[from] + cost;
    if (ng >= a.g[to] || a.pos[to] == -2) return false;
    a.g[to] = ng;
    a.f[to] = ng + search::octileCost(s, to / 2, goalCell);
    a.parent[to] = from;
    heap.pushOrDecrease(to);
    return true;
  };

  while (!heap.empty()) {
    const std::int32_t st = heap.pop();
    if (!ctx.budget.spend()) return Status::kBudgetExhausted;
    const std::int32_t c = st / 2;
    const std::int32_t stage = st % 2;
    const CellMask mc = grid.mask(c);
    if (c == goalCell) {
      if (stage == 1) {
        // Walk back to the last stage-0 state: the crossing ends there.
        std::int32_t child = st;
        std::int32_t t = a.parent[st];
        while (t >= 0 && t % 2 == 1) {
          child = t;
          t = a.parent[t];
        }
        if (t < 0) return Status::kInternal;
        result->found = true;
        result->cost = a.g[st];
        result->entryCell = child / 2;
        result->component = labels[child / 2];
        result->object = first[t / 2];
        for (std::int32_t u = t; u >= 0 && grid.mask(u / 2) != 0; u = a.parent[u]) {
          if (result->crossing.pushBack(u / 2) != Status::kOk) break;
          result->exitCell = a.parent[u] >= 0 ? a.parent[u] / 2 : -1;
        }
        return Status::kOk;
      }
      if (mc == 0) {
        result->found = true;
        result->direct = true;
        result->cost = a.g[st];
        return Status::kOk;
      }
      if (!avoided(avoid, first[c], kGoalComponent)) {
        result->found = true;
        result->cost = a.g[st];
        result->entryCell = c;
        result->component = kGoalComponent;
        result->object = first[c];
        for (std::int32_t u = st; u >= 0 && grid.mask(u / 2) != 0; u = a.parent[u]) {
          if (result->crossing.pushBack(u / 2) != Status::kOk) break;
          result->exitCell = a.parent[u] >= 0 ? a.parent[u] / 2 : -1;
        }
        return Status::kOk;
      }
    }
    const std::int32_t cx = c % w;
    const std::int32_t cy = c / w;
    for (std::int32_t dy = -1; dy <= 1; ++dy) {
      const std::int32_t y = cy + dy;
      if (y < 0 || y >= h) continue;
      for (std::int32_t dx = -1; dx <= 1; ++dx) {
        const std::int32_t x = cx + dx;
        if ((dx == 0 && dy == 0) || x < 0 || x >= w) continue;
        const std::int32_t nb = y * w + x;
        const CellMask mn = grid.mask(nb);
        if ((mn & hard) != 0) continue;
        const std::int32_t step = (dx != 0 && dy != 0) ? search::kDiagonalCost : search::kStraightCost;
        const std::int32_t cost = step + weight * popCount(mn & ~mc);
        if (stage == 1) {
          relax(st, 2 * nb + 1, cost);
          continue;
        }
        if (mn == 0) {
          if (labels[nb] == accLabel) {
            if (relax(st, 2 * nb, cost)) first[nb] = 0xff;
          } else if (mc != 0 && !avoided(avoid, first[c], labels[nb])) {
            relax(st, 2 * nb + 1, cost);
          }
          continue;
        }
        const std::uint8_t label = mc == 0 ? static_cast<std::uint8_t>(lowestBit(mn)) : first[c];
        if (relax(st, 2 * nb, cost)) first[nb] = label;
      }
    }
  }
  return Status::kOk;
}

}  // namespace namo::planner
