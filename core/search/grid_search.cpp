#include "core/search/grid_search.hpp"

namespace namo::search {

using common::Status;

std::int32_t octileCost(const GridSpec& spec, std::int32_t a, std::int32_t b) {
  std::int32_t dx = a % spec.width - b % spec.width;
  std::int32_t dy = a / spec.width - b / spec.width;
  if (dx < 0) dx = -dx;
  if (dy < 0) dy = -dy;
  const std::int32_t lo = dx < dy ? dx : dy;
  const std::int32_t hi = dx < dy ? dy : dx;
  return kDiagonalCost * lo + kStraightCost * (hi - lo);
}

void StateHeap::up(std::size_t i) {
  const std::int32_t s = m_a.heap[i];
  while (i > 0) {
    const std::size_t p = (i - 1) / 2;
    if (!before(s, m_a.heap[p])) break;
    m_a.heap[i] = m_a.heap[p];
    m_a.pos[m_a.heap[i]] = static_cast<std::int32_t>(i);
    i = p;
  }
  m_a.heap[i] = s;
  m_a.pos[s] = static_cast<std::int32_t>(i);
}

void StateHeap::down(std::size_t i) {
  const std::int32_t s = m_a.heap[i];
  for (;;) {
    const std::size_t l = 2 * i + 1;
    if (l >= m_size) break;
    std::size_t c = l;
    if (l + 1 < m_size && before(m_a.heap[l + 1], m_a.heap[l])) c = l + 1;
    if (!before(m_a.heap[c], s)) break;
    m_a.heap[i] = m_a.heap[c];
    m_a.pos[m_a.heap[i]] = static_cast<std::int32_t>(i);
    i = c;
  }
  m_a.heap[i] = s;
  m_a.pos[s] = static_cast<std::int32_t>(i);
}

void StateHeap::pushOrDecrease(std::int32_t state) {
  const std::int32_t p = m_a.pos[state];
  if (p >= 0) {
    up(static_cast<std::size_t>(p));
    return;
  }
  m_a.heap[m_size] = state;
  m_a.pos[state] = static_cast<std::int32_t>(m_size);
  ++m_size;
  up(m_size - 1);
}

std::int32_t StateHeap::pop() {
  const std::int32_t top = m_a.heap[0];
  --m_size;
  if (m_size > 0) {
    m_a.heap[0] = m_a.heap[m_size];
    m_a.pos[m_a.heap[0]] = 0;
    down(0);
  }
  m_a.pos[top] = -2;
  return top;
}

bool ExtraObstacle::covers(const GridSpec& spec, std::int32_t cell) const {
  const std::int32_t ix = cell % spec.width;
  const std::int32_t iy = cell / spec.width;
  if (ix < range.i0 || ix > range.i1 || iy < range.j0 || iy > range.j1) return false;
  return distanceToConvex(poly, spec.centre(cell)) <= inflate;
}

Status findFreePath(const OccupancyGridBase& grid, const FreePathQuery& q, SearchArrays& a,
                    Budget& budget, std::int32_t* path, std::size_t pathCapacity,
                    FreePathResult* result) {
  *result = FreePathResult{};
  const GridSpec& s = grid.spec();
  const std::int32_t n = s.cellCount();
  if (a.capacity < static_cast<std::size_t>(n)) return Status::kCapacityExceeded;
  if (q.start < 0 || q.start >= n || q.goal < 0 || q.goal >= n) return Status::kInvalidArgument;
  auto blocked = [&](std::int32_t c) {
    return !grid.isFree(c, q.ignore) || (q.extra != nullptr && q.extra->covers(s, c));
  };
  const bool region = q.labels != nullptr && q.goalLabel != 0;
  if (blocked(q.start) || (!region && blocked(q.goal))) return Status::kOk;
  for (std::int32_t i = 0; i < n; ++i) {
    a.g[i] = kInfiniteCost;
    a.pos[i] = -1;
  }
  StateHeap heap(a);
  a.g[q.start] = 0;
  a.f[q.start] = octileCost(s, q.start, q.goal);
  a.parent[q.start] = -1;
  heap.pushOrDecrease(q.start);
  const std::int32_t w = s.width;
  const std::int32_t h = s.height;
  std::int32_t expanded = 0;
  while (!heap.empty()) {
    if (q.expansionLimit > 0 && expanded++ >= q.expansionLimit) {
      result->truncated = true;
      return Status::kOk;
    }
    const std::int32_t c = heap.pop();
    if (!budget.spend()) return Status::kBudgetExhausted;
    if (c == q.goal || (region && q.labels[c] == q.goalLabel)) {
      result->found = true;
      result->reached = c;
      result->cost = a.g[c];
      if (path != nullptr) {
        std::size_t len = 0;
        for (std::int32_t t = c; t >= 0; t = a.parent[t]) ++len;
        if (len > pathCapacity) return Status::kCapacityExceeded;
        std::size_t k = len;
        for (std::int32_t t = c; t >= 0; t = a.parent[t]) path[--k] = t;
        result->pathLength = len;
      }
      return Status::kOk;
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
        if (a.pos[nb] == -2) continue;
        const std::int32_t ng = a.g[c] + ((dx != 0 && dy != 0) ? kDiagonalCost : kStraightCost);
        if (ng >= a.g[nb]) continue;
        if (blocked(nb)) continue;
        a.g[nb] = ng;
        a.f[nb] = ng + octileCost(s, nb, q.goal);
        a.parent[nb] = c;
        heap.pushOrDecrease(nb);
      }
    }
  }
  return Status::kOk;
}

}  // namespace namo::search

namespace namo::search {

Status cellsConnected(const OccupancyGridBase& grid, const FreePathQuery& q, std::uint8_t* marks,
                      std::int32_t* queue, Budget& budget, bool* connected) {
  *connected = false;
  const GridSpec& s = grid.spec();
  const std::int32_t n = s.cellCount();
  if (q.start < 0 || q.start >= n || q.goal < 0 || q.goal >= n) return Status::kInvalidArgument;
  auto blocked = [&](std::int32_t c) {
    return !grid.isFree(c, q.ignore) || (q.extra != nullptr && q.extra->covers(s, c));
  };
  const bool region = q.labels != nullptr && q.goalLabel != 0;
  auto inGoal = [&](std::int32_t c) { return c == q.goal || (region && q.labels[c] == q.goalLabel); };
  if (blocked(q.start)) return Status::kOk;
  std::int32_t seedB = q.goal;
  if (blocked(seedB)) {
    if (!region) return Status::kOk;
    // The region's named cell is covered: seed from its lowest free cell.
    seedB = -1;
    for (std::int32_t c = 0; c < n; ++c) {
      if (q.labels[c] == q.goalLabel && !blocked(c)) {
        seedB = c;
        break;
      }
    }
    if (seedB < 0) return Status::kOk;
  }
  if (inGoal(q.start) || q.start == seedB) {
    *connected = true;
    return Status::kOk;
  }
  for (std::int32_t i = 0; i < n; ++i) marks[i] = 0;
  // Side 1 grows queue[0..) from the start, side 2 queue[..n) from the goal.
  std::int32_t headA = 0;
  std::int32_t tailA = 0;
  std::int32_t headB = n - 1;
  std::int32_t tailB = n - 1;
  queue[tailA++] = q.start;
  marks[q.start] = 1;
  queue[tailB--] = seedB;
  marks[seedB] = 2;
  const std::int32_t w = s.width;
  const std::int32_t h = s.height;
  while (headA < tailA && headB > tailB) {
    for (int side = 1; side <= 2; ++side) {
      std::int32_t c;
      if (side == 1) {
        c = queue[headA++];
      } else {
        c = queue[headB--];
      }
      if (!budget.spend()) return Status::kBudgetExhausted;
      const std::int32_t cx = c % w;
      const std::int32_t cy = c / w;
      for (std::int32_t dy = -1; dy <= 1; ++dy) {
        const std::int32_t y = cy + dy;
        if (y < 0 || y >= h) continue;
        for (std::int32_t dx = -1; dx <= 1; ++dx) {
          const std::int32_t x = cx + dx;
          if ((dx == 0 && dy == 0) || x < 0 || x >= w) continue;
          const std::int32_t nb = y * w + x;
          const std::uint8_t m = marks[nb];
          if (m == side || m == 3) continue;
          if (m != 0) {  // the other side's cell: they meet
            *connected = true;
            return Status::kOk;
          }
          if (blocked(nb)) {
            marks[nb] = 3;  // never test it again
            continue;
          }
          if (side == 1 && inGoal(nb)) {
            *connected = true;
            return Status::kOk;
          }
          marks[nb] = static_cast<std::uint8_t>(side);
          if (side == 1) {
            queue[tailA++] = nb;
          } else {
            queue[tailB--] = nb;
          }
        }
      }
      if (side == 1 && headA >= tailA) return Status::kOk;
      if (side == 2 && headB <= tailB) return Status::kOk;
    }
  }
  return Status::kOk;
}

}  // namespace namo::search
