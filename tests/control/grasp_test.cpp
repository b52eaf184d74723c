#include "core/control/grasp.hpp"

#include <gtest/gtest.h>

#include "core/common/dmath.hpp"
#include "tests/control/test_chains.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::control {
namespace {

using common::Status;
constexpr double kDt = 0.005;  // 200 Hz

// A contact in front of the right shoulder, in the WAIST_R_S (torso) frame,
// approached along +x with the forearm level and pointing forward.
struct Scene {
  Chain arm = test::buildChain(generated::kWaistToRightWrist);
  Eigen::Vector3d contact{0.28, -0.26, 0.08};
  Eigen::Vector3d forward{1.0, 0.0, 0.0};
  Eigen::Matrix3d R = rotationAboutAxis(Eigen::Vector3d::UnitY(), -common::kHalfPi);
  JointVector q0 = JointVector::Zero();
  GraspSettings settings;
  Scene() {
    q0(3) = -0.3;  // elbow slightly bent, arm down
    settings.approachMaxTravel_m = 0.07;
  }
};

TEST(Grasp, PreshapePointIsAboveAndCloser) {
  Scene s;
  GraspSequence g;
  ASSERT_EQ(g.start(s.arm, s.q0, s.contact, Eigen::Vector3d(2.0, 0.0, 0.7), s.R, s.settings), Status::kOk);
  const Eigen::Vector3d expected = s.contact + Eigen::Vector3d(-0.05, 0.0, 0.05);
  EXPECT_LT((g.preshapePoint() - expected).norm(), 1e-15);
  EXPECT_EQ(g.phase(), GraspPhase::kMoveToPreshape);
}

TEST(Grasp, ScriptedForceProfileReachesContactAndCloses) {
  Scene s;
  GraspSequence g;
  ASSERT_EQ(g.start(s.arm, s.q0, s.contact, s.forward, s.R, s.settings), Status::kOk);
  GraspCommand cmd;
  GraspInput in;
  in.dt_s = kDt;
  bool sawDown = false, sawForward = false, sawClosing = false;
  Eigen::Vector3d atPreshape = Eigen::Vector3d::Zero();
  GraspPhase last = g.phase();
  int ticks = 0;
  for (; ticks < 4000 && g.phase() != GraspPhase::kDone && g.phase() != GraspPhase::kFailed; ++ticks) {
    // Scripted sensors from the commanded hand position: the object's top
    // is at the contact height, its near face at the contact's x.
    in.wristForce_N = 0.0;
    if (g.phase() == GraspPhase::kApproachDown && cmd.p_base_hand.z() <= s.contact.z()) in.wristForce_N = 12.0;
    if (g.phase() == GraspPhase::kApproachForward && cmd.p_base_hand.x() >= s.contact.x()) in.wristForce_N = 12.0;
    in.fingerForce_N = cmd.handClosure >= 0.6 ? 6.0 : 0.0;
    ASSERT_EQ(g.tick(in, cmd), Status::kOk) << toString(g.phase());
    if (cmd.phase != last) {
      if (cmd.phase == GraspPhase::kApproachDown) atPreshape = cmd.p_base_hand;
      last = cmd.phase;
    }
    sawDown |= cmd.phase == GraspPhase::kApproachDown;
    sawForward |= cmd.phase == GraspPhase::kApproachForward;
    sawClosing |= cmd.phase == GraspPhase::kClosing;
    EXPECT_TRUE(s.arm.withinLimits(cmd.q));
    // The commanded joints realise the commanded hand position.
    if (cmd.phase == GraspPhase::kApproachDown || cmd.phase == GraspPhase::kApproachForward) {
      Pose3 T;
      ASSERT_EQ(s.arm.forward(cmd.q, T), Status::kOk);
      EXPECT_LT((T.p - cmd.p_base_hand).norm(), 1e-5);
      EXPECT_LT(rotationVector(s.R * T.R.transpose()).norm(), 1e-4);
    }
  }
  EXPECT_EQ(g.phase(), GraspPhase::kDone);
  EXPECT_TRUE(sawDown && sawForward && sawClosing);
  EXPECT_LT((atPreshape - g.preshapePoint()).norm(), 1e-9);
  // Stopped at contact: hand at the contact (within one tick of travel).
  EXPECT_LT((cmd.p_base_hand - s.contact).norm(), 2.0 * s.settings.approachSpeed_m_per_s * kDt + 1e-9);
  EXPECT_GE(cmd.handClosure, 0.6);
  EXPECT_LT(cmd.handClosure, 0.6 + 2.0 * s.settings.closeRate_per_s * kDt);
  // Preshape spline (1.5 s) + two approaches of ~0.05 m at 0.03 m/s + closing.
  EXPECT_GT(ticks * kDt, 1.5 + 2 * 0.05 / 0.03);
}

TEST(Grasp, NoContactTimesOutToFailure) {
  Scene s;
  s.settings.approachTimeout_s = 3.0;
  GraspSequence g;
  ASSERT_EQ(g.start(s.arm, s.q0, s.contact, s.forward, s.R, s.settings), Status::kOk);
  GraspCommand cmd;
  GraspInput in;
  in.dt_s = kDt;
  Status st = Status::kOk;
  int ticks = 0;
  for (; ticks < 4000 && st == Status::kOk; ++ticks) st = g.tick(in, cmd);
  EXPECT_EQ(st, Status::kTimeout);
  EXPECT_EQ(g.phase(), GraspPhase::kFailed);
  EXPECT_EQ(g.failedPhase(), GraspPhase::kApproachDown);
  EXPECT_EQ(g.status(), Status::kTimeout);
  EXPECT_NEAR(ticks * kDt, 1.5 + 3.0, 0.02);
  // The hand stopped at the end of its travel, not beyond.
  EXPECT_NEAR(g.preshapePoint().z() - cmd.p_base_hand.z(), s.settings.approachMaxTravel_m, 1e-9);
  // Further ticks keep reporting the failure without moving.
  const JointVector q = cmd.q;
  EXPECT_EQ(g.tick(in, cmd), Status::kTimeout);
  EXPECT_EQ(cmd.q, q);
}

TEST(Grasp, ContactButNoFingerForceTimesOutInClosing) {
  Scene s;
  GraspSequence g;
  ASSERT_EQ(g.start(s.arm, s.q0, s.contact, s.forward, s.R, s.settings), Status::kOk);
  GraspCommand cmd;
  GraspInput in;
  in.dt_s = kDt;
  in.wristForce_N = 20.0;  // contact at once in both approaches
  Status st = Status::kOk;
  for (int i = 0; i < 4000 && st == Status::kOk; ++i) st = g.tick(in, cmd);
  EXPECT_EQ(st, Status::kTimeout);
  EXPECT_EQ(g.failedPhase(), GraspPhase::kClosing);
  EXPECT_EQ(cmd.handClosure, 1.0);
}

TEST(Grasp, UnreachablePreshapeFailsAtStart) {
  Scene s;
  GraspSequence g;
  EXPECT_EQ(g.start(s.arm, s.q0, Eigen::Vector3d(1.5, 0.0, 0.0), s.forward, s.R, s.settings),
            Status::kNotConverged);
  EXPECT_EQ(g.phase(), GraspPhase::kFailed);
  EXPECT_EQ(g.start(s.arm, s.q0, s.contact, Eigen::Vector3d(0.0, 0.0, 1.0), s.R, s.settings),
            Status::kInvalidArgument);  // vertical approach direction: no horizontal part
}

TEST(Grasp, NoHeapAllocation) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  Scene s;
  GraspSequence g;
  GraspCommand cmd;
  GraspInput in;
  ::namo::test::AllocationCounter counter;
  EXPECT_EQ(g.start(s.arm, s.q0, s.contact, s.forward, s.R, s.settings), Status::kOk);
  for (int i = 0; i < 400; ++i) (void)g.tick(in, cmd);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::control
