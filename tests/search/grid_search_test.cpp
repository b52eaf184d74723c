// Grid searches: A* cost is the octile distance in open space, walls make
// it longer or impossible, the budget stops it, and the bidirectional flood
// agrees with A* on connectivity.
#include <gtest/gtest.h>

#include <memory>

#include "core/search/grid_search.hpp"

namespace namo::search {
namespace {

constexpr std::size_t kCells = 4096;

struct Buffers {
  std::unique_ptr<OccupancyGrid<kCells>> grid = std::make_unique<OccupancyGrid<kCells>>();
  std::int32_t g[kCells], f[kCells], parent[kCells], heap[kCells], pos[kCells], queue[kCells],
      path[kCells];
  std::uint8_t marks[kCells];
  SearchArrays arrays{g, f, parent, heap, pos, kCells};
  GridSpec spec;
  Buffers() {
    EXPECT_EQ(makeGridSpec({{0, 0}, {3.2, 3.2}}, 0.05, kCells, &spec), common::Status::kOk);
    EXPECT_EQ(grid->reset(spec), common::Status::kOk);
  }
};

TEST(GridSearch, OpenSpaceCostIsOctile) {
  auto b = std::make_unique<Buffers>();
  Budget budget{0, 1000000};
  FreePathQuery q;
  q.start = b->spec.cellOf({0.1, 0.1});
  q.goal = b->spec.cellOf({2.0, 1.0});
  FreePathResult r;
  ASSERT_EQ(findFreePath(*b->grid, q, b->arrays, budget, b->path, kCells, &r), common::Status::kOk);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.cost, octileCost(b->spec, q.start, q.goal));
  EXPECT_EQ(b->path[0], q.start);
  EXPECT_EQ(b->path[r.pathLength - 1], q.goal);
  // The dive tie-break keeps open-space searches near the straight line.
  EXPECT_LT(budget.used, 200);
}

TEST(GridSearch, WallDetourAndSealedGoal) {
  auto b = std::make_unique<Buffers>();
  // A wall at x = 1.6 from y = 0 to 2.8 (cells blocked by bit 0).
  common::FixedVector<Vec2, 8> wall;
  const Vec2 pts[] = {{1.55, 0.0}, {1.65, 0.0}, {1.65, 2.8}, {1.55, 2.8}};
  ASSERT_EQ(convexHull(pts, 4, wall), common::Status::kOk);
  b->grid->rasterizeConvex({wall.data(), wall.size(), {}}, 0.0, 0, true);
  Budget budget{0, 1000000};
  FreePathQuery q;
  q.start = b->spec.cellOf({0.5, 0.5});
  q.goal = b->spec.cellOf({2.5, 0.5});
  FreePathResult r;
  ASSERT_EQ(findFreePath(*b->grid, q, b->arrays, budget, b->path, kCells, &r), common::Status::kOk);
  ASSERT_TRUE(r.found);
  // Up and over the wall end and back down: about 7,900 units against 2,800.
  EXPECT_GT(r.cost, octileCost(b->spec, q.start, q.goal) + 4500);
  bool connected = false;
  ASSERT_EQ(cellsConnected(*b->grid, q, b->marks, b->queue, budget, &connected), common::Status::kOk);
  EXPECT_TRUE(connected);
  // Close the gap above the wall: no path, and the flood says the same.
  const Vec2 top[] = {{1.55, 2.8}, {1.65, 2.8}, {1.65, 3.2}, {1.55, 3.2}};
  common::FixedVector<Vec2, 8> cap;
  ASSERT_EQ(convexHull(top, 4, cap), common::Status::kOk);
  b->grid->rasterizeConvex({cap.data(), cap.size(), {}}, 0.0, 1, true);
  ASSERT_EQ(findFreePath(*b->grid, q, b->arrays, budget, b->path, kCells, &r), common::Status::kOk);
  EXPECT_FALSE(r.found);
  ASSERT_EQ(cellsConnected(*b->grid, q, b->marks, b->queue, budget, &connected), common::Status::kOk);
  EXPECT_FALSE(connected);
  // Ignoring the cap's bit reopens it; an extra obstacle over the gap closes it again.
  q.ignore = 2;
  ASSERT_EQ(cellsConnected(*b->grid, q, b->marks, b->queue, budget, &connected), common::Status::kOk);
  EXPECT_TRUE(connected);
  ExtraObstacle extra;
  extra.poly = {cap.data(), cap.size(), {}};
  extra.inflate = 0.0;
  extra.range = cellRange(b->spec, aabbOf(extra.poly), 0.0);
  q.extra = &extra;
  ASSERT_EQ(cellsConnected(*b->grid, q, b->marks, b->queue, budget, &connected), common::Status::kOk);
  EXPECT_FALSE(connected);
}

TEST(GridSearch, BudgetAndLimitsStopTheSearch) {
  auto b = std::make_unique<Buffers>();
  Budget budget{0, 10};
  FreePathQuery q;
  q.start = 0;
  q.goal = b->spec.cellCount() - 1;
  FreePathResult r;
  EXPECT_EQ(findFreePath(*b->grid, q, b->arrays, budget, b->path, kCells, &r),
            common::Status::kBudgetExhausted);
  Budget big{0, 1000000};
  q.expansionLimit = 5;
  ASSERT_EQ(findFreePath(*b->grid, q, b->arrays, big, b->path, kCells, &r), common::Status::kOk);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.found);
  q.expansionLimit = 0;
  EXPECT_EQ(findFreePath(*b->grid, q, b->arrays, big, b->path, 3, &r), common::Status::kCapacityExceeded);
  q.goal = -4;
  EXPECT_EQ(findFreePath(*b->grid, q, b->arrays, big, b->path, kCells, &r), common::Status::kInvalidArgument);
}

TEST(GridSearch, HeapPopsInKeyOrderWithStableTies) {
  std::int32_t g[8], f[8], parent[8], heap[8], pos[8];
  SearchArrays a{g, f, parent, heap, pos, 8};
  const std::int32_t fs[8] = {5, 3, 5, 1, 3, 9, 5, 0};
  const std::int32_t gs[8] = {1, 1, 2, 0, 1, 0, 2, 0};
  StateHeap h(a);
  for (std::int32_t i = 0; i < 8; ++i) {
    f[i] = fs[i];
    g[i] = gs[i];
    pos[i] = -1;
    h.pushOrDecrease(i);
  }
  f[5] = 2;  // decrease-key
  h.pushOrDecrease(5);
  const std::int32_t expect[8] = {7, 3, 5, 1, 4, 2, 6, 0};
  for (std::int32_t k : expect) ASSERT_EQ(h.pop(), k);
  EXPECT_TRUE(h.empty());
}

}  // namespace
}  // namespace namo::search
