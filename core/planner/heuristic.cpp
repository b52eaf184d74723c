#include "core/planner/heuristic.hpp"

namespace namo::planner {

using common::Status;
using search::CellWord;
using search::SearchMemory;

namespace {

constexpr std::uint16_t kNoObject = 0xFFFF;

// Movable regions entered by a step between cells with these words (see
// the file comment of heuristic.hpp).
std::int32_t regionsEntered(CellWord from, CellWord to) {
  const auto kTo = static_cast<std::int32_t>((to & search::kCoverMask) >> search::kCoverShift);
  const auto kFrom = static_cast<std::int32_t>((from & search::kCoverMask) >> search::kCoverShift);
  if (kTo > kFrom) return kTo - kFrom;
  if (kTo == kFrom && kTo > 0 && (to & search::kTagMask) != (from & search::kTagMask)) return 1;
  return 0;
}

struct Layered {
  const HeuristicQuery& q;
  PlannerContext& ctx;
  HeuristicResult& r;
  const search::OccupancyGridBase& grid;
  SearchMemory& m;
  search::OpenList open;
  std::int32_t weight = 0;  // cost units per region entered

  [[nodiscard]] std::int32_t estimate(std::int32_t cell) const {
    const std::int32_t length = ctx.buffers.goalDistance[cell];
    const std::uint8_t k = ctx.buffers.crossings[cell];
    if (length == search::kFieldCut || k == search::kCrossingsCut) return -1;
    const std::int64_t h = length + static_cast<std::int64_t>(weight) * k;
    return h < search::kInfiniteCost ? static_cast<std::int32_t>(h) : search::kInfiniteCost;
  }
  [[nodiscard]] bool avoided(std::int32_t object, std::int32_t component) const {
    for (const AvoidEntry& e : *q.avoid) {
      if (e.object != object) continue;
      const std::int32_t c = e.cell < 0 ? kGoalComponent : ctx.buffers.labels[e.cell];
      if (c == component) return true;
    }
    return false;
  }
  [[nodiscard]] std::uint16_t first(std::int32_t cell) const { return ctx.buffers.firstObject[cell]; }
  [[nodiscard]] static std::int32_t objectOf(std::uint16_t f) { return f == kNoObject ? -1 : f; }
  // The state that reached `state`, or -1 at the start.
  [[nodiscard]] std::int32_t parent(std::int32_t state) const {
    const std::uint32_t code = SearchMemory::moveOf(m.word(state));
    if (code == 0) return -1;
    const search::Move& mv = search::kingMoves()[(code - 1) % 8];
    const std::int32_t cell = state / 2 - (mv.dy * grid.spec().width + mv.dx);
    return 2 * cell + static_cast<std::int32_t>((code - 1) / 8);
  }
  Status relax(std::int32_t to, std::int32_t g, std::uint32_t code, bool* improved);
  Status expand(std::int32_t state, std::int32_t g);
  Status step(std::int32_t stage, std::int32_t c, CellWord wc, std::int32_t gStep, std::int32_t k, std::int32_t nb);
  void readCrossing(std::int32_t from);
  bool finishAtGoal(std::int32_t state, std::int32_t g);
};

Status Layered::relax(std::int32_t to, std::int32_t g, std::uint32_t code, bool* improved) {
  *improved = false;
  if (g >= search::kInfiniteCost) return Status::kOk;
  const std::uint32_t w = m.word(to);
  if (SearchMemory::closed(w) || g >= SearchMemory::costOf(w)) return Status::kOk;
  const std::int32_t h = estimate(to / 2);
  if (h < 0) return Status::kOk;  // the statics cut it off from the goal
  m.setWord(to, SearchMemory::pack(g, code));
  *improved = true;
  return open.push({g + h, g, to});
}

Status Layered::expand(std::int32_t state, std::int32_t g) {
  const std::int32_t c = state / 2;
  const std::int32_t stage = state % 2;
  const CellWord wc = grid.word(c);
  const search::Move* moves = search::kingMoves();
  Status status = Status::kOk;
  (void)search::forEachNeighbour(grid.spec(), c, [&](std::int32_t k, std::int32_t nb) {
    status = step(stage, c, wc, g + moves[k].cost, k, nb);
    return status == Status::kOk;
  });
  return status;
}

// The step from cell c (word wc, stage) into nb at cost g before regions.
Status Layered::step(std::int32_t stage, std::int32_t c, CellWord wc, std::int32_t gStep, std::int32_t k,
                     std::int32_t nb) {
  const CellWord wn = grid.word(nb);
  if ((wn & search::kStaticCell) != 0) return Status::kOk;
  const std::int64_t cost = gStep + static_cast<std::int64_t>(weight) * regionsEntered(wc, wn);
  const auto ng = static_cast<std::int32_t>(cost < search::kInfiniteCost ? cost : search::kInfiniteCost);
  const auto code = static_cast<std::uint32_t>(1 + k + 8 * stage);
  bool improved = false;
  if (stage == 1) {
    NAMO_TRY(relax(2 * nb + 1, ng, code, &improved));
  } else if (wn == 0) {
    const std::uint16_t label = ctx.buffers.labels[nb];
    if (label == q.accLabel) {
      NAMO_TRY(relax(2 * nb, ng, code, &improved));
      if (improved) ctx.buffers.firstObject[nb] = kNoObject;
    } else if (wc != 0 && !avoided(objectOf(first(c)), label)) {
      NAMO_TRY(relax(2 * nb + 1, ng, code, &improved));
    }
  } else {
    const std::int32_t entering = wc == 0 ? lowestCover(ctx, nb) : objectOf(first(c));
    NAMO_TRY(relax(2 * nb, ng, code, &improved));
    if (improved) ctx.buffers.firstObject[nb] = entering < 0 ? kNoObject : static_cast<std::uint16_t>(entering);
  }
  return Status::kOk;
}

// The obstacle cells of the path back from `from` until it leaves them.
void Layered::readCrossing(std::int32_t from) {
  for (std::int32_t u = from; u >= 0 && !grid.isFree(u / 2); u = parent(u)) {
    if (r.crossing.pushBack(u / 2) != Status::kOk) break;
    const std::int32_t p = parent(u);
    r.exitCell = p >= 0 ? p / 2 : -1;
  }
}

// At the goal cell: fills the result and returns true when the path ends
// here (otherwise the goal is avoided through this first obstacle).
bool Layered::finishAtGoal(std::int32_t state, std::int32_t g) {
  const std::int32_t c = state / 2;
  if (state % 2 == 1) {
    // Walk back to the last stage-0 state: the crossing ends there.
    std::int32_t child = state;
    std::int32_t t = parent(state);
    while (t >= 0 && t % 2 == 1) {
      child = t;
      t = parent(t);
    }
    if (t < 0) return false;  // cannot happen: stage 1 starts from stage 0
    r.cost = g;
    r.entryCell = child / 2;
    r.component = ctx.buffers.labels[child / 2];
    r.object = objectOf(first(t / 2));
    readCrossing(t);
    return true;
  }
  if (grid.isFree(c)) {
    r.direct = true;
    r.cost = g;
    return true;
  }
  if (avoided(objectOf(first(c)), kGoalComponent)) return false;
  r.cost = g;
  r.entryCell = c;
  r.component = kGoalComponent;
  r.object = objectOf(first(c));
  readCrossing(state);
  return true;
}

}  // namespace

Status findFirstObstacle(const HeuristicQuery& q, const NamoSettings& settings, PlannerContext& ctx,
                         HeuristicResult& result) {
  result = HeuristicResult{};
  const search::OccupancyGridBase& grid = *ctx.grid;
  const search::GridSpec& s = grid.spec();
  const std::int32_t n = s.cellCount();
  if (q.startCell < 0 || q.startCell >= n || q.goalCell < 0 || q.goalCell >= n || q.avoid == nullptr) {
    return Status::kInvalidArgument;
  }
  SearchMemory& m = ctx.buffers.memory;
  NAMO_TRY(m.begin(2 * static_cast<std::size_t>(n)));
  if (grid.isStatic(q.startCell) || grid.isStatic(q.goalCell)) return Status::kNoSolution;
  Layered l{q, ctx, result, grid, m, search::OpenList(m)};
  const double weightCells = settings.obstacleWeight / s.resolution;
  l.weight = static_cast<std::int32_t>(weightCells * search::kStraightCost + 0.5);
  const std::int32_t h0 = l.estimate(q.startCell);
  if (h0 < 0) return Status::kNoSolution;
  m.setWord(2 * q.startCell, SearchMemory::pack(0, 0));
  ctx.buffers.firstObject[q.startCell] = kNoObject;
  NAMO_TRY(l.open.push({h0, 0, 2 * q.startCell}));
  search::OpenList::Entry top;
  while (l.open.popLive(&top)) {
    if (!ctx.budget.spend()) return Status::kBudgetExhausted;
    if (top.state / 2 == q.goalCell && l.finishAtGoal(top.state, top.g)) return Status::kOk;
    m.setWord(top.state, m.word(top.state) | SearchMemory::kClosedBit);
    NAMO_TRY(l.expand(top.state, top.g));
  }
  return Status::kNoSolution;
}

}  // namespace namo::planner
