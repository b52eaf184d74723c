// Best-first searches on the occupancy grid: an indexed binary heap over
// integer state ids, and A* through free cells (navigation paths and the
// connectivity tests of MANIP-SEARCH). Costs are integers: a straight step
// costs kStraightCost, a diagonal one kDiagonalCost (99 / 70 ~ sqrt 2), so
// every target expands states in the same order. Ties: lower f, then higher
// g (dive towards the goal), then lower state id.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/status.hpp"
#include "core/search/grid.hpp"

namespace namo::search {

inline constexpr std::int32_t kStraightCost = 70;
inline constexpr std::int32_t kDiagonalCost = 99;
inline constexpr std::int32_t kInfiniteCost = 0x3fffffff;

// Octile distance between two cells in cost units (admissible, consistent).
[[nodiscard]] std::int32_t octileCost(const GridSpec& spec, std::int32_t a, std::int32_t b);

// Per-state arrays of a search, owned by the caller's workspace. States are
// 0 .. stateCount-1 (a cell, or a cell and a stage for layered searches).
struct SearchArrays {
  std::int32_t* g = nullptr;       // cost from the start
  std::int32_t* f = nullptr;       // g + heuristic, the heap key
  std::int32_t* parent = nullptr;  // predecessor state, -1 at the start
  std::int32_t* heap = nullptr;    // heap of state ids
  std::int32_t* pos = nullptr;     // position in heap, -1 not queued, -2 closed
  std::size_t capacity = 0;        // states every array holds
};

// Indexed min-heap on (f, -g, id) of the states in SearchArrays.
class StateHeap {
 public:
  explicit StateHeap(SearchArrays& a) : m_a(a) {}
  [[nodiscard]] bool empty() const { return m_size == 0; }
  // Inserts the state or moves it up after its f decreased.
  void pushOrDecrease(std::int32_t state);
  [[nodiscard]] std::int32_t pop();

 private:
  [[nodiscard]] bool before(std::int32_t a, std::int32_t b) const {
    if (m_a.f[a] != m_a.f[b]) return m_a.f[a] < m_a.f[b];
    if (m_a.g[a] != m_a.g[b]) return m_a.g[a] > m_a.g[b];
    return a < b;
  }
  void up(std::size_t i);
  void down(std::size_t i);
  SearchArrays& m_a;
  std::size_t m_size = 0;
};

// Shared work budget of one planning call: every expanded search state and
// evaluated manipulation counts as one.
struct Budget {
  std::int64_t used = 0;
  std::int64_t limit = 0;
  [[nodiscard]] bool spend(std::int64_t n = 1) {
    used += n;
    return used <= limit;
  }
};

// An extra convex obstacle for one query (a moved object's new place):
// cells whose centre is within inflate [m] of poly count as blocked.
struct ExtraObstacle {
  ConvexRef poly;
  double inflate = 0.0;
  CellRange range;  // cells it may cover (precomputed with cellRange)
  [[nodiscard]] bool covers(const GridSpec& spec, std::int32_t cell) const;
};

struct FreePathQuery {
  std::int32_t start = -1;
  std::int32_t goal = -1;
  CellMask ignore = 0;                   // mask bits treated as free
  const ExtraObstacle* extra = nullptr;  // optional
  // Optional goal region: with labels set, any free cell whose label is
  // goalLabel also ends the search (connectivity to a whole component; the
  // heuristic still aims at goal, so the search stays complete).
  const std::uint16_t* labels = nullptr;
  std::uint16_t goalLabel = 0;
  // findFreePath stops after this many expansions (0: no limit) and reports
  // truncated: a cheap first try before a full connectivity flood.
  std::int32_t expansionLimit = 0;
};

struct FreePathResult {
  bool found = false;
  std::int32_t cost = 0;        // cost units
  std::size_t pathLength = 0;   // cells written to path (start .. goal)
  std::int32_t reached = -1;    // the goal cell, or the goal-region cell reached
  bool truncated = false;       // expansionLimit reached before an answer
};

// A* from start to goal through free cells. path (capacity pathCapacity)
// may be null for a pure connectivity test. kBudgetExhausted when the budget
// runs out, kCapacityExceeded when the path does not fit or the arrays are
// smaller than the grid, kInvalidArgument for cells outside the grid.
[[nodiscard]] common::Status findFreePath(const OccupancyGridBase& grid, const FreePathQuery& query,
                                          SearchArrays& arrays, Budget& budget, std::int32_t* path,
                                          std::size_t pathCapacity, FreePathResult* result);

}  // namespace namo::search

namespace namo::search {

// Connectivity only: are query.start and query.goal (or the goal region,
// see FreePathQuery) joined by free cells? Bidirectional breadth-first
// flood, one cell from each side in turn: it stops when the sides meet or
// either runs dry, so refuting costs the smaller side, not the whole grid.
// marks and queue hold cellCount() entries (scratch). Budget as findFreePath.
[[nodiscard]] common::Status cellsConnected(const OccupancyGridBase& grid, const FreePathQuery& query,
                                            std::uint8_t* marks, std::int32_t* queue, Budget& budget,
                                            bool* connected);

}  // namespace namo::search
