// The walk watch on its own (core/exec/walk_watch.hpp), without the plant:
// a held object that left the grasp, and an object that moved onto the
// path still ahead.
#include "core/exec/walk_watch.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace namo::exec {
namespace {

using geometry::Pose2;
using geometry::Vec2;

// A 0.6 m square box, centred on its frame's origin.
const Vec2 kBox[4] = {{-0.3, -0.3}, {0.3, -0.3}, {0.3, 0.3}, {-0.3, 0.3}};

struct Placed {
  Vec2 v[4];
  explicit Placed(const Pose2& T) {
    for (int k = 0; k < 4; ++k) v[k] = T.apply(kBox[k]);
  }
  [[nodiscard]] geometry::ConvexView view() const { return {v, 4}; }
};

// The robot pulls the box along -x: the box is carried 0.8 m in front of
// the torso (its near side 0.5 m away), 0.1 m along the carry by now.
HeldVerdict check(const Pose2& tracked, Vec2* slip, const Vec2& torso = {0.0, 0.0}) {
  const Placed hull(tracked);
  HeldWatchInput in;
  in.T_world_object = tracked;
  in.T_world_carried = {0.8, 0.0, 0.0};
  in.reference_object = {};
  in.hull_world = hull.view();
  in.torso_world = torso;
  HeldWatchSettings s;
  s.disc_m = 0.305;  // the executive's for a 0.3 m radius: - 1 cm slack + 1.5 cm margin
  return checkHeld(in, s, slip);
}

TEST(HeldWatch, AnObjectWithinTheLimitIsHeld) {
  Vec2 slip{9.0, 9.0};
  EXPECT_EQ(check({0.8 - 0.04, 0.03, 0.0}, &slip), HeldVerdict::kHeld);  // 5 cm: as fault-free carries reach
  EXPECT_EQ(slip.x, 0.0);
  EXPECT_EQ(slip.y, 0.0);
}

TEST(HeldWatch, AnObjectBeyondTheLimitHasSlippedByItsOffset) {
  Vec2 slip;
  // 8 cm along the carry, its near side still 0.42 m from the torso.
  EXPECT_EQ(check({0.8 - 0.08, 0.0, 0.0}, &slip), HeldVerdict::kSlipped);
  EXPECT_NEAR(slip.x, -0.08, 1e-12);
  EXPECT_NEAR(slip.y, 0.0, 1e-12);
}

TEST(HeldWatch, ASlipIntoTheRobotsMarginIsInside) {
  Vec2 slip;
  // 10 cm towards the torso (the slip fault of a pull): its near side at
  // x = 0.4, 0.28 m from a torso at x = 0.12: inside the 0.305 m margin.
  EXPECT_EQ(check({0.7, 0.0, 0.0}, &slip, {0.12, 0.0}), HeldVerdict::kInside);
  EXPECT_NEAR(slip.x, -0.1, 1e-12);
  // The same slip with the torso further back is only slipped.
  EXPECT_EQ(check({0.7, 0.0, 0.0}, &slip, {-0.1, 0.0}), HeldVerdict::kSlipped);
}

TEST(HeldWatch, ANonFiniteEstimateIsNoSlip) {
  Vec2 slip;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(check({nan, 0.0, 0.0}, &slip), HeldVerdict::kHeld);
}

// A walk along +x from 0 to 2 m in 0.2 m poses.
common::FixedVector<Pose2, 16> straightPath() {
  common::FixedVector<Pose2, 16> p;
  for (int i = 0; i <= 10; ++i) EXPECT_EQ(p.pushBack({0.2 * i, 0.0, 0.0}), common::Status::kOk);
  return p;
}

TEST(PathWatch, AnObjectPushedOntoThePathAheadBlocksIt) {
  const auto path = straightPath();
  // Box centred 0.5 m to the side of x = 1.4: its side 0.2 m from the path.
  const Placed beside(Pose2{1.4, 0.5, 0.0});
  EXPECT_TRUE(pathBlocked(beside.view(), {0.5, 0.0}, path, 3, 0.305));
  // 0.7 m to the side: its side 0.4 m away, beyond the 0.305 m margin.
  const Placed clear(Pose2{1.4, 0.7, 0.0});
  EXPECT_FALSE(pathBlocked(clear.view(), {0.5, 0.0}, path, 3, 0.305));
}

TEST(PathWatch, OnlyThePathAheadCounts) {
  const auto path = straightPath();
  // On the path behind the robot (it stands at 1.5 m, poses from 8 on ahead).
  const Placed behind(Pose2{0.4, 0.0, 0.0});
  EXPECT_FALSE(pathBlocked(behind.view(), {1.5, 0.0}, path, 8, 0.305));
  // The segment from where the robot is to the next pose counts.
  const Placed next(Pose2{1.55, 0.55, 0.0});
  EXPECT_TRUE(pathBlocked(next.view(), {1.5, 0.0}, path, 8, 0.305));
}

TEST(PathWatch, AtTheEndOfThePathTheRobotsOwnPlaceCounts) {
  const auto path = straightPath();
  const Placed onRobot(Pose2{2.0, 0.55, 0.0});
  EXPECT_TRUE(pathBlocked(onRobot.view(), {2.0, 0.0}, path, path.size(), 0.305));
  const Placed away(Pose2{2.0, 1.0, 0.0});
  EXPECT_FALSE(pathBlocked(away.view(), {2.0, 0.0}, path, path.size(), 0.305));
}

// A robot facing +x with its soles 0.09 m either side of the origin and
// the box 0.45 m ahead, 0.45 m to one side: the sole on the box's side swings
// first, so the first shift of the COM goes to the other sole, away from it.
TEST(RetreatLead, TheSoleNearerTheObstaclesSwingsFirst) {
  const Vec2 soles[2] = {{0.0, 0.09}, {0.0, -0.09}};
  for (const double side : {-0.45, 0.45}) {
    const Placed box(Pose2{0.75, side, 0.0});
    locomotion::NavObstacles obstacles;
    geometry::Polygon hull;
    for (const Vec2& v : box.v) ASSERT_EQ(hull.pushBack(v), common::Status::kOk);
    ASSERT_EQ(locomotion::addConvexObstacle(&obstacles, hull), common::Status::kOk);
    EXPECT_EQ(firstSwingTowards(obstacles, soles), side < 0.0 ? locomotion::Foot::kRight : locomotion::Foot::kLeft);
  }
}

}  // namespace
}  // namespace namo::exec
