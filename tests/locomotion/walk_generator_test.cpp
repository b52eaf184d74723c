#include "core/locomotion/walk_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/locomotion/walk_test_paths.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::locomotion {
namespace {

using common::Status;

struct WalkStats {
  double maxMidSingleSupportError = 0.0;  // [m]
  double maxLateralSway = 0.0;            // [m] COM from the torso path's line
  double finalComError = 0.0;             // [m]
};

// Runs the walk; "mid single support" is the middle half of each hold phase
// in which one foot swings.
WalkStats runWalk(const test_paths::Path& path) {
  static PreviewGains gains;
  EXPECT_EQ(computePreviewGains(PreviewSettings{}, &gains), Status::kOk);
  static WalkPlan plan;
  EXPECT_EQ(planFootsteps(path, FootstepSettings{}, &plan), Status::kOk);
  WalkGenerator gen;
  EXPECT_EQ(gen.start(&plan, &gains), Status::kOk);
  WalkStats stats;
  WalkSample s;
  std::size_t phase = 1;
  while (!gen.done()) {
    EXPECT_EQ(gen.tick(&s), Status::kOk);
    while (phase + 1 < plan.phases.size() && s.t > plan.phases[phase].tHoldEnd) ++phase;
    const ZmpPhase& ph = plan.phases[phase];
    const double q = 0.25 * (ph.tHoldEnd - ph.tHoldStart);
    if (phase + 1 < plan.phases.size() && s.t >= ph.tHoldStart + q && s.t <= ph.tHoldEnd - q) {
      stats.maxMidSingleSupportError =
          std::fmax(stats.maxMidSingleSupportError, geometry::norm(s.zmpModel_world - s.zmpReference_world));
    }
    // Lateral sway: COM offset orthogonal to the planned torso heading,
    // measured from the nearest path pose.
    double best = INFINITY;
    for (const auto& p : path) {
      const geometry::Vec2 local = p.inverse().apply(s.com_world);
      if (std::fabs(local.x) < 0.1 + 1e-9) best = std::fmin(best, std::fabs(local.y));
    }
    if (std::isfinite(best)) stats.maxLateralSway = std::fmax(stats.maxLateralSway, best);
  }
  stats.finalComError = geometry::norm(s.com_world - path.back().position());
  return stats;
}

TEST(WalkGenerator, StraightTenStepWalkTracksZmpWithinOneCentimetre) {
  const WalkStats st = runWalk(test_paths::forwardPath({0.0, 0.0, 0.0}, 10, 0));
  std::printf("straight: max mid-SS ZMP error %.5f m, COM sway %.4f m, final COM error %.5f m\n",
              st.maxMidSingleSupportError, st.maxLateralSway, st.finalComError);
  EXPECT_LT(st.maxMidSingleSupportError, 0.01);
  EXPECT_GT(st.maxLateralSway, 0.01);   // the COM does sway towards the stance foot
  EXPECT_LT(st.maxLateralSway, 0.09);   // but stays between the feet
  EXPECT_LT(st.finalComError, 0.005);
}

TEST(WalkGenerator, TurningWalkTracksZmpWithinOneCentimetre) {
  const WalkStats st = runWalk(test_paths::forwardPath({1.0, 1.0, 0.3}, 10, 6));  // 9 deg per step
  std::printf("turning: max mid-SS ZMP error %.5f m, COM sway %.4f m, final COM error %.5f m\n",
              st.maxMidSingleSupportError, st.maxLateralSway, st.finalComError);
  EXPECT_LT(st.maxMidSingleSupportError, 0.01);
  EXPECT_LT(st.maxLateralSway, 0.09);
  EXPECT_LT(st.finalComError, 0.005);
}

TEST(WalkGenerator, WalkIsTheSameWhereverItStarts) {
  // Translation invariance: the same walk 4 m away from the origin gives the
  // same COM relative to its start (no start-up transient from absolute
  // coordinates).
  static PreviewGains gains;
  ASSERT_EQ(computePreviewGains(PreviewSettings{}, &gains), Status::kOk);
  static WalkPlan near;
  static WalkPlan far;
  ASSERT_EQ(planFootsteps(test_paths::forwardPath({0.0, 0.0, 0.0}, 4, 0), FootstepSettings{}, &near), Status::kOk);
  ASSERT_EQ(planFootsteps(test_paths::forwardPath({4.0, 3.0, 0.0}, 4, 0), FootstepSettings{}, &far), Status::kOk);
  WalkGenerator a;
  WalkGenerator b;
  ASSERT_EQ(a.start(&near, &gains), Status::kOk);
  ASSERT_EQ(b.start(&far, &gains), Status::kOk);
  WalkSample sa;
  WalkSample sb;
  double worst = 0.0;
  double worstStartZmp = 0.0;
  while (!a.done() && !b.done()) {
    ASSERT_EQ(a.tick(&sa), Status::kOk);
    ASSERT_EQ(b.tick(&sb), Status::kOk);
    worst = std::fmax(worst, geometry::norm((sb.com_world - geometry::Vec2{4.0, 3.0}) - sa.com_world));
    if (sa.t < FootstepSettings{}.initialHold) worstStartZmp = std::fmax(worstStartZmp, geometry::norm(sb.zmpModel_world - sb.zmpReference_world));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worstStartZmp, 0.01);
}

TEST(WalkGenerator, TickingAllocatesNothing) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  static PreviewGains gains;
  ASSERT_EQ(computePreviewGains(PreviewSettings{}, &gains), Status::kOk);
  static WalkPlan plan;
  static test_paths::Path path;
  path = test_paths::forwardPath({0.0, 0.0, 0.0}, 3, 2);
  static WalkGenerator gen;
  test::AllocationCounter counter;
  ASSERT_EQ(planFootsteps(path, FootstepSettings{}, &plan), Status::kOk);
  ASSERT_EQ(gen.start(&plan, &gains), Status::kOk);
  WalkSample s;
  while (!gen.done()) ASSERT_EQ(gen.tick(&s), Status::kOk);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(gen.tick(&s), Status::kOutOfRange);
}

}  // namespace
}  // namespace namo::locomotion
