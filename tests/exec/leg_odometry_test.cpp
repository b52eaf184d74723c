// Leg odometry and the measured ZMP on their own (core/exec/leg_odometry.hpp),
// fed with JVRC-1 postures made by leg IK from a known world motion and
// with wrenches built from chosen centres of pressure: the odometry follows
// the world when the feet do not slip, the stance passes by load, and the
// ZMP is the force-weighted centre of pressure.
#include "core/exec/leg_odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/dmath.hpp"
#include "tests/control/jvrc1_robot.hpp"
#include "tests/exec/leg_poses.hpp"

namespace namo::exec {
namespace {

using common::Side;
using common::Status;
using geometry::Pose2;
using geometry::Vec2;

const control::test::Jvrc1Robot& robot() { return control::test::jvrc1(); }

// The posture (joint angles) that puts the pelvis and the soles where asked.
control::ModelJointVector posesFor(const Pose2& pelvis, const Pose2 (&soles)[2], const double (&lift)[2]) {
  control::ModelJointVector q = robot().ready();
  EXPECT_EQ(test::setLegs(robot().legs, pelvis, soles, lift, q), Status::kOk);
  return q;
}

void expectPose(const Pose2& got, const Pose2& want, double tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(common::wrapAngle(got.yaw - want.yaw), 0.0, tol);
}

void configure(LegOdometry& odo) { ASSERT_EQ(odo.configure(robot().model, LegOdometrySettings{}), Status::kOk); }

TEST(LegOdometry, ResetPutsThePelvisAtTheStartWithTheLowerSoleOnTheFloor) {
  ASSERT_TRUE(robot().ok);
  LegOdometry odo;
  configure(odo);
  const Pose2 pelvis{1.0, 2.0, 0.4};
  const Pose2 soles[2] = {pelvis.compose({0.0, 0.09, 0.0}), pelvis.compose({0.05, -0.09, 0.0})};
  const double lift[2] = {0.0, 0.02};  // the right foot 2 cm up
  ASSERT_EQ(odo.reset(pelvis, posesFor(pelvis, soles, lift)), Status::kOk);
  EXPECT_EQ(odo.stance(), Side::kLeft);
  expectPose(odo.pelvisPlanar(), pelvis, 1e-12);
  EXPECT_NEAR(odo.pelvis().p.z(), test::kPelvisHeight_m, 1e-9);
  EXPECT_NEAR(odo.sole(Side::kLeft).p.z(), 0.0, 1e-12);
  EXPECT_NEAR(odo.sole(Side::kRight).p.z(), 0.02, 1e-9);
  expectPose(planarPose(odo.sole(Side::kRight)), soles[1], 1e-9);
  // The other way round: the right one is lower.
  const double liftLeft[2] = {0.02, 0.0};
  ASSERT_EQ(odo.reset(pelvis, posesFor(pelvis, soles, liftLeft)), Status::kOk);
  EXPECT_EQ(odo.stance(), Side::kRight);
  EXPECT_NEAR(odo.sole(Side::kRight).p.z(), 0.0, 1e-12);
}

// One step of a walk (world = odometry, no slip): the pelvis moves from
// `from` to `to` while `swing` lifts from its sole, swings and lands at
// `land`; then the load shifts onto it. `ticks` ticks; each tick checks the
// odometry against the world.
struct Walker {
  LegOdometry odo;
  Pose2 pelvis;
  Pose2 soles[2];
  double worst = 0.0;  // [m] or [rad], odometry pelvis against the world's

  void tick(const double (&lift)[2], const double (&load)[2]) {
    ASSERT_EQ(odo.update(posesFor(pelvis, soles, lift), load), Status::kOk);
    const Pose2 got = odo.pelvisPlanar();
    worst = std::fmax(worst, std::fmax(geometry::norm(got.position() - pelvis.position()),
                                       std::fabs(common::wrapAngle(got.yaw - pelvis.yaw))));
    worst = std::fmax(worst, std::fabs(odo.pelvis().p.z() - test::kPelvisHeight_m));
  }
  void step(Side swing, const Pose2& to, const Pose2& land, int ticks = 40) {
    const std::size_t s = common::index(swing);
    const std::size_t st = common::index(common::other(swing));
    const Pose2 from = pelvis;
    const Pose2 lifted = soles[s];
    double load[2] = {};
    load[st] = 600.0;
    for (int k = 1; k <= ticks; ++k) {
      const double u = static_cast<double>(k) / ticks;
      pelvis = geometry::lerp(from, to, u);
      soles[s] = geometry::lerp(lifted, land, u);
      double lift[2] = {};
      lift[s] = 0.04 * common::dsin(common::kPi * u);
      tick(lift, load);
      EXPECT_EQ(odo.stance(), common::other(swing)) << "the stance stays while the other swings";
    }
    // Landed: the load moves over in three ticks and the stance follows.
    const double zero[2] = {};
    for (double share : {0.5, 0.59, 0.61}) {
      load[s] = share * 600.0;
      load[st] = (1.0 - share) * 600.0;
      tick(zero, load);
    }
    EXPECT_EQ(odo.stance(), swing);
  }
};

TEST(LegOdometry, WalkingInPlaceKeepsThePelvisPose) {
  Walker w;
  configure(w.odo);
  w.pelvis = {0.5, -0.3, 0.3};
  w.soles[0] = w.pelvis.compose({0.0, 0.09, 0.0});
  w.soles[1] = w.pelvis.compose({0.0, -0.09, 0.0});
  const double flat[2] = {};
  ASSERT_EQ(w.odo.reset(w.pelvis, posesFor(w.pelvis, w.soles, flat)), Status::kOk);
  const Pose2 start = w.pelvis;
  for (int i = 0; i < 3; ++i) {
    w.step(Side::kRight, start, w.soles[1]);
    w.step(Side::kLeft, start, w.soles[0]);
  }
  expectPose(w.odo.pelvisPlanar(), start, 1e-9);
  EXPECT_LE(w.worst, 1e-9);
}

TEST(LegOdometry, WalkingForwardFollowsTheFeetAndPlantsEachWhereFkPutsIt) {
  Walker w;
  configure(w.odo);
  w.pelvis = {0.0, 0.0, 0.2};
  w.soles[0] = w.pelvis.compose({0.0, 0.09, 0.0});
  w.soles[1] = w.pelvis.compose({0.0, -0.09, 0.0});
  const double flat[2] = {};
  ASSERT_EQ(w.odo.reset(w.pelvis, posesFor(w.pelvis, w.soles, flat)), Status::kOk);
  // Steps of 0.2 m turning 0.05 rad: right, left, right, closing left.
  Pose2 torso = w.pelvis;
  Side swing = Side::kRight;
  for (int i = 0; i < 4; ++i) {
    const Pose2 next = i < 3 ? torso.compose({0.2, 0.0, 0.05}) : torso;
    const Pose2 land = next.compose({0.0, swing == Side::kLeft ? 0.09 : -0.09, 0.0});
    const Pose2 mid = geometry::lerp(torso, next, 0.5);
    w.step(swing, mid, land);
    // The new stance is planted where the joints put it: on its sole.
    expectPose(planarPose(w.odo.sole(swing)), land, 1e-9);
    EXPECT_NEAR(w.odo.sole(swing).p.z(), 0.0, 1e-12);
    torso = next;
    swing = common::other(swing);
  }
  EXPECT_LE(w.worst, 1e-9);
  EXPECT_GT(geometry::norm(w.odo.pelvisPlanar().position()), 0.5) << "it walked";
}

TEST(LegOdometry, StancePassesOnlyWithEnoughOfEnoughLoad) {
  LegOdometry odo;
  configure(odo);
  const Pose2 pelvis{};
  const Pose2 soles[2] = {{0.0, 0.09, 0.0}, {0.0, -0.09, 0.0}};
  const double flat[2] = {};
  const control::ModelJointVector poses = posesFor(pelvis, soles, flat);
  ASSERT_EQ(odo.reset(pelvis, poses), Status::kOk);
  ASSERT_EQ(odo.stance(), Side::kLeft);  // equal heights: the left
  ASSERT_EQ(odo.update(poses, {250.0, 350.0}), Status::kOk);     // 58 %: not enough
  EXPECT_EQ(odo.stance(), Side::kLeft);
  ASSERT_EQ(odo.update(poses, {10.0, 30.0}), Status::kOk);       // 75 % of 40 N: not standing
  EXPECT_EQ(odo.stance(), Side::kLeft);
  ASSERT_EQ(odo.update(poses, {230.0, 370.0}), Status::kOk);     // 62 %
  EXPECT_EQ(odo.stance(), Side::kRight);
  ASSERT_EQ(odo.update(poses, {250.0, 350.0}), Status::kOk);
  EXPECT_EQ(odo.stance(), Side::kRight);
  expectPose(odo.pelvisPlanar(), pelvis, 1e-9);
}

TEST(LegOdometry, RefusesBadSettings) {
  LegOdometry odo;
  EXPECT_EQ(odo.configure(robot().model, {0.5, 50.0}), Status::kInvalidArgument);
  EXPECT_EQ(odo.configure(robot().model, {1.0, 50.0}), Status::kInvalidArgument);
  EXPECT_EQ(odo.configure(robot().model, {0.6, -1.0}), Status::kInvalidArgument);
  EXPECT_EQ(odo.configure(robot().model, {std::nan(""), 50.0}), Status::kInvalidArgument);
  control::RobotModel empty;
  EXPECT_EQ(odo.configure(empty, LegOdometrySettings{}), Status::kInvalidArgument);
}

// --- measuredZmp -------------------------------------------------------------

// The ankle wrench of a floor force f_world acting at cop_world (world ==
// odometry frame here), in the ankle link's frame about its origin.
Wrench ankleWrench(const control::Pose3& T_odom_ankle, const Eigen::Vector3d& cop_world, const Eigen::Vector3d& f_world) {
  Wrench w;
  w.force_N = T_odom_ankle.R.transpose() * f_world;
  w.torque_Nm = T_odom_ankle.inverse().apply(cop_world).cross(w.force_N);
  return w;
}

struct Stand {
  control::ModelJointVector poses;
  control::Pose3 T_odom_pelvis;
  control::Pose3 T_odom_sole[2];
  control::Pose3 T_odom_ankle[2];
};

// Standing at `pelvis`, the left foot 0.1 m ahead and turned, both flat.
Stand stand(const Pose2& pelvis) {
  Stand s;
  const Pose2 soles[2] = {pelvis.compose({0.1, 0.1, 0.1}), pelvis.compose({-0.05, -0.09, -0.05})};
  const double flat[2] = {};
  s.poses = posesFor(pelvis, soles, flat);
  s.T_odom_pelvis = flatPose(pelvis, test::kPelvisHeight_m);
  for (Side side : {Side::kLeft, Side::kRight}) {
    const std::size_t i = common::index(side);
    control::Pose3 T_root_sole;
    control::Pose3 T_root_ankle;
    EXPECT_EQ(robot().model.solePose(s.poses, side, T_root_sole), Status::kOk);
    EXPECT_EQ(robot().model.linkPose(s.poses, robot().model.sole(side).ankleLink, T_root_ankle), Status::kOk);
    s.T_odom_sole[i] = s.T_odom_pelvis * T_root_sole;
    s.T_odom_ankle[i] = s.T_odom_pelvis * T_root_ankle;
  }
  return s;
}

TEST(MeasuredZmp, IsTheForceWeightedCentreOfPressureOfTheFeet) {
  const Stand s = stand({1.0, 2.0, 0.4});
  // Centres of pressure on each sole (sole frame), and floor forces with shear.
  const Eigen::Vector3d copL = s.T_odom_sole[0].apply({0.03, -0.01, 0.0});
  const Eigen::Vector3d copR = s.T_odom_sole[1].apply({-0.02, 0.015, 0.0});
  const Eigen::Vector3d fL(5.0, -3.0, 300.0);
  const Eigen::Vector3d fR(-2.0, 4.0, 200.0);
  const Wrench w[2] = {ankleWrench(s.T_odom_ankle[0], copL, fL), ankleWrench(s.T_odom_ankle[1], copR, fR)};
  Vec2 zmp{-9.0, -9.0};
  ASSERT_TRUE(measuredZmp(robot().model, s.T_odom_sole, w, 50.0, &zmp));
  const Eigen::Vector3d want = (copL * 300.0 + copR * 200.0) / 500.0;
  EXPECT_NEAR(zmp.x, want.x(), 1e-12);
  EXPECT_NEAR(zmp.y, want.y(), 1e-12);
  // One foot alone: its own centre of pressure.
  const Wrench leftOnly[2] = {w[0], Wrench{}};
  ASSERT_TRUE(measuredZmp(robot().model, s.T_odom_sole, leftOnly, 50.0, &zmp));
  EXPECT_NEAR(zmp.x, copL.x(), 1e-12);
  EXPECT_NEAR(zmp.y, copL.y(), 1e-12);
}

TEST(MeasuredZmp, IgnoresAFootPullingUpAndRefusesTooLittleLoad) {
  const Stand s = stand({0.0, 0.0, -0.7});
  const Eigen::Vector3d copR = s.T_odom_sole[1].apply({0.04, 0.0, 0.0});
  // The lifted left foot's sensor reads a little pull (its own weight).
  Wrench w[2] = {ankleWrench(s.T_odom_ankle[0], s.T_odom_sole[0].p, {0.0, 0.0, -8.0}),
                 ankleWrench(s.T_odom_ankle[1], copR, {0.0, 0.0, 600.0})};
  Vec2 zmp;
  ASSERT_TRUE(measuredZmp(robot().model, s.T_odom_sole, w, 50.0, &zmp));
  EXPECT_NEAR(zmp.x, copR.x(), 1e-12);
  EXPECT_NEAR(zmp.y, copR.y(), 1e-12);
  // 40 N in all: not standing; the ZMP is left as it was.
  w[1] = ankleWrench(s.T_odom_ankle[1], copR, {0.0, 0.0, 40.0});
  zmp = {7.0, 8.0};
  EXPECT_FALSE(measuredZmp(robot().model, s.T_odom_sole, w, 50.0, &zmp));
  EXPECT_EQ(zmp.x, 7.0);
  EXPECT_EQ(zmp.y, 8.0);
}

}  // namespace
}  // namespace namo::exec
