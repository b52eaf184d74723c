#include "core/common/dmath.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "core/common/hash.hpp"

namespace namo::common {
namespace {

// Distance in units in the last place between two finite doubles.
std::int64_t ulps(double a, double b) {
  std::int64_t ia = 0;
  std::int64_t ib = 0;
  std::memcpy(&ia, &a, 8);
  std::memcpy(&ib, &b, 8);
  if (ia < 0) ia = std::numeric_limits<std::int64_t>::min() - ia;
  if (ib < 0) ib = std::numeric_limits<std::int64_t>::min() - ib;
  return ia > ib ? ia - ib : ib - ia;
}

TEST(DMath, SinCosWithinTwoUlpOfLibmOverRobotAngles) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-100.0, 100.0);
  for (int i = 0; i < 200000; ++i) {
    const double x = angle(rng);
    const double s = dsin(x);
    const double c = dcos(x);
    // Near zeros of sin/cos relative ulps blow up; compare absolutely there.
    if (std::fabs(std::sin(x)) > 1e-3) {
      EXPECT_LE(ulps(s, std::sin(x)), 2) << x;
    }
    if (std::fabs(std::cos(x)) > 1e-3) {
      EXPECT_LE(ulps(c, std::cos(x)), 2) << x;
    }
    EXPECT_NEAR(s, std::sin(x), 1e-15);
    EXPECT_NEAR(c, std::cos(x), 1e-15);
  }
}

TEST(DMath, Atan2WithinTwoUlpOfLibmAndSpecialCases) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 200000; ++i) {
    const double y = u(rng);
    const double x = u(rng);
    EXPECT_LE(ulps(datan2(y, x), std::atan2(y, x)), 2) << y << " " << x;
  }
  const double inf = std::numeric_limits<double>::infinity();
  const double cases[][2] = {{0.0, 1.0}, {-0.0, 1.0}, {0.0, -1.0}, {-0.0, -1.0}, {1.0, 0.0},
                             {-1.0, 0.0}, {inf, inf}, {-inf, -inf}, {1.0, inf}, {1.0, -inf},
                             {inf, 1.0}, {1e300, 1e-300}, {1e-300, 1e300}};
  for (const auto& c : cases) {
    const double got = datan2(c[0], c[1]);
    const double want = std::atan2(c[0], c[1]);
    EXPECT_EQ(std::signbit(got), std::signbit(want)) << c[0] << " " << c[1];
    EXPECT_LE(ulps(got, want), 1) << c[0] << " " << c[1];
  }
  EXPECT_TRUE(std::isnan(datan2(std::nan(""), 1.0)));
}

TEST(DMath, RejectsNonFiniteAndWrapsAngles) {
  EXPECT_TRUE(std::isnan(dsin(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(dcos(std::nan(""))));
  EXPECT_TRUE(std::isnan(dsin(1e12)));
  EXPECT_DOUBLE_EQ(wrapAngle(3.0 * kPi / 2.0), -kPi / 2.0);
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), -kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), -kPi);
  EXPECT_NEAR(wrapAngle(20.0), 20.0 - 3.0 * kTwoPi, 1e-14);
}

// Same bits on every target: the hash of a fixed sweep is a constant.
TEST(DMath, SweepHashIsTargetIndependent) {
  Hash64 h;
  for (int i = -5000; i <= 5000; ++i) {
    const double x = i * 0.01237;
    h.add(dsin(x));
    h.add(dcos(x));
    h.add(datan2(x, 1.0 + 0.5 * x));
  }
  EXPECT_EQ(h.value(), 0x9488038e3459a09cULL) << std::hex << h.value();
}

}  // namespace
}  // namespace namo::common
