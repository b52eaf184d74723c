#include "core/exec/arms.hpp"

#include <cmath>
#include <cstring>

#include "core/common/dmath.hpp"

namespace namo::exec {

using common::Side;
using common::Status;
using geometry::Pose2;
using geometry::Vec2;

namespace {

constexpr Side kBoth[2] = {Side::kLeft, Side::kRight};

double clampUnit(double v) { return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v); }

// Sets the named joints of q (ArmsSettings::ready's form); a name the model
// lacks is refused, the joints before it already set.
Status setJoints(const control::RobotModel& model, const JointValue (&joints)[6], control::ModelJointVector& q) {
  for (const JointValue& j : joints) {
    const common::Result<std::size_t> i = model.findJoint(j.joint);
    if (!i.ok()) return i.status();
    q(static_cast<int>(i.value())) = j.value_rad;
  }
  return Status::kOk;
}

bool validSettings(const ArmsSettings& s) {
  return s.releaseTime_s > 0.0 && s.dt_s > 0.0 && s.graspPelvisTime_s >= 0.0 && s.carryReach_m >= 0.0 &&
         s.holdFreeHandFrom_m >= 0.0 &&
         s.carryReachTime_s > 0.0 && s.releaseRetract_m >= 0.0 && s.gripLossTicks >= 0 &&
         s.gripLossFraction >= 0.0 && s.twoHandIkMinDamping_m2 >= 0.0 &&
         s.twoHandHoldClosure >= 0.0 && s.twoHandHoldClosure <= 1.0 && std::isfinite(s.twoHandPreshapeHeight_m) &&
         std::isfinite(s.twoHandApproachMaxTravel_m) && s.readyRate_radps > 0.0;
}

}  // namespace

// --- set-up ----------------------------------------------------------------

Status Arms::buildChains(const control::RobotModel& model) {
  const ArmsSettings& s = m_settings;
  for (Side side : kBoth) {
    const std::size_t i = common::index(side);
    NAMO_TRY(model.buildChain(s.pelvisLink, s.handLink[i], m_pelvisToHand[i]));
    const common::Result<std::size_t> link = model.findLink(s.handLink[i]);
    if (!link.ok()) return link.status();
    m_handLink[i] = link.value();
  }
  NAMO_TRY(model.buildChain(s.pelvisLink, s.torsoLink, m_pelvisToTorso));
  NAMO_TRY(model.buildChain(s.torsoLink, s.handLink[common::index(Side::kLeft)], m_torsoToLeft));
  // The waist leads both hands' chains from the pelvis.
  const std::size_t waist = m_pelvisToTorso.chain.dof();
  for (const control::ModelChain& c : m_pelvisToHand) {
    if (c.chain.dof() <= waist) return Status::kInvalidArgument;
    for (std::size_t k = 0; k < waist; ++k) {
      if (c.modelJoint[k] != m_pelvisToTorso.modelJoint[k]) return Status::kInvalidArgument;
    }
  }
  return Status::kOk;
}

// Each hand's thumb closes from 0 to its limit farther from 0.
Status Arms::buildFingers(const control::RobotModel& model) {
  for (Side side : kBoth) {
    const std::size_t i = common::index(side);
    const common::Result<std::size_t> thumb = model.findJoint(m_settings.thumbJoint[i]);
    if (!thumb.ok()) return thumb.status();
    m_thumb[i] = thumb.value();
    const double lo = model.lower(m_thumb[i]);
    const double hi = model.upper(m_thumb[i]);
    m_thumbClosed[i] = std::fabs(lo) > std::fabs(hi) ? lo : hi;
  }
  return Status::kOk;
}

Status Arms::configure(const control::RobotModel& model, const ArmsSettings& settings, ArmsListener* listener) {
  if (listener == nullptr || !validSettings(settings)) return Status::kInvalidArgument;
  m_settings = settings;
  m_listener = listener;
  m_model = &model;
  for (control::Compliance& c : m_compliance) NAMO_TRY(c.configure(settings.compliance));
  NAMO_TRY(buildChains(model));
  NAMO_TRY(buildFingers(model));
  m_ready.setZero();
  NAMO_TRY(setJoints(model, settings.ready, m_ready));
  control::ModelJointVector check = m_ready;  // the names checked here, set later
  if (settings.readyAfterOneHand[0].joint[0] != '\0') NAMO_TRY(setJoints(model, settings.readyAfterOneHand, check));
  if (settings.readyBeforeOneHand[0].joint[0] != '\0') NAMO_TRY(setJoints(model, settings.readyBeforeOneHand, check));
  m_readyKind = 0;
  m_nextHands = 0;
  m_afterTwoHand = false;
  m_q = m_ready;
  for (Hand& h : m_hand) h = Hand{};
  setFingers();
  m_gripLostTicks = 0;
  m_carried = false;
  m_releaseReach = 0.0;
  m_ikWarned = false;
  m_handsOpen = false;
  m_ikWarnings = 0;
  m_holdFree = false;
  return Status::kOk;
}

// The thumb at closure x its closed angle; the fingers that mimic it follow.
void Arms::setFingers() {
  const control::RobotModel& model = *m_model;
  for (Side side : kBoth) {
    const std::size_t h = common::index(side);
    const double thumb = m_hand[h].close * m_thumbClosed[h];
    const char* thumbName = model.jointName(m_thumb[h]);
    m_q(static_cast<int>(m_thumb[h])) = thumb;
    for (std::size_t j = 0; j < model.dof(); ++j) {
      const control::JointSpec& spec = model.joint(j);
      if (std::strcmp(spec.mimicJoint, thumbName) != 0) continue;
      m_q(static_cast<int>(j)) = spec.mimicMultiplier * thumb + spec.mimicOffset;
    }
  }
}

void Arms::warn(Status status, double a, double b) {
  ++m_ikWarnings;
  if (m_ikWarned) return;
  m_ikWarned = true;
  m_listener->onArmsEvent(EventType::kIkWarning, status, a, b, 0.0, 0);
}

// --- grasp -----------------------------------------------------------------

Status Arms::startGrasp(const control::Pose3& T_world_pelvis, const Eigen::Vector3d* contacts_world,
                        std::size_t count) {
  if (count < 1 || count > 2) return Status::kInvalidArgument;
  // Hand per contact: one contact the right hand; two by side.
  Side handOfContact[2] = {Side::kRight, Side::kLeft};
  if (count == 2) {
    const control::Pose3 T_pelvis_world = T_world_pelvis.inverse();
    if (T_pelvis_world.apply(contacts_world[0]).y() > T_pelvis_world.apply(contacts_world[1]).y()) {
      handOfContact[0] = Side::kLeft;
      handOfContact[1] = Side::kRight;
    }
  }
  for (Hand& h : m_hand) {
    h.active = false;
    h.pending = false;
  }
  for (std::size_t k = 0; k < count; ++k) {
    Hand& h = hand(handOfContact[k]);
    h.contact_world = contacts_world[k];
    h.pending = true;
  }
  m_graspPelvis = T_world_pelvis;
  m_carried = false;
  const Eigen::Vector3d reach = T_world_pelvis.inverse().apply(contacts_world[0]);
  const double from = m_settings.holdFreeHandFrom_m;
  m_holdFree = m_settings.holdFreeHand && count == 1 && reach.x() * reach.x() + reach.y() * reach.y() >= from * from;
  if (m_holdFree) {
    const control::ModelChain& left = m_pelvisToHand[common::index(Side::kLeft)];
    control::JointVector q = control::JointVector::Zero();
    control::Pose3 T;
    left.gather(m_q, q);
    m_holdFree = left.chain.forward(q, T) == Status::kOk;
    m_p_pelvis_freeHand = T.p;
  }
  // The right hand first (with the waist), then the left with the waist held.
  return startHand(hand(Side::kRight).pending ? Side::kRight : Side::kLeft);
}

control::GraspSettings Arms::graspSettingsFor(Side side) const {
  control::GraspSettings gs = m_settings.grasp;
  const Hand& other = hand(side == Side::kLeft ? Side::kRight : Side::kLeft);
  if (!(other.pending || other.active)) return gs;
  if (m_settings.twoHandPreshapeHeight_m >= 0.0) gs.preshapeHeight_m = m_settings.twoHandPreshapeHeight_m;
  if (m_settings.twoHandApproachMaxTravel_m >= 0.0) gs.approachMaxTravel_m = m_settings.twoHandApproachMaxTravel_m;
  return gs;
}

Status Arms::startHand(Side side) {
  Hand& h = hand(side);
  const control::ModelChain& arm = m_pelvisToHand[common::index(side)];
  h.pending = false;
  const control::ModelChain& right = m_pelvisToHand[common::index(Side::kRight)];
  control::JointVector q = control::JointVector::Zero();
  if (side == Side::kLeft && hand(Side::kRight).active) {
    right.gather(m_q, q);
    (void)right.chain.forward(q, m_T_pelvis_rightHold);
  }
  const control::Pose3 T_pelvis_world = m_graspPelvis.inverse();
  const Eigen::Vector3d& p_world = h.contact_world;
  const Eigen::Vector3d p_base = T_pelvis_world.apply(p_world);
  Eigen::Vector3d dirWorld(p_world.x() - m_graspPelvis.p.x(), p_world.y() - m_graspPelvis.p.y(), 0.0);
  if (dirWorld.norm() < 1e-6) dirWorld = Eigen::Vector3d(1.0, 0.0, 0.0);
  const Eigen::Vector3d dirBase = T_pelvis_world.R * dirWorld;
  arm.gather(m_q, q);
  const control::GraspSettings gs = graspSettingsFor(side);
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
  if (arm.chain.forward(q, T) == Status::kOk) R = T.R;
  if (control::solveIk({arm.chain, pre, q}, gs.ik, m_ikWs, m_ikResult) == Status::kOk &&
      arm.chain.forward(m_ikResult.q, T) == Status::kOk) {
    R = T.R;
  }
  const std::int32_t hand = static_cast<std::int32_t>(common::index(side));
  m_listener->onArmsEvent(EventType::kGraspBegin, Status::kOk, p_world.x(), p_world.y(), p_world.z(), hand);
  const Status s = m_grasp[common::index(side)].start(arm.chain, q, p_base, dirBase, R, gs);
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
  const control::ModelChain& right = m_pelvisToHand[common::index(Side::kRight)];
  control::IkTarget t;
  t.mode = control::IkMode::kPose;
  t.T_base_tip = m_T_pelvis_rightHold;
  control::IkSettings ik = m_settings.grasp.trackingIk;
  for (std::size_t k = 0; k < m_pelvisToTorso.chain.dof(); ++k) ik.heldMask |= 1u << k;
  control::JointVector q = control::JointVector::Zero();
  right.gather(m_q, q);
  if (control::solveIk({right.chain, t, q}, ik, m_ikWs, m_ikResult) != Status::kOk) ++m_ikWarnings;
  right.scatter(m_ikResult.q, m_q);
}

// The free left hand back at its pelvis-frame position on the waist the
// right hand's solve left (position only: the arm's redundancy keeps it
// near its seed).
void Arms::holdFreeHand() {
  control::JointVector qWaist = control::JointVector::Zero();
  m_pelvisToTorso.gather(m_q, qWaist);
  control::Pose3 T_pelvis_torso;
  if (m_pelvisToTorso.chain.forward(qWaist, T_pelvis_torso) != Status::kOk) return;
  control::IkTarget t;
  t.mode = control::IkMode::kPosition;
  t.T_base_tip.p = T_pelvis_torso.inverse().apply(m_p_pelvis_freeHand);
  control::JointVector q = control::JointVector::Zero();
  m_torsoToLeft.gather(m_q, q);
  if (control::solveIk({m_torsoToLeft.chain, t, q}, m_settings.grasp.trackingIk, m_ikWs, m_ikResult) != Status::kOk) {
    ++m_ikWarnings;
  }
  m_torsoToLeft.scatter(m_ikResult.q, m_q);
}

Status Arms::tickHand(Side side, const ArmsSensors& sensors, bool* done) {
  const std::size_t i = common::index(side);
  control::GraspInput in;
  in.dt_s = m_settings.dt_s;
  in.wristForce_N = sensors.wristForce_world[i].norm();
  in.fingerForce_N = sensors.gripForce_N[i];
  control::GraspCommand gc;
  const Status s = m_grasp[i].tick(in, gc);
  // Once closed, the right arm is held by holdRightHand while the left grasps.
  if (!(side == Side::kRight && gc.phase == control::GraspPhase::kDone && hand(Side::kLeft).active)) {
    m_pelvisToHand[i].scatter(gc.q, m_q);
  }
  if (side == Side::kLeft && hand(Side::kRight).active) holdRightHand();
  m_hand[i].close = gc.handClosure;
  if (s != Status::kOk || gc.phase == control::GraspPhase::kFailed) {
    const Status why = s != Status::kOk ? s : m_grasp[i].status();
    m_listener->onArmsEvent(EventType::kGraspEnd, why, 0.0, 0.0, 0.0, static_cast<std::int32_t>(i));
    return why;
  }
  *done = gc.phase == control::GraspPhase::kDone;
  return Status::kOk;
}

// The pelvis the grasp follows this tick: the posture's, or filtered towards it
// (graspPelvisTime_s; the position only: the standing pelvis turns only with the feet).
control::Pose3 Arms::followPelvis(const control::Pose3& T_world_pelvis) const {
  if (!(m_settings.graspPelvisTime_s > 0.0)) return T_world_pelvis;
  const double k = m_settings.dt_s / (m_settings.graspPelvisTime_s + m_settings.dt_s);
  control::Pose3 T = T_world_pelvis;
  T.p = m_graspPelvis.p + k * (T_world_pelvis.p - m_graspPelvis.p);
  return T;
}

ArmsProgress Arms::tickGrasp(const ArmsSensors& sensors, const control::Pose3& T_world_pelvisNow, Status* status) {
  *status = Status::kOk;
  const control::Pose3 T_world_pelvis = followPelvis(T_world_pelvisNow);
  const control::Pose3 T_new_old = T_world_pelvis.inverse() * m_graspPelvis;
  for (std::size_t h = 0; h < 2; ++h) {
    if (m_hand[h].active) m_grasp[h].rebase(T_new_old);
  }
  m_T_pelvis_rightHold = T_new_old * m_T_pelvis_rightHold;
  m_graspPelvis = T_world_pelvis;
  bool allDone = true;
  // The right hand first: its solve moves the waist the left one keeps.
  for (Side side : {Side::kRight, Side::kLeft}) {
    if (!hand(side).active) continue;
    bool done = false;
    *status = tickHand(side, sensors, &done);
    if (*status != Status::kOk) {
      setFingers();
      return ArmsProgress::kFailed;
    }
    if (!done) allDone = false;
  }
  if (m_holdFree && !hand(Side::kLeft).active) holdFreeHand();
  setFingers();
  if (!allDone) return ArmsProgress::kRunning;
  if (hand(Side::kLeft).pending) {
    *status = startHand(Side::kLeft);
    return *status == Status::kOk ? ArmsProgress::kRunning : ArmsProgress::kFailed;
  }
  m_listener->onArmsEvent(EventType::kGraspEnd, Status::kOk, 0.0, 0.0, 0.0, 0);
  m_ikWarned = false;
  return ArmsProgress::kDone;
}

// --- carry -----------------------------------------------------------------

// The hands' poses in the pelvis frame from the arm angles, and the
// fixed-hand controller started from those angles.
Status Arms::holdPoses() {
  control::JointVector q[2];
  for (Side side : kBoth) {
    const std::size_t i = common::index(side);
    m_pelvisToHand[i].gather(m_q, q[i]);
    (void)m_pelvisToHand[i].chain.forward(q[i], m_hand[i].T_pelvis_hand);
  }
  control::JointVector qLeftArm = control::JointVector::Zero();
  m_torsoToLeft.gather(m_q, qLeftArm);
  control::FixedHandsSettings fixedHands = m_settings.fixedHands;
  if (hand(Side::kLeft).active && hand(Side::kRight).active && m_settings.twoHandIkMinDamping_m2 > 0.0) {
    fixedHands.ik.minDamping = m_settings.twoHandIkMinDamping_m2;
  }
  return m_fixedHands.init(m_pelvisToHand[common::index(Side::kRight)].chain, m_pelvisToTorso.chain,
                           m_torsoToLeft.chain, q[common::index(Side::kRight)], qLeftArm, fixedHands);
}

Status Arms::startCarry() {
  for (control::Compliance& c : m_compliance) c.reset();
  m_gripLostTicks = 0;
  m_carryTicks = 0;
  m_carried = true;
  if (hand(Side::kLeft).active && hand(Side::kRight).active && m_settings.twoHandHoldClosure > 0.0) {
    for (Hand& h : m_hand) h.close = std::fmax(h.close, m_settings.twoHandHoldClosure);
    setFingers();
  }
  return holdPoses() == Status::kOk ? Status::kOk : Status::kInvalidArgument;
}

// Holding hands follow the nominal pelvis, free ones the actual pelvis.
void Arms::fixedHandTargets(const control::Pose3& nominal, const control::Pose3& actual,
                            control::FixedHandsTargets* targets) const {
  const Hand& l = m_hand[common::index(Side::kLeft)];
  const Hand& r = m_hand[common::index(Side::kRight)];
  targets->T_world_right = (r.active ? nominal : actual) * r.T_pelvis_hand;
  targets->T_world_left = (l.active ? nominal : actual) * l.T_pelvis_hand;
  targets->rightOffset_world_m = r.active ? m_compliance[common::index(Side::kRight)].offset() : Eigen::Vector3d::Zero();
  targets->leftOffset_world_m = l.active ? m_compliance[common::index(Side::kLeft)].offset() : Eigen::Vector3d::Zero();
}

ArmsProgress Arms::tickCarry(const control::Pose3& nominal, const control::Pose3& actual, const ArmsSensors& sensors) {
  // The grip must last: a hand that lost its object stops the carry.
  bool gripOk = true;
  const double minGrip = m_settings.gripLossFraction * m_settings.grasp.fingerForceThreshold_N;
  for (std::size_t h = 0; h < 2; ++h) {
    if (m_hand[h].active && sensors.gripForce_N[h] < minGrip) gripOk = false;
  }
  m_gripLostTicks = gripOk ? 0 : m_gripLostTicks + 1;
  if (m_gripLostTicks > m_settings.gripLossTicks) {
    m_listener->onArmsEvent(EventType::kGripLost, Status::kNotSeen, 0.0, 0.0, 0.0, 0);
    return ArmsProgress::kGripLost;
  }
  for (std::size_t h = 0; h < 2; ++h) {
    if (m_hand[h].active && sensors.wristForce_world[h].allFinite()) {
      (void)m_compliance[h].update(sensors.wristForce_world[h], m_settings.dt_s);
    }
  }
  control::FixedHandsTargets targets;
  fixedHandTargets(nominal, actual, &targets);
  if (m_settings.carryReach_m > 0.0) {
    ++m_carryTicks;
    const Eigen::Vector3d reach = nominal.R.col(0) * reachNow();
    if (hand(Side::kRight).active) targets.rightOffset_world_m += reach;
    if (hand(Side::kLeft).active) targets.leftOffset_world_m += reach;
  }
  const Status s = m_fixedHands.tick(actual, targets, m_fixedWs, m_fixedOut);
  m_pelvisToHand[common::index(Side::kRight)].scatter(m_fixedOut.qRight, m_q);
  m_torsoToLeft.scatter(m_fixedOut.qLeft, m_q);
  if (s != Status::kOk) warn(s, m_fixedOut.rightPositionError_m, m_fixedOut.leftPositionError_m);
  Hand& l = hand(Side::kLeft);
  Hand& r = hand(Side::kRight);
  r.target_world = r.active ? Eigen::Vector3d(targets.T_world_right.p + targets.rightOffset_world_m)
                            : Eigen::Vector3d::Zero();
  l.target_world = l.active ? Eigen::Vector3d(targets.T_world_left.p + targets.leftOffset_world_m)
                            : Eigen::Vector3d::Zero();
  return ArmsProgress::kRunning;
}

// --- release ---------------------------------------------------------------

// How far the holding hands reach forward now (carryReach_m over its ramp).
double Arms::reachNow() const {
  if (!m_carried || !(m_settings.carryReach_m > 0.0)) return 0.0;
  return m_settings.carryReach_m * clampUnit(m_carryTicks * m_settings.dt_s / m_settings.carryReachTime_s);
}

void Arms::setNextGrasp(std::size_t hands) {
  m_nextHands = static_cast<std::uint8_t>(hands > 2 ? 2 : hands);
  chooseReady();
}

// readyByNextGrasp's choice (the joints found at configure).
void Arms::chooseReady() {
  const bool tucked = m_nextHands != 2 && !m_afterTwoHand && m_settings.readyAfterOneHand[0].joint[0] != '\0';
  const bool before = tucked && m_nextHands == 1 && m_settings.readyBeforeOneHand[0].joint[0] != '\0';
  const std::uint8_t kind = before ? 2 : (tucked ? 1 : 0);
  if (!m_settings.readyByNextGrasp || kind == m_readyKind) return;
  m_readyKind = kind;
  m_ready.setZero();
  (void)setJoints(*m_model, m_settings.ready, m_ready);
  if (kind != 0) (void)setJoints(*m_model, before ? m_settings.readyBeforeOneHand : m_settings.readyAfterOneHand, m_ready);
}

void Arms::tickIdle() {
  if (!m_settings.readyByNextGrasp || m_hand[0].active || m_hand[1].active) return;
  const double step = m_settings.readyRate_radps * m_settings.dt_s;
  for (int j = 0; j < m_q.size(); ++j) {
    const double d = m_ready(j) - m_q(j);
    m_q(j) = d > step ? m_q(j) + step : (d < -step ? m_q(j) - step : m_ready(j));
  }
  setFingers();
}

void Arms::startRelease() {
  m_releaseFrom = m_q;
  const bool oneHand = m_hand[0].active != m_hand[1].active;
  if (m_settings.readyByNextGrasp) {
    m_afterTwoHand = m_hand[0].active && m_hand[1].active;
    chooseReady();
  } else if (oneHand && m_settings.readyAfterOneHand[0].joint[0] != '\0') {
    (void)setJoints(*m_model, m_settings.readyAfterOneHand, m_ready);  // found at configure
  }
  m_handsOpen = false;
  m_releaseReach = 0.0;
  if (!(m_settings.releaseRetract_m > 0.0)) return;
  m_releaseReach = reachNow();
  // The poses to draw back from: where the hands are now.
  if (holdPoses() != Status::kOk) warn(Status::kInvalidArgument, 0.0, 0.0);
}

ReleaseTimeline Arms::releaseTimeline() const {
  ReleaseTimeline r;
  r.T_s = m_settings.releaseTime_s;
  r.drawn = m_settings.releaseRetract_m > 0.0;
  r.reachBackEnd_s = r.drawn && m_releaseReach > 0.0 ? 0.5 * r.T_s : 0.0;
  r.openEnd_s = r.reachBackEnd_s + 0.5 * r.T_s;
  r.drawBackEnd_s = r.drawn ? r.reachBackEnd_s + r.T_s : 0.5 * r.T_s;
  r.end_s = r.drawn ? r.reachBackEnd_s + 1.5 * r.T_s : r.T_s;
  return r;
}

double Arms::releaseDuration_s() const { return releaseTimeline().end_s; }

// The hands that hold (or grasped) back_m behind their release poses along
// the pelvis x, the others kept, solved in the pelvis frame (the robot
// stands while it releases); the arms go to ready from there.
void Arms::drawHandsBack(double back_m) {
  control::FixedHandsTargets targets;
  control::Pose3* T[2] = {&targets.T_world_left, &targets.T_world_right};
  for (Side side : kBoth) {
    const std::size_t i = common::index(side);
    *T[i] = m_hand[i].T_pelvis_hand;
    if (m_hand[i].active) T[i]->p.x() -= back_m;
  }
  const Status s = m_fixedHands.tick(control::Pose3{}, targets, m_fixedWs, m_fixedOut);
  m_pelvisToHand[common::index(Side::kRight)].scatter(m_fixedOut.qRight, m_q);
  m_torsoToLeft.scatter(m_fixedOut.qLeft, m_q);
  if (s != Status::kOk) warn(s, m_fixedOut.rightPositionError_m, m_fixedOut.leftPositionError_m);
  m_releaseFrom = m_q;
}

ArmsProgress Arms::tickRelease(double t) {
  // With the draw back: take back the reach (closed), open, draw back, ready.
  const ReleaseTimeline r = releaseTimeline();
  const double T = r.T_s;
  const double u = r.reachBackEnd_s;
  const double open = clampUnit((t - u) / (0.5 * T));
  const double back = clampUnit((t - r.drawBackEnd_s) / (0.5 * T));
  if (r.drawn && t < u) drawHandsBack(m_releaseReach * t / u);
  if (r.drawn && t >= r.openEnd_s && t < r.drawBackEnd_s) {
    drawHandsBack(m_releaseReach + m_settings.releaseRetract_m * clampUnit((t - u - 0.5 * T) / (0.5 * T)));
  }
  for (Hand& h : m_hand) {
    if (h.active) h.close = h.close < 1.0 - open ? h.close : 1.0 - open;
    h.target_world.setZero();
  }
  if (t >= r.drawBackEnd_s) m_q = m_releaseFrom + back * (m_ready - m_releaseFrom);
  m_handsOpen = open >= 1.0;
  if (t >= r.end_s) {
    for (Hand& h : m_hand) {
      h.active = false;
      h.close = 0.0;
    }
  }
  setFingers();
  return t < r.end_s ? ArmsProgress::kRunning : ArmsProgress::kDone;
}

}  // namespace namo::exec
