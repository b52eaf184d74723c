#include "core/geometry/minkowski.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/dmath.hpp"
#include "tests/geometry/geometry_fixtures.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::geometry {
namespace {

using common::Status;

TEST(MinkowskiDisc, ContainsExactSumWithinStatedBound) {
  const std::uint64_t seed = 777;
  SCOPED_TRACE(seed);
  test::Rng rng(seed);
  CSpacePolygon cspace;
  const std::size_t segmentCounts[] = {1, 2, 4, 8};
  for (int trial = 0; trial < 200; ++trial) {
    // One draw per statement: argument evaluation order differs between compilers.
    const std::size_t n = 3 + rng.below(30);
    const double spread = rng.uniform(0.05, 2.0);
    const Vec2 centre = rng.inBox(-10, 10);
    const Polygon poly = test::randomConvexPolygon(rng, n, spread, centre);
    MinkowskiSettings settings;
    settings.robotRadius = trial % 4 == 0 ? 0.3 : rng.uniform(0.01, 1.0);
    settings.segmentsPerArc = segmentCounts[trial % 4];
    const bool adaptive = trial % 3 == 0;
    if (adaptive) settings.maxSegmentAngle = common::kPi / 8.0;
    MinkowskiResult res;
    ASSERT_EQ(minkowskiDisc(poly, settings, cspace, res), Status::kOk) << trial;
    ASSERT_TRUE(isConvexCcw(cspace)) << trial;
    const double r = settings.robotRadius;
    // Sampled points of the exact sum: discs around every vertex (their
    // union's hull is the sum).
    for (const Vec2& v : poly) {
      for (int j = 0; j < 96; ++j) {
        double s = 0.0;
        double c = 0.0;
        common::dsincos(common::kTwoPi * j / 96.0 + 0.01 * trial, &s, &c);
        ASSERT_TRUE(containsPoint(cspace, v + Vec2{c, s} * r)) << trial << " angle " << j;
      }
    }
    // Points on the offset edges, away from the vertices.
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 a = poly[i];
      const Vec2 b = poly[(i + 1) % poly.size()];
      const Vec2 d = b - a;
      const Vec2 nrm = Vec2{d.y, -d.x} * (1.0 / norm(d));
      for (int j = 1; j < 8; ++j) {
        ASSERT_TRUE(containsPoint(cspace, a + d * (j / 8.0) + nrm * r)) << trial;
      }
    }
    // Over-approximation: no vertex farther than stated from the exact sum,
    // and the stated figure within the analytic worst case (180 deg arc).
    for (const Vec2& v : cspace) {
      ASSERT_LE(signedDistance(poly, v) - r, res.maxOverApproximation + 1e-12) << trial;
    }
    const double m = static_cast<double>(settings.segmentsPerArc);
    if (adaptive) {
      ASSERT_LE(res.maxOverApproximation, r * (1.0 / common::dcos(common::kPi / 16.0) - 1.0) + 1e-12);
      ASSERT_LE(cspace.size(), poly.size() + 16);  // sum of ceil(theta / (pi / 8))
    } else if (settings.segmentsPerArc > 1) {
      ASSERT_LE(res.maxOverApproximation, r * (1.0 / common::dcos(common::kHalfPi / m) - 1.0) + 1e-12);
    }
  }
}

TEST(MinkowskiDisc, BoxCornersDefaultSettings) {
  Polygon box;
  ASSERT_EQ(box.pushBack({0, 0}), Status::kOk);
  ASSERT_EQ(box.pushBack({1, 0}), Status::kOk);
  ASSERT_EQ(box.pushBack({1, 2}), Status::kOk);
  ASSERT_EQ(box.pushBack({0, 2}), Status::kOk);
  CSpacePolygon cspace;
  MinkowskiResult res;
  ASSERT_EQ(minkowskiDisc(box, MinkowskiSettings{}, cspace, res), Status::kOk);
  EXPECT_EQ(cspace.size(), 16u);  // 4 corners x 4 segments
  // 90 deg corners, 4 segments: 0.3 (1 / cos(11.25 deg) - 1) = 5.9 mm.
  EXPECT_NEAR(res.maxOverApproximation, 0.3 * (1.0 / std::cos(common::kPi / 16.0) - 1.0), 1e-9);
  // Area between the exact sum's (2 + 2 * 3 * 0.3 + pi 0.09) and a bit more.
  const double exact = 2.0 + 2.0 * 3.0 * 0.3 + common::kPi * 0.09;
  EXPECT_GT(signedArea(cspace), exact);
  EXPECT_LT(signedArea(cspace), exact * 1.01);
}

TEST(MinkowskiDisc, RejectsBadInput) {
  Polygon cw;
  ASSERT_EQ(cw.pushBack({0, 0}), Status::kOk);
  ASSERT_EQ(cw.pushBack({0, 1}), Status::kOk);
  ASSERT_EQ(cw.pushBack({1, 0}), Status::kOk);
  CSpacePolygon out;
  MinkowskiResult res;
  EXPECT_EQ(minkowskiDisc(cw, MinkowskiSettings{}, out, res), Status::kInvalidArgument);
  Polygon tri;
  ASSERT_EQ(tri.pushBack({0, 0}), Status::kOk);
  ASSERT_EQ(tri.pushBack({1, 0}), Status::kOk);
  ASSERT_EQ(tri.pushBack({0, 1}), Status::kOk);
  MinkowskiSettings s;
  s.robotRadius = std::nan("");
  EXPECT_EQ(minkowskiDisc(tri, s, out, res), Status::kInvalidArgument);
  s.robotRadius = 0.3;
  s.segmentsPerArc = 0;
  EXPECT_EQ(minkowskiDisc(tri, s, out, res), Status::kInvalidArgument);
  s.segmentsPerArc = 4;
  common::FixedVector<Vec2, 8> small;
  EXPECT_EQ(minkowskiDisc(tri, s, small, res), Status::kCapacityExceeded);
  EXPECT_TRUE(small.empty());
  s.robotRadius = 0.0;
  ASSERT_EQ(minkowskiDisc(tri, s, out, res), Status::kOk);
  EXPECT_EQ(out.size(), 3u);
}

TEST(MinkowskiDisc, NoHeapAllocation) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  test::Rng rng(11);
  const Polygon poly = test::randomConvexPolygon(rng, 40, 1.0);
  CSpacePolygon out;
  MinkowskiResult res;
  ::namo::test::AllocationCounter counter;
  ASSERT_EQ(minkowskiDisc(poly, MinkowskiSettings{}, out, res), Status::kOk);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::geometry
