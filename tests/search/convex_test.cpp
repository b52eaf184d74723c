// Exact planar helpers of core/search: hull, distances, separating-axis gap.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "core/search/convex.hpp"

namespace namo::search {
namespace {

using Poly = common::FixedVector<Vec2, 64>;

Poly square(double x0, double y0, double x1, double y1) {
  const Vec2 pts[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  Poly p;
  EXPECT_EQ(convexHull(pts, 4, p), common::Status::kOk);
  return p;
}

ConvexRef ref(const Poly& p, Vec2 off = {}) { return {p.data(), p.size(), off}; }

TEST(Convex, HullIsCcwDropsInteriorAndCollinearPoints) {
  const Vec2 pts[] = {{0, 0}, {1, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}, {0, 1}, {2, 2}};
  Poly h;
  ASSERT_EQ(convexHull(pts, 8, h), common::Status::kOk);
  ASSERT_EQ(h.size(), 4U);
  EXPECT_GT(polygonArea(h.data(), h.size()), 3.999);
  EXPECT_NEAR(polygonArea(h.data(), h.size()), 4.0, 1e-12);
  const Vec2 c = polygonCentroid(h.data(), h.size());
  EXPECT_NEAR(c.x, 1.0, 1e-12);
  EXPECT_NEAR(c.y, 1.0, 1e-12);
}

TEST(Convex, HullRejectsDegenerateAndNaN) {
  const Vec2 line[] = {{0, 0}, {1, 1}, {2, 2}};
  Poly h;
  EXPECT_EQ(convexHull(line, 3, h), common::Status::kDegenerate);
  const Vec2 bad[] = {{0, 0}, {1, 0}, {0, std::nan("")}};
  EXPECT_EQ(convexHull(bad, 3, h), common::Status::kInvalidArgument);
  Vec2 many[300];
  for (int i = 0; i < 300; ++i) many[i] = {std::cos(i * 0.02), std::sin(i * 0.02)};
  EXPECT_EQ(convexHull(many, 300, h), common::Status::kCapacityExceeded);
}

TEST(Convex, PointAndSegmentDistances) {
  const Poly s = square(0, 0, 1, 1);
  EXPECT_EQ(distanceToConvex(ref(s), {0.5, 0.5}), 0.0);
  EXPECT_NEAR(distanceToConvex(ref(s), {2.0, 0.5}), 1.0, 1e-12);
  EXPECT_NEAR(distanceToConvex(ref(s), {2.0, 2.0}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(distanceToConvex(ref(s, {1.0, 0.0}), {2.5, 0.5}), 0.5, 1e-12);
  // A segment passing over the square touches it; one beside it does not.
  EXPECT_EQ(segmentDistanceToConvex(ref(s), {-1, 0.5}, {2, 0.5}), 0.0);
  EXPECT_NEAR(segmentDistanceToConvex(ref(s), {-1, 1.3}, {2, 1.3}), 0.3, 1e-12);
  // Its closest point is a polygon vertex, not an endpoint.
  EXPECT_NEAR(segmentDistanceToConvex(ref(s), {1.2, 2.0}, {2.0, 1.2}), std::sqrt(2.0) * 0.6, 1e-12);
}

TEST(Convex, GapIsPositiveOnlyWhenDisjointAndBoundsTheDistance) {
  const Poly a = square(0, 0, 1, 1);
  const Poly b = square(1.5, 0.2, 2.0, 0.8);
  EXPECT_NEAR(convexGap(ref(a), ref(b)), 0.5, 1e-12);
  EXPECT_LE(convexGap(ref(a), ref(b, {-0.5, 0.0})), 0.0);  // touching
  EXPECT_LT(convexGap(ref(a), ref(b, {-1.0, 0.0})), 0.0);  // overlapping
  // Seeded property: gap > 0 implies no vertex of one inside the other and a
  // point distance at least the gap.
  std::uint64_t state = 12345;
  std::printf("seed %" PRIu64 "\n", state);
  auto next = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int i = 0; i < 500; ++i) {
    const Vec2 off{next() * 3.0 - 1.5, next() * 3.0 - 1.5};
    const double gap = convexGap(ref(a), ref(b, off));
    double minDist = 1e9;
    for (const Vec2& v : b) minDist = std::fmin(minDist, distanceToConvex(ref(a), v + off));
    for (const Vec2& v : a) minDist = std::fmin(minDist, distanceToConvex(ref(b, off), v));
    if (gap > 0.0) {
      EXPECT_GE(minDist + 1e-12, gap);
    }
    if (minDist == 0.0) {
      EXPECT_LE(gap, 0.0);
    }
  }
}

TEST(Convex, SweptHullCoversBothEnds) {
  const Poly a = square(0, 0, 1, 1);
  Poly swept;
  ASSERT_EQ(sweptHull(ref(a), {0, 0}, {2, 1}, swept), common::Status::kOk);
  EXPECT_EQ(swept.size(), 6U);
  EXPECT_NEAR(polygonArea(swept.data(), swept.size()), 1.0 + 2.0 * 1.0 + 1.0 * 1.0, 1e-12);
  EXPECT_TRUE(containsPoint(ref(swept), {2.5, 1.5}));
  EXPECT_TRUE(containsPoint(ref(swept), {1.5, 0.75}));
  EXPECT_FALSE(containsPoint(ref(swept), {2.5, 0.2}));
}

}  // namespace
}  // namespace namo::search
