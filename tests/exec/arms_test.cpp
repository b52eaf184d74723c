// The arms on their own (core/exec/arms.hpp), on JVRC-1's model with
// scripted sensors: which hand takes which contact, the grasp keeping its
// world course while the pelvis moves, the fingers following the grip,
// carrying with hands fixed to the nominal pelvis and compliance, grip
// loss, and the release back to the ready posture. Hand positions are FK
// of the arms' joints from the pelvis.
#include "core/exec/arms.hpp"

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

const control::test::Jvrc1Robot& robot() { return control::test::jvrc1(); }

struct Recorded {
  EventType type = EventType::kStart;
  Status status = Status::kOk;
  double a = 0.0, b = 0.0, c = 0.0;
  std::int32_t value = 0;
};

class Recorder final : public ArmsListener {
 public:
  void onArmsEvent(EventType type, Status status, double a, double b, double c, std::int32_t value) override {
    if (count < 16) events[count] = {type, status, a, b, c, value};
    ++count;
  }
  int count = 0;
  Recorded events[16];
};

// Static: the arms hold IK workspaces (as on the firmware).
Arms g_arms;
Arms g_other;
Recorder g_events;
Recorder g_otherEvents;

void configure(Arms& arms, Recorder& rec, const ArmsSettings& settings = ArmsSettings{}) {
  ASSERT_TRUE(robot().ok);
  rec = Recorder{};
  ASSERT_EQ(arms.configure(robot().model, settings, &rec), Status::kOk);
}

double joint(const Arms& arms, const char* name) {
  return arms.joints()(static_cast<int>(robot().model.findJoint(name).valueOr(0)));
}

// The wrist in the world: FK of the arms' joints from the pelvis.
control::Pose3 hand(const Arms& arms, const control::Pose3& T_world_pelvis, Side side) {
  control::LinkPoses poses;
  EXPECT_EQ(robot().model.forwardKinematics(arms.joints(), poses), Status::kOk);
  return T_world_pelvis * poses.T_root_link[arms.handLink(side)];
}

// Contacts in front of each shoulder (as in the grasp tests, there in the
// torso frame), here in the world for a pelvis at T_world_pelvis.
Eigen::Vector3d contact(const control::Pose3& T_world_pelvis, Side side) {
  control::ModelChain waist;
  EXPECT_EQ(robot().model.buildChain("PELVIS_S", "WAIST_R_S", waist), Status::kOk);
  control::Pose3 T_pelvis_torso;
  EXPECT_EQ(waist.chain.forward(control::JointVector::Zero(), T_pelvis_torso), Status::kOk);
  const double y = side == Side::kLeft ? 0.26 : -0.26;
  return T_world_pelvis.apply(T_pelvis_torso.apply({0.28, y, 0.08}));
}

control::Pose3 pelvisAt(double x, double y, double yaw) { return flatPose({x, y, yaw}, 0.72); }

// Scripted hands: the wrists feel contact at once (the approaches stop where
// they start), the fingers feel the object once the hand is 40 % closed.
ArmsSensors touching(const Arms& arms) {
  ArmsSensors s;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const std::size_t i = common::index(side);
    s.wristForce_world[i] = Eigen::Vector3d(0.0, 0.0, 10.0);
    s.gripForce_N[i] = arms.handClose(side) > 0.4 ? 5.0 : 0.0;
  }
  return s;
}

// A one-hand grasp at c with the scripted hands, ticked until it ends
// (2,000 ticks at most): how it ended.
ArmsProgress graspRightHand(const control::Pose3& pelvis, const Eigen::Vector3d& c) {
  if (g_arms.startGrasp(pelvis, &c, 1) != Status::kOk) return ArmsProgress::kFailed;
  Status status = Status::kOk;
  ArmsProgress p = ArmsProgress::kRunning;
  for (int k = 0; k < 2000 && p == ArmsProgress::kRunning; ++k) p = g_arms.tickGrasp(touching(g_arms), pelvis, &status);
  return p;
}

void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  EXPECT_LT((a - b).norm(), tol) << "(" << a.transpose() << ") vs (" << b.transpose() << ")";
}

TEST(Arms, ConfiguredArmsStandReadyWithTheHandsOpen) {
  configure(g_arms, g_events);
  EXPECT_EQ(joint(g_arms, "R_ELBOW_P"), -1.2);
  EXPECT_EQ(joint(g_arms, "L_SHOULDER_R"), 0.15);
  EXPECT_EQ(joint(g_arms, "R_SHOULDER_R"), -0.15);
  EXPECT_EQ(joint(g_arms, "WAIST_Y"), 0.0);
  EXPECT_EQ(joint(g_arms, "R_UTHUMB"), 0.0);
  EXPECT_EQ(joint(g_arms, "L_LINDEX"), 0.0);
  EXPECT_EQ(joint(g_arms, "R_KNEE"), 0.0) << "the legs are not the arms'";
  EXPECT_FALSE(g_arms.holding(Side::kLeft));
  EXPECT_EQ(g_arms.handClose(Side::kRight), 0.0);
  EXPECT_EQ(g_arms.handTarget(Side::kRight), Eigen::Vector3d::Zero());
}

TEST(Arms, TwoContactsGoToTheHandOnTheirSideOfThePelvis) {
  // The pelvis turned to face -x: the contact on its left has world y < 0.
  for (double yaw : {0.0, common::kPi}) {
    const control::Pose3 pelvis = pelvisAt(1.0, 0.5, yaw);
    const Eigen::Vector3d left = contact(pelvis, Side::kLeft);
    const Eigen::Vector3d right = contact(pelvis, Side::kRight);
    for (bool leftFirst : {true, false}) {
      configure(g_arms, g_events);
      const Eigen::Vector3d contacts[2] = {leftFirst ? left : right, leftFirst ? right : left};
      ASSERT_EQ(g_arms.startGrasp(pelvis, contacts, 2), Status::kOk);
      // The right hand starts (with the waist), the left waits for it.
      EXPECT_EQ(g_arms.handTarget(Side::kRight), right) << "yaw " << yaw;
      EXPECT_EQ(g_arms.handTarget(Side::kLeft), Eigen::Vector3d::Zero());
      EXPECT_TRUE(g_arms.holding(Side::kRight));
      EXPECT_FALSE(g_arms.holding(Side::kLeft));
      ASSERT_EQ(g_events.count, 1);
      EXPECT_EQ(g_events.events[0].type, EventType::kGraspBegin);
      EXPECT_EQ(g_events.events[0].value, static_cast<std::int32_t>(common::index(Side::kRight)));
      EXPECT_EQ(g_events.events[0].a, right.x());
      EXPECT_EQ(g_events.events[0].b, right.y());
      // Once the right hand has closed, the left takes the other contact.
      Status status = Status::kOk;
      for (int k = 0; k < 1000 && g_events.count < 2; ++k) {
        ASSERT_EQ(g_arms.tickGrasp(touching(g_arms), pelvis, &status), ArmsProgress::kRunning);
      }
      ASSERT_EQ(g_events.count, 2);
      EXPECT_EQ(g_events.events[1].type, EventType::kGraspBegin);
      EXPECT_EQ(g_events.events[1].value, static_cast<std::int32_t>(common::index(Side::kLeft)));
      EXPECT_EQ(g_events.events[1].a, left.x());
      EXPECT_EQ(g_events.events[1].b, left.y());
      EXPECT_EQ(g_arms.handTarget(Side::kLeft), left) << "yaw " << yaw;
      EXPECT_TRUE(g_arms.holding(Side::kLeft));
    }
  }
  // One contact, even on the left: the right hand.
  configure(g_arms, g_events);
  const control::Pose3 pelvis = pelvisAt(0.0, 0.0, 0.0);
  const Eigen::Vector3d one = contact(pelvis, Side::kLeft);
  ASSERT_EQ(g_arms.startGrasp(pelvis, &one, 1), Status::kOk);
  EXPECT_EQ(g_arms.handTarget(Side::kRight), one);
  EXPECT_EQ(g_arms.handTarget(Side::kLeft), Eigen::Vector3d::Zero());
  EXPECT_EQ(g_arms.startGrasp(pelvis, &one, 0), Status::kInvalidArgument);
  EXPECT_EQ(g_arms.startGrasp(pelvis, &one, 3), Status::kInvalidArgument);
}

TEST(Arms, GraspKeepsItsWorldCourseWhileThePelvisMoves) {
  // Two runs of the first 1.2 s of a grasp (the hand on its way to the
  // preshape point): one with the pelvis still, one with the pelvis
  // drifting 3 cm forward, 1.5 cm aside and turning 0.05 rad, as the
  // whole-body balance moves it while the arm reaches.
  const control::Pose3 still = pelvisAt(0.0, 0.0, 0.0);
  const Eigen::Vector3d c = contact(still, Side::kRight);
  configure(g_arms, g_events);
  configure(g_other, g_otherEvents);
  ASSERT_EQ(g_arms.startGrasp(still, &c, 1), Status::kOk);
  ASSERT_EQ(g_other.startGrasp(still, &c, 1), Status::kOk);
  const ArmsSensors none;
  double worstPosition = 0.0;
  double worstAngle = 0.0;
  double pelvisFrameShift = 0.0;
  Status status = Status::kOk;
  for (int k = 1; k <= 240; ++k) {
    const double u = k / 240.0;
    const control::Pose3 moving = pelvisAt(0.03 * u, -0.015 * u, 0.05 * u);
    ASSERT_EQ(g_arms.tickGrasp(none, still, &status), ArmsProgress::kRunning);
    ASSERT_EQ(g_other.tickGrasp(none, moving, &status), ArmsProgress::kRunning);
    const control::Pose3 a = hand(g_arms, still, Side::kRight);
    const control::Pose3 b = hand(g_other, moving, Side::kRight);
    worstPosition = std::max(worstPosition, (a.p - b.p).norm());
    worstAngle = std::max(worstAngle, control::rotationVector(a.R * b.R.transpose()).norm());
    pelvisFrameShift = std::max(pelvisFrameShift, (still.inverse().apply(a.p) - moving.inverse().apply(b.p)).norm());
  }
  std::printf("[arms] pelvis moved 3.4 cm: the hands part by %.3g m and %.3g rad in the world, %.3g m in the pelvis frame\n",
              worstPosition, worstAngle, pelvisFrameShift);
  EXPECT_LT(worstPosition, 1e-4);
  EXPECT_LT(worstAngle, 1e-3);
  EXPECT_GT(pelvisFrameShift, 0.02) << "the arm did move to compensate";
  EXPECT_EQ(g_arms.handTarget(Side::kRight), c) << "the target stays the contact in the world";
}

// holdFreeHand: a right-hand grasp of a contact straight ahead of the
// pelvis turns the waist; without the setting the free left arm keeps its
// joints and its hand swings with the torso, with it the left hand stays
// where it hung in the pelvis frame (physics, Figure 4 seed 9: swung 0.28 m
// behind the COM, its fingers struck the wall behind the robot).
TEST(Arms, HoldFreeHandKeepsTheFreeHandInThePelvisFrameWhileTheWaistTurnsForAFarContact) {
  const control::Pose3 pelvis = pelvisAt(0.0, 0.0, 0.0);
  const Eigen::Vector3d c = pelvis.apply({0.45, 0.0, -0.02});
  ArmsSettings held;
  held.holdFreeHand = true;
  configure(g_arms, g_events);
  configure(g_other, g_otherEvents, held);
  const Eigen::Vector3d start = hand(g_arms, pelvis, Side::kLeft).p;
  ASSERT_EQ(g_arms.startGrasp(pelvis, &c, 1), Status::kOk);
  ASSERT_EQ(g_other.startGrasp(pelvis, &c, 1), Status::kOk);
  const ArmsSensors none;
  Status status = Status::kOk;
  double swungOff = 0.0;
  double heldOff = 0.0;
  double waistYaw = 0.0;
  for (int k = 0; k < 400; ++k) {
    ASSERT_EQ(g_arms.tickGrasp(none, pelvis, &status), ArmsProgress::kRunning);
    ASSERT_EQ(g_other.tickGrasp(none, pelvis, &status), ArmsProgress::kRunning);
    swungOff = std::max(swungOff, (hand(g_arms, pelvis, Side::kLeft).p - start).norm());
    heldOff = std::max(heldOff, (hand(g_other, pelvis, Side::kLeft).p - start).norm());
    waistYaw = std::max(waistYaw, std::fabs(joint(g_other, "WAIST_Y")));
  }
  std::printf("[arms] waist yaw up to %.3f rad: the free hand moved %.3g m with its joints kept, %.3g m held\n",
              waistYaw, swungOff, heldOff);
  EXPECT_GT(waistYaw, 0.1) << "the reach turns the waist";
  EXPECT_GT(swungOff, 0.05) << "without the setting the free hand swings with the torso";
  EXPECT_LT(heldOff, 0.005);
  expectNear(hand(g_other, pelvis, Side::kRight).p, hand(g_arms, pelvis, Side::kRight).p, 1e-12);
  // holdFreeHandFrom_m beyond the contact's 0.45 m: not held, as without.
  held.holdFreeHandFrom_m = 0.46;
  configure(g_arms, g_events);
  configure(g_other, g_otherEvents, held);
  ASSERT_EQ(g_arms.startGrasp(pelvis, &c, 1), Status::kOk);
  ASSERT_EQ(g_other.startGrasp(pelvis, &c, 1), Status::kOk);
  for (int k = 0; k < 400; ++k) {
    ASSERT_EQ(g_arms.tickGrasp(none, pelvis, &status), ArmsProgress::kRunning);
    ASSERT_EQ(g_other.tickGrasp(none, pelvis, &status), ArmsProgress::kRunning);
  }
  expectNear(hand(g_other, pelvis, Side::kLeft).p, hand(g_arms, pelvis, Side::kLeft).p, 1e-12);
}

TEST(Arms, AFilteredGraspPelvisDoesNotPassTickJitterToTheArmButFollowsADrift) {
  // The balancing pelvis in physics steps back and forth every tick; a grasp
  // that follows it at once passes each step to the arm's joints (the loop
  // arms -> COM -> pelvis -> arms then rings). With graspPelvisTime_s the
  // grasp follows a filtered pelvis: the jitter is damped, a steady 2 cm
  // drift is still taken up.
  const control::Pose3 still = pelvisAt(0.0, 0.0, 0.0);
  const Eigen::Vector3d c = contact(still, Side::kRight);
  configure(g_arms, g_events);
  ArmsSettings filtered;
  filtered.graspPelvisTime_s = 0.2;
  g_otherEvents = Recorder{};
  ASSERT_EQ(g_other.configure(robot().model, filtered, &g_otherEvents), Status::kOk);
  ASSERT_EQ(g_arms.startGrasp(still, &c, 1), Status::kOk);
  ASSERT_EQ(g_other.startGrasp(still, &c, 1), Status::kOk);
  const ArmsSensors none;
  Status status = Status::kOk;
  double stepRaw = 0.0;
  double stepFiltered = 0.0;
  control::ModelJointVector lastRaw = g_arms.joints();
  control::ModelJointVector lastFiltered = g_other.joints();
  for (int k = 1; k <= 200; ++k) {  // 1 s: +-2 mm each tick about a 2 cm drift
    const double drift = 0.02 * std::min(1.0, k / 40.0);
    const control::Pose3 p = pelvisAt(drift + ((k % 2) != 0 ? 0.002 : -0.002), 0.0, 0.0);
    ASSERT_EQ(g_arms.tickGrasp(none, p, &status), ArmsProgress::kRunning);
    ASSERT_EQ(g_other.tickGrasp(none, p, &status), ArmsProgress::kRunning);
    if (k > 100) {  // the preshape move is slow there; the jitter dominates a tick's step
      stepRaw = std::max(stepRaw, (g_arms.joints() - lastRaw).cwiseAbs().maxCoeff());
      stepFiltered = std::max(stepFiltered, (g_other.joints() - lastFiltered).cwiseAbs().maxCoeff());
    }
    lastRaw = g_arms.joints();
    lastFiltered = g_other.joints();
  }
  // Where the filtered grasp puts the hand against the steady pelvis (the
  // jitter averaged out): within a few mm of where the unfiltered one does.
  const control::Pose3 mean = pelvisAt(0.02, 0.0, 0.0);
  const double apart = (hand(g_arms, mean, Side::kRight).p - hand(g_other, mean, Side::kRight).p).norm();
  std::printf("[arms] pelvis jitter +-2 mm a tick: largest joint step %.4f rad unfiltered, %.4f rad filtered; "
              "hands %.4f m apart after a 2 cm drift\n",
              stepRaw, stepFiltered, apart);
  EXPECT_GT(stepRaw, 0.004) << "the unfiltered grasp passes the jitter on";
  EXPECT_LT(stepFiltered, 0.3 * stepRaw);
  EXPECT_LT(apart, 0.006);
}

// Runs a two-hand grasp to its end with the scripted sensors; *rightClosed:
// the right hand when it closed (as the left one starts).
void graspBoth(const control::Pose3& pelvis, int* ticks, control::Pose3* rightClosed = nullptr,
               const ArmsSettings& settings = ArmsSettings{}) {
  configure(g_arms, g_events, settings);
  const Eigen::Vector3d contacts[2] = {contact(pelvis, Side::kLeft), contact(pelvis, Side::kRight)};
  ASSERT_EQ(g_arms.startGrasp(pelvis, contacts, 2), Status::kOk);
  Status status = Status::kOk;
  ArmsProgress p = ArmsProgress::kRunning;
  for (*ticks = 0; *ticks < 3000 && p == ArmsProgress::kRunning; ++*ticks) {
    const int events = g_events.count;
    p = g_arms.tickGrasp(touching(g_arms), pelvis, &status);
    if (rightClosed != nullptr && events == 1 && g_events.count == 2) *rightClosed = hand(g_arms, pelvis, Side::kRight);
    // The fingers follow each hand's closure all along, within the limits.
    ASSERT_TRUE(robot().model.withinLimits(g_arms.joints())) << "tick " << *ticks;
  }
  ASSERT_EQ(p, ArmsProgress::kDone) << static_cast<int>(status);
}

void expectFingersAt(Side side, double close) {
  const bool left = side == Side::kLeft;
  const double thumb = close * (left ? 0.78539816339699997 : -0.78539816339699997);  // the far limit
  EXPECT_NEAR(joint(g_arms, left ? "L_UTHUMB" : "R_UTHUMB"), thumb, 1e-15);
  EXPECT_NEAR(joint(g_arms, left ? "L_LTHUMB" : "R_LTHUMB"), 2.0 * thumb, 1e-15);   // mimic x2
  EXPECT_NEAR(joint(g_arms, left ? "L_UINDEX" : "R_UINDEX"), -2.0 * thumb, 1e-15);  // mimic x-2
  EXPECT_NEAR(joint(g_arms, left ? "L_LLITTLE" : "R_LLITTLE"), -2.0 * thumb, 1e-15);
}

TEST(Arms, TwoHandGraspClosesBothHandsRightFirstAndTheFingersFollow) {
  const control::Pose3 pelvis = pelvisAt(0.2, 0.1, 0.3);
  int ticks = 0;
  control::Pose3 rightClosed;
  graspBoth(pelvis, &ticks, &rightClosed);
  std::printf("[arms] two-hand grasp: %d ticks\n", ticks);
  // Events: the right begins, the left begins, one end.
  ASSERT_EQ(g_events.count, 3);
  EXPECT_EQ(g_events.events[0].type, EventType::kGraspBegin);
  EXPECT_EQ(g_events.events[0].value, 1);
  EXPECT_EQ(g_events.events[1].type, EventType::kGraspBegin);
  EXPECT_EQ(g_events.events[1].value, 0);
  EXPECT_EQ(g_events.events[2].type, EventType::kGraspEnd);
  EXPECT_EQ(g_events.events[2].status, Status::kOk);
  for (Side side : {Side::kLeft, Side::kRight}) {
    EXPECT_TRUE(g_arms.holding(side));
    const double close = g_arms.handClose(side);
    EXPECT_GT(close, 0.4);
    EXPECT_LT(close, 0.41);  // closing stops once the fingers feel the object
    expectFingersAt(side, close);
  }
  // The closed right hand stayed where it closed while the left grasped
  // (the left's solve moves the waist; the right arm is re-solved for it).
  const control::Pose3 rightNow = hand(g_arms, pelvis, Side::kRight);
  std::printf("[arms] the closed right hand moved %.3g m while the left grasped\n", (rightNow.p - rightClosed.p).norm());
  EXPECT_LT((rightNow.p - rightClosed.p).norm(), 1e-3);
  EXPECT_LT(control::rotationVector(rightNow.R * rightClosed.R.transpose()).norm(), 1e-3);
}

TEST(Arms, CarryFixesTheHandsToTheNominalPelvisWithCompliance) {
  const control::Pose3 start = pelvisAt(0.0, 0.0, 0.0);
  int ticks = 0;
  graspBoth(start, &ticks);
  ASSERT_EQ(g_arms.startCarry(), Status::kOk);
  // The hands' offsets from the pelvis as they closed.
  const control::Pose3 offset[2] = {start.inverse() * hand(g_arms, start, Side::kLeft),
                                    start.inverse() * hand(g_arms, start, Side::kRight)};
  ArmsSensors holding;
  holding.gripForce_N[0] = holding.gripForce_N[1] = 10.0;
  double worst = 0.0;
  double sway = 0.0;
  control::Pose3 nominal = start;
  control::Pose3 actual = start;
  for (int k = 1; k <= 200; ++k) {
    // The carry path 0.1 m ahead over 1 s; the pelvis sways 2 cm about it.
    nominal = pelvisAt(0.1 * k / 200.0, 0.0, 0.0);
    actual = pelvisAt(nominal.p.x(), 0.02 * common::dsin(common::kPi * k / 100.0), 0.0);
    ASSERT_EQ(g_arms.tickCarry(nominal, actual, holding), ArmsProgress::kRunning);
    for (Side side : {Side::kLeft, Side::kRight}) {
      const Eigen::Vector3d want = (nominal * offset[common::index(side)]).p;
      worst = std::max(worst, (hand(g_arms, actual, side).p - want).norm());
      EXPECT_LT((g_arms.handTarget(side) - want).norm(), 1e-12);
    }
    sway = std::max(sway, std::fabs(actual.p.y()));
  }
  std::printf("[arms] carry with a %.3f m sway: hands off the object's path by at most %.3g m\n", sway, worst);
  EXPECT_LT(worst, 1e-3);
  // 20 N pushing the right hand back: it yields F / k = 2 cm once settled
  // (1 s, ten time constants); the left does not move.
  ArmsSensors pushed = holding;
  pushed.wristForce_world[common::index(Side::kRight)] = Eigen::Vector3d(-20.0, 0.0, 0.0);
  for (int k = 0; k < 200; ++k) ASSERT_EQ(g_arms.tickCarry(nominal, nominal, pushed), ArmsProgress::kRunning);
  const Eigen::Vector3d yielded = g_arms.handTarget(Side::kRight) - (nominal * offset[1]).p;
  expectNear(yielded, Eigen::Vector3d(-0.02, 0.0, 0.0), 1e-4);
  expectNear(g_arms.handTarget(Side::kLeft), (nominal * offset[0]).p, 1e-12);
  EXPECT_LT((hand(g_arms, nominal, Side::kRight).p - g_arms.handTarget(Side::kRight)).norm(), 1e-3);
}

TEST(Arms, GripLostAfterGripLossTicksOfWeakGrip) {
  const control::Pose3 pelvis = pelvisAt(0.0, 0.0, 0.0);
  int ticks = 0;
  graspBoth(pelvis, &ticks);
  ASSERT_EQ(g_arms.startCarry(), Status::kOk);
  const ArmsSettings s;
  ArmsSensors sensors;
  sensors.gripForce_N[0] = sensors.gripForce_N[1] = 10.0;
  ASSERT_EQ(g_arms.tickCarry(pelvis, pelvis, sensors), ArmsProgress::kRunning);
  // Below half the finger threshold (2 N) on one hand: 10 ticks are borne,
  // a strong tick in between starts the count again.
  sensors.gripForce_N[0] = 1.9;
  for (int k = 0; k < s.gripLossTicks; ++k) ASSERT_EQ(g_arms.tickCarry(pelvis, pelvis, sensors), ArmsProgress::kRunning);
  sensors.gripForce_N[0] = 2.1;
  ASSERT_EQ(g_arms.tickCarry(pelvis, pelvis, sensors), ArmsProgress::kRunning);
  sensors.gripForce_N[0] = 0.0;
  for (int k = 0; k < s.gripLossTicks; ++k) ASSERT_EQ(g_arms.tickCarry(pelvis, pelvis, sensors), ArmsProgress::kRunning);
  const int before = g_events.count;
  EXPECT_EQ(g_arms.tickCarry(pelvis, pelvis, sensors), ArmsProgress::kGripLost);
  ASSERT_EQ(g_events.count, before + 1);
  EXPECT_EQ(g_events.events[before].type, EventType::kGripLost);
}

// Physics: a grasp ends at the first finger force, the hand closed only
// just enough to press a flat face (0.4 here); with twoHandHoldClosure a
// two-hand carry closes both hands further when it starts, a one-hand
// carry keeps its closure.
TEST(Arms, TwoHandHoldClosureClosesBothHoldingHandsWhenTheCarryStarts) {
  const control::Pose3 pelvis = pelvisAt(0.0, 0.0, 0.0);
  ArmsSettings settings;
  settings.twoHandHoldClosure = 0.6;
  int ticks = 0;
  graspBoth(pelvis, &ticks, nullptr, settings);
  for (Side side : {Side::kLeft, Side::kRight}) EXPECT_LT(g_arms.handClose(side), 0.41);
  ASSERT_EQ(g_arms.startCarry(), Status::kOk);
  for (Side side : {Side::kLeft, Side::kRight}) {
    EXPECT_EQ(g_arms.handClose(side), 0.6);
    expectFingersAt(side, 0.6);
  }
  // One hand holding: its closure stays where the grasp left it.
  configure(g_arms, g_events, settings);
  ASSERT_EQ(graspRightHand(pelvis, contact(pelvis, Side::kRight)), ArmsProgress::kDone);
  const double closed = g_arms.handClose(Side::kRight);
  EXPECT_LT(closed, 0.41);
  ASSERT_EQ(g_arms.startCarry(), Status::kOk);
  EXPECT_EQ(g_arms.handClose(Side::kRight), closed);
  EXPECT_EQ(g_arms.handClose(Side::kLeft), 0.0);
}

// The highest the right hand rises above its contact [m] over a grasp of
// the first `count` contacts (the right hand's, then the left's).
double rightHandRise(const ArmsSettings& settings, std::size_t count) {
  const control::Pose3 pelvis = pelvisAt(0.0, 0.0, 0.0);
  configure(g_arms, g_events, settings);
  const Eigen::Vector3d contacts[2] = {contact(pelvis, Side::kRight), contact(pelvis, Side::kLeft)};
  EXPECT_EQ(g_arms.startGrasp(pelvis, contacts, count), Status::kOk);
  Status status = Status::kOk;
  ArmsProgress p = ArmsProgress::kRunning;
  double rise = -1.0;
  for (int k = 0; k < 3000 && p == ArmsProgress::kRunning; ++k) {
    p = g_arms.tickGrasp(touching(g_arms), pelvis, &status);
    rise = std::fmax(rise, hand(g_arms, pelvis, Side::kRight).p.z() - contacts[0].z());
  }
  EXPECT_EQ(p, ArmsProgress::kDone) << static_cast<int>(status);
  return rise;
}

// Physics: a one-hand grasp's preshape 12 cm up clears the chair's rail,
// but Figure 4's table grasped by both hands from 12 cm fell in its carry;
// the two-hand preshape height applies only when both hands grasp.
TEST(Arms, TwoHandPreshapeHeightAppliesOnlyWhenBothHandsGrasp) {
  ArmsSettings high;
  high.grasp.preshapeHeight_m = 0.12;
  high.grasp.approachMaxTravel_m = 0.17;
  ArmsSettings scoped = high;
  scoped.twoHandPreshapeHeight_m = 0.05;
  scoped.twoHandApproachMaxTravel_m = 0.10;
  const double twoHigh = rightHandRise(high, 2);
  const double twoScoped = rightHandRise(scoped, 2);
  EXPECT_NEAR(twoHigh - twoScoped, 0.07, 0.01) << twoHigh << " " << twoScoped;
  EXPECT_EQ(rightHandRise(scoped, 1), rightHandRise(high, 1)) << "a one-hand grasp keeps the grasp's height";
  ArmsSettings bad = scoped;
  bad.twoHandPreshapeHeight_m = std::nan("");
  EXPECT_NE(g_arms.configure(robot().model, bad, &g_events), Status::kOk);
}

TEST(Arms, OneHandCarryIgnoresTheFreeHandsGrip) {
  const control::Pose3 pelvis = pelvisAt(0.0, 0.0, 0.0);
  configure(g_arms, g_events);
  const Eigen::Vector3d c = contact(pelvis, Side::kRight);
  ASSERT_EQ(graspRightHand(pelvis, c), ArmsProgress::kDone);
  EXPECT_TRUE(g_arms.holding(Side::kRight));
  EXPECT_FALSE(g_arms.holding(Side::kLeft));
  EXPECT_EQ(g_arms.handClose(Side::kLeft), 0.0);
  ASSERT_EQ(g_arms.startCarry(), Status::kOk);
  ArmsSensors sensors;
  sensors.gripForce_N[common::index(Side::kRight)] = 10.0;  // the left hand feels nothing
  for (int k = 0; k < 50; ++k) ASSERT_EQ(g_arms.tickCarry(pelvis, pelvis, sensors), ArmsProgress::kRunning);
  EXPECT_EQ(g_arms.handTarget(Side::kLeft), Eigen::Vector3d::Zero()) << "a free hand has no target";
}

// Physics: the holding hand reaches forward (the pelvis's heading) by
// carryReach_m over carryReachTime_s, so the object moves off the knees;
// a free hand does not.
TEST(Arms, CarryReachMovesTheHoldingHandForwardOverItsRampTime) {
  const control::Pose3 pelvis = pelvisAt(0.0, 0.0, 0.3);
  ArmsSettings settings;
  settings.carryReach_m = 0.08;
  settings.carryReachTime_s = 1.0;
  g_events = Recorder{};
  ASSERT_EQ(g_arms.configure(robot().model, settings, &g_events), Status::kOk);
  const Eigen::Vector3d c = contact(pelvis, Side::kRight);
  ASSERT_EQ(graspRightHand(pelvis, c), ArmsProgress::kDone);
  ASSERT_EQ(g_arms.startCarry(), Status::kOk);
  const Eigen::Vector3d closed = hand(g_arms, pelvis, Side::kRight).p;
  const Eigen::Vector3d forward(common::dcos(0.3), common::dsin(0.3), 0.0);
  ArmsSensors sensors;
  sensors.gripForce_N[common::index(Side::kRight)] = 10.0;
  for (int k = 0; k < 100; ++k) ASSERT_EQ(g_arms.tickCarry(pelvis, pelvis, sensors), ArmsProgress::kRunning);
  expectNear(g_arms.handTarget(Side::kRight), closed + 0.04 * forward, 1e-4);  // half way at 0.5 s
  for (int k = 0; k < 200; ++k) ASSERT_EQ(g_arms.tickCarry(pelvis, pelvis, sensors), ArmsProgress::kRunning);
  expectNear(g_arms.handTarget(Side::kRight), closed + 0.08 * forward, 1e-4);  // then it stays at the reach
  expectNear(hand(g_arms, pelvis, Side::kRight).p, closed + 0.08 * forward, 1e-3);
  EXPECT_EQ(g_arms.handTarget(Side::kLeft), Eigen::Vector3d::Zero());
}

TEST(Arms, ReleaseOpensTheHandsThenReturnsTheArmsToTheReadyPosture) {
  const control::Pose3 pelvis = pelvisAt(0.0, 0.0, 0.0);
  int ticks = 0;
  graspBoth(pelvis, &ticks);
  configure(g_other, g_otherEvents);  // stands ready
  const control::ModelJointVector from = g_arms.joints();
  const double closed = g_arms.handClose(Side::kRight);
  ASSERT_GT(closed, 0.4);
  ASSERT_GT(std::fabs(joint(g_arms, "R_SHOULDER_P") - 0.0), 0.05) << "the arm is away from ready";
  g_arms.startRelease();
  const double T = ArmsSettings{}.releaseTime_s;
  const char* arm[] = {"R_SHOULDER_P", "R_ELBOW_P", "L_SHOULDER_R", "WAIST_Y"};
  for (int k = 0; k <= 200; ++k) {
    const double t = T * k / 200.0;
    const ArmsProgress p = g_arms.tickRelease(t);
    ASSERT_EQ(p, t < T ? ArmsProgress::kRunning : ArmsProgress::kDone) << "t " << t;
    // The first half opens the hands, the arms still; the second brings
    // the arms back linearly.
    const double back = std::clamp((t - 0.5 * T) / (0.5 * T), 0.0, 1.0);
    for (const char* name : arm) {
      const int j = static_cast<int>(robot().model.findJoint(name).valueOr(0));
      const double ready = g_other.joints()(j);
      ASSERT_NEAR(g_arms.joints()(j), from(j) + back * (ready - from(j)), 1e-12) << name << " t " << t;
    }
    if (t < T) {
      EXPECT_LE(g_arms.handClose(Side::kRight), std::max(0.0, 1.0 - t / (0.5 * T)) + 1e-15);
      expectFingersAt(Side::kRight, g_arms.handClose(Side::kRight));
    }
    EXPECT_EQ(g_arms.handsOpen(), t >= 0.5 * T) << "t " << t;
    EXPECT_EQ(g_arms.handTarget(Side::kLeft), Eigen::Vector3d::Zero());
  }
  // Done: ready, hands open, nothing held.
  for (std::size_t j = 0; j < robot().model.dof(); ++j) {
    EXPECT_NEAR(g_arms.joints()(static_cast<int>(j)), g_other.joints()(static_cast<int>(j)), 1e-12)
        << robot().model.jointName(j);
  }
  for (Side side : {Side::kLeft, Side::kRight}) {
    EXPECT_FALSE(g_arms.holding(side));
    EXPECT_EQ(g_arms.handClose(side), 0.0);
  }
}

// releaseRetract_m: the closed hand first brings the object back by the
// carry's reach (it ends where the plan put it), then opens, then draws
// 10 cm straight back along the pelvis x before the joints go to ready;
// the free hand keeps its pose on the pelvis meanwhile.
TEST(Arms, ReleaseWithRetractTakesBackTheReachThenDrawsTheOpenHandBack) {
  const control::Pose3 pelvis = pelvisAt(0.0, 0.0, 0.0);
  ArmsSettings settings;
  settings.carryReach_m = 0.08;
  settings.releaseRetract_m = 0.1;
  g_events = Recorder{};
  ASSERT_EQ(g_arms.configure(robot().model, settings, &g_events), Status::kOk);
  configure(g_other, g_otherEvents);  // stands ready
  ASSERT_EQ(graspRightHand(pelvis, contact(pelvis, Side::kRight)), ArmsProgress::kDone);
  ASSERT_EQ(g_arms.startCarry(), Status::kOk);
  const Eigen::Vector3d closed = hand(g_arms, pelvis, Side::kRight).p;
  ArmsSensors sensors;
  sensors.gripForce_N[common::index(Side::kRight)] = 10.0;
  for (int k = 0; k < 300; ++k) ASSERT_EQ(g_arms.tickCarry(pelvis, pelvis, sensors), ArmsProgress::kRunning);
  expectNear(hand(g_arms, pelvis, Side::kRight).p, closed + Eigen::Vector3d(0.08, 0.0, 0.0), 1e-3);
  const Eigen::Vector3d freeHand = hand(g_arms, pelvis, Side::kLeft).p;
  const double grip = g_arms.handClose(Side::kRight);
  g_arms.startRelease();
  ASSERT_DOUBLE_EQ(g_arms.releaseDuration_s(), 2.0);  // 0.5 back, 0.5 open, 0.5 draw, 0.5 ready
  for (int k = 1; k <= 400; ++k) {
    const double t = 0.005 * k;
    const ArmsProgress p = g_arms.tickRelease(t);
    ASSERT_EQ(p, k < 400 ? ArmsProgress::kRunning : ArmsProgress::kDone) << "t " << t;
    const Eigen::Vector3d r = hand(g_arms, pelvis, Side::kRight).p;
    if (k == 100) {  // the reach taken back, the hand still closed
      expectNear(r, closed, 2e-3);
      EXPECT_EQ(g_arms.handClose(Side::kRight), grip);
      EXPECT_FALSE(g_arms.handsOpen());
    }
    if (k == 200) {  // open where it closed
      expectNear(r, closed, 1e-3);
      EXPECT_TRUE(g_arms.handsOpen());
      EXPECT_EQ(g_arms.handClose(Side::kRight), 0.0);
    }
    if (k == 300) expectNear(r, closed - Eigen::Vector3d(0.1, 0.0, 0.0), 2e-3);  // drawn back
    if (k <= 300) expectNear(hand(g_arms, pelvis, Side::kLeft).p, freeHand, 1e-3);
  }
  for (std::size_t j = 0; j < robot().model.dof(); ++j) {
    EXPECT_NEAR(g_arms.joints()(static_cast<int>(j)), g_other.joints()(static_cast<int>(j)), 1e-12)
        << robot().model.jointName(j);
  }
  EXPECT_FALSE(g_arms.holding(Side::kRight));
}

// Releases to the end (releaseDuration_s, ticked at the control period).
void releaseFully(Arms& arms) {
  arms.startRelease();
  const double T = arms.releaseDuration_s();
  ArmsProgress p = ArmsProgress::kRunning;
  for (int k = 0; p == ArmsProgress::kRunning && k < 10000; ++k) p = arms.tickRelease(k * 0.005);
  ASSERT_EQ(p, ArmsProgress::kDone) << "release of " << T << " s";
}

// readyAfterOneHand: a two-hand release returns the arms to ready; from the
// first one-hand release on, its joints replace ready's (physics: the free
// hands rolled in for the walk out past the chair just placed).
TEST(Arms, ReadyAfterOneHandReplacesReadyFromTheFirstOneHandRelease) {
  const control::Pose3 pelvis = pelvisAt(0.0, 0.0, 0.0);
  ArmsSettings s;
  const JointValue tucked[6] = {{"R_SHOULDER_P", 0.0}, {"R_SHOULDER_R", 0.08}, {"R_ELBOW_P", -0.3},
                                {"L_SHOULDER_P", 0.0}, {"L_SHOULDER_R", -0.08}, {"L_ELBOW_P", -0.3}};
  for (int k = 0; k < 6; ++k) s.readyAfterOneHand[k] = tucked[k];
  int ticks = 0;
  graspBoth(pelvis, &ticks, nullptr, s);
  releaseFully(g_arms);
  EXPECT_NEAR(joint(g_arms, "L_SHOULDER_R"), 0.15, 1e-12) << "a two-hand release: ready's";
  EXPECT_NEAR(joint(g_arms, "R_ELBOW_P"), -1.2, 1e-12);
  ASSERT_EQ(graspRightHand(pelvis, contact(pelvis, Side::kRight)), ArmsProgress::kDone);
  releaseFully(g_arms);
  EXPECT_NEAR(joint(g_arms, "L_SHOULDER_R"), -0.08, 1e-12) << "a one-hand release: readyAfterOneHand's";
  EXPECT_NEAR(joint(g_arms, "R_SHOULDER_R"), 0.08, 1e-12);
  EXPECT_NEAR(joint(g_arms, "R_ELBOW_P"), -0.3, 1e-12);
  // ... and it stays after a later two-hand release.
  const Eigen::Vector3d contacts[2] = {contact(pelvis, Side::kLeft), contact(pelvis, Side::kRight)};
  ASSERT_EQ(g_arms.startGrasp(pelvis, contacts, 2), Status::kOk);
  Status status = Status::kOk;
  ArmsProgress p = ArmsProgress::kRunning;
  for (int k = 0; k < 3000 && p == ArmsProgress::kRunning; ++k) p = g_arms.tickGrasp(touching(g_arms), pelvis, &status);
  ASSERT_EQ(p, ArmsProgress::kDone);
  releaseFully(g_arms);
  EXPECT_NEAR(joint(g_arms, "L_SHOULDER_R"), -0.08, 1e-12);
  // Off by default: a one-hand release returns to ready.
  configure(g_arms, g_events);
  ASSERT_EQ(graspRightHand(pelvis, contact(pelvis, Side::kRight)), ArmsProgress::kDone);
  releaseFully(g_arms);
  EXPECT_NEAR(joint(g_arms, "L_SHOULDER_R"), 0.15, 1e-12);
  // A joint the model lacks is refused at configure.
  s.readyAfterOneHand[2] = {"NO_SUCH_JOINT", 0.1};
  Recorder rec;
  EXPECT_EQ(g_arms.configure(robot().model, s, &rec), Status::kNotFound);
}

// readyByNextGrasp: between manipulations the arms go to the tucked
// posture unless the next grasp is two-handed, at most readyRate_radps a
// second per joint; a one-hand release ends in the posture the next grasp
// wants; a two-hand release ends at ready, which holds until the next
// one-hand release (physics: the free hands at ready brushed the chair on
// Figure 1's approach; tucked after Figure 4's table, more falls).
TEST(Arms, ReadyByNextGraspTucksUnlessTheNextGraspIsTwoHandedAtTheRateLimit) {
  const control::Pose3 pelvis = pelvisAt(0.0, 0.0, 0.0);
  ArmsSettings s;
  const JointValue tucked[6] = {{"R_SHOULDER_P", 0.0}, {"R_SHOULDER_R", 0.08}, {"R_ELBOW_P", -0.5},
                                {"L_SHOULDER_P", 0.0}, {"L_SHOULDER_R", -0.08}, {"L_ELBOW_P", -0.5}};
  for (int k = 0; k < 6; ++k) s.readyAfterOneHand[k] = tucked[k];
  s.readyByNextGrasp = true;
  s.readyRate_radps = 0.5;
  configure(g_arms, g_events, s);
  g_arms.setNextGrasp(2);
  g_arms.tickIdle();
  EXPECT_NEAR(joint(g_arms, "R_ELBOW_P"), -1.2, 1e-12) << "two hands next: ready";
  g_arms.setNextGrasp(1);
  const double step = 0.5 * s.dt_s;
  double before = joint(g_arms, "R_ELBOW_P");
  int ticks = 0;
  for (; ticks < 1000 && joint(g_arms, "R_ELBOW_P") != -0.5; ++ticks) {
    g_arms.tickIdle();
    EXPECT_LE(std::fabs(joint(g_arms, "R_ELBOW_P") - before), step + 1e-12) << "tick " << ticks;
    before = joint(g_arms, "R_ELBOW_P");
  }
  EXPECT_NEAR(ticks, 0.7 / step, 1.0) << "0.7 rad at 0.5 rad/s (the last tick rounding's)";
  EXPECT_NEAR(joint(g_arms, "L_SHOULDER_R"), -0.08, 1e-12);
  EXPECT_NEAR(joint(g_arms, "R_SHOULDER_R"), 0.08, 1e-12);
  EXPECT_EQ(joint(g_arms, "R_UTHUMB"), 0.0) << "the fingers stay open";
  // A one-hand release before a two-hand grasp ends at ready, not tucked.
  ASSERT_EQ(graspRightHand(pelvis, contact(pelvis, Side::kRight)), ArmsProgress::kDone);
  g_arms.setNextGrasp(2);
  releaseFully(g_arms);
  EXPECT_NEAR(joint(g_arms, "R_ELBOW_P"), -1.2, 1e-12);
  EXPECT_NEAR(joint(g_arms, "L_SHOULDER_R"), 0.15, 1e-12);
  // A two-hand release ends at ready even before a one-hand grasp, and
  // ready holds until a one-hand release.
  int graspTicks = 0;
  graspBoth(pelvis, &graspTicks, nullptr, s);
  g_arms.setNextGrasp(1);
  releaseFully(g_arms);
  EXPECT_NEAR(joint(g_arms, "R_ELBOW_P"), -1.2, 1e-12);
  for (int k = 0; k < 400; ++k) {
    g_arms.setNextGrasp(k < 200 ? 1 : 0);
    g_arms.tickIdle();
  }
  EXPECT_NEAR(joint(g_arms, "R_ELBOW_P"), -1.2, 1e-12) << "after a two-hand release";
  ASSERT_EQ(graspRightHand(pelvis, contact(pelvis, Side::kRight)), ArmsProgress::kDone);
  g_arms.setNextGrasp(0);
  releaseFully(g_arms);
  EXPECT_NEAR(joint(g_arms, "R_ELBOW_P"), -0.5, 1e-12) << "a one-hand release, no grasp next";
  EXPECT_NEAR(joint(g_arms, "L_SHOULDER_R"), -0.08, 1e-12);
  // Holding, the idle tick leaves the arms alone.
  ASSERT_EQ(graspRightHand(pelvis, contact(pelvis, Side::kRight)), ArmsProgress::kDone);
  const control::ModelJointVector held = g_arms.joints();
  g_arms.setNextGrasp(2);
  g_arms.tickIdle();
  EXPECT_EQ(g_arms.joints(), held);
  // readyBeforeOneHand: its joints before a one-hand grasp, readyAfterOneHand's before none.
  const JointValue beforeOne[6] = {{"R_SHOULDER_P", 0.0}, {"R_SHOULDER_R", 0.05}, {"R_ELBOW_P", -0.4},
                                   {"L_SHOULDER_P", 0.0}, {"L_SHOULDER_R", -0.05}, {"L_ELBOW_P", -0.4}};
  for (int k = 0; k < 6; ++k) s.readyBeforeOneHand[k] = beforeOne[k];
  configure(g_arms, g_events, s);
  for (int k = 0; k < 400; ++k) {
    g_arms.setNextGrasp(1);
    g_arms.tickIdle();
  }
  EXPECT_NEAR(joint(g_arms, "R_ELBOW_P"), -0.4, 1e-12) << "before a one-hand grasp";
  EXPECT_NEAR(joint(g_arms, "L_SHOULDER_R"), -0.05, 1e-12);
  for (int k = 0; k < 400; ++k) {
    g_arms.setNextGrasp(0);
    g_arms.tickIdle();
  }
  EXPECT_NEAR(joint(g_arms, "R_ELBOW_P"), -0.5, 1e-12) << "no grasp next";
  // Off (the default): setNextGrasp and tickIdle change nothing.
  configure(g_arms, g_events);
  g_arms.setNextGrasp(1);
  g_arms.tickIdle();
  EXPECT_EQ(joint(g_arms, "R_ELBOW_P"), -1.2);
  s.readyRate_radps = 0.0;
  Recorder rec;
  EXPECT_EQ(g_arms.configure(robot().model, s, &rec), Status::kInvalidArgument);
}

TEST(Arms, GraspWithoutContactTimesOut) {
  const control::Pose3 pelvis = pelvisAt(0.0, 0.0, 0.0);
  configure(g_arms, g_events);
  const Eigen::Vector3d c = contact(pelvis, Side::kRight);
  ASSERT_EQ(g_arms.startGrasp(pelvis, &c, 1), Status::kOk);
  Status status = Status::kOk;
  ArmsProgress p = ArmsProgress::kRunning;
  int k = 0;
  for (; k < 3000 && p == ArmsProgress::kRunning; ++k) p = g_arms.tickGrasp(ArmsSensors{}, pelvis, &status);
  EXPECT_EQ(p, ArmsProgress::kFailed);
  EXPECT_EQ(status, Status::kTimeout);
  const ArmsSettings s;
  // The preshape move, then the first approach's time-out.
  EXPECT_NEAR(k * s.dt_s, s.grasp.preshapeDuration_s + s.grasp.approachTimeout_s, 0.02);
  ASSERT_EQ(g_events.count, 2);
  EXPECT_EQ(g_events.events[1].type, EventType::kGraspEnd);
  EXPECT_EQ(g_events.events[1].status, Status::kTimeout);
}

TEST(Arms, ConfigureRefusesWhatTheModelOrSettingsLack) {
  Recorder rec;
  EXPECT_EQ(g_arms.configure(robot().model, ArmsSettings{}, nullptr), Status::kInvalidArgument);
  ArmsSettings s;
  s.releaseTime_s = 0.0;
  EXPECT_EQ(g_arms.configure(robot().model, s, &rec), Status::kInvalidArgument);
  s = ArmsSettings{};
  s.handLink[0] = "no_such_link";
  EXPECT_EQ(g_arms.configure(robot().model, s, &rec), Status::kNotFound);
  s = ArmsSettings{};
  s.thumbJoint[1] = "R_NO_THUMB";
  EXPECT_EQ(g_arms.configure(robot().model, s, &rec), Status::kNotFound);
  s = ArmsSettings{};
  s.ready[0] = {"NO_SUCH_JOINT", 0.1};
  EXPECT_EQ(g_arms.configure(robot().model, s, &rec), Status::kNotFound);
}

}  // namespace
}  // namespace namo::exec
