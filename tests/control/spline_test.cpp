#include "core/control/spline.hpp"

#include <gtest/gtest.h>

#include "tests/support/alloc_counter.hpp"

namespace namo::control {
namespace {

using common::Status;

TEST(Spline, RestToRestIsTheSmoothstepCubic) {
  PositionSpline s;
  const Eigen::Vector3d a(0.1, -0.2, 0.3), b(0.5, 0.2, -0.1);
  ASSERT_EQ(s.buildRestToRest(1.0, a, 3.0, b), Status::kOk);
  for (double t = 1.0; t <= 3.0; t += 0.125) {
    const double u = (t - 1.0) / 2.0;
    Eigen::Vector3d y, dy;
    s.evaluate(t, y, &dy);
    EXPECT_LT((y - (a + (b - a) * (3 * u * u - 2 * u * u * u))).norm(), 1e-14) << t;
    EXPECT_LT((dy - (b - a) * (6 * u - 6 * u * u) / 2.0).norm(), 1e-13) << t;
  }
  Eigen::Vector3d y, dy;
  s.evaluate(0.0, y, &dy);
  EXPECT_EQ(y, a);
  EXPECT_EQ(dy.norm(), 0.0);
  s.evaluate(10.0, y);
  EXPECT_EQ(y, b);
}

TEST(Spline, InterpolatesKnotsWithContinuousDerivatives) {
  using S1 = CubicSpline<1>;
  S1 s;
  const double t[5] = {0.0, 0.5, 1.5, 2.0, 3.0};
  S1::Point y[5];
  const double v[5] = {0.0, 1.0, -0.5, 0.25, 2.0};
  for (int i = 0; i < 5; ++i) y[i](0) = v[i];
  S1::Point v0, v1;
  v0(0) = 0.5;
  v1(0) = -1.0;
  ASSERT_EQ(s.build(t, y, 5, v0, v1), Status::kOk);
  for (int i = 0; i < 5; ++i) {
    S1::Point p;
    s.evaluate(t[i], p);
    EXPECT_NEAR(p(0), v[i], 1e-14);
  }
  const double e = 1e-7;
  for (int i = 1; i < 4; ++i) {
    S1::Point pa, pb, da, db, aa, ab;
    s.evaluate(t[i] - e, pa, &da, &aa);
    s.evaluate(t[i] + e, pb, &db, &ab);
    EXPECT_NEAR(da(0), db(0), 1e-5);
    EXPECT_NEAR(aa(0), ab(0), 1e-5);
  }
  // End velocities as requested.
  S1::Point p, d;
  s.evaluate(1e-9, p, &d);
  EXPECT_NEAR(d(0), 0.5, 1e-6);
  s.evaluate(3.0 - 1e-9, p, &d);
  EXPECT_NEAR(d(0), -1.0, 1e-6);
}

TEST(Spline, ReproducesACubicExactly) {
  // A clamped spline through samples of a cubic with its true end slopes is
  // that cubic.
  using S1 = CubicSpline<1>;
  auto f = [](double x) { return 0.3 * x * x * x - x * x + 0.5 * x + 2.0; };
  auto df = [](double x) { return 0.9 * x * x - 2.0 * x + 0.5; };
  double t[6];
  S1::Point y[6];
  for (int i = 0; i < 6; ++i) {
    t[i] = 0.4 * i + 0.05 * i * i;
    y[i](0) = f(t[i]);
  }
  S1::Point v0, v1;
  v0(0) = df(t[0]);
  v1(0) = df(t[5]);
  S1 s;
  ASSERT_EQ(s.build(t, y, 6, v0, v1), Status::kOk);
  for (double x = 0.0; x <= t[5]; x += 0.01) {
    S1::Point p;
    s.evaluate(x, p);
    EXPECT_NEAR(p(0), f(x), 1e-12) << x;
  }
}

TEST(Spline, JointSpaceAndBadInput) {
  JointSpline s;
  JointSpline::Point a = JointSpline::Point::Zero(), b = JointSpline::Point::Constant(0.5);
  EXPECT_EQ(s.buildRestToRest(0.0, a, 0.0, b), Status::kInvalidArgument);  // zero duration
  EXPECT_FALSE(s.valid());
  a(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(s.buildRestToRest(0.0, a, 1.0, b), Status::kInvalidArgument);
  double t[limits::kMaxSplineKnots + 1];
  JointSpline::Point y[limits::kMaxSplineKnots + 1];
  for (std::size_t i = 0; i <= limits::kMaxSplineKnots; ++i) {
    t[i] = static_cast<double>(i);
    y[i] = JointSpline::Point::Zero();
  }
  EXPECT_EQ(s.build(t, y, limits::kMaxSplineKnots + 1, b, b), Status::kCapacityExceeded);
  EXPECT_EQ(s.build(t, y, limits::kMaxSplineKnots, b, b), Status::kOk);
  EXPECT_EQ(s.build(t, y, 1, b, b), Status::kInvalidArgument);
}

TEST(Spline, NoHeapAllocation) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  JointSpline s;
  ::namo::test::AllocationCounter counter;
  EXPECT_EQ(s.buildRestToRest(0.0, JointSpline::Point::Zero(), 1.0, JointSpline::Point::Ones()), Status::kOk);
  JointSpline::Point y;
  s.evaluate(0.3, y);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::control
