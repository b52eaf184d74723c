#include "core/control/torso_positioning.hpp"

#include <gtest/gtest.h>

#include "core/common/dmath.hpp"

namespace namo::control {
namespace {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

TEST(TorsoPositioning, SecondStepPutsTheContactAtTheRegionCentreFacingTheApproach) {
  TorsoPositioningSettings s;
  const Vec2 contact{2.0, 1.0};
  const Vec2 dir{0.0, 3.0};  // approach along +y
  // Reached facing +x: far beyond the yaw tolerance, so it turns to +y.
  SecondStep second;
  ASSERT_EQ(planSecondStep({{1.5, 0.4, 0.0}, contact, dir}, s, second), Status::kOk);
  EXPECT_NEAR(second.T_world_final.yaw, common::kHalfPi, 1e-15);
  const Vec2 inTorso = second.T_world_final.inverse().apply(contact);
  EXPECT_NEAR(inTorso.x, s.region.centre().x, 1e-12);
  EXPECT_NEAR(inTorso.y, s.region.centre().y, 1e-12);
  EXPECT_TRUE(contactInRegion(second.T_world_final, contact, s.region));
  EXPECT_FALSE(contactInRegion({1.5, 0.4, 0.0}, contact, s.region));
}

TEST(TorsoPositioning, SecondStepCorrectsTheReachedPose) {
  TorsoPositioningSettings s;
  const Vec2 contact{1.0, -0.5};
  const Vec2 dir{1.0, 0.0};
  // Where the contact sits at the region centre, facing +x; the approach
  // walk stopped 7 cm short, 3 cm left, 0.02 rad off.
  const Vec2 c = s.region.centre();
  Pose2 reached{contact.x - c.x - 0.07, contact.y - c.y + 0.03, 0.02};
  SecondStep second;
  ASSERT_EQ(planSecondStep({reached, contact, dir}, s, second), Status::kOk);
  const Pose2& final = second.T_world_final;
  const Pose2& step = second.T_torso_step;
  EXPECT_TRUE(contactInRegion(final, contact, s.region));
  EXPECT_FALSE(contactInRegion(reached, contact, s.region));
  EXPECT_EQ(final.yaw, reached.yaw);  // within tolerance: heading kept
  const Vec2 p = final.inverse().apply(contact);
  EXPECT_NEAR(p.x, c.x, 1e-12);
  EXPECT_NEAR(p.y, c.y, 1e-12);
  // The step composes with the reached pose to the final pose, and it is
  // mostly forward (the shortfall).
  const Pose2 composed = reached.compose(step);
  EXPECT_NEAR(composed.x, final.x, 1e-12);
  EXPECT_NEAR(composed.y, final.y, 1e-12);
  EXPECT_NEAR(step.x, 0.07, 0.01);
  // A larger heading error is corrected.
  reached.yaw = 0.3;
  ASSERT_EQ(planSecondStep({reached, contact, dir}, s, second), Status::kOk);
  EXPECT_NEAR(final.yaw, 0.0, 1e-15);
  EXPECT_TRUE(contactInRegion(final, contact, s.region));
}

TEST(TorsoPositioning, BadInput) {
  TorsoPositioningSettings s;
  SecondStep second;
  EXPECT_EQ(planSecondStep({{0, 0, 0}, {1, 0}, {0, 0}}, s, second), Status::kDegenerate);
  EXPECT_EQ(planSecondStep({{0, 0, 0}, {NAN, 0}, {1, 0}}, s, second), Status::kInvalidArgument);
  s.region.xMin_m = 1.0;
  s.region.xMax_m = 0.0;
  EXPECT_EQ(planSecondStep({{0, 0, 0}, {1, 0}, {1, 0}}, s, second), Status::kInvalidArgument);
}

}  // namespace
}  // namespace namo::control
