#include "core/geometry/hull.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/geometry/predicates.hpp"
#include "tests/geometry/test_random.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::geometry {
namespace {

using common::Status;

// Test-only heap copies of the large workspaces (tests may allocate).
struct Buffers {
  HullWorkspace hull;
  BfpWorkspace bfp;
  Vec2 points[limits::kMaxHullInputPoints + 1];
};

std::unique_ptr<Buffers> makeBuffers() { return std::make_unique<Buffers>(); }

bool isInputPoint(const Vec2& v, const Vec2* pts, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (pts[i] == v) return true;
  }
  return false;
}

// Fills pts with one of several families, including degenerate ones.
std::size_t randomSet(test::Rng& rng, Vec2* pts, int family) {
  const std::size_t n = 3 + rng.below(300);
  for (std::size_t i = 0; i < n; ++i) {
    switch (family) {
      case 0:  // uniform square
        pts[i] = rng.inBox(-1.0, 1.0);
        break;
      case 1:  // lattice: many collinear triples and duplicates
        pts[i] = {static_cast<double>(rng.below(7)), static_cast<double>(rng.below(5))};
        break;
      case 2: {  // on a circle: every point a hull vertex
        double s = 0.0;
        double c = 0.0;
        common::dsincos(rng.uniform(0.0, common::kTwoPi), &s, &c);
        pts[i] = {3.0 + c, -2.0 + s};
        break;
      }
      case 3:  // tiny, far from the origin
        pts[i] = {1000.0 + rng.uniform(0.0, 1e-9), -500.0 + rng.uniform(0.0, 1e-9)};
        break;
      default:  // clustered duplicates
        pts[i] = i < 3 ? rng.inBox(0, 1) : pts[rng.below(3)];
        break;
    }
  }
  return n;
}

TEST(ConvexHull, SquareWithInteriorCollinearAndDuplicatePoints) {
  const Vec2 pts[] = {{0.5, 0.5}, {1, 1}, {0, 0}, {1, 0}, {0.5, 0}, {0, 1}, {1, 0.25},
                      {0, 0},     {1, 1}, {0, 0.5}, {0.25, 1}, {1, 0}, {-0.0, 1}};
  Polygon hull;
  ASSERT_EQ(convexHull(pts, std::size(pts), hull), Status::kOk);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_EQ(hull[0], (Vec2{0, 0}));  // starts at the (x, y) minimum, CCW
  EXPECT_EQ(hull[1], (Vec2{1, 0}));
  EXPECT_EQ(hull[2], (Vec2{1, 1}));
  EXPECT_EQ(hull[3], (Vec2{0, 1}));
  EXPECT_FALSE(std::signbit(hull[3].x));  // -0.0 read as +0.0
}

TEST(ConvexHull, DegenerateInvalidAndCapacity) {
  Polygon hull;
  EXPECT_EQ(convexHull(nullptr, 0, hull), Status::kDegenerate);
  EXPECT_EQ(convexHull(nullptr, 3, hull), Status::kInvalidArgument);
  const Vec2 one[] = {{1, 2}};
  EXPECT_EQ(convexHull(one, 1, hull), Status::kDegenerate);
  Vec2 same[50];
  for (auto& p : same) p = {0.3, 0.7};
  EXPECT_EQ(convexHull(same, 50, hull), Status::kDegenerate);
  Vec2 line[50];
  for (int i = 0; i < 50; ++i) line[i] = {0.125 * (i % 7), 2.0 - 0.25 * (i % 7)};  // exact doubles
  EXPECT_EQ(convexHull(line, 50, hull), Status::kDegenerate);
  EXPECT_TRUE(hull.empty());
  Vec2 bad[4] = {{0, 0}, {1, 0}, {0, 1}, {std::numeric_limits<double>::infinity(), 0}};
  EXPECT_EQ(convexHull(bad, 4, hull), Status::kInvalidArgument);
  bad[3] = {0.5, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_EQ(convexHull(bad, 4, hull), Status::kInvalidArgument);
  bad[3] = {1e200, 0.0};  // would overflow the orientation products
  EXPECT_EQ(convexHull(bad, 4, hull), Status::kInvalidArgument);

  auto buf = makeBuffers();
  EXPECT_EQ(convexHull(buf->points, limits::kMaxHullInputPoints + 1, buf->hull, hull),
            Status::kCapacityExceeded);
  EXPECT_EQ(convexHull(buf->points, limits::kMaxSmallHullInput + 1, hull), Status::kCapacityExceeded);
  // 200 points on a circle do not fit a 128-vertex Polygon.
  for (int i = 0; i < 200; ++i) {
    double s = 0.0;
    double c = 0.0;
    common::dsincos(common::kTwoPi * i / 200.0, &s, &c);
    buf->points[i] = {c, s};
  }
  EXPECT_EQ(convexHull(buf->points, 200, buf->hull, hull), Status::kCapacityExceeded);
  EXPECT_TRUE(hull.empty());
  common::FixedVector<Vec2, 256> big;
  EXPECT_EQ(convexHull(buf->points, 200, buf->hull, big), Status::kOk);
  EXPECT_EQ(big.size(), 200u);
}

TEST(ConvexHull, RandomSetsPropertiesAndOrderInvariance) {
  const std::uint64_t seed = 1234;
  SCOPED_TRACE(seed);
  test::Rng rng(seed);
  auto buf = makeBuffers();
  Vec2 shuffled[400];
  common::FixedVector<Vec2, 512> hull;
  common::FixedVector<Vec2, 512> hull2;
  int ok = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = randomSet(rng, buf->points, trial % 5);
    const Status st = convexHull(buf->points, n, buf->hull, hull);
    if (st != Status::kOk) {
      ASSERT_EQ(st, Status::kDegenerate) << trial;
      continue;
    }
    ++ok;
    ASSERT_TRUE(isConvexCcw(hull)) << trial;
    for (const Vec2& v : hull) ASSERT_TRUE(isInputPoint(v, buf->points, n));
    for (std::size_t i = 0; i < n; ++i) ASSERT_TRUE(containsPoint(hull, buf->points[i])) << trial;
    // Same set in another order: the same bits.
    std::copy(buf->points, buf->points + n, shuffled);
    for (std::size_t i = n; i > 1; --i) std::swap(shuffled[i - 1], shuffled[rng.below(i)]);
    ASSERT_EQ(convexHull(shuffled, n, buf->hull, hull2), Status::kOk);
    ASSERT_EQ(hull.size(), hull2.size());
    for (std::size_t i = 0; i < hull.size(); ++i) ASSERT_EQ(hull[i], hull2[i]);
    if (n <= limits::kMaxSmallHullInput) {
      ASSERT_EQ(convexHull(shuffled, n, hull2), Status::kOk);
      ASSERT_EQ(hull.size(), hull2.size());
    }
    ASSERT_EQ(convexHullInPlace(shuffled, n, hull2), Status::kOk);
    ASSERT_EQ(hull.size(), hull2.size());
  }
  EXPECT_GT(ok, 250);
}

TEST(ApproximateHull, BoundHoldsAndHullIsInsideExact) {
  const std::uint64_t seed = 4321;
  SCOPED_TRACE(seed);
  test::Rng rng(seed);
  auto buf = makeBuffers();
  common::FixedVector<Vec2, 1024> approx;
  common::FixedVector<Vec2, 512> exact;
  common::FixedVector<Vec2, 1024> grown;
  double worstRatio = 0.0;
  int ok = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = randomSet(rng, buf->points, trial % 5);
    BfpSettings settings;
    settings.relativeTolerance = trial % 2 == 0 ? 0.01 : 0.1;
    BfpResult res;
    const Status st = approximateHull(buf->points, n, settings, buf->bfp, approx, res);
    if (st != Status::kOk) {
      ASSERT_EQ(st, Status::kDegenerate) << trial;
      continue;
    }
    ++ok;
    ASSERT_TRUE(isConvexCcw(approx)) << trial;
    ASSERT_EQ(convexHull(buf->points, n, buf->hull, exact), Status::kOk) << trial;
    for (const Vec2& v : approx) {
      ASSERT_TRUE(isInputPoint(v, buf->points, n));
      ASSERT_TRUE(containsPoint(exact, v));
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double d = signedDistance(approx, buf->points[i]);
      ASSERT_LE(d, res.bound) << trial << " point " << i;
      if (res.bound > 0.0) worstRatio = std::max(worstRatio, d / res.bound);
    }
    // Grown by its bound it holds every point, hence the exact hull.
    ASSERT_EQ(growConvexPolygon(approx, res.bound, grown), Status::kOk);
    ASSERT_TRUE(isConvexCcw(grown)) << trial;
    for (const Vec2& v : exact) ASSERT_TRUE(containsPoint(grown, v)) << trial;
  }
  EXPECT_GT(ok, 180);
  std::printf("BFP worst distance / bound over %d sets: %.3f\n", ok, worstRatio);
}

TEST(ApproximateHull, StripsFromToleranceAndCoarsening) {
  auto buf = makeBuffers();
  const std::size_t n = 1000;
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0.0;
    double c = 0.0;
    common::dsincos(common::kTwoPi * static_cast<double>(i) / static_cast<double>(n), &s, &c);
    buf->points[i] = {2.0 * c, 2.0 * s};
  }
  common::FixedVector<Vec2, 512> big;
  BfpResult res;
  ASSERT_EQ(approximateHull(buf->points, n, BfpSettings{}, buf->bfp, big, res), Status::kOk);
  EXPECT_EQ(res.strips, 100u);  // 1% of the 4 m extent over a 4 m x range
  EXPECT_NEAR(res.bound, 0.04, 1e-9);
  common::FixedVector<Vec2, 24> small;
  ASSERT_EQ(approximateHull(buf->points, n, BfpSettings{}, buf->bfp, small, res), Status::kOk);
  EXPECT_LE(res.strips, 11u);  // 2 k + 4 candidates at most
  EXPECT_GT(res.bound, 0.3);
  for (std::size_t i = 0; i < n; ++i) ASSERT_LE(signedDistance(small, buf->points[i]), res.bound);
  BfpSettings strict;
  strict.coarsenToFit = false;
  EXPECT_EQ(approximateHull(buf->points, n, strict, buf->bfp, small, res), Status::kCapacityExceeded);
  BfpSettings absolute;
  absolute.absoluteTolerance = 0.5;
  ASSERT_EQ(approximateHull(buf->points, n, absolute, buf->bfp, big, res), Status::kOk);
  EXPECT_EQ(res.strips, 8u);
  BfpSettings bad;
  bad.relativeTolerance = 0.0;
  EXPECT_EQ(approximateHull(buf->points, n, bad, buf->bfp, big, res), Status::kInvalidArgument);
  // An x extent of denormal size: the strip scale overflows to infinity,
  // which must not reach an undefined float-to-integer conversion.
  const Vec2 thin[] = {{0, 0}, {1e-310, 1}, {0, 2}, {5e-311, 0.5}};
  ASSERT_EQ(approximateHull(thin, 4, BfpSettings{}, buf->bfp, big, res), Status::kOk);
  EXPECT_EQ(res.strips, 1u);
  Vec2 line[3] = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_EQ(approximateHull(line, 3, BfpSettings{}, buf->bfp, big, res), Status::kDegenerate);
}

TEST(GrowConvexPolygon, ContainsOffsetWithinStatedOverApproximation) {
  Polygon tri;
  ASSERT_EQ(tri.pushBack({0, 0}), Status::kOk);
  ASSERT_EQ(tri.pushBack({4, 0}), Status::kOk);
  ASSERT_EQ(tri.pushBack({0, 0.2}), Status::kOk);  // sharp corner at (4, 0)
  common::FixedVector<Vec2, 16> out;
  const double d = 0.5;
  ASSERT_EQ(growConvexPolygon(tri, d, out), Status::kOk);
  EXPECT_TRUE(isConvexCcw(out));
  // Every point at distance d from the triangle is inside.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 360; ++j) {
      double s = 0.0;
      double c = 0.0;
      common::dsincos(common::kTwoPi * j / 360.0, &s, &c);
      ASSERT_TRUE(containsPoint(out, tri[static_cast<std::size_t>(i)] + Vec2{c, s} * d));
    }
  }
  // No vertex farther than 1.415 d from the triangle.
  for (const Vec2& v : out) EXPECT_LE(signedDistance(tri, v), 1.415 * d);
  EXPECT_EQ(growConvexPolygon(tri, -1.0, out), Status::kInvalidArgument);
  common::FixedVector<Vec2, 3> tiny;
  EXPECT_EQ(growConvexPolygon(tri, d, tiny), Status::kCapacityExceeded);
}

TEST(SimplifyConvex, DropsNearlyCollinearVerticesWithinTolerance) {
  Polygon p;
  ASSERT_EQ(p.pushBack({0, 0}), Status::kOk);
  ASSERT_EQ(p.pushBack({0.5, -1e-6}), Status::kOk);  // slightly convex: kept by the exact hull
  ASSERT_EQ(p.pushBack({1, 0}), Status::kOk);
  ASSERT_EQ(p.pushBack({1, 1}), Status::kOk);
  ASSERT_EQ(p.pushBack({0.5, 1.0 + 2e-6}), Status::kOk);
  ASSERT_EQ(p.pushBack({0, 1}), Status::kOk);
  ASSERT_TRUE(isConvexCcw(p));
  Polygon out;
  ASSERT_EQ(simplifyConvex(p, 1e-5, out), Status::kOk);
  EXPECT_EQ(out.size(), 4u);
  ASSERT_EQ(simplifyConvex(p, 1.5e-6, out), Status::kOk);
  EXPECT_EQ(out.size(), 5u);  // the 2e-6 bump stays
  ASSERT_EQ(simplifyConvex(p, 0.0, out), Status::kOk);
  EXPECT_EQ(out.size(), 6u);
  EXPECT_EQ(simplifyConvex(p, -1.0, out), Status::kInvalidArgument);
  EXPECT_EQ(simplifyConvex(p, 1e-5, p), Status::kInvalidArgument);

  const std::uint64_t seed = 808;
  SCOPED_TRACE(seed);
  test::Rng rng(seed);
  auto buf = makeBuffers();
  common::FixedVector<Vec2, 512> hull;
  common::FixedVector<Vec2, 512> simple;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = randomSet(rng, buf->points, 2);  // circle: every point a vertex
    ASSERT_EQ(convexHull(buf->points, n, buf->hull, hull), Status::kOk);
    const double tol = rng.uniform(0.0, 0.05);
    ASSERT_EQ(simplifyConvex(hull, tol, simple), Status::kOk);
    ASSERT_TRUE(isConvexCcw(simple));
    ASSERT_LE(simple.size(), hull.size());
    for (const Vec2& v : simple) ASSERT_TRUE(isInputPoint(v, hull.data(), hull.size()));
    for (const Vec2& v : hull) ASSERT_LE(signedDistance(simple, v), tol + 1e-15) << trial;
  }
}

TEST(ConvexHull, NoHeapAllocation) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  auto buf = makeBuffers();
  test::Rng rng(3);
  for (int i = 0; i < 2000; ++i) buf->points[i] = rng.inBox(-1, 1);
  Polygon hull;
  common::FixedVector<Vec2, 512> grown;
  BfpResult res;
  ::namo::test::AllocationCounter counter;
  ASSERT_EQ(convexHull(buf->points, 2000, buf->hull, hull), Status::kOk);
  ASSERT_EQ(convexHull(buf->points, 200, hull), Status::kOk);
  ASSERT_EQ(approximateHull(buf->points, 2000, BfpSettings{}, buf->bfp, hull, res), Status::kOk);
  ASSERT_EQ(growConvexPolygon(hull, res.bound, grown), Status::kOk);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::geometry
