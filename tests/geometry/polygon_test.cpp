#include "core/geometry/polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/geometry/hull.hpp"
#include "core/geometry/predicates.hpp"
#include "tests/geometry/test_random.hpp"

namespace namo::geometry {
namespace {

using common::Status;

Polygon square(double x0, double y0, double side) {
  Polygon p;
  EXPECT_EQ(p.pushBack({x0, y0}), Status::kOk);
  EXPECT_EQ(p.pushBack({x0 + side, y0}), Status::kOk);
  EXPECT_EQ(p.pushBack({x0 + side, y0 + side}), Status::kOk);
  EXPECT_EQ(p.pushBack({x0, y0 + side}), Status::kOk);
  return p;
}

Polygon randomConvex(test::Rng& rng, std::size_t n, double spread) {
  Vec2 pts[64];
  for (std::size_t i = 0; i < n; ++i) pts[i] = rng.inBox(-spread, spread);
  Polygon hull;
  while (convexHull(pts, n, hull) != Status::kOk) {
    for (std::size_t i = 0; i < n; ++i) pts[i] = rng.inBox(-spread, spread);
  }
  return hull;
}

TEST(Polygon, AreaAndCentroidOfKnownShapes) {
  const Polygon s = square(1.0, 2.0, 2.0);
  EXPECT_DOUBLE_EQ(signedArea(s), 4.0);
  const Vec2 c = centroid(s);
  EXPECT_DOUBLE_EQ(c.x, 2.0);
  EXPECT_DOUBLE_EQ(c.y, 3.0);
  Polygon tri;
  ASSERT_EQ(tri.pushBack({0, 0}), Status::kOk);
  ASSERT_EQ(tri.pushBack({0, 3}), Status::kOk);  // clockwise
  ASSERT_EQ(tri.pushBack({3, 0}), Status::kOk);
  EXPECT_DOUBLE_EQ(signedArea(tri), -4.5);
  EXPECT_DOUBLE_EQ(centroid(tri).x, 1.0);
  EXPECT_DOUBLE_EQ(centroid(tri).y, 1.0);
  // Zero area: mean of vertices, not a division by zero.
  Polygon seg;
  ASSERT_EQ(seg.pushBack({0, 0}), Status::kOk);
  ASSERT_EQ(seg.pushBack({2, 2}), Status::kOk);
  EXPECT_DOUBLE_EQ(centroid(seg).x, 1.0);
  EXPECT_EQ(signedArea(seg), 0.0);
}

TEST(Polygon, BoundingBoxAndOverlap) {
  const Polygon s = square(-1.0, 0.5, 2.0);
  Box2 b;
  ASSERT_EQ(boundingBox(s, b), Status::kOk);
  EXPECT_EQ(b.min.x, -1.0);
  EXPECT_EQ(b.max.y, 2.5);
  EXPECT_TRUE(overlaps(b, Box2{{1.0, 2.5}, {3.0, 3.0}}));  // touching counts
  EXPECT_FALSE(overlaps(b, Box2{{1.01, 0.0}, {3.0, 3.0}}));
  Polygon empty;
  EXPECT_EQ(boundingBox(empty, b), Status::kInvalidArgument);
  Vec2 bad[2] = {{0, 0}, {std::numeric_limits<double>::quiet_NaN(), 1.0}};
  EXPECT_EQ(boundingBox(bad, 2, b), Status::kInvalidArgument);
}

TEST(Polygon, IsConvexCcwRejectsClockwiseCollinearAndDoubleWinding) {
  EXPECT_TRUE(isConvexCcw(square(0, 0, 1)));
  Polygon cw;
  for (int i = 3; i >= 0; --i) ASSERT_EQ(cw.pushBack(square(0, 0, 1)[static_cast<std::size_t>(i)]), Status::kOk);
  EXPECT_FALSE(isConvexCcw(cw));
  Polygon collinear = square(0, 0, 1);
  ASSERT_EQ(collinear.insert(1, {0.5, 0.0}), Status::kOk);
  EXPECT_FALSE(isConvexCcw(collinear));
  // A pentagram's vertices in star order turn left everywhere but wind twice.
  Polygon star;
  for (int i = 0; i < 5; ++i) {
    const double a = common::kTwoPi * static_cast<double>((2 * i) % 5) / 5.0;
    ASSERT_EQ(star.pushBack({common::dcos(a), common::dsin(a)}), Status::kOk);
  }
  EXPECT_FALSE(isConvexCcw(star));
  Polygon two;
  ASSERT_EQ(two.pushBack({0, 0}), Status::kOk);
  ASSERT_EQ(two.pushBack({1, 0}), Status::kOk);
  EXPECT_FALSE(isConvexCcw(two));
}

TEST(Polygon, TransformIsRigidAndKeepsOrientation) {
  const Polygon s = square(0.0, 0.0, 1.0);
  const Pose2 T_world_body{2.0, -1.0, common::kHalfPi};
  Polygon out;
  ASSERT_EQ(transformPolygon(T_world_body, s, out), Status::kOk);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_NEAR(out[1].x, 2.0, 1e-15);  // (1, 0) -> (0, 1) + (2, -1)
  EXPECT_NEAR(out[1].y, 0.0, 1e-15);
  EXPECT_NEAR(signedArea(out), 1.0, 1e-14);
  EXPECT_TRUE(isConvexCcw(out));
  // In place.
  Polygon same = s;
  ASSERT_EQ(transformPolygon(T_world_body, same, same), Status::kOk);
  EXPECT_EQ(same[2], out[2]);
  common::FixedVector<Vec2, 3> small;
  EXPECT_EQ(transformPolygon(T_world_body, s, small), Status::kCapacityExceeded);
}

TEST(Polygon, DistancePointSegment) {
  EXPECT_DOUBLE_EQ(distancePointSegment({0, 1}, {-1, 0}, {1, 0}), 1.0);
  EXPECT_DOUBLE_EQ(distancePointSegment({3, 4}, {0, 0}, {-1, 0}), 5.0);
  EXPECT_DOUBLE_EQ(distancePointSegment({3, 4}, {0, 0}, {0, 0}), 5.0);
}

TEST(Polygon, ContainsPointMatchesHalfPlaneBruteForce) {
  const std::uint64_t seed = 99;
  SCOPED_TRACE(seed);
  test::Rng rng(seed);
  for (int trial = 0; trial < 300; ++trial) {
    const Polygon poly = randomConvex(rng, 3 + rng.below(40), 2.0);
    for (int q = 0; q < 50; ++q) {
      // Vertices, edge midpoints and random points.
      Vec2 p = rng.inBox(-2.5, 2.5);
      if (q % 5 == 0) p = poly[rng.below(poly.size())];
      bool brute = true;
      for (std::size_t i = 0; i < poly.size(); ++i) {
        if (orient2d(poly[i], poly[(i + 1) % poly.size()], p) < 0) brute = false;
      }
      ASSERT_EQ(containsPoint(poly, p), brute) << trial << " " << q;
    }
  }
  EXPECT_TRUE(containsPoint(square(0, 0, 1), {1.0, 0.5}));   // boundary
  EXPECT_FALSE(containsPoint(square(0, 0, 1), {1.0 + 1e-15, 0.5}));
  EXPECT_FALSE(containsPoint(square(0, 0, 1), {2.0, 0.0}));  // on an edge's line, outside
}

TEST(Polygon, SignedDistance) {
  const Polygon s = square(0.0, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(signedDistance(s, {1.0, 1.0}), -1.0);
  EXPECT_DOUBLE_EQ(signedDistance(s, {1.0, 0.5}), -0.5);
  EXPECT_DOUBLE_EQ(signedDistance(s, {5.0, 6.0}), 5.0);  // to corner (2, 2)
  EXPECT_DOUBLE_EQ(signedDistance(s, {2.0, 1.0}), 0.0);
  EXPECT_DOUBLE_EQ(signedDistance(s, {-0.25, 1.0}), 0.25);
}

TEST(Polygon, ConvexDistanceAgreesWithSampling) {
  const std::uint64_t seed = 5;
  SCOPED_TRACE(seed);
  test::Rng rng(seed);
  int touching = 0;
  int apart = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Polygon a = randomConvex(rng, 3 + rng.below(12), 1.0);
    Polygon b0 = randomConvex(rng, 3 + rng.below(12), 1.0);
    Polygon b;
    ASSERT_EQ(transformPolygon({rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)}, b0, b),
              Status::kOk);
    const double d = convexDistance(a, b);
    // Distances are attained between a vertex and an edge: brute force.
    double brute = std::numeric_limits<double>::infinity();
    for (const Vec2& p : a) brute = std::fmin(brute, std::fmax(0.0, signedDistance(b, p)));
    for (const Vec2& p : b) brute = std::fmin(brute, std::fmax(0.0, signedDistance(a, p)));
    if (d == 0.0) {
      ++touching;
    } else {
      ++apart;
      EXPECT_NEAR(d, brute, 1e-12) << trial;
    }
  }
  EXPECT_GT(touching, 10);
  EXPECT_GT(apart, 10);
  EXPECT_DOUBLE_EQ(convexDistance(square(0, 0, 1), square(3, 0, 1)), 2.0);
  EXPECT_EQ(convexDistance(square(0, 0, 1), square(1, 1, 1)), 0.0);  // touching corner
}

}  // namespace
}  // namespace namo::geometry
