#include "core/control/compliance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/alloc_counter.hpp"

namespace namo::control {
namespace {

using common::Status;
constexpr double kDt = 0.005;  // 200 Hz control rate

TEST(Compliance, SteadyStateOffsetIsForceOverStiffnessPerAxis) {
  Compliance c;
  ASSERT_EQ(c.configure(ComplianceSettings{}), Status::kOk);
  const Eigen::Vector3d F(20.0, -15.0, 8.0);
  for (int i = 0; i < 2000; ++i) ASSERT_EQ(c.update(F, kDt), Status::kOk);  // 10 s
  EXPECT_NEAR(c.offset().x(), 20.0 / 1000.0, 1e-9);
  EXPECT_NEAR(c.offset().y(), -15.0 / 1000.0, 1e-9);
  EXPECT_NEAR(c.offset().z(), 8.0 / 200.0, 1e-9);
}

TEST(Compliance, StepResponseIsFirstOrderMonotoneAndStableAt200Hz) {
  Compliance c;
  const ComplianceSettings s;
  ASSERT_EQ(c.configure(s), Status::kOk);
  const Eigen::Vector3d F(10.0, 10.0, 5.0);
  const Eigen::Vector3d target(10.0 / 1000.0, 10.0 / 1000.0, 5.0 / 200.0);
  const Eigen::Vector3d tau = s.damping_Ns_per_m.cwiseQuotient(s.stiffness_N_per_m);  // c / k [s]
  Eigen::Vector3d prev = Eigen::Vector3d::Zero();
  for (int i = 1; i <= 1000; ++i) {
    ASSERT_EQ(c.update(F, kDt), Status::kOk);
    const double t = i * kDt;
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(c.offset()(a), prev(a));           // monotone: no oscillation
      EXPECT_LE(c.offset()(a), target(a) + 1e-15);  // no overshoot
      // Discrete first order: o_n = o_ss (1 - (1 - dt/tau)^n).
      const double expected = target(a) * (1.0 - std::pow(1.0 - kDt / tau(a), i));
      EXPECT_NEAR(c.offset()(a), expected, 1e-12) << "axis " << a << " t " << t;
    }
    prev = c.offset();
  }
  // After one time constant about 63 % of the step.
  Compliance d;
  ASSERT_EQ(d.configure(s), Status::kOk);
  for (int i = 0; i < static_cast<int>(std::lround(tau.x() / kDt)); ++i) ASSERT_EQ(d.update(F, kDt), Status::kOk);
  EXPECT_NEAR(d.offset().x() / target.x(), 1.0 - std::exp(-1.0), 0.01);
  // Release: the offset decays back to zero.
  for (int i = 0; i < 3000; ++i) ASSERT_EQ(c.update(Eigen::Vector3d::Zero(), kDt), Status::kOk);
  EXPECT_LT(c.offset().norm(), 1e-9);
}

TEST(Compliance, OffsetsAndRatesAreClamped) {
  ComplianceSettings s;
  s.maxOffset_m = Eigen::Vector3d(0.02, 0.02, 0.02);
  s.maxRate_m_per_s = Eigen::Vector3d(0.1, 0.1, 0.1);
  Compliance c;
  ASSERT_EQ(c.configure(s), Status::kOk);
  const Eigen::Vector3d F(500.0, -500.0, 100.0);  // F/k = 0.5 m, 0.5 m
  ASSERT_EQ(c.update(F, kDt), Status::kOk);
  EXPECT_NEAR(c.offset().x(), 0.1 * kDt, 1e-15);  // rate limited
  EXPECT_NEAR(c.offset().y(), -0.1 * kDt, 1e-15);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(c.update(F, kDt), Status::kOk);
  EXPECT_EQ(c.offset().x(), 0.02);
  EXPECT_EQ(c.offset().y(), -0.02);
  EXPECT_EQ(c.offset().z(), 0.02);
}

TEST(Compliance, MeasuredPositionReading) {
  // With x(t) read from measurement, a hand that lags its command by a
  // constant still converges to an offset set by F/k and the lag.
  Compliance c;
  ASSERT_EQ(c.configure(ComplianceSettings{}), Status::kOk);
  const Eigen::Vector3d F(10.0, 0.0, 0.0);
  for (int i = 0; i < 2000; ++i) ASSERT_EQ(c.updateMeasured(F, kDt, c.offset()), Status::kOk);
  EXPECT_NEAR(c.offset().x(), 0.01, 1e-9);  // identical to update() when x = x_d
}

TEST(Compliance, UnstableOrBadInputIsRefused) {
  Compliance c;
  ComplianceSettings s;
  s.damping_Ns_per_m.z() = 0.0;
  EXPECT_EQ(c.configure(s), Status::kInvalidArgument);
  s = ComplianceSettings{};
  s.damping_Ns_per_m = Eigen::Vector3d(2.0, 2.0, 2.0);  // dt k / c = 2.5 at 200 Hz: unstable
  ASSERT_EQ(c.configure(s), Status::kOk);
  EXPECT_EQ(c.update(Eigen::Vector3d(1.0, 0.0, 0.0), kDt), Status::kInvalidArgument);
  EXPECT_EQ(c.offset().norm(), 0.0);
  ASSERT_EQ(c.configure(ComplianceSettings{}), Status::kOk);
  EXPECT_EQ(c.update(Eigen::Vector3d(NAN, 0.0, 0.0), kDt), Status::kInvalidArgument);
  EXPECT_EQ(c.update(Eigen::Vector3d(1.0, 0.0, 0.0), 0.0), Status::kInvalidArgument);
  EXPECT_EQ(c.offset().norm(), 0.0);
}

TEST(Compliance, NoHeapAllocation) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  Compliance c;
  ::namo::test::AllocationCounter counter;
  EXPECT_EQ(c.configure(ComplianceSettings{}), Status::kOk);
  EXPECT_EQ(c.update(Eigen::Vector3d(1.0, 2.0, 3.0), kDt), Status::kOk);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::control
