#include "core/control/torso_positioning.hpp"

#include <gtest/gtest.h>

#include "core/common/dmath.hpp"

namespace namo::control {
namespace {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

TEST(TorsoPositioning, FinalPosePutsTheContactAtTheRegionCentre) {
  TorsoPositioningSettings s;
  const Vec2 contact{2.0, 1.0};
  const Vec2 dir{0.0, 3.0};  // approach along +y
  TorsoPlacement p;
  ASSERT_EQ(planTorsoPlacement({contact, dir}, s, p), Status::kOk);
  EXPECT_NEAR(p.T_world_final.yaw, common::kHalfPi, 1e-15);
  const Vec2 inTorso = p.T_world_final.inverse().apply(contact);
  EXPECT_NEAR(inTorso.x, s.region.centre().x, 1e-12);
  EXPECT_NEAR(inTorso.y, s.region.centre().y, 1e-12);
  EXPECT_TRUE(contactInRegion(p.T_world_final, contact, s.region));
  // Step 1 stands off along -approach, same heading; contact not yet in reach.
  EXPECT_NEAR(p.T_world_approach.x, p.T_world_final.x, 1e-12);
  EXPECT_NEAR(p.T_world_approach.y, p.T_world_final.y - s.standoff_m, 1e-12);
  EXPECT_EQ(p.T_world_approach.yaw, p.T_world_final.yaw);
  EXPECT_FALSE(contactInRegion(p.T_world_approach, contact, s.region));
}

TEST(TorsoPositioning, SecondStepCorrectsTheReachedPose) {
  TorsoPositioningSettings s;
  const Vec2 contact{1.0, -0.5};
  const Vec2 dir{1.0, 0.0};
  TorsoPlacement p;
  ASSERT_EQ(planTorsoPlacement({contact, dir}, s, p), Status::kOk);
  // Walking error on step 1: 4 cm short, 3 cm left, 0.02 rad heading.
  Pose2 reached = p.T_world_approach;
  reached.x -= 0.04;
  reached.y += 0.03;
  reached.yaw += 0.02;
  SecondStep second;
  ASSERT_EQ(planSecondStep({reached, contact, dir}, s, second), Status::kOk);
  const Pose2& final = second.T_world_final;
  const Pose2& step = second.T_torso_step;
  EXPECT_TRUE(contactInRegion(final, contact, s.region));
  EXPECT_EQ(final.yaw, reached.yaw);  // within tolerance: heading kept
  const Vec2 c = final.inverse().apply(contact);
  EXPECT_NEAR(c.x, s.region.centre().x, 1e-12);
  EXPECT_NEAR(c.y, s.region.centre().y, 1e-12);
  // The step composes with the reached pose to the final pose, and it is
  // mostly forward (standoff + shortfall).
  const Pose2 composed = reached.compose(step);
  EXPECT_NEAR(composed.x, final.x, 1e-12);
  EXPECT_NEAR(composed.y, final.y, 1e-12);
  EXPECT_NEAR(step.x, s.standoff_m + 0.04, 0.01);
  // A larger heading error is corrected.
  reached.yaw = 0.3;
  ASSERT_EQ(planSecondStep({reached, contact, dir}, s, second), Status::kOk);
  EXPECT_NEAR(final.yaw, 0.0, 1e-15);
  EXPECT_TRUE(contactInRegion(final, contact, s.region));
}

TEST(TorsoPositioning, BadInput) {
  TorsoPositioningSettings s;
  TorsoPlacement p;
  EXPECT_EQ(planTorsoPlacement({{0, 0}, {0, 0}}, s, p), Status::kDegenerate);
  EXPECT_EQ(planTorsoPlacement({{NAN, 0}, {1, 0}}, s, p), Status::kInvalidArgument);
  s.region.xMin_m = 1.0;
  s.region.xMax_m = 0.0;
  EXPECT_EQ(planTorsoPlacement({{0, 0}, {1, 0}}, s, p), Status::kInvalidArgument);
}

}  // namespace
}  // namespace namo::control
