// Grasp positioning on its own (core/exec/grasp_positioning.hpp): a robot
// that stopped off its planned grasp pose gets the short walk that puts the
// contact back where the plan had it in the torso frame, unless the contact
// is already there, the walks are used up, or the walk is not clear. Rooms
// of boxes whose clearances are worked out by hand.
#include "core/exec/grasp_positioning.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace namo::exec {
namespace {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

locomotion::NavObstacles g_obstacles;
WalkPath g_path;

void addBox(double x0, double y0, double x1, double y1) {
  geometry::Polygon p;
  ASSERT_EQ(p.pushBack({x0, y0}), Status::kOk);
  ASSERT_EQ(p.pushBack({x1, y0}), Status::kOk);
  ASSERT_EQ(p.pushBack({x1, y1}), Status::kOk);
  ASSERT_EQ(p.pushBack({x0, y1}), Status::kOk);
  ASSERT_EQ(locomotion::addConvexObstacle(&g_obstacles, p), Status::kOk);
}

// A 4 m room with a chair whose near face is x = 2.0; the plan grasps it at
// (2.0, 1.0, 0.7) with the torso 0.32 m straight back, facing +x (the
// planner's one-hand grasp: the contact dead ahead). Radius 0.3 m: the
// planned pose keeps 0.32 from the chair, more than the plain disc 0.305.
void chairRoom(double shift_m = 0.0) {
  g_obstacles = locomotion::NavObstacles{};
  g_obstacles.hasBounds = true;
  g_obstacles.bounds_world = {{0.0, 0.0}, {4.0, 4.0}};
  addBox(2.0 + shift_m, 0.8, 2.4 + shift_m, 1.2);
}

GraspPositioningInput input(const Pose2& torsoNow) {
  GraspPositioningInput in;
  in.obstacles = &g_obstacles;
  in.T_world_torsoPlanned = {1.68, 1.0, 0.0};
  in.p_world_contactPlanned = {2.0, 1.0};
  in.p_world_contact = {2.0, 1.0};
  in.T_world_torso = torsoNow;
  in.robotRadius_m = 0.3;
  in.clearanceMargin_m = 0.015;
  return in;
}

// The contact in the torso frame at the path's end, minus where the plan had it.
Vec2 errorAtEnd(const GraspPositioningInput& in) {
  const Pose2 end = g_path[g_path.size() - 1];
  return end.inverse().apply(in.p_world_contact) - Vec2{0.32, 0.0};
}

TEST(GraspPositioning, ContactInsideTheRegionNeedsNoWalk) {
  chairRoom();
  const GraspPositioningInput in = input({1.67, 1.004, 0.02});
  GraspPositioningWorkspace ws{g_path};
  GraspPositioningResult r;
  ASSERT_EQ(solveGraspPositioning(in, GraspPositioningSettings{}, ws, r), Status::kOk);
  EXPECT_EQ(r.adjust, GraspAdjust::kInRegion);
  EXPECT_EQ(g_path.size(), 0u);
  EXPECT_LT(geometry::norm(r.error_torso), 0.015 * std::sqrt(2.0));
}

TEST(GraspPositioning, StoppedShortAndAsideWalksToPutTheContactAtThePlannedSpot) {
  chairRoom();
  // 4 cm short and 2.5 cm to the left (drift of the approach walk).
  const GraspPositioningInput in = input({1.64, 1.025, 0.0});
  GraspPositioningWorkspace ws{g_path};
  GraspPositioningResult r;
  ASSERT_EQ(solveGraspPositioning(in, GraspPositioningSettings{}, ws, r), Status::kOk);
  ASSERT_EQ(r.adjust, GraspAdjust::kStep);
  EXPECT_NEAR(r.error_torso.x, 0.04, 1e-12);
  EXPECT_NEAR(r.error_torso.y, -0.025, 1e-12);
  ASSERT_GE(g_path.size(), 2u);
  EXPECT_EQ(g_path[0].x, in.T_world_torso.x);
  EXPECT_EQ(g_path[0].y, in.T_world_torso.y);
  EXPECT_NEAR(geometry::norm(errorAtEnd(in)), 0.0, 1e-12);
  EXPECT_NEAR(g_path[g_path.size() - 1].x, 1.68, 1e-12);
}

TEST(GraspPositioning, ObjectMovedSinceThePlanIsFollowed) {
  chairRoom(0.03);
  GraspPositioningInput in = input({1.68, 1.0, 0.0});
  in.p_world_contact = {2.03, 1.0};  // the tracker sees the chair 3 cm farther
  GraspPositioningWorkspace ws{g_path};
  GraspPositioningResult r;
  ASSERT_EQ(solveGraspPositioning(in, GraspPositioningSettings{}, ws, r), Status::kOk);
  ASSERT_EQ(r.adjust, GraspAdjust::kStep);
  EXPECT_NEAR(g_path[g_path.size() - 1].x, 1.71, 1e-12);
  EXPECT_NEAR(geometry::norm(errorAtEnd(in)), 0.0, 1e-12);
}

TEST(GraspPositioning, HeadingBeyondToleranceIsTurnedToThePlannedOne) {
  chairRoom();
  const GraspPositioningInput in = input({1.68, 1.0, 0.12});
  GraspPositioningWorkspace ws{g_path};
  GraspPositioningResult r;
  ASSERT_EQ(solveGraspPositioning(in, GraspPositioningSettings{}, ws, r), Status::kOk);
  ASSERT_EQ(r.adjust, GraspAdjust::kStep);
  EXPECT_NEAR(r.yawError_rad, -0.12, 1e-12);
  EXPECT_EQ(g_path[g_path.size() - 1].yaw, 0.0);
  EXPECT_NEAR(geometry::norm(errorAtEnd(in)), 0.0, 1e-12);
}

TEST(GraspPositioning, AfterTheLastAllowedWalkTheGraspStartsFromWhereItIs) {
  chairRoom();
  GraspPositioningInput in = input({1.64, 1.0, 0.0});
  in.stepsTaken = 2;
  GraspPositioningWorkspace ws{g_path};
  GraspPositioningResult r;
  ASSERT_EQ(solveGraspPositioning(in, GraspPositioningSettings{}, ws, r), Status::kOk);
  EXPECT_EQ(r.adjust, GraspAdjust::kLimit);
  EXPECT_EQ(g_path.size(), 0u);
  GraspPositioningSettings none;
  none.maxSteps = 0;  // positioning off
  in.stepsTaken = 0;
  ASSERT_EQ(solveGraspPositioning(in, none, ws, r), Status::kOk);
  EXPECT_EQ(r.adjust, GraspAdjust::kLimit);
}

TEST(GraspPositioning, AWalkIntoAnotherObstacleIsNotTaken) {
  chairRoom();
  // A cabinet whose face y = 0.66 stands 0.315 from the torso now (1.645,
  // 0.975): the step 2.5 cm towards it would leave 0.29, inside rule 2's
  // radius - 1 cm.
  addBox(1.0, 0.2, 1.9, 0.66);
  const GraspPositioningInput in = input({1.68, 0.975, 0.0});
  GraspPositioningWorkspace ws{g_path};
  GraspPositioningResult r;
  ASSERT_EQ(solveGraspPositioning(in, GraspPositioningSettings{}, ws, r), Status::kOk);
  EXPECT_EQ(r.adjust, GraspAdjust::kStep);  // away from the cabinet: clear
  const GraspPositioningInput toward = input({1.68, 1.025, 0.0});
  chairRoom();
  addBox(1.0, 0.2, 1.9, 0.72);  // 0.305 from y = 1.025; the step to y = 1.0 would leave 0.28
  ASSERT_EQ(solveGraspPositioning(toward, GraspPositioningSettings{}, ws, r), Status::kOk);
  EXPECT_EQ(r.adjust, GraspAdjust::kBlocked);
  EXPECT_EQ(g_path.size(), 0u);
}

TEST(GraspPositioning, AStepTowardsTheGraspedObjectMayComeAsCloseAsThePlannedPose) {
  // The planner stands the torso cellInflate from the object, which may be
  // less than the lattice's plain disc: 0.30 here against 0.305.
  chairRoom();
  GraspPositioningInput in = input({1.66, 1.0, 0.0});
  in.T_world_torsoPlanned = {1.70, 1.0, 0.0};
  GraspPositioningWorkspace ws{g_path};
  GraspPositioningResult r;
  ASSERT_EQ(solveGraspPositioning(in, GraspPositioningSettings{}, ws, r), Status::kOk);
  ASSERT_EQ(r.adjust, GraspAdjust::kStep);
  EXPECT_NEAR(g_path[g_path.size() - 1].x, 1.70, 1e-12);
  // Never inside rule 2's radius - 1 cm, even where the plan's pose moved
  // with a contact the tracker puts 4 cm into the chair would be (0.26).
  in.T_world_torso = {1.72, 1.0, 0.0};
  in.p_world_contact = {2.04, 1.0};
  ASSERT_EQ(solveGraspPositioning(in, GraspPositioningSettings{}, ws, r), Status::kOk);
  EXPECT_EQ(r.adjust, GraspAdjust::kBlocked);
  // From that start inside (0.28), a step out to where the plan stood is taken.
  in.T_world_torsoPlanned = {1.68, 1.0, 0.0};
  in.p_world_contact = {2.0, 1.0};
  ASSERT_EQ(solveGraspPositioning(in, GraspPositioningSettings{}, ws, r), Status::kOk);
  EXPECT_EQ(r.adjust, GraspAdjust::kStep);
  EXPECT_NEAR(g_path[g_path.size() - 1].x, 1.68, 1e-12);
}

TEST(GraspPositioning, ATooLongCorrectionIsNotAnAdjustment) {
  chairRoom();
  const GraspPositioningInput in = input({1.40, 1.0, 0.0});
  GraspPositioningWorkspace ws{g_path};
  GraspPositioningResult r;
  ASSERT_EQ(solveGraspPositioning(in, GraspPositioningSettings{}, ws, r), Status::kOk);
  EXPECT_EQ(r.adjust, GraspAdjust::kBlocked);
  EXPECT_EQ(g_path.size(), 0u);
}

TEST(GraspPositioning, BadInput) {
  chairRoom();
  GraspPositioningInput in = input({1.6, 1.0, 0.0});
  GraspPositioningWorkspace ws{g_path};
  GraspPositioningResult r;
  in.T_world_torso.x = NAN;
  EXPECT_EQ(solveGraspPositioning(in, GraspPositioningSettings{}, ws, r), Status::kInvalidArgument);
  in = input({1.6, 1.0, 0.0});
  in.obstacles = nullptr;
  EXPECT_EQ(solveGraspPositioning(in, GraspPositioningSettings{}, ws, r), Status::kInvalidArgument);
  in = input({1.6, 1.0, 0.0});
  GraspPositioningSettings s;
  s.regionHalf_m = -0.01;
  EXPECT_EQ(solveGraspPositioning(in, s, ws, r), Status::kInvalidArgument);
}

}  // namespace
}  // namespace namo::exec
