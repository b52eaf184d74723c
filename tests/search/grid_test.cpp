// Occupancy grid: cells are blocked exactly when their centre lies within
// the inflation distance of an obstacle (checked against brute force).
#include <gtest/gtest.h>

#include <memory>

#include "core/geometry/hull.hpp"
#include "core/search/grid.hpp"

namespace namo::search {
namespace {

using Poly = common::FixedVector<Vec2, 64>;

TEST(Grid, SpecCoversBoundsAndRefusesTooManyCells) {
  GridSpec s;
  ASSERT_EQ(makeGridSpec({{0, 0}, {5, 5}}, 0.05, 10404, &s), common::Status::kOk);
  EXPECT_EQ(s.width, 100);
  EXPECT_EQ(s.height, 100);
  EXPECT_EQ(s.cellOf({0.01, 0.01}), 0);
  EXPECT_EQ(s.cellOf({4.99, 4.99}), 9999);
  EXPECT_EQ(s.cellOf({5.01, 1.0}), -1);
  EXPECT_EQ(makeGridSpec({{0, 0}, {11, 11}}, 0.05, 10404, &s), common::Status::kCapacityExceeded);
  EXPECT_EQ(makeGridSpec({{0, 0}, {5, 5}}, 0.0, 10404, &s), common::Status::kInvalidArgument);
  EXPECT_EQ(makeGridSpec({{0, 0}, {5, std::nan("")}}, 0.05, 10404, &s), common::Status::kInvalidArgument);
}

TEST(Grid, RegionsMatchBruteForceAndComeOffExactly) {
  auto grid = std::make_unique<OccupancyGrid<4096>>();
  GridSpec s;
  ASSERT_EQ(makeGridSpec({{0, 0}, {3, 3}}, 0.05, 4096, &s), common::Status::kOk);
  ASSERT_EQ(grid->reset(s), common::Status::kOk);
  const Vec2 pts[] = {{1.0, 1.1}, {1.8, 0.9}, {2.1, 1.7}, {1.3, 2.0}};
  Poly hull;
  ASSERT_EQ(geometry::convexHull(pts, 4, hull), common::Status::kOk);
  const geometry::ConvexView a{hull.data(), hull.size(), {0.1, -0.05}};
  const geometry::ConvexView b{hull.data(), hull.size(), {0.5, 0.3}};  // overlaps a
  const double inflate = 0.305;
  grid->addMovable(a, inflate, 3);
  grid->addMovable(b, inflate, 700);
  int blocked = 0;
  int both = 0;
  for (std::int32_t c = 0; c < s.cellCount(); ++c) {
    const bool inA = coversCell(s, a, inflate, c);
    const bool inB = coversCell(s, b, inflate, c);
    ASSERT_EQ(grid->movableCount(c), (inA ? 1 : 0) + (inB ? 1 : 0)) << "cell " << c;
    ASSERT_EQ(grid->soleMovable(c), inA && !inB ? 3 : (inB && !inA ? 700 : -1)) << "cell " << c;
    ASSERT_FALSE(grid->isStatic(c));
    blocked += inA || inB ? 1 : 0;
    both += inA && inB ? 1 : 0;
  }
  EXPECT_GT(blocked, 300);
  EXPECT_GT(both, 50);
  // Taking a off leaves exactly b; taking b off too leaves nothing.
  grid->removeMovable(a, inflate, 3);
  for (std::int32_t c = 0; c < s.cellCount(); ++c) {
    ASSERT_EQ(grid->soleMovable(c), coversCell(s, b, inflate, c) ? 700 : -1) << "cell " << c;
  }
  grid->removeMovable(b, inflate, 700);
  for (std::int32_t c = 0; c < s.cellCount(); ++c) ASSERT_EQ(grid->word(c), 0U);
}

TEST(Grid, StaticRegionsAndBoundsBlockForGood) {
  auto grid = std::make_unique<OccupancyGrid<4096>>();
  GridSpec s;
  ASSERT_EQ(makeGridSpec({{0, 0}, {2, 2}}, 0.05, 4096, &s), common::Status::kOk);
  ASSERT_EQ(grid->reset(s), common::Status::kOk);
  grid->rasterizeBounds({{0, 0}, {2, 2}}, 0.3);
  EXPECT_TRUE(grid->isStatic(s.cellOf({0.27, 1.0})));
  EXPECT_TRUE(grid->isFree(s.cellOf({0.32, 1.0})));
  EXPECT_TRUE(grid->isFree(s.cellOf({1.0, 1.0})));
  EXPECT_TRUE(grid->isStatic(s.cellOf({1.0, 1.73})));
  const Vec2 pts[] = {{0.9, 0.9}, {1.1, 0.9}, {1.1, 1.1}, {0.9, 1.1}};
  Poly pillar;
  ASSERT_EQ(geometry::convexHull(pts, 4, pillar), common::Status::kOk);
  grid->addStatic({pillar.data(), pillar.size(), {}}, 0.0);
  const std::int32_t c = s.cellOf({1.0, 1.0});
  EXPECT_TRUE(grid->isStatic(c));
  EXPECT_FALSE(grid->isFree(c));
  EXPECT_EQ(grid->movableCount(c), 0);
  EXPECT_EQ(grid->soleMovable(c), -1);
  // A movable region over a static cell never names the cell's object.
  grid->addMovable({pillar.data(), pillar.size(), {}}, 0.0, 5);
  EXPECT_EQ(grid->soleMovable(c), -1);
  EXPECT_EQ(grid->movableCount(c), 1);
}

}  // namespace
}  // namespace namo::search
