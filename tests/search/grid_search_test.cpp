// Grid searches: A* cost is the octile distance in open space, walls make
// it longer or impossible, the budget stops it, the bidirectional flood
// agrees with A* on connectivity, the open list pops in key order with
// stale entries dropped, stamps change nothing but the cost, and the static
// distance field is a lower bound of every path.
#include <gtest/gtest.h>

#include <memory>

#include "core/geometry/hull.hpp"
#include "core/search/grid_search.hpp"

namespace namo::search {
namespace {

constexpr std::size_t kCells = 4096;

struct Buffers {
  std::unique_ptr<OccupancyGrid<kCells>> grid = std::make_unique<OccupancyGrid<kCells>>();
  std::uint32_t words[2 * kCells];  // floods keep marks and queue here
  std::uint16_t stamps[2 * kCells] = {};
  std::int32_t heap[3 * kCells];
  std::int32_t field[kCells];
  SearchMemory memory{words, stamps, 2 * kCells, heap, kCells};
  GridSpec spec;
  Buffers() {
    EXPECT_EQ(makeGridSpec({{0, 0}, {3.2, 3.2}}, 0.05, kCells, &spec), common::Status::kOk);
    EXPECT_EQ(grid->reset(spec), common::Status::kOk);
  }
  void box(Vec2 lo, Vec2 hi, std::int32_t object) {
    const Vec2 pts[] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
    common::FixedVector<Vec2, 8> hull;
    ASSERT_EQ(geometry::convexHull(pts, 4, hull), common::Status::kOk);
    grid->addMovable({hull.data(), hull.size(), {}}, 0.0, object);
  }
};

TEST(GridSearch, OpenSpaceCostIsOctile) {
  auto b = std::make_unique<Buffers>();
  Budget budget{0, 1000000};
  FreePathQuery q;
  q.start = b->spec.cellOf({0.1, 0.1});
  q.goal = b->spec.cellOf({2.0, 1.0});
  FreePathResult r;
  ASSERT_EQ(findFreePath(q, *b->grid, b->memory, budget, true, r), common::Status::kOk);
  EXPECT_EQ(r.cost, octileCost(b->spec, q.start, q.goal));
  ASSERT_GE(r.pathLength, 2U);
  EXPECT_EQ(r.path[0], q.start);
  EXPECT_EQ(r.path[r.pathLength - 1], q.goal);
  // The dive tie-break keeps open-space searches near the straight line.
  EXPECT_LT(budget.used, 200);
}

TEST(GridSearch, WallDetourAndSealedGoal) {
  auto b = std::make_unique<Buffers>();
  b->box({1.55, 0.0}, {1.65, 2.8}, 0);  // a wall at x = 1.6 from y = 0 to 2.8
  Budget budget{0, 1000000};
  FreePathQuery q;
  q.start = b->spec.cellOf({0.5, 0.5});
  q.goal = b->spec.cellOf({2.5, 0.5});
  FreePathResult r;
  ASSERT_EQ(findFreePath(q, *b->grid, b->memory, budget, false, r), common::Status::kOk);
  // Up and over the wall end and back down: about 7,900 units against 2,800.
  EXPECT_GT(r.cost, octileCost(b->spec, q.start, q.goal) + 4500);
  EXPECT_EQ(cellsConnected(q, *b->grid, b->memory, budget), common::Status::kOk);
  // The field from the goal is the same cost, and a lower bound everywhere.
  ASSERT_EQ(staticDistanceField(q.goal, *b->grid, b->memory, budget, b->field), common::Status::kOk);
  EXPECT_LE(b->field[q.start], octileCost(b->spec, q.start, q.goal));  // movables do not count
  // Close the gap above the wall: no path, and the flood says the same.
  b->box({1.55, 2.8}, {1.65, 3.2}, 1);
  EXPECT_EQ(findFreePath(q, *b->grid, b->memory, budget, false, r), common::Status::kNoSolution);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(cellsConnected(q, *b->grid, b->memory, budget), common::Status::kNoSolution);
  // A goal region: any cell of a label counts, even when the named cell is covered.
  std::uint16_t labels[kCells] = {};
  for (std::int32_t c = 0; c < b->spec.cellCount(); ++c) labels[c] = b->spec.centre(c).x > 2.0 ? 7 : 0;
  FreePathQuery region = q;
  region.goal = b->spec.cellOf({1.6, 1.0});  // inside the wall
  region.labels = labels;
  region.goalLabel = 7;
  EXPECT_EQ(cellsConnected(region, *b->grid, b->memory, budget), common::Status::kNoSolution);
  region.start = b->spec.cellOf({2.2, 0.5});
  EXPECT_EQ(cellsConnected(region, *b->grid, b->memory, budget), common::Status::kOk);
  EXPECT_EQ(findFreePath(region, *b->grid, b->memory, budget, false, r), common::Status::kOk);
}

TEST(GridSearch, FieldIsALowerBoundAndStaticsCutItOff) {
  auto b = std::make_unique<Buffers>();
  const Vec2 pts[] = {{1.55, 0.0}, {1.65, 0.0}, {1.65, 2.8}, {1.55, 2.8}};
  common::FixedVector<Vec2, 8> wall;
  ASSERT_EQ(geometry::convexHull(pts, 4, wall), common::Status::kOk);
  b->grid->addStatic({wall.data(), wall.size(), {}}, 0.0);
  b->box({0.4, 1.0}, {1.0, 1.4}, 3);  // movable: ignored by the field
  Budget budget{0, 1000000};
  const std::int32_t goal = b->spec.cellOf({2.5, 0.5});
  ASSERT_EQ(staticDistanceField(goal, *b->grid, b->memory, budget, b->field), common::Status::kOk);
  EXPECT_EQ(b->field[goal], 0);
  EXPECT_EQ(b->field[b->spec.cellOf({1.6, 1.0})], kFieldCut);  // inside the wall
  for (std::int32_t c = 0; c < b->spec.cellCount(); c += 37) {
    if (b->grid->isStatic(c) || b->field[c] == kFieldCut) continue;
    EXPECT_GE(b->field[c], octileCost(b->spec, c, goal)) << c;
  }
  // Over the wall: the field knows the detour the octile distance does not.
  const std::int32_t start = b->spec.cellOf({0.5, 0.5});
  EXPECT_GT(b->field[start], octileCost(b->spec, start, goal) + 4500);
  // The same wall up to the top: the left half is cut off.
  const Vec2 top[] = {{1.55, 2.8}, {1.65, 2.8}, {1.65, 3.2}, {1.55, 3.2}};
  ASSERT_EQ(geometry::convexHull(top, 4, wall), common::Status::kOk);
  b->grid->addStatic({wall.data(), wall.size(), {}}, 0.0);
  ASSERT_EQ(staticDistanceField(goal, *b->grid, b->memory, budget, b->field), common::Status::kOk);
  EXPECT_EQ(b->field[start], kFieldCut);
}

TEST(GridSearch, BudgetAndLimitsStopTheSearch) {
  auto b = std::make_unique<Buffers>();
  Budget budget{0, 10};
  FreePathQuery q;
  q.start = 0;
  q.goal = b->spec.cellCount() - 1;
  FreePathResult r;
  EXPECT_EQ(findFreePath(q, *b->grid, b->memory, budget, false, r), common::Status::kBudgetExhausted);
  Budget big{0, 1000000};
  q.expansionLimit = 5;
  EXPECT_EQ(findFreePath(q, *b->grid, b->memory, big, false, r), common::Status::kNoSolution);
  EXPECT_TRUE(r.truncated);
  q.expansionLimit = 0;
  q.goal = -4;
  EXPECT_EQ(findFreePath(q, *b->grid, b->memory, big, false, r), common::Status::kInvalidArgument);
  // Memory smaller than the grid is refused, not overrun.
  SearchMemory small{b->words, nullptr, 100, b->heap, 100};
  q.goal = 5;
  EXPECT_EQ(findFreePath(q, *b->grid, small, big, false, r), common::Status::kCapacityExceeded);
}

TEST(GridSearch, StampsOrClearingGiveTheSameSearches) {
  auto a = std::make_unique<Buffers>();
  auto b = std::make_unique<Buffers>();
  b->memory.stamps = nullptr;
  for (Buffers* x : {a.get(), b.get()}) x->box({1.0, 0.3}, {1.3, 2.9}, 0);
  Budget ba{0, 1000000};
  Budget bb{0, 1000000};
  for (int i = 0; i < 40; ++i) {
    FreePathQuery q;
    q.start = a->spec.cellOf({0.2 + 0.015 * i, 0.2 + 0.07 * i});
    q.goal = a->spec.cellOf({3.0 - 0.05 * i, 3.0 - 0.06 * i});
    FreePathResult ra;
    FreePathResult rb;
    const common::Status sa = findFreePath(q, *a->grid, a->memory, ba, true, ra);
    const common::Status sb = findFreePath(q, *b->grid, b->memory, bb, true, rb);
    ASSERT_EQ(sa, sb);
    ASSERT_EQ(ra.cost, rb.cost);
    ASSERT_EQ(ra.pathLength, rb.pathLength);
    for (std::size_t k = 0; k < ra.pathLength; ++k) ASSERT_EQ(ra.path[k], rb.path[k]);
    ASSERT_EQ(cellsConnected(q, *a->grid, a->memory, ba), cellsConnected(q, *b->grid, b->memory, bb));
  }
  EXPECT_EQ(ba.used, bb.used);
}

TEST(GridSearch, OpenListPopsInKeyOrderAndDropsStaleEntries) {
  std::uint32_t words[8];
  std::int32_t heap[3 * 4];
  SearchMemory m{words, nullptr, 8, heap, 4};
  ASSERT_EQ(m.begin(8), common::Status::kOk);
  OpenList open(m);
  auto push = [&](std::int32_t s, std::int32_t f, std::int32_t g) {
    m.setWord(s, SearchMemory::pack(g, 0));
    return open.push({f, g, s});
  };
  ASSERT_EQ(push(0, 5, 1), common::Status::kOk);
  ASSERT_EQ(push(1, 3, 1), common::Status::kOk);
  ASSERT_EQ(push(2, 5, 2), common::Status::kOk);
  ASSERT_EQ(push(3, 1, 0), common::Status::kOk);
  // Full: pushing state 0 again at a lower cost drops its stale entry.
  ASSERT_EQ(push(0, 2, 0), common::Status::kOk);
  EXPECT_EQ(open.size(), 4U);
  // Full of live entries: refused.
  EXPECT_EQ(push(4, 9, 0), common::Status::kCapacityExceeded);
  const std::int32_t expect[4] = {3, 0, 1, 2};  // f 1, 2, 3, then 5 with the higher g first
  for (std::int32_t s : expect) {
    OpenList::Entry e;
    ASSERT_TRUE(open.popLive(&e));
    EXPECT_EQ(e.state, s);
    m.setWord(s, m.word(s) | SearchMemory::kClosedBit);
  }
  OpenList::Entry e;
  EXPECT_FALSE(open.popLive(&e));
}

}  // namespace
}  // namespace namo::search
