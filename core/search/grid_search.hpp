// Best-first searches on the occupancy grid: A* through free cells
// (navigation paths and the connectivity tests of MANIP-SEARCH), a
// bidirectional flood for connectivity, and the static distance field that
// guides the heuristic planner. Costs are integers: a straight step costs
// kStraightCost, a diagonal one kDiagonalCost (99 / 70 ~ sqrt 2), so every
// target expands states in the same order. Ties: lower f, then higher g
// (dive towards the goal), then lower state id.
//
// Memory. A search state (a cell, or a cell and a stage for layered
// searches) is one 32-bit word in SearchMemory: its cost so far, the move
// that reached it and whether it is closed. Searches never clear the whole
// array: with stamps (host workspaces) a word is valid only when its stamp
// equals the current search's epoch, so a search costs what it explores;
// without stamps (small images) each search clears the words of its states.
// The open list is a heap of (f, g, state) entries that allows duplicates
// (an improved state is pushed again; the stale entry is skipped when it
// comes out), so the pop order is the same as an indexed heap's; when the
// heap fills, stale entries are dropped before it refuses with
// kCapacityExceeded. The heap's storage also holds the path of the last
// findFreePath; the breadth-first floods (components, connectivity,
// crossings) keep their queues in the words (two per cell).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/king_moves.hpp"
#include "core/common/status.hpp"
#include "core/search/grid.hpp"

namespace namo::search {

inline constexpr std::int32_t kStraightCost = 70;
inline constexpr std::int32_t kDiagonalCost = 99;
// Costs are kept in 26 bits: more than 65 million units (a path of ~900,000
// cells); a state that would cost more is not generated.
inline constexpr std::int32_t kInfiniteCost = (1 << 26) - 1;

// Octile distance between two cells in cost units (admissible, consistent).
[[nodiscard]] std::int32_t octileCost(const GridSpec& spec, std::int32_t a, std::int32_t b);

// The 8 king moves, in the fixed order every search expands them:
// (dx, dy) for dy = -1, 0, 1 and dx = -1, 0, 1 (the centre left out).
struct Move {
  std::int32_t dx = 0;
  std::int32_t dy = 0;
  std::int32_t cost = 0;
};
[[nodiscard]] const Move* kingMoves();  // 8 entries

// Calls visit(k, neighbour) for the king moves k from cell c that stay in
// the grid, in kingMoves() order (common::kKingMoves), while visit returns
// true; false when one stopped it.
template <class Visit>
bool forEachNeighbour(const GridSpec& s, std::int32_t c, Visit&& visit) {
  return common::forEachKingNeighbour(s.width, s.height, c, static_cast<Visit&&>(visit));
}

// Caller-owned scratch memory of the searches (see the file comment).
struct SearchMemory {
  std::uint32_t* words = nullptr;   // one per state
  std::uint16_t* stamps = nullptr;  // one per state, or nullptr
  std::size_t stateCapacity = 0;
  std::int32_t* heap = nullptr;     // 3 int32 per entry
  std::size_t heapCapacity = 0;     // entries
  std::uint16_t epoch = 0;

  // Forgets every earlier search (clears the stamps): for a copy of a
  // memory that other copies have used.
  void reset();
  // Starts a search over states [0, states): kCapacityExceeded when the
  // memory holds fewer.
  [[nodiscard]] common::Status begin(std::size_t states);
  [[nodiscard]] std::uint32_t word(std::int32_t s) const {
    return (stamps == nullptr || stamps[s] == epoch) ? words[s] : kUnvisited;
  }
  void setWord(std::int32_t s, std::uint32_t w) {
    words[s] = w;
    if (stamps != nullptr) stamps[s] = epoch;
  }
  // int32 slots of the heap's storage, for paths.
  [[nodiscard]] std::size_t scratchSlots() const { return 3 * heapCapacity; }

  // Word layout: bits 0..25 g, 26..30 the move code (0: none), 31 closed.
  static constexpr std::uint32_t kUnvisited = static_cast<std::uint32_t>(kInfiniteCost);
  static constexpr std::uint32_t kClosedBit = 1U << 31;
  static constexpr int kMoveShift = 26;
  [[nodiscard]] static std::int32_t costOf(std::uint32_t w) { return static_cast<std::int32_t>(w & 0x3FFFFFFU); }
  [[nodiscard]] static std::uint32_t moveOf(std::uint32_t w) { return (w >> kMoveShift) & 0x1FU; }
  [[nodiscard]] static bool closed(std::uint32_t w) { return (w & kClosedBit) != 0; }
  [[nodiscard]] static std::uint32_t pack(std::int32_t g, std::uint32_t move) {
    return static_cast<std::uint32_t>(g) | (move << kMoveShift);
  }
};

// Open list of a search over SearchMemory (see the file comment).
class OpenList {
 public:
  struct Entry {
    std::int32_t f = 0;
    std::int32_t g = 0;
    std::int32_t state = 0;
  };
  explicit OpenList(SearchMemory& m) : m_m(m) {}
  [[nodiscard]] bool empty() const { return m_size == 0; }
  [[nodiscard]] std::size_t size() const { return m_size; }
  [[nodiscard]] common::Status push(const Entry& e);
  // The next entry whose state is open with the entry's cost (stale ones
  // are dropped); false when none is left.
  [[nodiscard]] bool popLive(Entry* e);

 private:
  [[nodiscard]] Entry at(std::size_t i) const {
    return {m_m.heap[3 * i], m_m.heap[3 * i + 1], m_m.heap[3 * i + 2]};
  }
  void put(std::size_t i, const Entry& e) {
    m_m.heap[3 * i] = e.f;
    m_m.heap[3 * i + 1] = e.g;
    m_m.heap[3 * i + 2] = e.state;
  }
  [[nodiscard]] bool live(const Entry& e) const {
    const std::uint32_t w = m_m.word(e.state);
    return !SearchMemory::closed(w) && SearchMemory::costOf(w) == e.g;
  }
  void up(std::size_t i);
  void down(std::size_t i);
  void compact();
  SearchMemory& m_m;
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

struct FreePathQuery {
  std::int32_t start = -1;
  std::int32_t goal = -1;
  // Optional goal region: with labels set, any free cell whose label is
  // goalLabel also ends the search (connectivity to a whole component; the
  // heuristic still aims at goal, so the search stays complete).
  const std::uint16_t* labels = nullptr;
  std::uint16_t goalLabel = 0;
  // findFreePath stops after this many expansions (0: no limit) and reports
  // truncated: a cheap first try before a full connectivity flood.
  std::int32_t expansionLimit = 0;
  // Optional: a distance field (staticDistanceField, any target). Then
  // potential[c] - potential[goal] is a lower bound of the distance from c to
  // goal too (the triangle inequality), and findFreePath's estimate is the
  // larger of it and the octile distance: across a building it leads the
  // search along the corridors. Cells with a negative potential use octile.
  const std::int32_t* potential = nullptr;
};

struct FreePathResult {
  bool truncated = false;       // expansionLimit reached before an answer
  std::int32_t cost = 0;        // cost units
  std::int32_t reached = -1;    // the goal cell, or the goal-region cell reached
  // Cells start .. reached, in the memory's heap storage: valid until the
  // next search on the same memory (when wanted, else nullptr).
  const std::int32_t* path = nullptr;
  std::size_t pathLength = 0;
};

// A* from start to goal through free cells. kOk with a path; kNoSolution when
// none exists (or, with truncated set, none was found within the expansion
// limit); kBudgetExhausted when the budget runs out; kCapacityExceeded when
// the memory is smaller than the grid or the path does not fit;
// kInvalidArgument for cells outside the grid.
[[nodiscard]] common::Status findFreePath(const FreePathQuery& query, const OccupancyGridBase& grid,
                                          SearchMemory& memory, Budget& budget, bool wantPath,
                                          FreePathResult& result);

// Connectivity only: are query.start and query.goal (or the goal region)
// joined by free cells? Bidirectional breadth-first flood, one cell from each
// side in turn: it stops when the sides meet or either runs dry, so refuting
// costs the smaller side, not the whole grid. kOk when connected,
// kNoSolution when not; budget as findFreePath; the memory must hold two
// states a cell (marks, then the queue).
[[nodiscard]] common::Status cellsConnected(const FreePathQuery& query, const OccupancyGridBase& grid,
                                            SearchMemory& memory, Budget& budget);

// Distance field to `goal` through cells no static obstacle covers (the
// movable ones count as free), in cost units; kFieldCut where the statics
// cut the cell off from the goal. A lower bound of every path cost on the
// grid: the heuristic planner's estimate.
inline constexpr std::int32_t kFieldCut = -1;
[[nodiscard]] common::Status staticDistanceField(std::int32_t goal, const OccupancyGridBase& grid,
                                                 SearchMemory& memory, Budget& budget, std::int32_t* field);

// Fewest movable regions a path from each cell to `goal` must enter
// (entering several at one step counts once; static cells are walls),
// saturated at 254; kCrossingsCut where the statics cut the cell off. A
// 0-1 breadth-first search from the goal, its ring in the memory's words.
// A lower bound, with consistent steps, of what the heuristic planner pays
// for obstacles: its estimate adds it to the distance field.
inline constexpr std::uint8_t kCrossingsCut = 0xFF;
[[nodiscard]] common::Status crossingField(std::int32_t goal, const OccupancyGridBase& grid, SearchMemory& memory,
                                           Budget& budget, std::uint8_t* crossings);

}  // namespace namo::search
