// Occupancy grid: cells are blocked exactly when their centre lies within
// the inflation distance of an obstacle (checked against brute force).
#include <gtest/gtest.h>

#include <memory>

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

TEST(Grid, RasterizedRegionMatchesBruteForce) {
  auto grid = std::make_unique<OccupancyGrid<4096>>();
  GridSpec s;
  ASSERT_EQ(makeGridSpec({{0, 0}, {3, 3}}, 0.05, 4096, &s), common::Status::kOk);
  ASSERT_EQ(grid->reset(s), common::Status::kOk);
  const Vec2 pts[] = {{1.0, 1.1}, {1.8, 0.9}, {2.1, 1.7}, {1.3, 2.0}};
  Poly hull;
  ASSERT_EQ(convexHull(pts, 4, hull), common::Status::kOk);
  const ConvexRef ref{hull.data(), hull.size(), {0.1, -0.05}};
  const double inflate = 0.305;
  grid->rasterizeConvex(ref, inflate, 3, true);
  int blocked = 0;
  for (std::int32_t c = 0; c < s.cellCount(); ++c) {
    const bool expect = distanceToConvex(ref, s.centre(c)) <= inflate;
    ASSERT_EQ((grid->mask(c) >> 3) & 1U, expect ? 1U : 0U) << "cell " << c;
    blocked += expect ? 1 : 0;
  }
  EXPECT_GT(blocked, 300);
  // Clearing the bit restores every cell.
  grid->rasterizeConvex(ref, inflate, 3, false);
  for (std::int32_t c = 0; c < s.cellCount(); ++c) ASSERT_EQ(grid->mask(c), 0U);
}

TEST(Grid, BoundsBlockTheRimOnly) {
  auto grid = std::make_unique<OccupancyGrid<4096>>();
  GridSpec s;
  ASSERT_EQ(makeGridSpec({{0, 0}, {2, 2}}, 0.05, 4096, &s), common::Status::kOk);
  ASSERT_EQ(grid->reset(s), common::Status::kOk);
  grid->rasterizeBounds({{0, 0}, {2, 2}}, 0.3);
  EXPECT_FALSE(grid->isFree(s.cellOf({0.27, 1.0})));
  EXPECT_TRUE(grid->isFree(s.cellOf({0.32, 1.0})));
  EXPECT_TRUE(grid->isFree(s.cellOf({1.0, 1.0})));
  EXPECT_FALSE(grid->isFree(s.cellOf({1.0, 1.73})));
  EXPECT_TRUE(grid->isFree(s.cellOf({1.0, 1.73}), kBoundsMask));
}

}  // namespace
}  // namespace namo::search
