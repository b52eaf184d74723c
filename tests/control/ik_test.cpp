// IK behaviour (portable; a 300-case subset of the acceptance run).
#include "core/control/ik.hpp"

#include <gtest/gtest.h>

#include "core/common/dmath.hpp"
#include "tests/control/ik_cases.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::control {
namespace {

using common::Status;

TEST(Ik, SubsetOfReachableTargetsSucceeds) {
  for (const ChainSpec* spec : {&generated::kWaistToRightWrist, &generated::kPelvisToRightWrist}) {
    for (IkMode mode : {IkMode::kPose, IkMode::kPosition}) {
      const test::IkRunStats s = test::runIkCases(*spec, mode, 300, 20261213);
      EXPECT_GE(s.successRate(), 0.99) << spec->name;
      EXPECT_EQ(s.limitViolations, 0);
      EXPECT_EQ(s.statusMismatch, 0);
    }
  }
}

TEST(Ik, WarmStartConvergesInFewIterations) {
  const test::IkRunStats s = test::runIkCases(generated::kWaistToRightWrist, IkMode::kPose, 300, 5,
                                              test::SeedKind::kPerturbed, 0.1);
  EXPECT_GE(s.successRate(), 0.99);
  EXPECT_LT(s.meanIterations(), 8.0);
}

TEST(Ik, UnreachableTargetEndsWithStatusAndBestEffort) {
  const Chain c = test::buildChain(generated::kWaistToRightWrist);
  IkTarget far;
  far.mode = IkMode::kPosition;
  far.T_base_tip.p = Eigen::Vector3d(2.0, -0.24, 0.33);  // arm reach is ~0.55 m
  IkSettings s;
  IkWorkspace ws;
  IkResult r;
  EXPECT_EQ(solveIk({c, far, test::midConfig(c)}, s, ws, r), Status::kNotConverged);
  EXPECT_LE(r.iterations, s.maxIterations);
  EXPECT_TRUE(c.withinLimits(r.q));
  // Best effort: the arm points at the target, the residual is the excess.
  Pose3 T;
  ASSERT_EQ(c.forward(r.q, T), Status::kOk);
  EXPECT_NEAR(r.positionError_m, (T.p - far.T_base_tip.p).norm(), 1e-12);
  EXPECT_LT(r.positionError_m, 2.0 - 0.5);
  // A reachable position with an orientation the wrist limits forbid.
  IkTarget twisted;
  twisted.mode = IkMode::kPose;
  twisted.T_base_tip.p = Eigen::Vector3d(0.25, -0.24, 0.0);
  twisted.T_base_tip.R = rotationAboutAxis(Eigen::Vector3d::UnitX(), common::kPi) *
                         rotationAboutAxis(Eigen::Vector3d::UnitZ(), 3.0);
  s.maxIterations = 100;
  const Status st = solveIk({c, twisted, test::midConfig(c)}, s, ws, r);
  if (st != Status::kOk) {
    EXPECT_EQ(st, Status::kNotConverged);
    EXPECT_GT(r.positionError_m + r.orientationError_rad, s.positionTolerance_m);
  }
  EXPECT_TRUE(c.withinLimits(r.q));
}

TEST(Ik, IterationCapIsRespected) {
  const Chain c = test::buildChain(generated::kWaistToRightWrist);
  std::mt19937_64 rng = test::seededRng(11, "Ik.IterationCapIsRespected");
  IkTarget t;
  ASSERT_EQ(c.forward(test::randomConfig(c, rng), t.T_base_tip), Status::kOk);
  IkSettings s;
  s.maxIterations = 2;
  IkWorkspace ws;
  IkResult r;
  EXPECT_EQ(solveIk({c, t, test::midConfig(c)}, s, ws, r), Status::kNotConverged);
  EXPECT_EQ(r.iterations, 2);
  s.maxIterations = 0;
  EXPECT_EQ(solveIk({c, t, test::midConfig(c)}, s, ws, r), Status::kNotConverged);
  EXPECT_EQ(r.iterations, 0);
}

TEST(Ik, HeldJointsKeepTheirSeedValue) {
  // Waist yaw and roll held (as in fixed-hand walking): only pitch and the
  // arm move, and a target reachable that way is still reached.
  const Chain c = test::buildChain(generated::kPelvisToRightWrist);
  std::mt19937_64 rng = test::seededRng(12, "Ik.HeldJointsKeepTheirSeedValue");
  IkSettings s;
  s.heldMask = (1u << 0) | (1u << 2);
  IkWorkspace ws;
  IkResult r;
  int ok = 0;
  for (int k = 0; k < 50; ++k) {
    JointVector qTrue = test::randomConfig(c, rng);
    qTrue(0) = 0.1;
    qTrue(2) = -0.05;
    IkTarget t;
    ASSERT_EQ(c.forward(qTrue, t.T_base_tip), Status::kOk);
    JointVector seed = test::midConfig(c);
    seed(0) = 0.1;
    seed(2) = -0.05;
    if (solveIk({c, t, seed}, s, ws, r) == Status::kOk) ++ok;
    EXPECT_EQ(r.q(0), 0.1);
    EXPECT_EQ(r.q(2), -0.05);
  }
  EXPECT_GE(ok, 49);
}

TEST(Ik, JointLimitsHoldWhenTheTargetPullsOutside) {
  // Elbow pitch's upper limit is 0 (straight arm): a target straight below
  // the shoulder beyond full reach drives the elbow to its limit, never past.
  const Chain c = test::buildChain(generated::kWaistToRightWrist);
  IkTarget t;
  t.mode = IkMode::kPosition;
  t.T_base_tip.p = Eigen::Vector3d(0.0, -0.24, 0.33 - 0.7);
  IkSettings s;
  s.maxRestarts = 0;
  IkWorkspace ws;
  IkResult r;
  JointVector seed = JointVector::Zero();
  seed(3) = -0.5;
  EXPECT_EQ(solveIk({c, t, seed}, s, ws, r), Status::kNotConverged);
  EXPECT_TRUE(c.withinLimits(r.q));
  EXPECT_LE(r.q(3), 0.0);
  // Near the straight arm the error gradient vanishes (a singularity), so
  // the best effort is close to, not exactly at, the optimum 0.7 - 0.544.
  EXPECT_GT(r.q(3), -0.3);
  EXPECT_GE(r.positionError_m, 0.7 - 0.544 - 1e-9);
  EXPECT_LT(r.positionError_m, 0.7 - 0.544 + 3e-3);
}

TEST(Ik, BadInputGivesInvalidArgument) {
  const Chain c = test::buildChain(generated::kWaistToRightWrist);
  IkTarget t;
  IkSettings s;
  IkWorkspace ws;
  IkResult r;
  t.T_base_tip.p.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solveIk({c, t, JointVector::Zero()}, s, ws, r), Status::kInvalidArgument);
  t.T_base_tip.p.x() = 0.2;
  JointVector seed = JointVector::Zero();
  seed(1) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(solveIk({c, t, seed}, s, ws, r), Status::kInvalidArgument);
  s.heldMask = 1u << 9;  // the arm has 7 joints
  EXPECT_EQ(solveIk({c, t, JointVector::Zero()}, s, ws, r), Status::kInvalidArgument);
  s = IkSettings{};
  s.positionTolerance_m = -1.0;
  EXPECT_EQ(solveIk({c, t, JointVector::Zero()}, s, ws, r), Status::kInvalidArgument);
}

TEST(Ik, NoHeapAllocation) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  const Chain c = test::buildChain(generated::kPelvisToRightWrist);
  std::mt19937_64 rng = test::seededRng(13, "Ik.NoHeapAllocation");
  IkTarget t;
  ASSERT_EQ(c.forward(test::randomConfig(c, rng), t.T_base_tip), Status::kOk);
  IkSettings s;
  IkWorkspace ws;
  IkResult r;
  ::namo::test::AllocationCounter counter;
  EXPECT_EQ(solveIk({c, t, test::midConfig(c)}, s, ws, r), Status::kOk);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::control
