// Leg IK on JVRC-1: the 10,000-target round trip (random in-limit leg
// angles -> FK -> IK from the nominal seed -> FK), seeds, statuses for
// targets out of reach and beyond the joint limits, and bad input.
#include "core/control/leg_ik.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <random>

#include "core/control/generated/jvrc1_model.hpp"
#include "tests/control/model_spec_copy.hpp"
#include "tests/control/test_chains.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::control {
namespace {

using common::Side;
using common::Status;

struct Legs {
  RobotModel model;
  LegModel legs;
  Legs() {
    EXPECT_EQ(RobotModel::build(generated::kJvrc1Model, model), Status::kOk);
    EXPECT_EQ(LegModel::build(model, "PELVIS_S", kJvrc1LegJoints, legs), Status::kOk);
  }
  const Chain& chain(Side s) const { return legs.chain(s).chain; }
};

TEST(LegIk, TenThousandRandomReachableTargetsRoundTrip) {
  const Legs l;
  LegIkSettings settings;
  LegIkWorkspace ws;
  LegIkResult r;
  for (Side side : {Side::kLeft, Side::kRight}) {
    std::mt19937_64 rng = test::seededRng(side == Side::kLeft ? 1201 : 1202, "LegIk.TenThousandRoundTrip");
    double worstP = 0.0, worstR = 0.0;
    int ok = 0, corrected = 0, sameBranch = 0, outside = 0;
    constexpr int kTargets = 10000;
    for (int k = 0; k < kTargets; ++k) {
      const JointVector qTrue = test::randomConfig(l.chain(side), rng);
      const Pose3 target = l.legs.T_pelvis_sole(side, qTrue);
      const Status st = solveLegIk(LegIkInput{l.legs, side, target}, settings, ws, r);
      ok += st == Status::kOk ? 1 : 0;
      corrected += r.refinements > 0 ? 1 : 0;
      outside += l.chain(side).withinLimits(r.q) ? 0 : 1;
      sameBranch += (r.q - qTrue).head<kLegDof>().cwiseAbs().maxCoeff() < 1e-6 ? 1 : 0;
      // Errors measured here, independently of the solver's report.
      const Pose3 T = l.legs.T_pelvis_sole(side, r.q);
      worstP = std::max(worstP, (T.p - target.p).norm());
      worstR = std::max(worstR, rotationVector(target.R * T.R.transpose()).norm());
    }
    std::printf("[leg_ik] %s: %d/%d kOk, worst |dp| %.3g m, worst |dR| %.3g rad, corrected passes %d, "
                "the sampled solution %d, outside limits %d\n",
                common::toString(side), ok, kTargets, worstP, worstR, corrected, sameBranch, outside);
    EXPECT_EQ(ok, kTargets);
    EXPECT_LE(worstP, 1e-6);
    EXPECT_LE(worstR, 1e-6);
    EXPECT_EQ(outside, 0);
  }
}

TEST(LegIk, CorrectedPassesFinishWhereTheAxesMissEachOther) {
  // Hip roll 0.5 um off the hip pitch axis, ankle pitch 0.8 um off the roll
  // axis: the closed form is 1e-7 m out, corrected passes finish (also at
  // full reach, where the straight knee is singular).
  test::SpecCopy c;
  c.joint("R_HIP_R").xyz_m[0] = 5e-7;
  c.joint("R_ANKLE_P").xyz_m[2] = -8e-7;
  RobotModel model;
  ASSERT_EQ(RobotModel::build(c.spec, model), Status::kOk);
  LegModel legs;
  ASSERT_EQ(LegModel::build(model, "PELVIS_S", kJvrc1LegJoints, legs), Status::kOk);
  std::mt19937_64 rng = test::seededRng(1203, "LegIk.CorrectedPassesFinishWhereTheAxesMissEachOther");
  LegIkSettings settings;
  LegIkWorkspace ws;
  LegIkResult r;
  int ok = 0, iterations = 0;
  for (int k = 0; k < 1000; ++k) {
    const JointVector qTrue = test::randomConfig(legs.chain(Side::kRight).chain, rng);
    const Pose3 target = legs.T_pelvis_sole(Side::kRight, qTrue);
    const Status st = solveLegIk(LegIkInput{legs, Side::kRight, target}, settings, ws, r);
    ok += st == Status::kOk ? 1 : 0;
    iterations += r.refinements;
    EXPECT_LE(r.positionError_m, settings.positionTolerance_m);
    EXPECT_LE(r.orientationError_rad, settings.orientationTolerance_rad);
  }
  std::printf("[leg_ik] offset axes: %d/1000 kOk, mean corrected passes %.2f\n", ok, iterations / 1000.0);
  EXPECT_EQ(ok, 1000);
  EXPECT_GE(iterations, 1000);  // every solve needed a corrected pass
  // 2 um is beyond what the closed form may ignore.
  c.joint("R_HIP_R").xyz_m[0] = 2e-6;
  ASSERT_EQ(RobotModel::build(c.spec, model), Status::kOk);
  EXPECT_EQ(LegModel::build(model, "PELVIS_S", kJvrc1LegJoints, legs), Status::kInvalidArgument);
}

TEST(LegIk, TheSeedPicksTheSolution) {
  // Near full extension both knee branches are exact and in the limits;
  // the seed decides which one comes back.
  const Legs l;
  JointVector q = JointVector::Zero();
  q(3) = 0.05;  // knee slightly bent: the leg is longest at kneePhase_rad (0.163 rad)
  const Pose3 target = l.legs.T_pelvis_sole(Side::kRight, q);
  LegIkInput in{l.legs, Side::kRight, target};
  in.useSeed = true;
  in.seed = q;
  LegIkWorkspace ws;
  LegIkResult r;
  ASSERT_EQ(solveLegIk(in, LegIkSettings{}, ws, r), Status::kOk);
  EXPECT_NEAR(r.q(3), 0.05, 1e-7);
  in.seed(3) = 0.3;  // nearer the other branch
  ASSERT_EQ(solveLegIk(in, LegIkSettings{}, ws, r), Status::kOk);
  EXPECT_NEAR(r.q(3), 2.0 * l.legs.leg(Side::kRight).kneePhase_rad - 0.05, 1e-7);
  EXPECT_LT(r.positionError_m, 1e-9);
}

TEST(LegIk, ResultNamesItsModelJoints) {
  const Legs l;
  const char* right[] = {"R_HIP_P", "R_HIP_R", "R_HIP_Y", "R_KNEE", "R_ANKLE_R", "R_ANKLE_P"};
  Pose3 target;
  target.p = Eigen::Vector3d(0.02, -0.096, -0.75);
  LegIkWorkspace ws;
  LegIkResult r;
  ASSERT_EQ(solveLegIk(LegIkInput{l.legs, Side::kRight, target}, LegIkSettings{}, ws, r), Status::kOk);
  ModelJointVector q = ModelJointVector::Zero();
  r.writeTo(q);
  for (std::size_t k = 0; k < kLegDof; ++k) {
    EXPECT_STREQ(l.model.jointName(r.modelJoint[k]), right[k]);
    EXPECT_EQ(q(static_cast<Eigen::Index>(r.modelJoint[k])), r.q(static_cast<Eigen::Index>(k)));
  }
  // Straight down, 0.10 m shorter than the straight leg: knee bent, hip and
  // ankle pitch sharing the bend, no roll or yaw.
  EXPECT_GT(r.q(3), 0.5);
  EXPECT_LT(r.q(0), 0.0);
  EXPECT_LT(r.q(5), 0.0);
  EXPECT_NEAR(r.q(1), 0.0, 1e-12);
  EXPECT_NEAR(r.q(2), 0.0, 1e-12);
  EXPECT_NEAR(r.q(4), 0.0, 1e-12);
}

TEST(LegIk, TargetsOutOfReach) {
  const Legs l;
  LegIkWorkspace ws;
  LegIkResult r;
  for (Side side : {Side::kLeft, Side::kRight}) {
    Pose3 far;
    far.p = Eigen::Vector3d(0.0, common::lateralSign(side) * 0.096, -2.0);  // the leg is 0.85 m long
    EXPECT_EQ(solveLegIk(LegIkInput{l.legs, side, far}, LegIkSettings{}, ws, r), Status::kOutOfRange);
    EXPECT_TRUE(l.chain(side).withinLimits(r.q));
    // Best effort: the straight leg, about 1.15 m short.
    EXPECT_GT(r.positionError_m, 2.0 - 0.86);
    EXPECT_LT(r.positionError_m, 1.2);
    // The ankle at the hip: closer than even a fully folded knee (|hip -
    // ankle| >= 0.03 m); folds the limits allow stop at 0.25 m (below).
    Pose3 close;
    close.p = Eigen::Vector3d(0.0, common::lateralSign(side) * 0.096, -0.107736);
    EXPECT_EQ(solveLegIk(LegIkInput{l.legs, side, close}, LegIkSettings{}, ws, r), Status::kOutOfRange);
    EXPECT_TRUE(l.chain(side).withinLimits(r.q));
  }
}

TEST(LegIk, TargetBeyondAJointLimit) {
  // The sole turned 1 rad outward: only hip yaw turns it, and it stops at
  // 0.52 rad (R_HIP_Y lower, L_HIP_Y upper).
  const Legs l;
  LegIkWorkspace ws;
  LegIkResult r;
  for (Side side : {Side::kLeft, Side::kRight}) {
    Pose3 target;
    target.p = Eigen::Vector3d(0.02, common::lateralSign(side) * 0.096, -0.75);
    target.R = rotationAboutAxis(Eigen::Vector3d::UnitZ(), common::lateralSign(side) * 1.0);
    EXPECT_EQ(solveLegIk(LegIkInput{l.legs, side, target}, LegIkSettings{}, ws, r), Status::kJointLimit);
    EXPECT_TRUE(l.chain(side).withinLimits(r.q));
    EXPECT_NEAR(std::fabs(r.q(2)), 0.523598775598, 1e-9);
    EXPECT_GT(r.orientationError_rad, 0.3);  // what the hip yaw lacks, give or take the knee's tilt
    EXPECT_LT(r.orientationError_rad, 0.5);
    // Within the limit the same target is reached.
    target.R = rotationAboutAxis(Eigen::Vector3d::UnitZ(), common::lateralSign(side) * 0.5);
    EXPECT_EQ(solveLegIk(LegIkInput{l.legs, side, target}, LegIkSettings{}, ws, r), Status::kOk);
    // The ankle 0.1 m below the hip: the knee would fold past its 150 degrees.
    target = Pose3{};
    target.p = Eigen::Vector3d(0.0, common::lateralSign(side) * 0.096, -0.207736);
    EXPECT_EQ(solveLegIk(LegIkInput{l.legs, side, target}, LegIkSettings{}, ws, r), Status::kJointLimit);
    EXPECT_TRUE(l.chain(side).withinLimits(r.q));
    EXPECT_EQ(r.q(3), 2.61799387799);  // the knee at its limit
  }
}

TEST(LegIk, BadInput) {
  const Legs l;
  LegIkWorkspace ws;
  LegIkResult r;
  Pose3 target;
  target.p = Eigen::Vector3d(0.0, -0.096, -0.75);
  LegIkInput in{l.legs, Side::kRight, target};
  in.T_pelvis_sole.p.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solveLegIk(in, LegIkSettings{}, ws, r), Status::kInvalidArgument);
  in.T_pelvis_sole = target;
  in.useSeed = true;
  in.seed(2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(solveLegIk(in, LegIkSettings{}, ws, r), Status::kInvalidArgument);
  in.useSeed = false;
  LegIkSettings s;
  s.positionTolerance_m = 0.0;
  EXPECT_EQ(solveLegIk(in, s, ws, r), Status::kInvalidArgument);
  EXPECT_EQ(solveLegIk(in, LegIkSettings{}, ws, r), Status::kOk);
}

TEST(LegIk, LegModelChecksTheLegs) {
  const Legs l;
  LegModel legs;
  LegJointNames names[2] = {kJvrc1LegJoints[0], kJvrc1LegJoints[1]};
  names[1].joints[3] = "R_KNEES";
  EXPECT_EQ(LegModel::build(l.model, "PELVIS_S", names, legs), Status::kNotFound);
  names[1] = kJvrc1LegJoints[1];
  std::swap(names[1].joints[0], names[1].joints[1]);  // roll before pitch: not the URDF's order
  EXPECT_EQ(LegModel::build(l.model, "PELVIS_S", names, legs), Status::kInvalidArgument);
  // The waist is not the root frame.
  EXPECT_EQ(LegModel::build(l.model, "WAIST_R_S", kJvrc1LegJoints, legs), Status::kInvalidArgument);
  EXPECT_EQ(LegModel::build(l.model, "nope", kJvrc1LegJoints, legs), Status::kNotFound);
}

TEST(LegIk, SolvesAllocateNothing) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  const Legs l;
  Pose3 target;
  target.p = Eigen::Vector3d(0.05, 0.1, -0.76);
  LegIkWorkspace ws;
  LegIkResult r;
  ::namo::test::AllocationCounter counter;
  EXPECT_EQ(solveLegIk(LegIkInput{l.legs, Side::kLeft, target}, LegIkSettings{}, ws, r), Status::kOk);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::control
