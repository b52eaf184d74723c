#include "core/geometry/intersect.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "tests/geometry/geometry_fixtures.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::geometry {
namespace {

using common::Status;

Polygon rect(double x0, double y0, double x1, double y1) {
  Polygon p;
  EXPECT_EQ(p.pushBack({x0, y0}), Status::kOk);
  EXPECT_EQ(p.pushBack({x1, y0}), Status::kOk);
  EXPECT_EQ(p.pushBack({x1, y1}), Status::kOk);
  EXPECT_EQ(p.pushBack({x0, y1}), Status::kOk);
  return p;
}

TEST(IntersectSat, ExactTouchingAndSeparated) {
  EXPECT_TRUE(intersectSat(rect(0, 0, 1, 1), rect(1, 0, 2, 1)));   // shared edge
  EXPECT_TRUE(intersectSat(rect(0, 0, 1, 1), rect(1, 1, 2, 2)));   // shared corner
  EXPECT_FALSE(intersectSat(rect(0, 0, 1, 1), rect(1.0000000000000002, 0, 2, 1)));
  EXPECT_TRUE(intersectSat(rect(0, 0, 3, 3), rect(1, 1, 2, 2)));   // containment
  // Diamond against a square's corner: separated only along the diamond's edge.
  Polygon diamond;
  ASSERT_EQ(diamond.pushBack({2, 0}), Status::kOk);
  ASSERT_EQ(diamond.pushBack({3, 1}), Status::kOk);
  ASSERT_EQ(diamond.pushBack({2, 2}), Status::kOk);
  ASSERT_EQ(diamond.pushBack({1, 1}), Status::kOk);
  EXPECT_FALSE(intersectSat(rect(0, 0, 1.45, 0.45), diamond));
  EXPECT_TRUE(intersectSat(rect(0, 0, 1.5, 0.5), diamond));        // touches the edge
}

TEST(IntersectSat, PointsAndSegments) {
  Polygon pt;
  ASSERT_EQ(pt.pushBack({0.5, 0.5}), Status::kOk);
  EXPECT_TRUE(intersectSat(pt, rect(0, 0, 1, 1)));
  EXPECT_FALSE(intersectSat(pt, rect(0.6, 0, 1, 1)));
  Polygon s1;
  ASSERT_EQ(s1.pushBack({0, 0}), Status::kOk);
  ASSERT_EQ(s1.pushBack({1, 1}), Status::kOk);
  Polygon s2;
  ASSERT_EQ(s2.pushBack({2, 2}), Status::kOk);
  ASSERT_EQ(s2.pushBack({3, 3}), Status::kOk);
  EXPECT_FALSE(intersectSat(s1, s2));  // collinear, disjoint
  Polygon cross;
  ASSERT_EQ(cross.pushBack({0, 1}), Status::kOk);
  ASSERT_EQ(cross.pushBack({1, 0}), Status::kOk);
  EXPECT_TRUE(intersectSat(s1, cross));
  EXPECT_TRUE(intersectSat(s1, rect(0.9, -5, 5, 0.95)));  // segment enters the box
}

TEST(IntersectCcd, AgreesWithSatOnRandomPairs) {
  const std::uint64_t seed = 31337;
  SCOPED_TRACE(seed);
  test::Rng rng(seed);
  int hits = 0;
  int nearMisses = 0;
  int disagreeGjk = 0;
  int disagreeMpr = 0;
  const int kPairs = 4000;
  for (int trial = 0; trial < kPairs; ++trial) {
    // One draw per statement: argument evaluation order differs between compilers.
    const std::size_t na = 3 + rng.below(20);
    const double sa = rng.uniform(0.1, 1.0);
    const Polygon a = test::randomConvexPolygon(rng, na, sa);
    const std::size_t nb = 3 + rng.below(20);
    const double sb = rng.uniform(0.1, 1.0);
    const Vec2 cb = rng.inBox(-1.2, 1.2);
    const Polygon b = test::randomConvexPolygon(rng, nb, sb, cb);
    const bool sat = intersectSat(a, b);
    const double gap = convexDistance(a, b);
    hits += sat ? 1 : 0;
    const bool gjk = intersectCcd(a, b, {CcdMethod::kGjk, 100, 1e-9});
    const bool mpr = intersectCcd(a, b, {CcdMethod::kMpr, 100, 1e-9});
    if (sat || gap > 1e-6) {
      // Clear cases: exact agreement required. Overlaps are "clear" for GJK
      // as long as their penetration is not tiny; count rather than fail
      // when sat is true but barely.
      if (gjk != sat) ++disagreeGjk;
      if (mpr != sat) ++disagreeMpr;
    } else {
      ++nearMisses;
    }
  }
  std::printf("pairs %d  intersecting %d  near misses (gap < 1 um) %d  GJK disagreements %d  "
              "MPR disagreements %d\n", kPairs, hits, nearMisses, disagreeGjk, disagreeMpr);
  EXPECT_GT(hits, kPairs / 5);
  EXPECT_GT(kPairs - hits, kPairs / 5);
  EXPECT_EQ(disagreeGjk, 0);
  EXPECT_EQ(disagreeMpr, 0);
}

TEST(IntersectCcd, EmptyNeverIntersects) {
  Polygon empty;
  EXPECT_FALSE(intersectCcd(empty, rect(0, 0, 1, 1)));
  EXPECT_FALSE(intersectSat(empty, rect(0, 0, 1, 1)));
}

TEST(Intersect, NoHeapAllocation) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  test::Rng rng(2);
  const Polygon a = test::randomConvexPolygon(rng, 30, 1.0);
  const Polygon b = test::randomConvexPolygon(rng, 30, 1.0, {0.5, 0.5});
  ::namo::test::AllocationCounter counter;
  const bool g = intersectCcd(a, b, {CcdMethod::kGjk, 100, 1e-9});
  const bool m = intersectCcd(a, b, {CcdMethod::kMpr, 100, 1e-9});
  const bool s = intersectSat(a, b);
  const double d = convexDistance(a, b);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(g && m && s);
  EXPECT_EQ(d, 0.0);
}

}  // namespace
}  // namespace namo::geometry
