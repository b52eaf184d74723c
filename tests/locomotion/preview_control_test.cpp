#include "core/locomotion/preview_control.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/alloc_counter.hpp"

namespace namo::locomotion {
namespace {

using common::Status;

TEST(PreviewGains, MatchPublishedReferenceValues) {
  PreviewSettings s;  // dt 5 ms, zc 0.814 m, g 9.8, Q 1, R 1e-6, 1.6 s
  PreviewGains g;
  ASSERT_EQ(computePreviewGains(s, &g), Status::kOk);
  EXPECT_EQ(g.count, 320u);
  // The published values carry 4 to 6 significant digits: each gain must
  // agree to within 1e-3 relative and round to the published digits.
  struct Ref {
    double value;
    int decimals;
  };
  const Ref gi{618.556, 3};
  const Ref gp[] = {{618.556, 3}, {777.45, 2}, {952.24, 2}, {1082.22, 2}, {1155.16, 2}, {1181.2, 1}};
  const auto check = [](double got, const Ref& ref, const char* what) {
    EXPECT_NEAR(got, ref.value, 1e-3 * ref.value) << what;
    EXPECT_LE(std::fabs(got - ref.value), 0.5 * std::pow(10.0, -ref.decimals) + 1e-12) << what;
  };
  check(g.gi, gi, "Gi");
  for (std::size_t j = 0; j < 6; ++j) check(g.gp[j], gp[j], "Gp");
  EXPECT_NEAR(g.gp[0], g.gi, 1e-9 * g.gi);  // Gp(1) == Gi in this convention
  // The preview gains decay to a small tail at 1.6 s: the horizon is long enough.
  EXPECT_LT(std::fabs(g.gp[g.count - 1]), 0.01 * g.gp[5]);
  EXPECT_GT(g.gx[0], 0.0);
}

TEST(PreviewGains, RefusesBadSettings) {
  PreviewGains g;
  PreviewSettings s;
  s.dt = NAN;
  EXPECT_EQ(computePreviewGains(s, &g), Status::kInvalidArgument);
  s = PreviewSettings{};
  s.r = 0.0;
  EXPECT_EQ(computePreviewGains(s, &g), Status::kInvalidArgument);
  s = PreviewSettings{};
  s.horizon = 10.0;  // 2000 samples
  EXPECT_EQ(computePreviewGains(s, &g), Status::kCapacityExceeded);
  s = PreviewSettings{};
  s.maxIterations = 3;
  EXPECT_EQ(computePreviewGains(s, &g), Status::kNotConverged);
  EXPECT_EQ(computePreviewGains(PreviewSettings{}, nullptr), Status::kInvalidArgument);
}

TEST(PreviewController, TracksAStepOfTheReferenceWithoutSteadyError) {
  PreviewGains g;
  ASSERT_EQ(computePreviewGains(PreviewSettings{}, &g), Status::kOk);
  PreviewController c;
  ASSERT_EQ(c.reset(&g, {0.0, 0.0}, {0.0, 0.0}), Status::kOk);
  // Reference steps to (0.1, -0.05) at tick 400; the preview starts moving
  // the COM before the step.
  const auto ref = [](std::size_t k) { return k >= 400 ? geometry::Vec2{0.1, -0.05} : geometry::Vec2{}; };
  for (std::size_t i = 1; i <= g.count; ++i) ASSERT_EQ(c.setReference(i, ref(i)), Status::kOk);
  double comBeforeStep = 0.0;
  for (std::size_t k = 0; k < 1200; ++k) {
    if (k == 399) comBeforeStep = c.state().x[0];
    c.tick(ref(k + g.count + 1));
  }
  EXPECT_GT(comBeforeStep, 0.01);  // anticipation
  EXPECT_NEAR(c.modelZmp().x, 0.1, 1e-4);
  EXPECT_NEAR(c.modelZmp().y, -0.05, 1e-4);
  EXPECT_NEAR(c.state().x[0], 0.1, 1e-4);
}

TEST(PreviewController, GainsAndTicksAllocateNothing) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  static PreviewGains g;
  static PreviewController c;
  test::AllocationCounter counter;
  ASSERT_EQ(computePreviewGains(PreviewSettings{}, &g), Status::kOk);
  ASSERT_EQ(c.reset(&g, {0.0, 0.0}, {0.0, 0.0}), Status::kOk);
  for (int k = 0; k < 100; ++k) c.tick({0.01, 0.0});
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::locomotion
