#include "core/locomotion/footsteps.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/dmath.hpp"
#include "tests/locomotion/walk_test_paths.hpp"

namespace namo::locomotion {
namespace {

using common::Status;

TEST(Footsteps, AlternateBesideEachTorsoPose) {
  const auto path = test_paths::forwardPath({0.0, 0.0, 0.0}, 10, 0);
  WalkPlan plan;
  FootstepSettings s;
  ASSERT_EQ(planFootsteps(path, s, &plan), Status::kOk);
  // 2 initial feet, 10 path steps, 1 closing step.
  ASSERT_EQ(plan.footsteps.size(), 13u);
  EXPECT_EQ(plan.footsteps[0].foot, Foot::kLeft);
  EXPECT_NEAR(plan.footsteps[0].T_world_foot.y, 0.09, 1e-12);
  EXPECT_NEAR(plan.footsteps[1].T_world_foot.y, -0.09, 1e-12);
  for (std::size_t i = 2; i < plan.footsteps.size(); ++i) {
    const Footstep& f = plan.footsteps[i];
    EXPECT_NE(f.foot, plan.footsteps[i - 1].foot) << "feet alternate";
    const std::size_t poseIndex = i - 1 < path.size() ? i - 1 : path.size() - 1;
    const geometry::Pose2& torso = path[poseIndex];
    // Lateral offset orthogonal to the heading, 0.09 m, on the foot's side.
    const geometry::Vec2 local = torso.inverse().apply(f.T_world_foot.position());
    EXPECT_NEAR(local.x, 0.0, 1e-12);
    EXPECT_NEAR(local.y, f.foot == Foot::kLeft ? 0.09 : -0.09, 1e-12);
    EXPECT_NEAR(f.tLand, s.initialHold + static_cast<double>(i - 1) * (s.singleSupport + s.doubleSupport), 1e-9);
  }
  const double expected = s.initialHold + 11 * (s.singleSupport + s.doubleSupport) + s.doubleSupport + s.finalHold;
  EXPECT_NEAR(plan.duration, expected, 1e-9);
}

TEST(Footsteps, ZmpHoldsOnStanceFootAndMovesLinearlyInDoubleSupport) {
  const auto path = test_paths::forwardPath({1.0, 2.0, 0.5}, 4, 3);
  WalkPlan plan;
  FootstepSettings s;
  ASSERT_EQ(planFootsteps(path, s, &plan), Status::kOk);
  // First swing phase: ZMP on the first stance foot (right: the turn is CCW
  // so the left foot leads).
  const ZmpPhase& ph = plan.phases[1];
  const geometry::Vec2 right = plan.footsteps[1].T_world_foot.position();
  EXPECT_EQ(plan.footsteps[2].foot, Foot::kLeft);
  const geometry::Vec2 mid = zmpReferenceAt(plan, 0.5 * (ph.tHoldStart + ph.tHoldEnd));
  EXPECT_NEAR(mid.x, right.x, 1e-12);
  EXPECT_NEAR(mid.y, right.y, 1e-12);
  // Halfway through the following transition: the midpoint of the two feet.
  const double tMidDs = ph.tHoldEnd + 0.5 * s.doubleSupport;
  const geometry::Vec2 z = zmpReferenceAt(plan, tMidDs);
  const geometry::Vec2 landed = plan.footsteps[2].T_world_foot.position();
  EXPECT_NEAR(z.x, 0.5 * (right.x + landed.x), 1e-9);
  EXPECT_NEAR(z.y, 0.5 * (right.y + landed.y), 1e-9);
  // Continuity: no jumps between 1 ms samples.
  geometry::Vec2 prev = zmpReferenceAt(plan, 0.0);
  for (double t = 0.001; t < plan.duration + 0.1; t += 0.001) {
    const geometry::Vec2 cur = zmpReferenceAt(plan, t);
    EXPECT_LT(geometry::norm(cur - prev), 0.01) << "t=" << t;
    prev = cur;
  }
  // Torso yaw ends at the last pose's yaw.
  EXPECT_NEAR(common::wrapAngle(torsoYawAt(plan, plan.duration) - path.back().yaw), 0.0, 1e-12);
}

TEST(Footsteps, ClockwiseTurnLeadsWithTheRightFoot) {
  const auto path = test_paths::forwardPath({0.0, 0.0, 0.0}, 3, -4);
  WalkPlan plan;
  ASSERT_EQ(planFootsteps(path, FootstepSettings{}, &plan), Status::kOk);
  EXPECT_EQ(plan.footsteps[2].foot, Foot::kRight);
}

TEST(Footsteps, RefusesBadInput) {
  WalkPlan plan;
  test_paths::Path empty;
  EXPECT_EQ(planFootsteps(empty, FootstepSettings{}, &plan), Status::kInvalidArgument);
  auto path = test_paths::forwardPath({0.0, 0.0, 0.0}, 3, 0);
  path[1].x = NAN;
  EXPECT_EQ(planFootsteps(path, FootstepSettings{}, &plan), Status::kInvalidArgument);
  FootstepSettings s;
  s.singleSupport = 0.0;
  EXPECT_EQ(planFootsteps(test_paths::forwardPath({0, 0, 0}, 2, 0), s, &plan), Status::kInvalidArgument);
}

}  // namespace
}  // namespace namo::locomotion
