#include "core/locomotion/hand_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/locomotion/walk_generator.hpp"
#include "tests/locomotion/walk_test_paths.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::locomotion {
namespace {

using common::Status;

FixedHandTrajectory g_traj;

TEST(FixedHandTrajectory, FollowsTheTorsoTranslatedToTheHands) {
  // Torso walks 1 m along x at constant yaw (a manipulation path).
  static PreviewGains gains;
  ASSERT_EQ(computePreviewGains(PreviewSettings{}, &gains), Status::kOk);
  static WalkPlan plan;
  ASSERT_EQ(planFootsteps(test_paths::forwardPath({0.5, 0.5, 0.0}, 5, 0), FootstepSettings{}, &plan),
            Status::kOk);
  WalkGenerator gen;
  ASSERT_EQ(gen.start(&plan, &gains), Status::kOk);
  static double times[limits::kMaxHandKnots];
  static geometry::Pose2 torso[limits::kMaxHandKnots];
  std::size_t n = 0;
  WalkSample s;
  while (!gen.done()) {
    ASSERT_EQ(gen.tick(&s), Status::kOk);
    if (s.tick % 20 == 0) {  // 0.1 s knots
      times[n] = s.t;
      torso[n] = s.T_world_torso;
      ++n;
    }
  }
  const HandPoint hands[2] = {{0.9, 0.7, 0.8}, {0.9, 0.3, 0.8}};
  ASSERT_EQ(g_traj.build(times, torso, n, hands, 2), Status::kOk);
  for (std::size_t h = 0; h < 2; ++h) {
    const HandPoint start = g_traj.position(h, times[0]);
    EXPECT_DOUBLE_EQ(start.x, hands[h].x);
    EXPECT_DOUBLE_EQ(start.y, hands[h].y);
    for (std::size_t i = 0; i < n; i += 7) {
      const HandPoint p = g_traj.position(h, times[i]);
      EXPECT_NEAR(p.x - hands[h].x, torso[i].x - torso[0].x, 1e-9);
      EXPECT_NEAR(p.y - hands[h].y, torso[i].y - torso[0].y, 1e-9);
      EXPECT_NEAR(p.z, 0.8, 1e-12);
    }
    // Between knots the spline stays close to the torso motion (5 ms check).
    for (std::size_t i = 0; i + 1 < n; i += 5) {
      const double t = 0.5 * (times[i] + times[i + 1]);
      const HandPoint p = g_traj.position(h, t);
      const double torsoMid = 0.5 * (torso[i].x + torso[i + 1].x) - torso[0].x;
      EXPECT_NEAR(p.x - hands[h].x, torsoMid, 2e-3);
    }
    // At rest at both ends.
    EXPECT_NEAR(g_traj.velocity(h, times[0] + 1e-6).x, 0.0, 1e-4);
    EXPECT_NEAR(g_traj.velocity(h, times[n - 1] - 1e-6).x, 0.0, 1e-4);
  }
  // The hands keep their spacing (a rigidly held object).
  const HandPoint a = g_traj.position(0, 3.3);
  const HandPoint b = g_traj.position(1, 3.3);
  EXPECT_NEAR(std::hypot(a.x - b.x, a.y - b.y), 0.4, 1e-9);
}

TEST(FixedHandTrajectory, RotatesWithTheTorsoWhenItTurns) {
  const double times[3] = {0.0, 1.0, 2.0};
  const geometry::Pose2 torso[3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.5}, {0.0, 0.0, 1.0}};
  const HandPoint hand[1] = {{0.5, 0.0, 1.0}};
  ASSERT_EQ(g_traj.build(times, torso, 3, hand, 1), Status::kOk);
  const HandPoint p = g_traj.position(0, 2.0);
  EXPECT_NEAR(p.x, 0.5 * std::cos(1.0), 1e-9);
  EXPECT_NEAR(p.y, 0.5 * std::sin(1.0), 1e-9);
}

TEST(FixedHandTrajectory, RefusesBadInputAndAllocatesNothing) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  const double times[3] = {0.0, 1.0, 1.0};
  const geometry::Pose2 torso[3] = {};
  const HandPoint hand[1] = {{0.5, 0.0, 1.0}};
  test::AllocationCounter counter;
  EXPECT_EQ(g_traj.build(times, torso, 3, hand, 1), Status::kInvalidArgument);  // repeated time
  EXPECT_EQ(g_traj.build(times, torso, 1, hand, 1), Status::kInvalidArgument);
  EXPECT_EQ(g_traj.build(times, torso, 2, hand, 3), Status::kCapacityExceeded);
  EXPECT_EQ(g_traj.build(times, torso, 2, hand, 1), Status::kOk);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::locomotion
