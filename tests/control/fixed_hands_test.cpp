#include "core/control/fixed_hands.hpp"

#include <gtest/gtest.h>

#include "core/common/dmath.hpp"
#include "tests/control/test_chains.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::control {
namespace {

using common::Status;
constexpr double kDt = 0.005;

// Both hands hold a box in front of the torso while the pelvis walks
// forward with lateral sway and small balancer pitch/roll motions.
struct Walk {
  Chain right = test::buildChain(generated::kPelvisToRightWrist);
  Chain waist = test::buildChain(generated::kPelvisToWaist);
  Chain left = test::buildChain(generated::kWaistToLeftWrist);
  JointVector qRight = JointVector::Zero();
  JointVector qLeft = JointVector::Zero();
  Pose3 T_object_right, T_object_left;  // grasp offsets, fixed at grasp time
  Pose3 T_world_object0;

  Walk() {
    // Arms forward, elbows bent: R/L shoulder pitch -0.6, elbow -1.2.
    qRight(1) = 0.05;  // waist pitch
    qRight(3) = -0.6;
    qRight(4) = -0.15;
    qRight(6) = -1.2;
    qLeft(0) = -0.6;
    qLeft(1) = 0.15;
    qLeft(3) = -1.2;
    const Pose3 T_world_pelvis0 = pelvisAt(0.0);
    Pose3 T_pr, T_pw, T_wl;
    right.forwardUnchecked(qRight, T_pr);
    waist.forwardUnchecked(qRight, T_pw);
    left.forwardUnchecked(qLeft, T_wl);
    const Pose3 T_world_right = T_world_pelvis0 * T_pr;
    const Pose3 T_world_left = T_world_pelvis0 * T_pw * T_wl;
    T_world_object0.p = 0.5 * (T_world_right.p + T_world_left.p);
    T_object_right = T_world_object0.inverse() * T_world_right;
    T_object_left = T_world_object0.inverse() * T_world_left;
  }

  // Pelvis: 0.1 m/s forward, +-2 cm lateral sway at 1 Hz, balancer pitch
  // and roll of a few hundredths of a radian.
  static Pose3 pelvisAt(double t) {
    Pose3 T;
    T.p = Eigen::Vector3d(0.1 * t, 0.02 * common::dsin(common::kTwoPi * t), 0.8);
    T.R = rotationFromRpy(0.02 * common::dsin(common::kTwoPi * t), 0.03 * common::dsin(common::kPi * t), 0.0);
    return T;
  }
  // The object follows the walking path (straight line) without sway.
  Pose3 objectAt(double t) const {
    Pose3 T = T_world_object0;
    T.p.x() += 0.1 * t;
    return T;
  }
  FixedHandsTargets targetsAt(double t) const {
    FixedHandsTargets g;
    g.T_world_right = objectAt(t) * T_object_right;
    g.T_world_left = objectAt(t) * T_object_left;
    return g;
  }
  // Hand frames in the world from joint angles (independent of the solver).
  void hands(const Pose3& T_world_pelvis, const JointVector& qr, const JointVector& ql, Pose3* r, Pose3* l) const {
    Pose3 T_pr, T_pw, T_wl;
    right.forwardUnchecked(qr, T_pr);
    waist.forwardUnchecked(qr, T_pw);
    left.forwardUnchecked(ql, T_wl);
    *r = T_world_pelvis * T_pr;
    *l = T_world_pelvis * T_pw * T_wl;
  }
};

TEST(FixedHands, HandsStayOnTheWorkspacePathWhileWalking) {
  Walk w;
  FixedHandsController c;
  ASSERT_EQ(c.init(w.right, w.waist, w.left, w.qRight, w.qLeft, FixedHandsSettings{}), Status::kOk);
  FixedHandsWorkspace ws;
  FixedHandsOutput out;
  double worstP = 0.0, worstR = 0.0;
  long iterations = 0;
  double pitchMin = 1e9, pitchMax = -1e9;
  const int ticks = 600;  // 3 s at 200 Hz
  for (int i = 1; i <= ticks; ++i) {
    const double t = i * kDt;
    const Pose3 T_world_pelvis = Walk::pelvisAt(t);
    const FixedHandsTargets g = w.targetsAt(t);
    ASSERT_EQ(c.tick(T_world_pelvis, g, ws, out), Status::kOk) << "t=" << t;
    iterations += out.iterations;
    Pose3 r, l;
    w.hands(T_world_pelvis, out.qRight, out.qLeft, &r, &l);
    worstP = std::max({worstP, (r.p - g.T_world_right.p).norm(), (l.p - g.T_world_left.p).norm()});
    worstR = std::max({worstR, rotationVector(g.T_world_right.R * r.R.transpose()).norm(),
                       rotationVector(g.T_world_left.R * l.R.transpose()).norm()});
    // Torso yaw and roll held; pitch free.
    EXPECT_EQ(out.qRight(0), w.qRight(0));
    EXPECT_EQ(out.qRight(2), w.qRight(2));
    pitchMin = std::min(pitchMin, out.qRight(1));
    pitchMax = std::max(pitchMax, out.qRight(1));
    EXPECT_TRUE(w.right.withinLimits(out.qRight));
    EXPECT_TRUE(w.left.withinLimits(out.qLeft));
  }
  std::printf("[fixed_hands] %d ticks: worst hand error %.3g m, %.3g rad; mean IK iterations per tick %.2f; "
              "waist pitch range [%.4f, %.4f] rad\n",
              ticks, worstP, worstR, static_cast<double>(iterations) / ticks, pitchMin, pitchMax);
  EXPECT_LT(worstP, 1e-5);
  EXPECT_LT(worstR, 1e-4);
  EXPECT_GT(pitchMax - pitchMin, 1e-3);  // the torso pitch did help the arms
}

TEST(FixedHands, RebalanceResolvesForAMovedTorso) {
  Walk w;
  FixedHandsController c;
  ASSERT_EQ(c.init(w.right, w.waist, w.left, w.qRight, w.qLeft, FixedHandsSettings{}), Status::kOk);
  FixedHandsWorkspace ws;
  FixedHandsOutput out;
  EXPECT_EQ(c.rebalance(Walk::pelvisAt(0.0), ws, out), Status::kInvalidArgument);  // no targets yet
  const FixedHandsTargets g = w.targetsAt(0.5);
  ASSERT_EQ(c.tick(Walk::pelvisAt(0.5), g, ws, out), Status::kOk);
  // The balancer shifts the pelvis 1.5 cm back and tilts it.
  Pose3 moved = Walk::pelvisAt(0.5);
  moved.p.x() -= 0.015;
  moved.R = moved.R * rotationFromRpy(0.03, -0.04, 0.0);
  ASSERT_EQ(c.rebalance(moved, ws, out), Status::kOk);
  Pose3 r, l;
  w.hands(moved, out.qRight, out.qLeft, &r, &l);
  EXPECT_LT((r.p - g.T_world_right.p).norm(), 1e-5);
  EXPECT_LT((l.p - g.T_world_left.p).norm(), 1e-5);
  EXPECT_EQ(out.qRight(0), w.qRight(0));
  EXPECT_EQ(out.qRight(2), w.qRight(2));
}

TEST(FixedHands, ComplianceOffsetsShiftTheHands) {
  Walk w;
  FixedHandsController c;
  ASSERT_EQ(c.init(w.right, w.waist, w.left, w.qRight, w.qLeft, FixedHandsSettings{}), Status::kOk);
  FixedHandsWorkspace ws;
  FixedHandsOutput out;
  FixedHandsTargets g = w.targetsAt(0.0);
  g.rightOffset_world_m = Eigen::Vector3d(0.01, 0.0, -0.005);
  g.leftOffset_world_m = Eigen::Vector3d(-0.01, 0.005, 0.0);
  ASSERT_EQ(c.tick(Walk::pelvisAt(0.0), g, ws, out), Status::kOk);
  Pose3 r, l;
  w.hands(Walk::pelvisAt(0.0), out.qRight, out.qLeft, &r, &l);
  EXPECT_LT((r.p - (g.T_world_right.p + g.rightOffset_world_m)).norm(), 1e-5);
  EXPECT_LT((l.p - (g.T_world_left.p + g.leftOffset_world_m)).norm(), 1e-5);
}

TEST(FixedHands, UnreachableTargetReportsStatus) {
  Walk w;
  FixedHandsController c;
  ASSERT_EQ(c.init(w.right, w.waist, w.left, w.qRight, w.qLeft, FixedHandsSettings{}), Status::kOk);
  FixedHandsWorkspace ws;
  FixedHandsOutput out;
  FixedHandsTargets g = w.targetsAt(0.0);
  g.T_world_left.p.x() += 1.0;  // 1 m ahead of where the arm can reach
  EXPECT_EQ(c.tick(Walk::pelvisAt(0.0), g, ws, out), Status::kNotConverged);
  // The right hand converged; the left one is the failure, about 1 m short.
  EXPECT_LE(out.rightPositionError_m, FixedHandsSettings{}.ik.positionTolerance_m);
  EXPECT_GT(out.leftPositionError_m, 0.3);
  EXPECT_TRUE(w.left.withinLimits(out.qLeft));
  g.T_world_right.p.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(c.tick(Walk::pelvisAt(0.0), g, ws, out), Status::kInvalidArgument);
}

TEST(FixedHands, InitChecksTheChains) {
  Walk w;
  FixedHandsController c;
  EXPECT_EQ(c.init(w.left, w.waist, w.left, w.qRight, w.qLeft, FixedHandsSettings{}), Status::kInvalidArgument);
  FixedHandsSettings s;
  s.waistPitchJoint = "R_ELBOW_P";  // not a waist joint
  EXPECT_EQ(c.init(w.right, w.waist, w.left, w.qRight, w.qLeft, s), Status::kNotFound);
}

TEST(FixedHands, NoHeapAllocation) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  Walk w;
  FixedHandsController c;
  FixedHandsWorkspace ws;
  FixedHandsOutput out;
  ::namo::test::AllocationCounter counter;
  EXPECT_EQ(c.init(w.right, w.waist, w.left, w.qRight, w.qLeft, FixedHandsSettings{}), Status::kOk);
  for (int i = 1; i <= 20; ++i) EXPECT_EQ(c.tick(Walk::pelvisAt(i * kDt), w.targetsAt(i * kDt), ws, out), Status::kOk);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::control
