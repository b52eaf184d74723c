#include "core/exec/arms.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/control/generated/jvrc1_chains.hpp"

namespace namo::exec {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

namespace {

constexpr int kRight = 0;
constexpr int kLeft = 1;
constexpr int kWaistJoints = 3;  // WAIST_Y, WAIST_P, WAIST_R lead the pelvis-to-wrist chains
constexpr int kArmJoints = 7;

double clampUnit(double v) { return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v); }

Eigen::Vector3d vector3(const double v[3]) { return {v[0], v[1], v[2]}; }

}  // namespace

Status Arms::configure(const ArmsSettings& settings, ArmsListener* listener) {
  if (listener == nullptr || !(settings.releaseTime_s > 0.0) || !(settings.pelvisHeight_m > 0.0) ||
      !(settings.dt_s > 0.0) || settings.gripLossTicks < 0 || !(settings.gripLossFraction >= 0.0)) {
    return Status::kInvalidArgument;
  }
  m_settings = settings;
  m_listener = listener;
  for (control::Compliance& c : m_compliance) NAMO_TRY(c.configure(settings.compliance));
  namespace gen = control::generated;
  NAMO_TRY(control::Chain::build(gen::kPelvisToRightWrist, m_pelvisToRight));
  NAMO_TRY(control::Chain::build(gen::kPelvisToWaist, m_pelvisToWaist));
  NAMO_TRY(control::Chain::build(gen::kPelvisToLeftWrist, m_pelvisToLeft));
  NAMO_TRY(control::Chain::build(gen::kWaistToLeftWrist, m_waistToLeft));
  if (m_pelvisToRight.dof() != kWaistJoints + kArmJoints || m_waistToLeft.dof() != kArmJoints ||
      m_pelvisToWaist.dof() != kWaistJoints || m_pelvisToLeft.dof() != kWaistJoints + kArmJoints) {
    return Status::kInvalidArgument;
  }
  // Ready posture: arms forward, elbows bent (hands in front of the torso).
  m_ready[kRight].setZero();
  m_ready[kRight](3) = -0.6;   // R_SHOULDER_P
  m_ready[kRight](4) = -0.15;  // R_SHOULDER_R
  m_ready[kRight](6) = -1.2;   // R_ELBOW_P
  m_ready[kLeft].setZero();
  m_ready[kLeft](0) = -0.6;    // L_SHOULDER_P
  m_ready[kLeft](1) = 0.15;    // L_SHOULDER_R
  m_ready[kLeft](3) = -1.2;    // L_ELBOW_P
  for (int h = 0; h < 2; ++h) {
    m_q[h] = m_ready[h];
    m_hand[h] = Hand{};
  }
  m_gripLostTicks = 0;
  m_ikWarned = false;
  m_ikWarnings = 0;
  return Status::kOk;
}

control::Pose3 Arms::pelvisPose(const Pose2& T) const {
  control::Pose3 P;
  double s = 0.0;
  double c = 0.0;
  common::dsincos(T.yaw, &s, &c);
  P.R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  P.p = Eigen::Vector3d(T.x, T.y, m_settings.pelvisHeight_m);
  return P;
}

void Arms::warn(Status status, double a, double b) {
  ++m_ikWarnings;
  if (m_ikWarned) return;
  m_ikWarned = true;
  m_listener->onArmsEvent(EventType::kIkWarning, status, a, b, 0.0, 0);
}

// --- grasp -----------------------------------------------------------------

Status Arms::startGrasp(const Pose2& torso, const Eigen::Vector3d* contacts_world, std::size_t count) {
  if (count < 1 || count > 2) return Status::kInvalidArgument;
  // Hand per contact: one contact the right hand; two by side.
  int handOfContact[2] = {kRight, kLeft};
  if (count == 2) {
    const Vec2 a = torso.inverse().apply({contacts_world[0].x(), contacts_world[0].y()});
    const Vec2 b = torso.inverse().apply({contacts_world[1].x(), contacts_world[1].y()});
    if (a.y > b.y) {
      handOfContact[0] = kLeft;
      handOfContact[1] = kRight;
    }
  }
  for (Hand& h : m_hand) {
    h.active = false;
    h.pending = false;
  }
  for (std::size_t k = 0; k < count; ++k) {
    Hand& h = m_hand[handOfContact[k]];
    h.contact_world = contacts_world[k];
    h.pending = true;
  }
  m_graspTorso = torso;
  // The right hand first (with the waist), then the left with the waist held.
  return startHand(m_hand[kRight].pending ? kRight : kLeft);
}

Status Arms::startHand(int hand) {
  Hand& h = m_hand[hand];
  h.pending = false;
  if (hand == kLeft && m_hand[kRight].active) (void)m_pelvisToRight.forward(m_q[kRight], m_T_pelvis_rightHold);
  const Pose2 torso = m_graspTorso;
  const control::Pose3 T_pelvis_world = pelvisPose(torso).inverse();
  const Eigen::Vector3d& p_world = h.contact_world;
  const Eigen::Vector3d p_base = T_pelvis_world.apply(p_world);
  Eigen::Vector3d dirWorld(p_world.x() - torso.x, p_world.y() - torso.y, 0.0);
  if (dirWorld.norm() < 1e-6) dirWorld = Eigen::Vector3d(1.0, 0.0, 0.0);
  const Eigen::Vector3d dirBase = T_pelvis_world.R * dirWorld;
  // Chains from the pelvis: the waist helps the reach.
  const control::Chain& arm = hand == kRight ? m_pelvisToRight : m_pelvisToLeft;
  control::JointVector q = control::JointVector::Zero();
  for (int i = 0; i < kWaistJoints; ++i) q(i) = m_q[kRight](i);
  for (int i = 0; i < kArmJoints; ++i) q(kWaistJoints + i) = hand == kRight ? m_q[kRight](kWaistJoints + i) : m_q[kLeft](i);
  const control::GraspSettings& gs = m_settings.grasp;
  h.target_world = p_world;
  // Hand orientation: the one a position-only solve reaches at the
  // preshape point from the current arm (the grasp keeps it throughout).
  Eigen::Vector3d dirFlat(dirBase.x(), dirBase.y(), 0.0);
  if (dirFlat.norm() > 1e-9) dirFlat.normalize();
  control::IkTarget pre;
  pre.mode = control::IkMode::kPosition;
  pre.T_base_tip.p = p_base + Eigen::Vector3d(0.0, 0.0, gs.preshapeHeight_m) - gs.preshapeBack_m * dirFlat;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  control::Pose3 T;
  if (arm.forward(q, T) == Status::kOk) R = T.R;
  if (control::solveIk({arm, pre, q}, gs.ik, m_ikWs, m_ikResult) == Status::kOk &&
      arm.forward(m_ikResult.q, T) == Status::kOk) {
    R = T.R;
  }
  m_listener->onArmsEvent(EventType::kGraspBegin, Status::kOk, p_world.x(), p_world.y(), p_world.z(), hand);
  const Status s = m_grasp[hand].start(arm, q, p_base, dirBase, R, gs);
  if (s != Status::kOk) {
    m_listener->onArmsEvent(EventType::kGraspEnd, s, 0.0, 0.0, 0.0, hand);
    return s;
  }
  h.active = true;
  return Status::kOk;
}

// The left solve moves the waist too; the closed right hand keeps its
// grasp pose by an arm re-solve with the new waist held.
void Arms::holdRightHand() {
  control::IkTarget t;
  t.mode = control::IkMode::kPose;
  t.T_base_tip = m_T_pelvis_rightHold;
  control::IkSettings ik = m_settings.grasp.trackingIk;
  ik.heldMask |= 0x7u;
  if (control::solveIk({m_pelvisToRight, t, m_q[kRight]}, ik, m_ikWs, m_ikResult) != Status::kOk) ++m_ikWarnings;
  m_q[kRight] = m_ikResult.q;
}

Status Arms::tickHand(int hand, const ArmsSensors& sensors, bool* done) {
  control::GraspInput in;
  in.dt_s = m_settings.dt_s;
  const double* f = sensors.wristForce_world[hand];
  in.wristForce_N = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  in.fingerForce_N = sensors.gripForce[hand];
  control::GraspCommand gc;
  const Status s = m_grasp[hand].tick(in, gc);
  if (hand == kRight) {
    // Once closed, the right arm is held by holdRightHand while the left grasps.
    if (!(gc.phase == control::GraspPhase::kDone && m_hand[kLeft].active)) {
      for (int i = 0; i < kWaistJoints + kArmJoints; ++i) m_q[kRight](i) = gc.q(i);
    }
  } else {
    for (int i = 0; i < kWaistJoints; ++i) m_q[kRight](i) = gc.q(i);
    for (int i = 0; i < kArmJoints; ++i) m_q[kLeft](i) = gc.q(kWaistJoints + i);
    if (m_hand[kRight].active) holdRightHand();
  }
  m_hand[hand].close = gc.handClosure;
  if (s != Status::kOk || gc.phase == control::GraspPhase::kFailed) {
    const Status why = s != Status::kOk ? s : m_grasp[hand].status();
    m_listener->onArmsEvent(EventType::kGraspEnd, why, 0.0, 0.0, 0.0, hand);
    return why;
  }
  *done = gc.phase == control::GraspPhase::kDone;
  return Status::kOk;
}

ArmsProgress Arms::tickGrasp(const ArmsSensors& sensors, Status* status) {
  *status = Status::kOk;
  bool allDone = true;
  for (int h = 0; h < 2; ++h) {
    if (!m_hand[h].active) continue;
    bool done = false;
    *status = tickHand(h, sensors, &done);
    if (*status != Status::kOk) return ArmsProgress::kFailed;
    if (!done) allDone = false;
  }
  if (!allDone) return ArmsProgress::kRunning;
  if (m_hand[kLeft].pending) {
    *status = startHand(kLeft);
    return *status == Status::kOk ? ArmsProgress::kRunning : ArmsProgress::kFailed;
  }
  m_listener->onArmsEvent(EventType::kGraspEnd, Status::kOk, 0.0, 0.0, 0.0, 0);
  m_ikWarned = false;
  return ArmsProgress::kDone;
}

// --- carry -----------------------------------------------------------------

Status Arms::startCarry() {
  control::JointVector qLeftChain = control::JointVector::Zero();
  for (int i = 0; i < kWaistJoints; ++i) qLeftChain(i) = m_q[kRight](i);
  for (int i = 0; i < kArmJoints; ++i) qLeftChain(kWaistJoints + i) = m_q[kLeft](i);
  (void)m_pelvisToRight.forward(m_q[kRight], m_hand[kRight].T_pelvis_hand);
  (void)m_pelvisToLeft.forward(qLeftChain, m_hand[kLeft].T_pelvis_hand);
  for (control::Compliance& c : m_compliance) c.reset();
  m_gripLostTicks = 0;
  if (m_fixedHands.init(m_pelvisToRight, m_pelvisToWaist, m_waistToLeft, m_q[kRight], m_q[kLeft],
                        m_settings.fixedHands) != Status::kOk) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

// Holding hands follow the nominal pelvis, free ones the actual pelvis.
void Arms::fixedHandTargets(const control::Pose3& nominal, const control::Pose3& actual,
                            control::FixedHandsTargets* targets) const {
  const bool held[2] = {m_hand[kRight].active, m_hand[kLeft].active};
  targets->T_world_right = (held[kRight] ? nominal : actual) * m_hand[kRight].T_pelvis_hand;
  targets->T_world_left = (held[kLeft] ? nominal : actual) * m_hand[kLeft].T_pelvis_hand;
  targets->rightOffset_world_m = held[kRight] ? m_compliance[kRight].offset() : Eigen::Vector3d::Zero();
  targets->leftOffset_world_m = held[kLeft] ? m_compliance[kLeft].offset() : Eigen::Vector3d::Zero();
}

ArmsProgress Arms::tickCarry(const control::Pose3& nominal, const control::Pose3& actual, const ArmsSensors& sensors) {
  // The grip must last: a hand that lost its object stops the carry.
  bool gripOk = true;
  const double minGrip = m_settings.gripLossFraction * m_settings.grasp.fingerForceThreshold_N;
  for (int h = 0; h < 2; ++h) {
    if (m_hand[h].active && sensors.gripForce[h] < minGrip) gripOk = false;
  }
  m_gripLostTicks = gripOk ? 0 : m_gripLostTicks + 1;
  if (m_gripLostTicks > m_settings.gripLossTicks) {
    m_listener->onArmsEvent(EventType::kGripLost, Status::kNotSeen, 0.0, 0.0, 0.0, 0);
    return ArmsProgress::kGripLost;
  }
  for (int h = 0; h < 2; ++h) {
    const Eigen::Vector3d f = vector3(sensors.wristForce_world[h]);
    if (m_hand[h].active && f.allFinite()) (void)m_compliance[h].update(f, m_settings.dt_s);
  }
  control::FixedHandsTargets targets;
  fixedHandTargets(nominal, actual, &targets);
  const Status s = m_fixedHands.tick(actual, targets, m_fixedWs, m_fixedOut);
  m_q[kRight] = m_fixedOut.qRight;
  m_q[kLeft] = m_fixedOut.qLeft;
  if (s != Status::kOk) warn(s, m_fixedOut.rightPositionError_m, m_fixedOut.leftPositionError_m);
  m_hand[kRight].target_world = m_hand[kRight].active ? Eigen::Vector3d(targets.T_world_right.p + targets.rightOffset_world_m)
                                                      : Eigen::Vector3d::Zero();
  m_hand[kLeft].target_world = m_hand[kLeft].active ? Eigen::Vector3d(targets.T_world_left.p + targets.leftOffset_world_m)
                                                    : Eigen::Vector3d::Zero();
  return ArmsProgress::kRunning;
}

// --- release ---------------------------------------------------------------

void Arms::startRelease() {
  m_releaseFrom[kRight] = m_q[kRight];
  m_releaseFrom[kLeft] = m_q[kLeft];
  m_handsOpen = false;
}

ArmsProgress Arms::tickRelease(double t) {
  const double T = m_settings.releaseTime_s;
  const double open = clampUnit(t / (0.5 * T));
  const double back = clampUnit((t - 0.5 * T) / (0.5 * T));
  for (int h = 0; h < 2; ++h) {
    Hand& hand = m_hand[h];
    if (hand.active) hand.close = hand.close < 1.0 - open ? hand.close : 1.0 - open;
    m_q[h] = m_releaseFrom[h] + back * (m_ready[h] - m_releaseFrom[h]);
    hand.target_world.setZero();
  }
  m_handsOpen = open >= 1.0;
  if (t < T) return ArmsProgress::kRunning;
  for (Hand& hand : m_hand) {
    hand.active = false;
    hand.close = 0.0;
  }
  return ArmsProgress::kDone;
}

}  // namespace namo::exec
