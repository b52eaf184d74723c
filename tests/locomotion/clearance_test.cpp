#include "core/locomotion/clearance.hpp"

#include <gtest/gtest.h>

#include "tests/support/split_mix.hpp"

namespace namo::locomotion {
namespace {

using geometry::Vec2;

NavObstacles roomWithTwoBoxes() {
  NavObstacles set;
  set.hasBounds = true;
  set.bounds_world = {{0.0, 0.0}, {4.0, 3.0}};
  geometry::Polygon a;
  for (const Vec2& v : {Vec2{1.0, 1.0}, Vec2{2.0, 1.0}, Vec2{2.0, 1.5}, Vec2{1.0, 1.5}}) (void)a.pushBack(v);
  geometry::Polygon b;
  for (const Vec2& v : {Vec2{3.0, 2.0}, Vec2{3.5, 2.2}, Vec2{3.2, 2.6}}) (void)b.pushBack(v);
  EXPECT_EQ(addConvexObstacle(&set, a), common::Status::kOk);
  EXPECT_EQ(addConvexObstacle(&set, b), common::Status::kOk);
  return set;
}

TEST(Clearance, PointClearanceIsTheNearestObstacleOrSide) {
  const NavObstacles set = roomWithTwoBoxes();
  EXPECT_DOUBLE_EQ(pointClearance(set, {1.5, 0.5}), 0.5);   // box below, floor side as far
  EXPECT_DOUBLE_EQ(pointClearance(set, {1.5, 2.0}), 0.5);   // box top edge
  EXPECT_DOUBLE_EQ(pointClearance(set, {0.2, 2.5}), 0.2);   // left wall
  EXPECT_DOUBLE_EQ(pointClearance(set, {1.5, 1.2}), 0.0);   // inside the box
  EXPECT_LT(pointClearance(set, {-0.1, 1.0}), 0.0);         // outside the bounds
  NavObstacles empty;
  EXPECT_EQ(pointClearance(empty, {7.0, 7.0}), 1e9);
}

// pointClearance agrees with the planner's own test at random points: a
// point is clear at c exactly when its clearance reaches c.
TEST(Clearance, PointClearanceAgreesWithSegmentClearOnRandomPoints) {
  const NavObstacles set = roomWithTwoBoxes();
  test::SplitMix64 rng(20261216);
  for (int i = 0; i < 5000; ++i) {
    const double x = rng.uniform(0.0, 4.0);
    const double y = rng.uniform(0.0, 3.0);
    const Vec2 p{x, y};
    const double c = pointClearance(set, p);
    EXPECT_TRUE(segmentClear(set, p, p, c - 1e-9)) << x << ", " << y;
    EXPECT_FALSE(segmentClear(set, p, p, c + 1e-9)) << x << ", " << y;
  }
}

}  // namespace
}  // namespace namo::locomotion
