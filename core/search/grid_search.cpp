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

namespace {

constexpr Move move(const common::KingMove& m) { return {m.dx, m.dy, m.diagonal ? kDiagonalCost : kStraightCost}; }

}  // namespace

const Move* kingMoves() {
  static constexpr Move kMoves[8] = {move(common::kKingMoves[0]), move(common::kKingMoves[1]),
                                     move(common::kKingMoves[2]), move(common::kKingMoves[3]),
                                     move(common::kKingMoves[4]), move(common::kKingMoves[5]),
                                     move(common::kKingMoves[6]), move(common::kKingMoves[7])};
  return kMoves;
}

void SearchMemory::reset() {
  epoch = 0;
  if (stamps == nullptr) return;
  for (std::size_t i = 0; i < stateCapacity; ++i) stamps[i] = 0;
}

Status SearchMemory::begin(std::size_t states) {
  if (states > stateCapacity || words == nullptr || heap == nullptr || heapCapacity == 0) {
    return Status::kCapacityExceeded;
  }
  if (stamps == nullptr) {
    for (std::size_t i = 0; i < states; ++i) words[i] = kUnvisited;
    return Status::kOk;
  }
  ++epoch;
  if (epoch == 0) {  // wrapped: old stamps could alias the new epoch
    for (std::size_t i = 0; i < stateCapacity; ++i) stamps[i] = 0;
    epoch = 1;
  }
  return Status::kOk;
}

namespace {

// (f, g, state) order: lower f, then higher g, then lower state.
bool before(const OpenList::Entry& a, const OpenList::Entry& b) {
  if (a.f != b.f) return a.f < b.f;
  if (a.g != b.g) return a.g > b.g;
  return a.state < b.state;
}

}  // namespace

void OpenList::up(std::size_t i) {
  const Entry e = at(i);
  while (i > 0) {
    const std::size_t p = (i - 1) / 2;
    const Entry pe = at(p);
    if (!before(e, pe)) break;
    put(i, pe);
    i = p;
  }
  put(i, e);
}

void OpenList::down(std::size_t i) {
  const Entry e = at(i);
  for (;;) {
    const std::size_t l = 2 * i + 1;
    if (l >= m_size) break;
    std::size_t c = l;
    if (l + 1 < m_size && before(at(l + 1), at(l))) c = l + 1;
    const Entry ce = at(c);
    if (!before(ce, e)) break;
    put(i, ce);
    i = c;
  }
  put(i, e);
}

void OpenList::compact() {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < m_size; ++i) {
    const Entry e = at(i);
    if (live(e)) put(kept++, e);
  }
  m_size = kept;
  for (std::size_t i = m_size / 2; i-- > 0;) down(i);
}

Status OpenList::push(const Entry& e) {
  if (m_size == m_m.heapCapacity) {
    compact();
    if (m_size == m_m.heapCapacity) return Status::kCapacityExceeded;
  }
  put(m_size++, e);
  up(m_size - 1);
  return Status::kOk;
}

bool OpenList::popLive(Entry* e) {
  while (m_size > 0) {
    *e = at(0);
    --m_size;
    if (m_size > 0) {
      put(0, at(m_size));
      down(0);
    }
    if (live(*e)) return true;
  }
  return false;
}

namespace {

// Writes the path start .. last into the heap storage (the search is over),
// following the move codes back from last.
Status writePath(const OccupancyGridBase& grid, SearchMemory& m, std::int32_t last, FreePathResult& r) {
  const std::int32_t w = grid.spec().width;
  const Move* moves = kingMoves();
  std::size_t len = 1;
  for (std::int32_t c = last; SearchMemory::moveOf(m.word(c)) != 0; ++len) {
    const Move& mv = moves[SearchMemory::moveOf(m.word(c)) - 1];
    c -= mv.dy * w + mv.dx;
  }
  if (len > m.scratchSlots()) return Status::kCapacityExceeded;
  std::int32_t* out = m.heap;
  std::size_t k = len;
  for (std::int32_t c = last;; ) {
    out[--k] = c;
    const std::uint32_t code = SearchMemory::moveOf(m.word(c));
    if (code == 0) break;
    const Move& mv = moves[code - 1];
    c -= mv.dy * w + mv.dx;
  }
  r.path = out;
  r.pathLength = len;
  return Status::kOk;
}

}  // namespace

Status findFreePath(const FreePathQuery& q, const OccupancyGridBase& grid, SearchMemory& m, Budget& budget,
                    bool wantPath, FreePathResult& result) {
  result = FreePathResult{};
  const GridSpec& s = grid.spec();
  const std::int32_t n = s.cellCount();
  if (q.start < 0 || q.start >= n || q.goal < 0 || q.goal >= n) return Status::kInvalidArgument;
  NAMO_TRY(m.begin(static_cast<std::size_t>(n)));
  const bool region = q.labels != nullptr && q.goalLabel != 0;
  if (!grid.isFree(q.start) || (!region && !grid.isFree(q.goal))) return Status::kNoSolution;
  OpenList open(m);
  // The estimate: octile, or the potential difference when it says more.
  auto estimate = [&](std::int32_t c) {
    const std::int32_t o = octileCost(s, c, q.goal);
    if (q.potential == nullptr || q.potential[c] < 0 || q.potential[q.goal] < 0) return o;
    const std::int32_t p = q.potential[c] - q.potential[q.goal];
    return p > o ? p : o;
  };
  m.setWord(q.start, SearchMemory::pack(0, 0));
  NAMO_TRY(open.push({estimate(q.start), 0, q.start}));
  const Move* moves = kingMoves();
  std::int32_t expanded = 0;
  OpenList::Entry top;
  while (open.popLive(&top)) {
    if (q.expansionLimit > 0 && expanded++ >= q.expansionLimit) {
      result.truncated = true;
      return Status::kNoSolution;
    }
    const std::int32_t c = top.state;
    if (!budget.spend()) return Status::kBudgetExhausted;
    if (c == q.goal || (region && q.labels[c] == q.goalLabel)) {
      result.reached = c;
      result.cost = top.g;
      return wantPath ? writePath(grid, m, c, result) : Status::kOk;
    }
    m.setWord(c, m.word(c) | SearchMemory::kClosedBit);
    Status pushed = Status::kOk;
    (void)forEachNeighbour(s, c, [&](std::int32_t k, std::int32_t nb) {
      const std::uint32_t wn = m.word(nb);
      const std::int32_t ng = top.g + moves[k].cost;
      if (SearchMemory::closed(wn) || ng >= SearchMemory::costOf(wn) || !grid.isFree(nb)) return true;
      m.setWord(nb, SearchMemory::pack(ng, static_cast<std::uint32_t>(k + 1)));
      pushed = open.push({ng + estimate(nb), ng, nb});
      return pushed == Status::kOk;
    });
    NAMO_TRY(pushed);
  }
  return Status::kNoSolution;
}

}  // namespace namo::search

namespace namo::search {

namespace {

// A flood's state per cell, kept in the memory's words: 0 unseen, 1 / 2
// reached from the start / goal side, 3 blocked (never tested again).
std::uint32_t markOf(const SearchMemory& m, std::int32_t c) {
  const std::uint32_t w = m.word(c);
  return w == SearchMemory::kUnvisited ? 0U : w;
}

// The cell the goal side starts from: the goal, or (when a region is given
// and the goal cell is covered) the region's lowest free cell; -1 none.
std::int32_t goalSeed(const FreePathQuery& q, const OccupancyGridBase& grid) {
  if (grid.isFree(q.goal)) return q.goal;
  if (q.labels == nullptr || q.goalLabel == 0) return -1;
  const std::int32_t n = grid.spec().cellCount();
  for (std::int32_t c = 0; c < n; ++c) {
    if (q.labels[c] == q.goalLabel && grid.isFree(c)) return c;
  }
  return -1;
}

struct Flood {
  const FreePathQuery& q;
  const OccupancyGridBase& grid;
  SearchMemory& m;
  std::int32_t* queue;  // side 1 grows queue[0..), side 2 queue[..n)
  std::int32_t head[3] = {0, 0, 0};
  std::int32_t tail[3] = {0, 0, 0};

  [[nodiscard]] bool inGoal(std::int32_t c) const {
    return c == q.goal || (q.labels != nullptr && q.goalLabel != 0 && q.labels[c] == q.goalLabel);
  }
  void seed(std::int32_t side, std::int32_t c) {
    m.setWord(c, static_cast<std::uint32_t>(side));
    if (side == 1) {
      queue[tail[1]++] = c;
    } else {
      queue[tail[2]--] = c;
    }
  }
  // Expands one cell of `side`: kOk when the sides meet, kNoSolution
  // otherwise (the caller tests whether the side ran dry).
  Status expand(std::int32_t side) {
    const std::int32_t c = side == 1 ? queue[head[1]++] : queue[head[2]--];
    const bool apart = forEachNeighbour(grid.spec(), c, [&](std::int32_t, std::int32_t nb) {
      const std::uint32_t mark = markOf(m, nb);
      if (mark == static_cast<std::uint32_t>(side) || mark == 3) return true;
      if (mark != 0) return false;  // the other side's cell: they meet
      if (!grid.isFree(nb)) {
        m.setWord(nb, 3);
        return true;
      }
      if (side == 1 && inGoal(nb)) return false;
      seed(side, nb);
      return true;
    });
    return apart ? Status::kNoSolution : Status::kOk;
  }
  [[nodiscard]] bool dry(std::int32_t side) const {
    return side == 1 ? head[1] >= tail[1] : head[2] <= tail[2];
  }
};

}  // namespace

Status cellsConnected(const FreePathQuery& q, const OccupancyGridBase& grid, SearchMemory& m, Budget& budget) {
  const std::int32_t n = grid.spec().cellCount();
  if (q.start < 0 || q.start >= n || q.goal < 0 || q.goal >= n) return Status::kInvalidArgument;
  NAMO_TRY(m.begin(2 * static_cast<std::size_t>(n)));
  if (!grid.isFree(q.start)) return Status::kNoSolution;
  const std::int32_t seedB = goalSeed(q, grid);
  if (seedB < 0) return Status::kNoSolution;
  // Marks in the first n words, the queue in the next n.
  Flood f{q, grid, m, reinterpret_cast<std::int32_t*>(m.words + n)};
  if (f.inGoal(q.start) || q.start == seedB) return Status::kOk;
  f.head[2] = f.tail[2] = n - 1;
  f.seed(1, q.start);
  f.seed(2, seedB);
  while (!f.dry(1) && !f.dry(2)) {
    for (std::int32_t side = 1; side <= 2; ++side) {
      if (!budget.spend()) return Status::kBudgetExhausted;
      if (f.expand(side) == Status::kOk) return Status::kOk;
      if (f.dry(side)) return Status::kNoSolution;
    }
  }
  return Status::kNoSolution;
}

Status staticDistanceField(std::int32_t goal, const OccupancyGridBase& grid, SearchMemory& m, Budget& budget,
                           std::int32_t* field) {
  const GridSpec& s = grid.spec();
  const std::int32_t n = s.cellCount();
  if (goal < 0 || goal >= n) return Status::kInvalidArgument;
  for (std::int32_t c = 0; c < n; ++c) field[c] = kFieldCut;
  if (grid.isStatic(goal)) return Status::kOk;
  NAMO_TRY(m.begin(static_cast<std::size_t>(n)));
  OpenList open(m);
  m.setWord(goal, SearchMemory::pack(0, 0));
  NAMO_TRY(open.push({0, 0, goal}));
  const Move* moves = kingMoves();
  OpenList::Entry top;
  while (open.popLive(&top)) {
    if (!budget.spend()) return Status::kBudgetExhausted;
    const std::int32_t c = top.state;
    field[c] = top.g;
    m.setWord(c, m.word(c) | SearchMemory::kClosedBit);
    Status pushed = Status::kOk;
    (void)forEachNeighbour(s, c, [&](std::int32_t k, std::int32_t nb) {
      const std::uint32_t wn = m.word(nb);
      const std::int32_t ng = top.g + moves[k].cost;
      if (SearchMemory::closed(wn) || ng >= SearchMemory::costOf(wn) || grid.isStatic(nb)) return true;
      m.setWord(nb, SearchMemory::pack(ng, 0));
      pushed = open.push({ng, ng, nb});
      return pushed == Status::kOk;
    });
    NAMO_TRY(pushed);
  }
  return Status::kOk;
}

}  // namespace namo::search

namespace namo::search {

namespace {

// Whether stepping from a cell with word `from` into one with word `to`
// enters a movable region (the heuristic planner's count, at most 1).
bool entersRegion(CellWord from, CellWord to) {
  const CellWord kTo = to & kCoverMask;
  const CellWord kFrom = from & kCoverMask;
  return kTo > kFrom || (kTo == kFrom && kTo != 0 && (to & kTagMask) != (from & kTagMask));
}

}  // namespace

Status crossingField(std::int32_t goal, const OccupancyGridBase& grid, SearchMemory& m, Budget& budget,
                     std::uint8_t* out) {
  const GridSpec& s = grid.spec();
  const std::int32_t n = s.cellCount();
  if (goal < 0 || goal >= n) return Status::kInvalidArgument;
  const std::size_t ring = 2 * static_cast<std::size_t>(n);
  NAMO_TRY(m.begin(ring));  // the ring overwrites the words: no search is valid after this
  for (std::int32_t c = 0; c < n; ++c) out[c] = kCrossingsCut;
  if (grid.isStatic(goal)) return Status::kOk;
  std::uint32_t* q = m.words;
  std::size_t head = 0;  // ring [head, head + size)
  std::size_t size = 0;
  out[goal] = 0;
  q[size++] = static_cast<std::uint32_t>(goal);
  while (size > 0) {
    const auto b = static_cast<std::int32_t>(q[head]);
    head = head + 1 == ring ? 0 : head + 1;
    --size;
    if (!budget.spend()) return Status::kBudgetExhausted;
    const CellWord wb = grid.word(b);
    const bool fits = forEachNeighbour(s, b, [&](std::int32_t, std::int32_t a) {
      const CellWord wa = grid.word(a);
      if ((wa & kStaticCell) != 0) return true;
      const bool enters = entersRegion(wa, wb);  // a path goes from a into b
      int d = out[b] + (enters ? 1 : 0);
      if (d > 254) d = 254;
      if (d >= out[a]) return true;
      out[a] = static_cast<std::uint8_t>(d);
      if (size == ring) return false;
      if (enters) {
        const std::size_t back = head + size;
        q[back >= ring ? back - ring : back] = static_cast<std::uint32_t>(a);
      } else {
        head = head == 0 ? ring - 1 : head - 1;
        q[head] = static_cast<std::uint32_t>(a);
      }
      ++size;
      return true;
    });
    if (!fits) return Status::kCapacityExceeded;
  }
  return Status::kOk;
}

}  // namespace namo::search
