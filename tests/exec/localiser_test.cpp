// The localiser on its own: sightings pull the world-from-odometry estimate
// by the gain, late frames are matched with the odometry of their own time,
// bad odometry is refused, and the applied transform follows its target
// through the first-order filter.
#include "core/exec/localiser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/common/dmath.hpp"

namespace namo::exec {
namespace {

using common::Status;
using geometry::Pose2;

constexpr std::int64_t kTickUs = 5000;

void expectPose(const Pose2& got, const Pose2& want, double tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(common::wrapAngle(got.yaw - want.yaw), 0.0, tol);
}

// Gain 1 and no smoothing: the applied estimate is the last sighting's.
void configureImmediate(Localiser& l) { ASSERT_EQ(l.configure({1.0, 0.0, 0.005}), Status::kOk); }

TEST(Localiser, SightingWithFullGainPutsTheTorsoWhereTheTrackerSawIt) {
  Localiser l;
  configureImmediate(l);
  const Pose2 odom{1.0, -0.5, 0.5 * common::kPi};
  ASSERT_EQ(l.tick(0, odom), Status::kOk);
  const Pose2 seen{3.0, 2.0, 0.5 * common::kPi + 0.1};
  l.observe(0, seen);
  ASSERT_EQ(l.tick(kTickUs, odom), Status::kOk);  // the filter applies it at the tick
  expectPose(l.torso(), seen, 1e-12);
  // T_world_odom * T_odom_torso = T_world_torso, with odometry's rotation.
  expectPose(l.worldFromOdom().compose(odom), seen, 1e-12);
  expectPose(l.odometry(), odom, 0.0);
}

TEST(Localiser, EachSightingMovesTheEstimateByTheGain) {
  Localiser l;
  ASSERT_EQ(l.configure({0.2, 0.0, 0.005}), Status::kOk);
  const Pose2 odom{1.0, 0.0, 0.0};
  ASSERT_EQ(l.tick(0, odom), Status::kOk);
  // The tracker sees the torso 1 m ahead and 0.5 m left of its odometry:
  // T_world_odom = (1, 0.5, 0.3) would explain it.
  const Pose2 T_world_odom{1.0, 0.5, 0.3};
  const Pose2 seen = T_world_odom.compose(odom);
  l.observe(0, seen);
  ASSERT_EQ(l.tick(kTickUs, odom), Status::kOk);
  expectPose(l.worldFromOdom(), {0.2, 0.1, 0.06}, 1e-12);
  l.observe(kTickUs, seen);
  ASSERT_EQ(l.tick(2 * kTickUs, odom), Status::kOk);
  // 0.2 of the remaining 0.8 more: 0.36 of the way.
  expectPose(l.worldFromOdom(), {0.36, 0.18, 0.108}, 1e-12);
}

TEST(Localiser, YawIsPulledAlongTheShorterArc) {
  Localiser l;
  ASSERT_EQ(l.configure({0.5, 0.0, 0.005}), Status::kOk);
  ASSERT_EQ(l.tick(0, Pose2{}), Status::kOk);
  l.observe(0, {0.0, 0.0, 3.1});
  l.observe(0, {0.0, 0.0, 3.1});  // target yaw 3.1 * 0.75 = 2.325
  ASSERT_EQ(l.tick(kTickUs, Pose2{}), Status::kOk);
  EXPECT_NEAR(l.worldFromOdom().yaw, 2.325, 1e-12);
  // -3.1 is 0.83 rad away across +-pi, not 5.4 rad back through 0.
  l.observe(kTickUs, {0.0, 0.0, -3.1});
  ASSERT_EQ(l.tick(2 * kTickUs, Pose2{}), Status::kOk);
  const double expected = common::wrapAngle(2.325 + 0.5 * common::wrapAngle(-3.1 - 2.325));
  EXPECT_NEAR(l.worldFromOdom().yaw, expected, 1e-12);
  EXPECT_GT(std::fabs(l.worldFromOdom().yaw), 2.325) << "turned towards 0 instead of across pi";
}

TEST(Localiser, LateFrameUsesTheOdometryOfItsOwnTime) {
  Localiser l;
  configureImmediate(l);
  // Odometry walks 1 cm a tick along x; the world is the odometry frame
  // moved by (1, 2) and turned by 0.2 rad.
  const Pose2 T_world_odom{1.0, 2.0, 0.2};
  auto odomAt = [](int k) { return Pose2{0.01 * k, 0.0, 0.0}; };
  for (int k = 0; k <= 10; ++k) ASSERT_EQ(l.tick(k * kTickUs, odomAt(k)), Status::kOk);
  // A frame taken at tick 4 arrives now, at tick 10 (and one between ticks
  // 4 and 5 belongs to tick 4 as well).
  l.observe(4 * kTickUs, T_world_odom.compose(odomAt(4)));
  ASSERT_EQ(l.tick(11 * kTickUs, odomAt(11)), Status::kOk);
  expectPose(l.worldFromOdom(), T_world_odom, 1e-12);
  l.observe(4 * kTickUs + 2500, T_world_odom.compose(odomAt(4)));
  ASSERT_EQ(l.tick(12 * kTickUs, odomAt(12)), Status::kOk);
  expectPose(l.worldFromOdom(), T_world_odom, 1e-12);
  // Matched with the odometry of the arrival it would have been 8 cm off.
  EXPECT_NEAR(geometry::norm(T_world_odom.compose(odomAt(4)).compose(odomAt(12).inverse()).position() -
                             T_world_odom.position()),
              0.08, 1e-12);
}

TEST(Localiser, FrameOlderThanTheHistoryUsesTheOldestOdometryKept) {
  Localiser l;
  configureImmediate(l);
  const int ticks = static_cast<int>(limits::kOdometryHistory) + 10;
  auto odomAt = [](int k) { return Pose2{0.01 * k, 0.0, 0.0}; };
  for (int k = 0; k < ticks; ++k) ASSERT_EQ(l.tick(k * kTickUs, odomAt(k)), Status::kOk);
  const int oldest = ticks - static_cast<int>(limits::kOdometryHistory);
  // A frame from before the history: the oldest kept sample stands in.
  l.observe(0, {5.0, 0.0, 0.0});
  ASSERT_EQ(l.tick(ticks * kTickUs, odomAt(ticks)), Status::kOk);
  expectPose(l.worldFromOdom(), Pose2{5.0, 0.0, 0.0}.compose(odomAt(oldest).inverse()), 1e-12);
}

TEST(Localiser, NonFiniteOdometryIsRefusedAndTheLastGoodPoseKept) {
  Localiser l;
  configureImmediate(l);
  const Pose2 good{0.3, 0.4, 0.1};
  ASSERT_EQ(l.tick(0, good), Status::kOk);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(l.tick(kTickUs, {nan, 0.0, 0.0}), Status::kInvalidArgument);
  EXPECT_EQ(l.tick(2 * kTickUs, {0.0, inf, 0.0}), Status::kInvalidArgument);
  EXPECT_EQ(l.tick(3 * kTickUs, {0.0, 0.0, nan}), Status::kInvalidArgument);
  expectPose(l.odometry(), good, 0.0);
  // The refused ticks are recorded with the good pose: a frame from one of
  // them is matched with it, and the estimate stays finite.
  const Pose2 seen{2.0, 1.0, 0.0};
  l.observe(2 * kTickUs, seen);
  ASSERT_EQ(l.tick(4 * kTickUs, good), Status::kOk);
  expectPose(l.worldFromOdom(), seen.compose(good.inverse()), 1e-12);
  expectPose(l.torso(), seen, 1e-12);
}

TEST(Localiser, NonFiniteSightingIsIgnored) {
  Localiser l;
  configureImmediate(l);
  ASSERT_EQ(l.tick(0, Pose2{}), Status::kOk);
  l.observe(0, {1.0, 2.0, 0.0});
  ASSERT_EQ(l.tick(kTickUs, Pose2{}), Status::kOk);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  l.observe(kTickUs, {nan, 0.0, 0.0});
  l.observe(kTickUs, {0.0, std::numeric_limits<double>::infinity(), 0.0});
  l.observe(kTickUs, {0.0, 0.0, nan});
  ASSERT_EQ(l.tick(2 * kTickUs, Pose2{}), Status::kOk);
  // One bad frame must not poison the estimate for good.
  expectPose(l.worldFromOdom(), {1.0, 2.0, 0.0}, 0.0);
  l.observe(2 * kTickUs, {3.0, 2.0, 0.0});
  ASSERT_EQ(l.tick(3 * kTickUs, Pose2{}), Status::kOk);
  expectPose(l.torso(), {3.0, 2.0, 0.0}, 1e-12);
}

TEST(Localiser, SmoothingFollowsTheTargetAsAFirstOrderFilter) {
  Localiser l;
  const LocaliserSettings s{1.0, 0.5, 0.005};
  ASSERT_EQ(l.configure(s), Status::kOk);
  ASSERT_EQ(l.tick(0, Pose2{}), Status::kOk);
  l.observe(0, {1.0, -2.0, 0.4});
  const double k = s.dt_s / (s.smoothingTime_s + s.dt_s);
  double previous = 0.0;
  for (int n = 1; n <= 1000; ++n) {
    ASSERT_EQ(l.tick(n * kTickUs, Pose2{}), Status::kOk);
    const double fraction = 1.0 - std::pow(1.0 - k, n);
    const Pose2& w = l.worldFromOdom();
    ASSERT_NEAR(w.x, fraction, 1e-9) << "tick " << n;
    ASSERT_NEAR(w.y, -2.0 * fraction, 1e-9) << "tick " << n;
    ASSERT_NEAR(w.yaw, 0.4 * fraction, 1e-9) << "tick " << n;
    ASSERT_GT(w.x, previous) << "monotone, no overshoot";
    ASSERT_LE(w.x, 1.0);
    previous = w.x;
    if (n == 100) {
      EXPECT_NEAR(w.x, 1.0 - std::exp(-1.0), 0.01) << "one time constant: 63 %";
    }
  }
  // 5 s = 10 time constants: within 5e-5 of the way.
  expectPose(l.worldFromOdom(), {1.0, -2.0, 0.4}, 2e-4);
}

TEST(Localiser, SightingBeforeTheFirstTickIsIgnored) {
  Localiser l;
  configureImmediate(l);
  l.observe(0, {5.0, 5.0, 1.0});
  ASSERT_EQ(l.tick(0, Pose2{}), Status::kOk);
  ASSERT_EQ(l.tick(kTickUs, Pose2{}), Status::kOk);
  expectPose(l.worldFromOdom(), Pose2{}, 0.0);
}

TEST(Localiser, ConfigureRefusesBadSettingsAndForgetsEverything) {
  Localiser l;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(l.configure({0.0, 0.5, 0.005}), Status::kInvalidArgument);
  EXPECT_EQ(l.configure({1.01, 0.5, 0.005}), Status::kInvalidArgument);
  EXPECT_EQ(l.configure({nan, 0.5, 0.005}), Status::kInvalidArgument);
  EXPECT_EQ(l.configure({0.2, -0.1, 0.005}), Status::kInvalidArgument);
  EXPECT_EQ(l.configure({0.2, nan, 0.005}), Status::kInvalidArgument);
  EXPECT_EQ(l.configure({0.2, 0.5, 0.0}), Status::kInvalidArgument);
  EXPECT_EQ(l.configure({0.2, 0.5, nan}), Status::kInvalidArgument);
  ASSERT_EQ(l.configure({1.0, 0.0, 0.005}), Status::kOk);
  ASSERT_EQ(l.tick(0, {1.0, 1.0, 0.0}), Status::kOk);
  l.observe(0, {3.0, 1.0, 0.0});
  ASSERT_EQ(l.tick(kTickUs, {1.0, 1.0, 0.0}), Status::kOk);
  ASSERT_NEAR(l.worldFromOdom().x, 2.0, 1e-12);
  ASSERT_EQ(l.configure({1.0, 0.0, 0.005}), Status::kOk);
  expectPose(l.worldFromOdom(), Pose2{}, 0.0);
  expectPose(l.odometry(), Pose2{}, 0.0);
  l.observe(0, {9.0, 9.0, 0.0});  // no history after configure: ignored
  ASSERT_EQ(l.tick(2 * kTickUs, Pose2{}), Status::kOk);
  expectPose(l.worldFromOdom(), Pose2{}, 0.0);
}

}  // namespace
}  // namespace namo::exec
