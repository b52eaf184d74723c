// The walk policy on its own (core/exec/walk_policy.hpp): the obstacles of
// a world state, straight carry walks, and the navigate walk's retreat,
// roomy margin with its fall-backs, escape query and final shuffle, on
// rooms of boxes whose clearances are worked out by hand.
#include "core/exec/walk_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/common/dmath.hpp"

namespace namo::exec {
namespace {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

// Static: the lattice's workspace is large (as on the firmware).
locomotion::NavWorkspace g_nav;
locomotion::NavResult g_navResult;
locomotion::NavObstacles g_obstacles;
planner::Scene g_scene;

void addBox(locomotion::NavObstacles& obs, double x0, double y0, double x1, double y1) {
  geometry::Polygon p;
  ASSERT_EQ(p.pushBack({x0, y0}), Status::kOk);
  ASSERT_EQ(p.pushBack({x1, y0}), Status::kOk);
  ASSERT_EQ(p.pushBack({x1, y1}), Status::kOk);
  ASSERT_EQ(p.pushBack({x0, y1}), Status::kOk);
  ASSERT_EQ(locomotion::addConvexObstacle(&obs, p), Status::kOk);
}

void room(double x0, double y0, double x1, double y1) {
  g_obstacles = locomotion::NavObstacles{};
  g_obstacles.hasBounds = true;
  g_obstacles.bounds_world = {{x0, y0}, {x1, y1}};
}

// The executive's settings: margin 1.5 cm, retreat 0.2 m, 5 cm more where
// there is room, a 3 cm smaller disc to escape.
WalkSettings settings() {
  WalkSettings s;
  s.nav.clearanceMargin = 0.015;
  s.nav.heuristicWeight = 2.0;
  s.nav.expansionBudget = 60000;
  s.retreat_m = 0.2;
  s.preferredExtraClearance_m = 0.05;
  s.escapeShrink_m = 0.03;
  return s;
}

WalkInput input(const Pose2& start, const Pose2& target) {
  WalkInput in;
  in.obstacles = &g_obstacles;
  in.start_world = start;
  in.target_world = target;
  in.robotRadius_m = 0.3;
  in.goalTolerance_m = 0.05;
  in.goalHasYaw = true;
  in.yawTolerance_rad = 0.05;
  in.retreatFirst = false;
  in.exactTarget = true;
  return in;
}

Status walk(const WalkInput& in, const WalkSettings& s, WalkResult& result) {
  WalkWorkspace ws{g_nav, g_navResult};
  return solveWalk(in, s, ws, result);
}

void expectPose(const Pose2& got, const Pose2& want, double tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(common::wrapAngle(got.yaw - want.yaw), 0.0, tol);
}

// --- buildNavObstacles -----------------------------------------------------

void addObject(bool movable, std::initializer_list<Vec2> pts) {
  planner::SceneObject o;
  o.movable = movable;
  for (const Vec2& p : pts) ASSERT_EQ(o.footprint.pushBack(p), Status::kOk);
  ASSERT_EQ(g_scene.objects.pushBack(o), Status::kOk);
}

void expectBox(const locomotion::ConvexObstacle& o, double x0, double y0, double x1, double y1) {
  EXPECT_NEAR(o.box_world.min.x, x0, 1e-12);
  EXPECT_NEAR(o.box_world.min.y, y0, 1e-12);
  EXPECT_NEAR(o.box_world.max.x, x1, 1e-12);
  EXPECT_NEAR(o.box_world.max.y, y1, 1e-12);
  EXPECT_EQ(o.hull_world.size(), 4u);
}

TEST(WalkPolicy, ObstaclesMoveMovablesByTheirMotionAndSkipOne) {
  g_scene = planner::Scene{};
  g_scene.bounds = {{0.0, 0.0}, {5.0, 4.0}};
  addObject(false, {{1.0, 1.0}, {1.5, 1.0}, {1.5, 1.5}, {1.0, 1.5}});   // a wall piece
  addObject(true, {{2.0, 1.0}, {2.4, 1.0}, {2.4, 1.4}, {2.0, 1.4}});    // moved
  addObject(true, {{3.0, 3.0}, {3.2, 3.0}, {3.2, 3.2}, {3.0, 3.2}});    // skipped
  addObject(true, {{4.0, 0.5}, {4.0, 0.8}, {4.3, 0.8}, {4.3, 0.5}});    // clockwise, not moved
  const Pose2 motion[4] = {{1.0, 1.0, 0.0}, {0.5, 0.0, 0.5 * common::kPi}, {0.3, 0.0, 0.0}, {}};
  locomotion::NavObstacles& out = g_obstacles;
  ASSERT_EQ(buildNavObstacles(g_scene, motion, 2, out), Status::kOk);
  EXPECT_TRUE(out.hasBounds);
  EXPECT_EQ(out.bounds_world.min.x, 0.0);
  EXPECT_EQ(out.bounds_world.max.y, 4.0);
  ASSERT_EQ(out.obstacles.size(), 3u);
  expectBox(out.obstacles[0], 1.0, 1.0, 1.5, 1.5);  // static: the motion does not apply
  // Turned a quarter about the origin, (x, y) -> (-y, x), then 0.5 along x.
  expectBox(out.obstacles[1], -0.9, 2.0, -0.5, 2.4);
  EXPECT_EQ(geometry::regionDistance(out.obstacles[1].hull_world, {-0.7, 2.2}), 0.0);
  EXPECT_GT(geometry::regionDistance(out.obstacles[1].hull_world, {2.2, 1.2}), 1.0);
  expectBox(out.obstacles[2], 4.0, 0.5, 4.3, 0.8);
  // The skipped object's square is free space.
  EXPECT_GT(locomotion::pointClearance(out, {3.1, 3.1}), 0.5);

  // No motion: every object as in the scene, and none skipped.
  ASSERT_EQ(buildNavObstacles(g_scene, nullptr, -1, out), Status::kOk);
  ASSERT_EQ(out.obstacles.size(), 4u);
  expectBox(out.obstacles[1], 2.0, 1.0, 2.4, 1.4);
  expectBox(out.obstacles[2], 3.0, 3.0, 3.2, 3.2);
}

TEST(WalkPolicy, ObjectWithoutAHullIsLeftOutAndReported) {
  g_scene = planner::Scene{};
  g_scene.bounds = {{0.0, 0.0}, {5.0, 4.0}};
  addObject(true, {{1.0, 1.0}, {1.5, 1.0}, {1.5, 1.5}});
  addObject(true, {{2.0, 2.0}, {2.5, 2.5}, {3.0, 3.0}});  // collinear: no area
  addObject(false, {{4.0, 1.0}, {4.5, 1.0}, {4.5, 1.5}});
  const Status s = buildNavObstacles(g_scene, nullptr, -1, g_obstacles);
  EXPECT_EQ(s, Status::kDegenerate);
  ASSERT_EQ(g_obstacles.obstacles.size(), 2u);  // the others still go in
  EXPECT_NEAR(g_obstacles.obstacles[1].box_world.min.x, 4.0, 1e-12);
}

// --- straightWalk ------------------------------------------------------------

using Poses = common::FixedVector<Pose2, 64>;

// Poses evenly spaced from `from` to from + d, all at from.yaw.
void expectEvenSteps(const Poses& out, const Pose2& from, const Vec2& d, std::size_t steps) {
  ASSERT_EQ(out.size(), steps + 1);
  for (std::size_t i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(steps);
    expectPose(out[i], {from.x + t * d.x, from.y + t * d.y, from.yaw}, 1e-12);
  }
}

TEST(WalkPolicy, StraightWalkTakesForwardStepsOf20cmAndOthersOf10cm) {
  const Pose2 from{1.0, 2.0, 0.3};
  Poses out;
  const Vec2 ahead{common::dcos(0.3), common::dsin(0.3)};
  const Vec2 left{-ahead.y, ahead.x};
  // Forward 0.5 m: three steps of 0.167 m.
  ASSERT_EQ(straightWalk(from, ahead * 0.5, out), Status::kOk);
  expectEvenSteps(out, from, ahead * 0.5, 3);
  // Exactly 0.4 m forward: two steps, not three.
  ASSERT_EQ(straightWalk(from, ahead * 0.4, out), Status::kOk);
  expectEvenSteps(out, from, ahead * 0.4, 2);
  // Sideways 0.25 m and backwards 0.3 m: steps of at most 0.1 m.
  ASSERT_EQ(straightWalk(from, left * 0.25, out), Status::kOk);
  expectEvenSteps(out, from, left * 0.25, 3);
  ASSERT_EQ(straightWalk(from, ahead * -0.3, out), Status::kOk);
  expectEvenSteps(out, from, ahead * -0.3, 3);
  // Within 8 deg of the heading counts as forward; 9 deg does not.
  const Vec2 at7{common::dcos(0.3 + 7.0 * common::kPi / 180.0), common::dsin(0.3 + 7.0 * common::kPi / 180.0)};
  const Vec2 at9{common::dcos(0.3 - 9.0 * common::kPi / 180.0), common::dsin(0.3 - 9.0 * common::kPi / 180.0)};
  ASSERT_EQ(straightWalk(from, at7 * 0.6, out), Status::kOk);
  EXPECT_EQ(out.size(), 4u);
  ASSERT_EQ(straightWalk(from, at9 * 0.6, out), Status::kOk);
  EXPECT_EQ(out.size(), 7u);
  // No displacement: one step that stays.
  ASSERT_EQ(straightWalk(from, {0.0, 0.0}, out), Status::kOk);
  expectEvenSteps(out, from, {0.0, 0.0}, 1);
}

TEST(WalkPolicy, StraightWalkRefusesWhatItsOutputCannotHold) {
  const Pose2 from{0.0, 0.0, 0.0};
  common::FixedVector<Pose2, 3> out;
  ASSERT_EQ(straightWalk(from, {0.4, 0.0}, out), Status::kOk);  // two steps, three poses
  EXPECT_EQ(out.size(), 3u);
  EXPECT_EQ(straightWalk(from, {0.5, 0.0}, out), Status::kCapacityExceeded);
  EXPECT_EQ(straightWalk(from, {0.0, 0.25}, out), Status::kCapacityExceeded);
}

TEST(WalkPolicy, StraightWalkRefusesNonFiniteInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Poses out;
  EXPECT_EQ(straightWalk({0.0, 0.0, 0.0}, {nan, 0.0}, out), Status::kInvalidArgument);
  EXPECT_EQ(straightWalk({0.0, 0.0, 0.0}, {0.0, inf}, out), Status::kInvalidArgument);
  EXPECT_EQ(straightWalk({nan, 0.0, 0.0}, {0.2, 0.0}, out), Status::kInvalidArgument);
  EXPECT_EQ(straightWalk({0.0, 0.0, inf}, {0.2, 0.0}, out), Status::kInvalidArgument);
  EXPECT_EQ(out.size(), 0u);
}

// --- solveWalk ---------------------------------------------------------------

TEST(WalkPolicy, RetreatStepsBackOnlyWhileClearanceGrows) {
  // The object just released 0.4 m in front; a wall 0.95 m behind. Back
  // steps: 0.9 (clearance 0.5), 0.8 (0.6), 0.7 (0.65: the wall is now
  // nearer), and 0.6 would have 0.55: the retreat stops at 0.7 of the 0.5 m
  // allowed.
  room(-1.0, -2.0, 3.0, 2.0);
  addBox(g_obstacles, 1.4, -0.3, 1.8, 0.3);
  addBox(g_obstacles, 0.0, -2.0, 0.05, 2.0);
  WalkSettings s = settings();
  s.retreat_m = 0.5;
  WalkInput in = input({1.0, 0.0, 0.0}, {0.7, 0.0, 0.0});
  in.retreatFirst = true;
  WalkResult r;
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  ASSERT_EQ(r.path_world.size(), 4u) << "start and three back steps (the lattice starts on the target)";
  expectPose(r.path_world[0], {1.0, 0.0, 0.0}, 0.0);
  expectPose(r.path_world[1], {0.9, 0.0, 0.0}, 1e-12);
  expectPose(r.path_world[2], {0.8, 0.0, 0.0}, 1e-12);
  expectPose(r.path_world[3], {0.7, 0.0, 0.0}, 1e-12);
  EXPECT_EQ(g_navResult.path.poses_world.size(), 1u) << "the back steps are the retreat's, not the lattice's";
}

TEST(WalkPolicy, RetreatGoesStraightBackAtMostRetreatMetres) {
  room(0.0, 0.0, 4.0, 4.0);
  WalkSettings s = settings();
  s.retreat_m = 0.25;  // two 0.1 m back steps
  // Facing +y, so back is -y; the target is where two back steps end.
  WalkInput in = input({2.0, 2.5, 0.5 * common::kPi}, {2.0, 2.3, 0.5 * common::kPi});
  in.retreatFirst = true;
  WalkResult r;
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  ASSERT_EQ(r.path_world.size(), 3u);
  expectPose(r.path_world[1], {2.0, 2.4, 0.5 * common::kPi}, 1e-12);
  expectPose(r.path_world[2], {2.0, 2.3, 0.5 * common::kPi}, 1e-12);
  EXPECT_EQ(r.queries, 1);
}

TEST(WalkPolicy, RoomyMarginIsLimitedByTheRoomAtTheStartAndTheGoal) {
  // Base disc with 1 mm to spare: 0.3 - 0.01 + 0.001 + 0.015 = 0.306 m.
  const WalkSettings s = settings();
  WalkResult r;
  room(0.0, 0.0, 6.0, 4.0);
  ASSERT_EQ(walk(input({1.0, 2.0, 0.0}, {5.0, 2.0, 0.0}), s, r), Status::kOk);
  EXPECT_NEAR(r.margin_m, 0.065, 1e-12) << "room everywhere: the full 5 cm more";
  EXPECT_EQ(r.queries, 1);
  // The goal 0.33 m from a wall: 2.4 cm of room.
  ASSERT_EQ(walk(input({1.0, 2.0, 0.0}, {5.0, 0.33, 0.0}), s, r), Status::kOk);
  EXPECT_NEAR(r.margin_m, 0.015 + 0.024, 1e-9);
  EXPECT_EQ(r.queries, 1);
  // The start 0.32 m from a wall: 1.4 cm.
  ASSERT_EQ(walk(input({1.0, 0.32, 0.0}, {5.0, 2.0, 0.0}), s, r), Status::kOk);
  EXPECT_NEAR(r.margin_m, 0.015 + 0.014, 1e-9);
  // Every pose of the walk keeps that margin from the wall (y = 0).
  for (const Pose2& p : r.path_world) EXPECT_GE(p.y, 0.3 - 0.01 + 0.029 - 1e-9);
  // No room at all (the start 0.31 m off the wall, under 5 mm more): the plain margin.
  ASSERT_EQ(walk(input({1.0, 0.31, 0.0}, {5.0, 2.0, 0.0}), s, r), Status::kOk);
  EXPECT_NEAR(r.margin_m, 0.015, 1e-12);
}

// A walk to a grasp pose 0.31 m before a box (its target has no room for
// the extra clearance) along a wall 0.4 m beside the path: with
// approachBackoff_m the lattice walks to a roomier point 0.2 or 0.4 m from
// the target keeping the full 5 cm more from the wall, then onto the
// target; without, the whole walk keeps the plain margin.
TEST(WalkPolicy, ApproachBackoffKeepsTheExtraClearanceUpToAGraspPoseAndStepsOntoIt) {
  WalkSettings s = settings();
  room(0.0, 0.0, 6.0, 4.0);
  addBox(g_obstacles, 0.0, 0.0, 6.0, 1.6);  // the wall: y = 1.6
  addBox(g_obstacles, 4.31, 1.7, 4.8, 2.4);  // the object, 0.31 m ahead of the target
  const WalkInput in = input({1.0, 2.0, 0.0}, {4.0, 2.0, 0.0});
  WalkResult r;
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  EXPECT_NEAR(r.margin_m, 0.015, 1e-12) << "no room at the target: the plain margin";
  s.approachBackoff_m = 0.2;
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  EXPECT_NEAR(r.margin_m, 0.065, 1e-12);
  expectPose(r.path_world[r.path_world.size() - 1], in.target_world, 1e-12);
  for (std::size_t i = 0; i + 1 < r.path_world.size(); ++i) {
    EXPECT_GE(r.path_world[i].y - 1.6, 0.3 - 0.01 + 0.065 - 1e-9) << "pose " << i;
  }
}

// Physics' walks (forPhysics): 10 cm more, tapered. A walk along a wall
// between a start and a goal 0.33 m from it (2.4 cm of room each): cut to
// their room, the whole walk hugs the wall at 0.33 m, where JVRC-1's
// shoulder touched it in the sway; tapered, it keeps the full 10 cm (0.405
// m) once 0.75 m from both and never asks more than the start has.
TEST(WalkPolicy, TaperedExtraKeepsTheFullExtraAwayFromATightStartAndGoal) {
  WalkSettings s = settings();
  s.preferredExtraClearance_m = 0.10;
  WalkResult r;
  room(0.0, 0.0, 6.0, 4.0);
  // The goal's yaw free: arriving along the wall with the wall's yaw and no
  // turn in place there is beyond the lattice's 15 deg turns.
  WalkInput in = input({1.0, 0.33, 0.0}, {5.0, 0.33, 0.0});
  in.goalHasYaw = false;
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  EXPECT_NEAR(r.margin_m, 0.015 + 0.024, 1e-9) << "cut to the room at both ends";
  double lowestMid = 1.0;
  for (const Pose2& p : r.path_world) {
    if (p.x > 1.5 && p.x < 4.5) lowestMid = std::fmin(lowestMid, p.y);
  }
  EXPECT_LT(lowestMid, 0.36) << "the cut extra lets the walk hug the wall";

  s.taperExtraClearance = true;
  s.turnWhereExtraFits = true;
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  EXPECT_NEAR(r.margin_m, 0.015 + 0.10, 1e-12);
  EXPECT_EQ(r.queries, 1);
  ASSERT_GE(r.path_world.size(), 3u);
  expectPose(r.path_world[0], in.start_world, 0.0);
  expectPose(r.path_world[r.path_world.size() - 1], in.target_world, 1e-12);
  for (const Pose2& p : r.path_world) {
    // The disc asked of p's segments (their points nearest the start and
    // the goal lie at most a 0.2 m step nearer): 0.305 m + min(0.10,
    // 0.024 + 0.15 d_start, 0.024 + 0.15 d_goal).
    const double dStart = geometry::norm(p.position() - in.start_world.position());
    const double dGoal = geometry::norm(p.position() - in.target_world.position());
    const double extra = std::fmin(0.10, 0.024 + 0.15 * std::fmax(0.0, std::fmin(dStart, dGoal) - 0.2));
    EXPECT_GE(p.y, 0.305 + extra - 1e-9) << "at x " << p.x;
  }
  // Turns in place (a pose repeated with a new yaw) only at the start or
  // where the full 10 cm more fits.
  for (std::size_t i = 1; i + 1 < r.path_world.size(); ++i) {
    const Pose2& p = r.path_world[i];
    const Pose2& next = r.path_world[i + 1];
    if (geometry::norm(next.position() - p.position()) > 1e-9) continue;
    if (geometry::norm(p.position() - in.start_world.position()) < 1e-9) continue;
    EXPECT_GE(p.y, 0.405 - 1e-9) << "turn at x " << p.x;
  }
  for (const Pose2& p : r.path_world) {
    const double dStart = geometry::norm(p.position() - in.start_world.position());
    const double dGoal = geometry::norm(p.position() - in.target_world.position());
    if (dStart > 0.75 && dGoal > 0.75) {
      EXPECT_GE(p.y, 0.405 - 1e-9) << "at x " << p.x;
    }
  }
}

// A doorway of half-width w at x = 1.3..1.5 in a corridor; the robot walks
// straight through it along y = 0.
void doorway(double w) {
  room(-0.5, -0.8, 3.5, 0.8);
  addBox(g_obstacles, 1.3, w, 1.5, 1.0);
  addBox(g_obstacles, 1.3, -1.0, 1.5, -w);
}

TEST(WalkPolicy, NarrowDoorwayFallsBackToHalfTheExtraThenThePlainMargin) {
  WalkSettings s = settings();
  s.nav.expansionBudget = 2000;  // keeps the queries that cannot pass short
  const WalkInput in = input({0.0, 0.0, 0.0}, {3.0, 0.0, 0.0});
  WalkResult r;
  // Discs tried: 0.355 (5 cm more), 0.33, 0.3175, 0.31125, then 0.305.
  doorway(0.32);
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  EXPECT_EQ(r.queries, 3);
  EXPECT_NEAR(r.margin_m, 0.015 + 0.0125, 1e-12);
  doorway(0.308);
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  EXPECT_EQ(r.queries, 5);
  EXPECT_NEAR(r.margin_m, 0.015, 1e-12);
  expectPose(r.path_world[r.path_world.size() - 1], in.target_world, 1e-9);
  // Narrower than the plain disc: no walk.
  doorway(0.30);
  EXPECT_NE(walk(in, s, r), Status::kOk);
  EXPECT_EQ(r.queries, 5);
}

// Every pose of the path from index `from` on clears the plain disc
// (0.3 - 0.01 + 0.015 = 0.305 m) from every obstacle.
void expectPlainDiscFrom(const WalkResult& r, std::size_t from) {
  for (std::size_t i = from; i < r.path_world.size(); ++i) {
    EXPECT_GE(locomotion::pointClearance(g_obstacles, r.path_world[i].position()), 0.305 - 1e-9) << "pose " << i;
  }
}

TEST(WalkPolicy, StartInsideTheMarginStepsOutThenKeepsThePlainDisc) {
  // 0.29 m from the wall: inside the plain disc (0.305 m), outside the
  // escape disc (0.275 m). One 0.1 m side step (+y) leaves the plain disc
  // (0.39 m of clearance); the lattice goes on from there with the plain
  // disc and the full 5 cm more.
  room(0.0, 0.0, 6.0, 4.0);
  WalkSettings s = settings();
  const WalkInput in = input({1.0, 0.29, 0.0}, {4.0, 2.0, 0.0});
  WalkResult r;
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  EXPECT_EQ(r.queries, 2) << "the plain query, then the lattice after the escape step";
  EXPECT_NEAR(r.margin_m, 0.015 + 0.05, 1e-12);
  expectPose(r.path_world[0], in.start_world, 0.0);
  expectPose(r.path_world[1], {1.0, 0.39, 0.0}, 1e-12);
  expectPose(r.path_world[r.path_world.size() - 1], in.target_world, 1e-9);
  expectPlainDiscFrom(r, 1);
  // Without the escape the start's collision is the answer.
  s.escapeShrink_m = 0.0;
  EXPECT_EQ(walk(in, s, r), Status::kCollision);
  EXPECT_EQ(r.queries, 1);
}

TEST(WalkPolicy, StartInsideTheMarginBesideATargetAlongTheWallNeverComesBackInside) {
  // figure4 heavy seed 6: the chair released 0.304 m from the torso, and
  // the walk planned with the 3 cm smaller disc the whole way passed it at
  // 0.276 m (426 ticks of contact). Here the target lies along the wall the
  // start is too close to: the smaller disc's shortest way hugs the wall.
  room(0.0, 0.0, 6.0, 4.0);
  const WalkInput in = input({1.0, 0.29, 0.0}, {4.0, 0.5, 0.0});
  WalkResult r;
  ASSERT_EQ(walk(in, settings(), r), Status::kOk);
  expectPose(r.path_world[r.path_world.size() - 1], in.target_world, 1e-9);
  expectPlainDiscFrom(r, 1);
}

TEST(WalkPolicy, StartInsideTheEscapeDiscStepsOnlyAwayOrEndsInCollision) {
  // 0.26 m from the wall, facing away from it: a step straight on leaves
  // the plain disc without coming nearer to the wall on the way.
  room(0.0, 0.0, 6.0, 4.0);
  const WalkSettings s = settings();
  WalkResult r;
  ASSERT_EQ(walk(input({1.0, 0.26, 0.5 * common::kPi}, {4.0, 2.0, 0.0}), s, r), Status::kOk);
  expectPose(r.path_world[1], {1.0, 0.36, 0.5 * common::kPi}, 1e-12);
  expectPlainDiscFrom(r, 1);
  // In a 0.5 m slot no step gains room: the escape disc's query, kCollision.
  room(0.0, 0.0, 6.0, 4.0);
  addBox(g_obstacles, 0.0, 0.5, 6.0, 4.0);
  EXPECT_EQ(walk(input({1.0, 0.25, 0.0}, {4.0, 0.25, 0.0}), s, r), Status::kCollision);
  EXPECT_EQ(r.queries, 2);
  EXPECT_EQ(r.path_world.size(), 1u);
}

TEST(WalkPolicy, ExactTargetAppendsTheShuffleOntoTheTarget) {
  room(0.0, 0.0, 6.0, 4.0);
  const WalkSettings s = settings();
  WalkInput in = input({1.0, 2.0, 0.0}, {2.03, 2.01, 0.02});
  WalkResult r;
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  const std::size_t n = r.path_world.size();
  ASSERT_EQ(n, g_navResult.path.poses_world.size() + 1);
  expectPose(r.path_world[n - 1], in.target_world, 0.0);
  const Pose2 latticeEnd = r.path_world[n - 2];
  EXPECT_LE(geometry::norm(latticeEnd.position() - in.target_world.position()), in.goalTolerance_m);
  EXPECT_GT(geometry::norm(latticeEnd.position() - in.target_world.position()), 1e-3);
  // Without it the walk ends where the lattice stopped.
  in.exactTarget = false;
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  ASSERT_EQ(r.path_world.size(), g_navResult.path.poses_world.size());
  expectPose(r.path_world[r.path_world.size() - 1], latticeEnd, 0.0);
  // A lattice that lands on the target needs no shuffle: five forward steps.
  in = input({1.0, 2.0, 0.0}, {2.0, 2.0, 0.0});
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  EXPECT_EQ(r.path_world.size(), 6u);
  EXPECT_EQ(r.path_world.size(), g_navResult.path.poses_world.size());
}

// Figure 4's approach: the grasp pose 0.95 m straight ahead, 0.32 m short
// of the table's face. The lattice's 0.2 m steps reach it only by a detour
// with turns in place beside the table; straightWhenClear walks it straight
// at the start's heading (five 0.19 m steps), and not when the way is
// blocked, the target lies off the heading or asks another yaw.
TEST(WalkPolicy, StraightWhenClearWalksATargetAheadStraight) {
  room(0.0, 0.0, 7.0, 5.0);
  addBox(g_obstacles, 2.3, 1.8, 2.9, 3.2);  // the table
  WalkSettings s = settings();
  const WalkInput in = input({1.03, 2.5, 0.0}, {1.98, 2.5, 0.0});
  WalkResult r;
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  double turned = 0.0;
  for (std::size_t i = 1; i < r.path_world.size(); ++i) {
    turned += std::fabs(common::wrapAngle(r.path_world[i].yaw - r.path_world[i - 1].yaw));
  }
  EXPECT_GT(turned, 0.3);  // the lattice's detour
  EXPECT_GT(r.queries, 0);
  s.straightWhenClear = true;
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  ASSERT_EQ(r.path_world.size(), 6u);
  EXPECT_EQ(r.queries, 0);
  for (std::size_t i = 0; i < r.path_world.size(); ++i) {
    expectPose(r.path_world[i], {1.03 + 0.19 * static_cast<double>(i), 2.5, 0.0}, 1e-12);
  }
  // A box in the way, a target 20 deg off the heading, another yaw: the lattice.
  addBox(g_obstacles, 1.5, 2.75, 1.6, 3.0);  // 0.25 m beside the line: inside the 0.305 m disc
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  EXPECT_GT(r.queries, 0);
  room(0.0, 0.0, 7.0, 5.0);
  ASSERT_EQ(walk(input({1.0, 2.0, 0.0}, {1.94, 2.34, 0.0}), s, r), Status::kOk);
  EXPECT_GT(r.queries, 0);
  ASSERT_EQ(walk(input({1.0, 2.0, 0.0}, {2.0, 2.0, 0.3}), s, r), Status::kOk);
  EXPECT_GT(r.queries, 0);
}

TEST(WalkPolicy, RefusesNonFiniteStartOrTarget) {
  room(0.0, 0.0, 6.0, 4.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  WalkResult r;
  for (bool retreat : {false, true}) {
    WalkInput in = input({nan, 2.0, 0.0}, {4.0, 2.0, 0.0});
    in.retreatFirst = retreat;
    EXPECT_EQ(walk(in, settings(), r), Status::kInvalidArgument);
    in = input({1.0, 2.0, 0.0}, {4.0, nan, 0.0});
    in.retreatFirst = retreat;
    EXPECT_EQ(walk(in, settings(), r), Status::kInvalidArgument);
    in = input({1.0, 2.0, 0.0}, {4.0, 2.0, nan});
    EXPECT_EQ(walk(in, settings(), r), Status::kInvalidArgument);
    in = input({1.0, 2.0, 0.0}, {4.0, 2.0, 0.0});
    in.goalTolerance_m = nan;
    EXPECT_EQ(walk(in, settings(), r), Status::kInvalidArgument);
  }
}

TEST(WalkPolicy, RefusesBadInputAndSettings) {
  room(0.0, 0.0, 6.0, 4.0);
  WalkResult r;
  WalkInput in = input({1.0, 2.0, 0.0}, {4.0, 2.0, 0.0});
  in.obstacles = nullptr;
  EXPECT_EQ(walk(in, settings(), r), Status::kInvalidArgument);
  in.obstacles = &g_obstacles;
  WalkSettings s = settings();
  s.retreat_m = 1.5;
  EXPECT_EQ(walk(in, s, r), Status::kInvalidArgument);
  s = settings();
  s.preferredExtraClearance_m = -0.01;
  EXPECT_EQ(walk(in, s, r), Status::kInvalidArgument);
  s = settings();
  s.escapeShrink_m = 0.3;  // the whole radius
  EXPECT_EQ(walk(in, s, r), Status::kInvalidArgument);
  s = settings();
  s.retreat_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(walk(in, s, r), Status::kInvalidArgument);
  EXPECT_EQ(r.queries, 0);
  EXPECT_EQ(r.path_world.size(), 0u);
}

}  // namespace
// The taper is per obstacle: a grasp pose 0.31 m from its object has no
// room from it, but 0.40 m from a wall corner it has 10 cm of room from the
// wall, and the walk keeps that much from the corner on its way in (with
// the goal's least room for every obstacle it passed the corner 0.35 m
// off, and in physics a shoulder touched such a corner).
TEST(WalkPolicy, TaperedExtraFromAWallIsTheGoalsRoomFromThatWall) {
  WalkSettings s = settings();
  s.preferredExtraClearance_m = 0.10;
  s.taperExtraClearance = true;
  room(0.0, 0.0, 6.0, 4.0);
  addBox(g_obstacles, 4.31, 1.7, 4.8, 2.4);  // the object, 0.31 m ahead of the target
  addBox(g_obstacles, 3.7, 0.0, 3.8, 1.65);  // a wall whose corner is 0.403 m from the target
  const WalkInput in = input({1.0, 2.0, 0.0}, {4.0, 2.0, 0.0});
  WalkResult r;
  ASSERT_EQ(walk(in, s, r), Status::kOk);
  expectPose(r.path_world[r.path_world.size() - 1], in.target_world, 1e-12);
  const Vec2 corner{3.8, 1.65};
  const double goalRoom = geometry::norm(in.target_world.position() - corner) - 0.305;
  double nearest = 1.0;
  for (std::size_t i = 0; i + 1 < r.path_world.size(); ++i) {
    const Pose2& a = r.path_world[i];
    const Pose2& b = r.path_world[i + 1];
    nearest = std::fmin(nearest, geometry::distancePointSegment(corner, a.position(), b.position()));
  }
  EXPECT_GE(nearest, 0.305 + std::fmin(0.10, goalRoom) - 1e-9);
}

// WalkSettings::goalRoomShift_m: a goal 0.32 m before a box (1.5 cm of room
// beyond the plain disc, under the 5 cm extra) is walked to the roomiest point
// 2 or 4 cm from it, here 4 cm back from the box; the walk ends farther from
// the box than without, within the lattice's tolerance of that point. A goal
// with room for the extra is walked to as without.
TEST(WalkPolicy, GoalRoomShiftEndsTheWalkToATightGoalFartherFromTheBox) {
  WalkSettings s = settings();
  room(0.0, 0.0, 6.0, 4.0);
  addBox(g_obstacles, 4.32, 1.7, 4.8, 2.3);
  WalkInput in = input({1.0, 2.0, 0.0}, {4.0, 2.0, 0.0});
  in.goalHasYaw = false;
  in.exactTarget = false;
  WalkResult plain;
  ASSERT_EQ(walk(in, s, plain), Status::kOk);
  s.goalRoomShift_m = 0.04;
  WalkResult shifted;
  ASSERT_EQ(walk(in, s, shifted), Status::kOk);
  const Pose2 a = plain.path_world[plain.path_world.size() - 1];
  const Pose2 b = shifted.path_world[shifted.path_world.size() - 1];
  std::printf("end x %.4f m, shifted %.4f m\n", a.x, b.x);
  EXPECT_LT(b.x, a.x - 0.02) << "farther from the box's face at x = 4.32";
  EXPECT_LE(geometry::norm(b.position() - Vec2{3.96, 2.0}), in.goalTolerance_m + 1e-9);
  // In the open: the same walk.
  in.target_world = {3.0, 3.0, 0.0};
  s.goalRoomShift_m = 0.0;
  ASSERT_EQ(walk(in, s, plain), Status::kOk);
  s.goalRoomShift_m = 0.04;
  ASSERT_EQ(walk(in, s, shifted), Status::kOk);
  ASSERT_EQ(shifted.path_world.size(), plain.path_world.size());
  for (std::size_t i = 0; i < plain.path_world.size(); ++i) expectPose(shifted.path_world[i], plain.path_world[i], 0.0);
}

}  // namespace namo::exec
