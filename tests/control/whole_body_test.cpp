// Whole-body placement on JVRC-1: the COM follows the target on walking-like
// inputs (feet 0.09-0.105 m either side of the mid-line, 0.2 m steps, pelvis
// 0.75-0.82 m high), with and without a 15 kg object split between the
// hands; the COM height the preview control should use; statuses.
#include "core/control/whole_body.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <random>

#include "core/common/dmath.hpp"
#include "core/control/generated/jvrc1_model.hpp"
#include "tests/control/test_chains.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::control {
namespace {

using common::Side;
using common::Status;

struct Robot {
  RobotModel model;
  LegModel legs;
  Robot() {
    EXPECT_EQ(RobotModel::build(generated::kJvrc1Model, model), Status::kOk);
    EXPECT_EQ(LegModel::build(model, "PELVIS_S", kJvrc1LegJoints, legs), Status::kOk);
  }
  void set(ModelJointVector& q, const char* joint, double value) const {
    q(static_cast<Eigen::Index>(model.findJoint(joint).value())) = value;
  }
  // The executive's ready posture: arms forward, elbows bent, hands in front.
  ModelJointVector ready() const {
    ModelJointVector q = ModelJointVector::Zero();
    set(q, "R_SHOULDER_P", -0.6);
    set(q, "R_SHOULDER_R", -0.15);
    set(q, "R_ELBOW_P", -1.2);
    set(q, "L_SHOULDER_P", -0.6);
    set(q, "L_SHOULDER_R", 0.15);
    set(q, "L_ELBOW_P", -1.2);
    return q;
  }
  // Half of a 15 kg object in each hand, 0.1 m below the wrist.
  PointLoads carried() const {
    PointLoads loads;
    for (const char* wrist : {"r_wrist", "l_wrist"}) {
      EXPECT_EQ(loads.pushBack({model.findLink(wrist).value(), 7.5, Eigen::Vector3d(0.0, 0.0, -0.1)}), Status::kOk);
    }
    return loads;
  }
};

Pose3 flatPose(double x, double y, double yaw) {
  Pose3 T;
  T.R = rotationAboutAxis(Eigen::Vector3d::UnitZ(), yaw);
  T.p = Eigen::Vector3d(x, y, 0.0);
  return T;
}

// A random walking-like instant: feet 0.09-0.105 m either side of the
// mid-line, one up to 0.1 m ahead and the other as far behind (0.2 m steps
// in double support), feet turned up to 0.05 rad, the pelvis
// maxPelvisHeight_m - 0.07 .. maxPelvisHeight_m high, and the COM target
// within 2 cm of the feet's midpoint along the walk and 5 cm across (where
// preview control keeps it at 0.8 s per step).
WholeBodyInput walkingInstant(const Robot& r, std::mt19937_64& rng, double maxPelvisHeight_m) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double yaw = common::kPi * u(rng);
  const Pose3 T_world_mid = flatPose(2.0 * u(rng), 2.0 * u(rng), yaw);
  const double stagger = 0.1 * u(rng);
  const double wl = 0.0975 + 0.0075 * u(rng), wr = 0.0975 + 0.0075 * u(rng);
  WholeBodyInput in{r.model, r.legs};
  in.T_world_sole[common::index(Side::kLeft)] = T_world_mid * flatPose(stagger, wl, 0.05 * u(rng));
  in.T_world_sole[common::index(Side::kRight)] = T_world_mid * flatPose(-stagger, -wr, 0.05 * u(rng));
  in.pelvisYaw_rad = yaw;
  in.pelvisHeight_m = maxPelvisHeight_m - 0.035 + 0.035 * u(rng);
  const double dx = 0.02 * u(rng), dy = 0.05 * u(rng);
  in.com_world_m = T_world_mid.apply(Eigen::Vector3d(dx, dy, 0.0)).head<2>();
  in.q = r.ready();
  return in;
}

// Independent check of an answer: FK of the joints from the pelvis puts the
// soles where asked and the COM where reported.
void checkAnswer(const Robot& r, const WholeBodyInput& in, const WholeBodyResult& res, double& worstSole) {
  LinkPoses poses;
  ASSERT_EQ(r.model.forwardKinematics(res.q, poses), Status::kOk);
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Pose3 T = res.T_world_pelvis * r.model.T_root_sole(poses, side);
    const Pose3& want = in.T_world_sole[common::index(side)];
    worstSole = std::max({worstSole, (T.p - want.p).norm(), rotationVector(want.R * T.R.transpose()).norm()});
  }
  CenterOfMass com;
  ASSERT_EQ(r.model.centerOfMass(poses, in.loads, com), Status::kOk);
  EXPECT_LT((res.T_world_pelvis.apply(com.p_root_m) - res.com_world_m).norm(), 1e-12);
  EXPECT_LE((res.com_world_m.head<2>() - in.com_world_m).norm(), 1e-4);  // 0.1 mm
  EXPECT_TRUE(r.model.withinLimits(res.q));
}

TEST(WholeBody, ComFollowsTheTargetOnWalkingLikeInputs) {
  const Robot r;
  WholeBodySettings settings;
  WholeBodyWorkspace ws;
  WholeBodyResult res, next;
  for (bool loaded : {false, true}) {
    std::mt19937_64 rng = test::seededRng(loaded ? 902 : 901, "WholeBody.ComFollowsTheTargetOnWalkingLikeInputs");
    // Carrying 15 kg in front puts the pelvis 0.19 m behind the COM (0.10 m
    // without): at 0.2 m steps the front foot is out of reach above 0.78 m
    // (StatusesForInputsItCannotMeet).
    const double maxPelvisHeight_m = loaded ? 0.78 : 0.82;
    int coldMax = 0, warmMax = 0, cold = 0, warm = 0, ok = 0;
    double worstSole = 0.0, worstCom = 0.0;
    constexpr int kCases = 1000;
    for (int k = 0; k < kCases; ++k) {
      WholeBodyInput in = walkingInstant(r, rng, maxPelvisHeight_m);
      if (loaded) in.loads = r.carried();
      ok += solveWholeBody(in, settings, ws, res) == Status::kOk ? 1 : 0;
      checkAnswer(r, in, res, worstSole);
      worstCom = std::max(worstCom, res.comError_m);
      cold += res.iterations;
      coldMax = std::max(coldMax, res.iterations);
      // The next 5 ms tick: the COM target 1 mm on; warm start from this
      // pelvis moved as far as the target.
      const Eigen::Vector2d move = 0.001 * Eigen::Vector2d(common::dcos(in.pelvisYaw_rad), common::dsin(in.pelvisYaw_rad));
      in.com_world_m += move;
      in.q = res.q;
      in.usePelvisGuess = true;
      in.pelvisGuess_world_m = res.T_world_pelvis.p.head<2>() + move;
      ok += solveWholeBody(in, settings, ws, next) == Status::kOk ? 1 : 0;
      checkAnswer(r, in, next, worstSole);
      warm += next.iterations;
      warmMax = std::max(warmMax, next.iterations);
    }
    std::printf("[whole_body] %s, pelvis %.2f-%.2f m: %d/%d kOk; iterations cold mean %.2f max %d, warm mean %.2f "
                "max %d; worst COM error %.3g m, worst sole error %.3g\n",
                loaded ? "15 kg in the hands" : "no load", maxPelvisHeight_m - 0.07, maxPelvisHeight_m, ok, 2 * kCases,
                static_cast<double>(cold) / kCases,
                coldMax, static_cast<double>(warm) / kCases, warmMax, worstCom, worstSole);
    EXPECT_EQ(ok, 2 * kCases);
    EXPECT_LE(worstCom, settings.comTolerance_m);
    EXPECT_LE(worstSole, 1e-6);
    EXPECT_LE(coldMax, 5);
    EXPECT_LE(warmMax, 2);
  }
}

TEST(WholeBody, ComHeightForThePreviewControl) {
  // Standing, feet under the hips (0.096 m either side), arms ready: the
  // COM height the preview control's cart should have at each pelvis height.
  const Robot r;
  WholeBodyWorkspace ws;
  WholeBodyResult res;
  for (bool loaded : {false, true}) {
    double previous = 0.0;
    for (double h : {0.75, 0.80, 0.82}) {
      WholeBodyInput in{r.model, r.legs};
      in.T_world_sole[common::index(Side::kLeft)] = flatPose(0.0, 0.096, 0.0);
      in.T_world_sole[common::index(Side::kRight)] = flatPose(0.0, -0.096, 0.0);
      in.pelvisHeight_m = h;
      in.q = r.ready();
      if (loaded) in.loads = r.carried();
      ASSERT_EQ(solveWholeBody(in, WholeBodySettings{}, ws, res), Status::kOk);
      std::printf("[whole_body] %s: pelvis %.2f m -> COM height %.4f m (pelvis x %+.4f m from the COM), %d iterations\n",
                  loaded ? "15 kg in the hands" : "no load", h, res.com_world_m.z(), res.T_world_pelvis.p.x(),
                  res.iterations);
      // The COM sits a few centimetres above the pelvis origin and moves with it.
      EXPECT_GT(res.com_world_m.z(), h);
      EXPECT_LT(res.com_world_m.z(), h + 0.15);
      if (previous > 0.0) {
        EXPECT_GT(res.com_world_m.z(), previous);
      }
      previous = res.com_world_m.z();
      EXPECT_NEAR(res.com_world_m.y(), 0.0, 1e-9);  // left-right symmetric
    }
  }
}

TEST(WholeBody, StatusesForInputsItCannotMeet) {
  const Robot r;
  WholeBodyWorkspace ws;
  WholeBodyResult res;
  WholeBodyInput in{r.model, r.legs};
  in.T_world_sole[common::index(Side::kLeft)] = flatPose(0.0, 0.096, 0.0);
  in.T_world_sole[common::index(Side::kRight)] = flatPose(0.0, -0.096, 0.0);
  in.q = r.ready();
  ASSERT_EQ(solveWholeBody(in, WholeBodySettings{}, ws, res), Status::kOk);
  // The pelvis higher than the legs reach.
  in.pelvisHeight_m = 1.0;
  EXPECT_EQ(solveWholeBody(in, WholeBodySettings{}, ws, res), Status::kOutOfRange);
  EXPECT_TRUE(r.model.withinLimits(res.q));
  // The COM 1 m ahead of the feet.
  in.pelvisHeight_m = 0.8;
  in.com_world_m = Eigen::Vector2d(1.0, 0.0);
  const Status far = solveWholeBody(in, WholeBodySettings{}, ws, res);
  EXPECT_TRUE(far == Status::kOutOfRange || far == Status::kJointLimit) << common::toString(far);
  // 15 kg in the hands, the pelvis 0.82 m high, the feet 0.2 m apart: the
  // front foot is out of reach.
  in.com_world_m = Eigen::Vector2d(0.0, 0.0);
  in.T_world_sole[common::index(Side::kLeft)] = flatPose(0.1, 0.096, 0.0);
  in.T_world_sole[common::index(Side::kRight)] = flatPose(-0.1, -0.096, 0.0);
  in.pelvisHeight_m = 0.82;
  in.loads = r.carried();
  EXPECT_EQ(solveWholeBody(in, WholeBodySettings{}, ws, res), Status::kOutOfRange);
  in.pelvisHeight_m = 0.75;  // lower, it is reached
  EXPECT_EQ(solveWholeBody(in, WholeBodySettings{}, ws, res), Status::kOk);
  in.loads.clear();
  in.pelvisHeight_m = 0.8;
  // One iterate only: not converged from a cold start.
  in.com_world_m = Eigen::Vector2d(0.03, 0.0);
  WholeBodySettings one;
  one.maxIterations = 1;
  EXPECT_EQ(solveWholeBody(in, one, ws, res), Status::kNotConverged);
  EXPECT_EQ(res.iterations, 1);
  // Bad input.
  in.pelvisYaw_rad = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solveWholeBody(in, WholeBodySettings{}, ws, res), Status::kInvalidArgument);
  in.pelvisYaw_rad = 0.0;
  ASSERT_EQ(in.loads.pushBack({r.model.linkCount(), 1.0, Eigen::Vector3d::Zero()}), Status::kOk);
  EXPECT_EQ(solveWholeBody(in, WholeBodySettings{}, ws, res), Status::kOutOfRange);
  in.loads.clear();
  one.comTolerance_m = 0.0;
  EXPECT_EQ(solveWholeBody(in, one, ws, res), Status::kInvalidArgument);
}

TEST(WholeBody, SolvesAllocateNothing) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  const Robot r;
  std::mt19937_64 rng = test::seededRng(903, "WholeBody.SolvesAllocateNothing");
  WholeBodyInput in = walkingInstant(r, rng, 0.78);
  in.loads = r.carried();
  WholeBodyWorkspace ws;
  WholeBodyResult res;
  ::namo::test::AllocationCounter counter;
  EXPECT_EQ(solveWholeBody(in, WholeBodySettings{}, ws, res), Status::kOk);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::control
