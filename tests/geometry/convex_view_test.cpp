// Distances and separation of translated convex polygons (ConvexView): the
// planner's, the lattice's and the checkers' one implementation.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "core/geometry/hull.hpp"
#include "core/geometry/intersect.hpp"
#include "core/geometry/polygon.hpp"
#include "tests/geometry/test_random.hpp"

namespace namo::geometry {
namespace {

using common::Status;

Polygon box(double x0, double y0, double x1, double y1) {
  const Vec2 pts[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  Polygon p;
  EXPECT_EQ(convexHull(pts, 4, p), Status::kOk);
  return p;
}

TEST(ConvexView, RegionDistanceIsZeroInsideAndFollowsTheOffset) {
  const Polygon s = box(0, 0, 1, 1);
  EXPECT_EQ(regionDistance(s, {0.5, 0.5}), 0.0);
  EXPECT_EQ(regionDistance(s, {1.0, 0.5}), 0.0);  // on the boundary
  EXPECT_NEAR(regionDistance(s, {2.0, 0.5}), 1.0, 1e-12);
  EXPECT_NEAR(regionDistance(s, {2.0, 2.0}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(regionDistance(ConvexView(s, {1.0, 0.0}), {2.5, 0.5}), 0.5, 1e-12);
  EXPECT_EQ(regionDistance(ConvexView(s, {1.0, 0.0}), {1.5, 0.5}), 0.0);
  const Box2 b = boundingBox(ConvexView(s, {1.0, 2.0}));
  EXPECT_EQ(b.min.x, 1.0);
  EXPECT_EQ(b.max.y, 3.0);
}

TEST(Box2, InsideDistanceAndOverlapWithAMargin) {
  const Box2 b{{0.0, 0.0}, {4.0, 2.0}};
  EXPECT_EQ(insideDistance(b, {1.0, 0.5}), 0.5);  // nearest side: y = 0
  EXPECT_EQ(insideDistance(b, {3.75, 1.0}), 0.25);
  EXPECT_EQ(insideDistance(b, {4.0, 1.0}), 0.0);
  EXPECT_EQ(insideDistance(b, {5.0, 1.0}), -1.0);
  EXPECT_TRUE(std::isnan(insideDistance(b, {std::nan(""), 1.0})));
  const Box2 c{{4.5, 0.0}, {5.0, 1.0}};
  EXPECT_FALSE(overlaps(b, c));
  EXPECT_FALSE(overlaps(b, c, 0.4));
  EXPECT_TRUE(overlaps(b, c, 0.5));
}

TEST(ConvexView, SegmentRegionDistance) {
  const Polygon s = box(0, 0, 1, 1);
  EXPECT_EQ(segmentRegionDistance(s, {-1, 0.5}, {2, 0.5}), 0.0);  // crosses
  EXPECT_EQ(segmentRegionDistance(s, {-1, 1.0}, {2, 1.0}), 0.0);  // grazes an edge, exactly
  EXPECT_NEAR(segmentRegionDistance(s, {-1, 1.3}, {2, 1.3}), 0.3, 1e-12);
  EXPECT_NEAR(segmentRegionDistance(s, {-1, 2}, {2, 2}), 1.0, 1e-12);
  EXPECT_NEAR(segmentRegionDistance(s, {2, 2}, {3, 3}), std::sqrt(2.0), 1e-12);
  // The closest point is a polygon vertex, not an endpoint.
  EXPECT_NEAR(segmentRegionDistance(s, {1.2, 2.0}, {2.0, 1.2}), std::sqrt(2.0) * 0.6, 1e-12);
}

// -penetrationDepth bounds the distance from below: positive only when the
// polygons are apart, and never above the true gap.
TEST(ConvexView, SeparationIsALowerBoundOfTheDistance) {
  const Polygon a = box(0, 0, 1, 1);
  const Polygon b = box(1.5, 0.2, 2.0, 0.8);
  EXPECT_NEAR(-penetrationDepth(a, b), 0.5, 1e-12);
  EXPECT_LE(-penetrationDepth(a, ConvexView(b, {-0.5, 0.0})), 0.0);  // touching
  EXPECT_LT(-penetrationDepth(a, ConvexView(b, {-1.0, 0.0})), 0.0);  // overlapping
  test::Rng rng(12345);
  std::printf("seed %" PRIu64 "\n", static_cast<std::uint64_t>(12345));
  int apart = 0;
  for (int i = 0; i < 500; ++i) {
    const ConvexView moved(b, rng.inBox(-1.5, 1.5));
    const double separation = -penetrationDepth(a, moved);
    double minDist = 1e9;
    for (std::size_t k = 0; k < b.size(); ++k) minDist = std::fmin(minDist, regionDistance(a, moved[k]));
    for (const Vec2& v : a) minDist = std::fmin(minDist, regionDistance(moved, v));
    if (separation > 0.0) {
      ++apart;
      EXPECT_GE(minDist + 1e-12, separation);
    } else {
      EXPECT_LT(minDist, 1.0);  // close or overlapping
    }
  }
  EXPECT_GT(apart, 100);
}

TEST(ConvexView, SweptHullCoversBothEndsAndTheWayBetween) {
  const Polygon s = box(0, 0, 1, 1);
  Polygon swept;
  ASSERT_EQ(sweptHull(ConvexView(s, {1.0, 0.0}), {0.0, 0.0}, {2.0, 1.0}, swept), Status::kOk);
  EXPECT_EQ(swept.size(), 6U);
  EXPECT_NEAR(signedArea(swept), 1.0 + 2.0 * 1.0 + 1.0 * 1.0, 1e-12);  // the square plus the swept band
  for (double t : {0.0, 0.25, 0.5, 1.0}) {
    for (std::size_t k = 0; k < s.size(); ++k) EXPECT_TRUE(containsPoint(swept, s[k] + Vec2{1.0 + 2.0 * t, t}));
  }
}

TEST(ConvexIntersectionArea, OverlapOfTwoSquares) {
  const Polygon a = box(0, 0, 2, 2);
  const Polygon b = box(1, 1, 3, 3);
  common::FixedVector<Vec2, 16> sa;
  common::FixedVector<Vec2, 16> sb;
  double area = -1.0;
  ASSERT_EQ(convexIntersectionArea(a, b, sa, sb, &area), Status::kOk);
  EXPECT_NEAR(area, 1.0, 1e-12);
  ASSERT_EQ(convexIntersectionArea(a, box(2, 0, 3, 1), sa, sb, &area), Status::kOk);
  EXPECT_NEAR(area, 0.0, 1e-12);  // touching along an edge
}

}  // namespace
}  // namespace namo::geometry
