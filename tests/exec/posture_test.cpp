// Whole-body posture on its own (core/exec/posture.hpp): every check is
// forward kinematics and the whole-body COM of the joints it returns, on
// JVRC-1's model: the COM where the body asks (loads included), the soles
// where the feet go, the pelvis at its height and heading, the upper body
// as given; the pelvis predicted from the last solve; statuses.
#include "core/exec/posture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/dmath.hpp"
#include "core/exec/leg_odometry.hpp"
#include "tests/control/jvrc1_robot.hpp"

namespace namo::exec {
namespace {

using common::Side;
using common::Status;
using geometry::Pose2;
using geometry::Vec2;

const control::test::Jvrc1Robot& robot() { return control::test::jvrc1(); }

PostureSettings settings() { return {0.72, control::WholeBodySettings{}}; }

// A walking-like instant: the left foot swinging 3 cm up and 10 cm ahead,
// the right 10 cm behind, the COM over the right half, the pelvis turned.
BodySample swingInstant() {
  BodySample b;
  b.walking = true;
  const Pose2 mid{0.4, -0.2, 0.3};
  b.feet[0].T_world_foot = mid.compose({0.1, 0.09, 0.02});
  b.feet[0].lift_m = 0.03;
  b.feet[1].T_world_foot = mid.compose({-0.1, -0.09, -0.01});
  b.com_world = mid.apply({0.0, -0.04});
  b.comPattern_world = b.com_world;
  b.torsoYaw = 0.3;
  return b;
}

struct Measured {
  double solePosition_m = 0.0;      // worst of both soles
  double soleOrientation_rad = 0.0;
  double com_m = 0.0;               // |COM xy - asked|
  Eigen::Vector3d com_world = Eigen::Vector3d::Zero();
};

// FK and the COM of the result, independently of the solver's own figures.
Measured measure(const BodySample& body, const PostureResult& res, const common::VectorBase<control::PointLoad>& loads) {
  const control::RobotModel& model = robot().model;
  Measured m;
  control::LinkPoses poses;
  EXPECT_EQ(model.forwardKinematics(res.q, poses), Status::kOk);
  for (Side side : {Side::kLeft, Side::kRight}) {
    const locomotion::FootState& f = body.feet[common::index(side)];
    const control::Pose3 want = flatPose(f.T_world_foot, f.lift_m);
    const control::Pose3 got = res.T_world_pelvis * model.T_root_sole(poses, side);
    m.solePosition_m = std::max(m.solePosition_m, (got.p - want.p).norm());
    m.soleOrientation_rad = std::max(m.soleOrientation_rad, control::rotationVector(want.R * got.R.transpose()).norm());
  }
  control::CenterOfMass com;
  EXPECT_EQ(model.centerOfMass(poses, loads, com), Status::kOk);
  m.com_world = res.T_world_pelvis.apply(com.p_root_m);
  m.com_m = std::hypot(m.com_world.x() - body.com_world.x, m.com_world.y() - body.com_world.y);
  EXPECT_TRUE(model.withinLimits(res.q));
  return m;
}

TEST(Posture, ComAndSolesOfTheResultAreWhereAsked) {
  const control::test::Jvrc1Robot& r = robot();
  ASSERT_TRUE(r.ok);
  Posture posture;
  ASSERT_EQ(posture.configure(r.model, r.legs, settings()), Status::kOk);
  const BodySample body = swingInstant();
  const control::ModelJointVector upper = r.ready();
  PostureResult res;
  ASSERT_EQ(posture.solve(body, upper, control::PointLoads{}, res), Status::kOk);
  const Measured m = measure(body, res, control::PointLoads{});
  std::printf("[posture] sole error %.3g m %.3g rad, COM error %.3g m, %d iterations\n", m.solePosition_m,
              m.soleOrientation_rad, m.com_m, res.iterations);
  EXPECT_LE(m.solePosition_m, 1e-6);
  EXPECT_LE(m.soleOrientation_rad, 1e-6);
  EXPECT_LE(m.com_m, settings().wholeBody.comTolerance_m);
  EXPECT_LT((m.com_world - res.com_world).norm(), 1e-12) << "the reported COM is the joints' COM";
  // The pelvis at its height and the body's heading.
  EXPECT_NEAR(res.T_world_pelvis.p.z(), 0.72, 1e-12);
  EXPECT_NEAR(planarPose(res.T_world_pelvis).yaw, 0.3, 1e-12);
  EXPECT_LT(std::fabs(res.T_world_pelvis.R(2, 2) - 1.0), 1e-12) << "upright";
  // Every joint outside the legs is the upper body's, untouched.
  for (std::size_t j = 0; j < r.model.dof(); ++j) {
    bool leg = false;
    for (Side side : {Side::kLeft, Side::kRight}) {
      for (std::size_t k = 0; k < control::kLegDof; ++k) leg = leg || r.legs.modelJoint(side, k) == j;
    }
    if (!leg) {
      EXPECT_EQ(res.q(static_cast<int>(j)), upper(static_cast<int>(j))) << r.model.jointName(j);
    }
  }
}

TEST(Posture, LoadsInTheHandsMoveThePelvisBack) {
  const control::test::Jvrc1Robot& r = robot();
  Posture posture;
  ASSERT_EQ(posture.configure(r.model, r.legs, settings()), Status::kOk);
  BodySample body = swingInstant();
  body.feet[0].lift_m = 0.0;
  PostureResult free;
  ASSERT_EQ(posture.solve(body, r.ready(), control::PointLoads{}, free), Status::kOk);
  // 10 kg held in front (5 kg at each wrist): the pelvis goes back to keep
  // the COM where it was asked.
  control::PointLoads loads;
  for (const char* wrist : {"l_wrist", "r_wrist"}) {
    ASSERT_EQ(loads.pushBack({r.model.findLink(wrist).valueOr(0), 5.0, Eigen::Vector3d::Zero()}), Status::kOk);
  }
  PostureResult loaded;
  ASSERT_EQ(posture.solve(body, r.ready(), loads, loaded), Status::kOk);
  const Measured m = measure(body, loaded, loads);
  EXPECT_LE(m.com_m, settings().wholeBody.comTolerance_m);
  EXPECT_LE(m.solePosition_m, 1e-6);
  // Along the heading (0.3 rad), in the pelvis's own terms.
  const Pose2 heading{0.0, 0.0, 0.3};
  const Vec2 back = heading.inverse().rotate(
      {loaded.T_world_pelvis.p.x() - free.T_world_pelvis.p.x(), loaded.T_world_pelvis.p.y() - free.T_world_pelvis.p.y()});
  std::printf("[posture] 10 kg in the hands: pelvis %.4f m along, %.4f m across\n", back.x, back.y);
  EXPECT_LT(back.x, -0.02);
  EXPECT_LT(std::fabs(back.y), 0.01);
  // Without the loads in the COM sum, the same joints would put the COM ahead of the target.
  const Measured unloadedCom = measure(body, loaded, control::PointLoads{});
  EXPECT_GT(unloadedCom.com_m, 0.01);
}

TEST(Posture, PelvisIsPredictedFromTheLastSolve) {
  const control::test::Jvrc1Robot& r = robot();
  Posture posture;
  ASSERT_EQ(posture.configure(r.model, r.legs, settings()), Status::kOk);
  // Before any solve: the pelvis under the COM.
  const control::Pose3 first = posture.predictPelvis({1.0, 2.0}, 0.5);
  EXPECT_EQ(first.p.x(), 1.0);
  EXPECT_EQ(first.p.y(), 2.0);
  EXPECT_EQ(first.p.z(), 0.72);
  EXPECT_NEAR(planarPose(first).yaw, 0.5, 1e-15);
  const BodySample body = swingInstant();
  PostureResult res;
  ASSERT_EQ(posture.solve(body, r.ready(), control::PointLoads{}, res), Status::kOk);
  EXPECT_EQ(posture.lastPelvis().p, res.T_world_pelvis.p);
  // Then last tick's pelvis offset from its COM, carried to the new COM.
  const Vec2 next = body.com_world + Vec2{0.01, 0.002};
  const control::Pose3 predicted = posture.predictPelvis(next, 0.31);
  EXPECT_NEAR(predicted.p.x(), next.x + res.T_world_pelvis.p.x() - res.com_world.x(), 1e-12);
  EXPECT_NEAR(predicted.p.y(), next.y + res.T_world_pelvis.p.y() - res.com_world.y(), 1e-12);
  EXPECT_NEAR(planarPose(predicted).yaw, 0.31, 1e-15);
  // The arms put the COM in front of the pelvis: the prediction is behind the COM.
  const Pose2 heading{0.0, 0.0, 0.3};
  EXPECT_LT(heading.inverse().rotate({predicted.p.x() - next.x, predicted.p.y() - next.y}).x, -0.01);
}

TEST(Posture, StatusesForWhatItCannotDo) {
  const control::test::Jvrc1Robot& r = robot();
  Posture posture;
  PostureResult res;
  EXPECT_EQ(posture.solve(swingInstant(), r.ready(), control::PointLoads{}, res), Status::kInvalidArgument)
      << "not configured";
  EXPECT_EQ(posture.configure(r.model, r.legs, {0.0, control::WholeBodySettings{}}), Status::kInvalidArgument);
  ASSERT_EQ(posture.configure(r.model, r.legs, settings()), Status::kOk);
  // The feet 1.2 m apart: no leg reaches; the status says so and the result
  // holds the last iterate.
  BodySample wide = swingInstant();
  wide.feet[0].T_world_foot = {0.0, 0.6, 0.0};
  wide.feet[0].lift_m = 0.0;
  wide.feet[1].T_world_foot = {0.0, -0.6, 0.0};
  wide.com_world = {0.0, 0.0};
  wide.torsoYaw = 0.0;
  res.iterations = -1;
  const Status s = posture.solve(wide, r.ready(), control::PointLoads{}, res);
  EXPECT_NE(s, Status::kOk);
  EXPECT_NE(s, Status::kInvalidArgument);
  EXPECT_GT(res.iterations, 0);
  EXPECT_TRUE(res.q.allFinite());
  EXPECT_TRUE(r.model.withinLimits(res.q));
  // A non-finite wish is refused.
  BodySample bad = swingInstant();
  bad.com_world.x = std::nan("");
  EXPECT_EQ(posture.solve(bad, r.ready(), control::PointLoads{}, res), Status::kInvalidArgument);
}

TEST(Posture, EveryTickOfAWalkPutsTheComAndTheSolesWhereTheBodyAsks) {
  // A Body walk of three 0.2 m steps turning 9 deg, solved tick by tick
  // with the arms ready (warm starts from the last tick, as the executive).
  const control::test::Jvrc1Robot& r = robot();
  static locomotion::WalkPlan walk;
  static locomotion::PreviewGains gains;
  ASSERT_EQ(locomotion::computePreviewGains(locomotion::PreviewSettings{}, &gains), Status::kOk);
  locomotion::FootstepSettings fs;
  fs.zmpInward = 0.02;
  Body body;
  ASSERT_EQ(body.configure(fs, locomotion::BalancerSettings{}, &gains, &walk), Status::kOk);
  body.placeFeetBeside(Pose2{});
  common::FixedVector<Pose2, 8> path;
  Pose2 p;
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(path.pushBack(p), Status::kOk);
    p = p.compose({0.2, 0.0, 0.05});
  }
  Posture posture;
  ASSERT_EQ(posture.configure(r.model, r.legs, settings()), Status::kOk);
  PostureResult res;
  BodySample sample;
  body.stand(0.0, Pose2{}, &sample);
  ASSERT_EQ(posture.solve(sample, r.ready(), control::PointLoads{}, res), Status::kOk);
  ASSERT_EQ(body.startWalk(path, Pose2{}, {res.com_world.x(), res.com_world.y()}), Status::kOk);
  double worstSole = 0.0;
  double worstCom = 0.0;
  int worstIterations = 0;
  int ticks = 0;
  int ok = 0;
  double maxLift = 0.0;
  while (body.tickWalk(false, {}, {}, Pose2{}, &sample)) {
    ok += posture.solve(sample, r.ready(), control::PointLoads{}, res) == Status::kOk ? 1 : 0;
    const Measured m = measure(sample, res, control::PointLoads{});
    worstSole = std::max({worstSole, m.solePosition_m, m.soleOrientation_rad});
    worstCom = std::max(worstCom, m.com_m);
    worstIterations = std::max(worstIterations, res.iterations);
    maxLift = std::max({maxLift, sample.feet[0].lift_m, sample.feet[1].lift_m});
    ++ticks;
  }
  std::printf("[posture] walk of %d ticks: %d kOk, worst sole %.3g, worst COM %.3g m, at most %d iterations\n", ticks,
              ok, worstSole, worstCom, worstIterations);
  EXPECT_EQ(ok, ticks);
  EXPECT_LE(worstSole, 1e-6);
  EXPECT_LE(worstCom, settings().wholeBody.comTolerance_m);
  EXPECT_LE(worstIterations, 3) << "warm starts";
  EXPECT_NEAR(maxLift, fs.swingHeight, 1e-3) << "the swinging soles were lifted";
}

}  // namespace
}  // namespace namo::exec
