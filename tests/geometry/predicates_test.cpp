#include "core/geometry/predicates.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>

#include "tests/geometry/test_random.hpp"

namespace namo::geometry {
namespace {

// Exact reference: coordinates are integers times 2^-40, so the determinant
// scaled by 2^80 is an integer that fits in __int128.
int orientReference(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by,
                    std::int64_t cx, std::int64_t cy) {
  const __int128 det = static_cast<__int128>(bx - ax) * (cy - ay) -
                       static_cast<__int128>(by - ay) * (cx - ax);
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

constexpr double kUnit = 1.0 / 1099511627776.0;  // 2^-40

TEST(Orient2d, BasicTurns) {
  EXPECT_EQ(orient2d({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(orient2d({0, 0}, {0, 1}, {1, 0}), -1);
  EXPECT_EQ(orient2d({0, 0}, {1, 1}, {2, 2}), 0);
  EXPECT_EQ(orient2d({1, 1}, {1, 1}, {3, 7}), 0);
}

// Nearly collinear triples: a on the 2^-53 lattice near (0.5, 0.5), b = (12,
// 12), c = (24, 24) (Shewchuk's example), where the naive double
// determinant has the wrong sign in a sizeable fraction of cases.
TEST(Orient2d, ExactOnNearlyCollinearLattice) {
  const std::uint64_t seed = 20261213;
  SCOPED_TRACE(seed);
  test::Rng rng(seed);
  constexpr double kFine = 1.0 / 9007199254740992.0;  // 2^-53
  const std::int64_t one = std::int64_t{1} << 53;
  int naiveWrong = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const std::int64_t ax = one / 2 + static_cast<std::int64_t>(rng.below(256));
    const std::int64_t ay = one / 2 + static_cast<std::int64_t>(rng.below(256));
    const std::int64_t bx = 12 * one;
    const std::int64_t cx = 24 * one;
    const Vec2 a{static_cast<double>(ax) * kFine, static_cast<double>(ay) * kFine};
    const Vec2 b{12.0, 12.0};
    const Vec2 c{24.0, 24.0};
    const int ref = orientReference(ax, ay, bx, bx, cx, cx);
    ASSERT_EQ(orient2d(a, b, c), ref) << "trial " << trial;
    ASSERT_EQ(orient2d(b, c, a), ref);
    ASSERT_EQ(orient2d(b, a, c), -ref);
    const double naive = (a.x - c.x) * (b.y - c.y) - (a.y - c.y) * (b.x - c.x);
    const int naiveSign = naive > 0 ? 1 : (naive < 0 ? -1 : 0);
    if (naiveSign != ref) ++naiveWrong;
  }
  // The exact path is exercised: the plain determinant is often wrong here.
  std::printf("naive determinant wrong in %d of 5000 cases\n", naiveWrong);
  EXPECT_GT(naiveWrong, 250);
}

TEST(Orient2d, RandomAgreesWithIntegerReference) {
  const std::uint64_t seed = 7;
  SCOPED_TRACE(seed);
  test::Rng rng(seed);
  for (int trial = 0; trial < 5000; ++trial) {
    std::int64_t v[6];
    for (auto& x : v) x = static_cast<std::int64_t>(rng.below(std::uint64_t{1} << 44)) - (std::int64_t{1} << 43);
    if (trial % 3 == 0) {  // force exact collinearity: c = a + 2 (b - a)
      v[4] = v[0] + 2 * (v[2] - v[0]);
      v[5] = v[1] + 2 * (v[3] - v[1]);
    }
    const Vec2 a{static_cast<double>(v[0]) * kUnit, static_cast<double>(v[1]) * kUnit};
    const Vec2 b{static_cast<double>(v[2]) * kUnit, static_cast<double>(v[3]) * kUnit};
    const Vec2 c{static_cast<double>(v[4]) * kUnit, static_cast<double>(v[5]) * kUnit};
    ASSERT_EQ(orient2d(a, b, c), orientReference(v[0], v[1], v[2], v[3], v[4], v[5])) << trial;
  }
}

}  // namespace
}  // namespace namo::geometry
