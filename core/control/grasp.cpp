#include "core/control/grasp.hpp"

#include <cmath>

namespace namo::control {

using common::Status;

const char* toString(GraspPhase phase) {
  switch (phase) {
    case GraspPhase::kIdle: return "idle";
    case GraspPhase::kMoveToPreshape: return "move_to_preshape";
    case GraspPhase::kApproachDown: return "approach_down";
    case GraspPhase::kApproachForward: return "approach_forward";
    case GraspPhase::kClosing: return "closing";
    case GraspPhase::kDone: return "done";
    case GraspPhase::kFailed: return "failed";
  }
  return "unknown";
}

namespace {
bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

Status GraspSequence::start(const Chain& arm, const JointVector& q_current,
                            const Eigen::Vector3d& p_base_contact, const Eigen::Vector3d& approachDir_base,
                            const Eigen::Matrix3d& R_base_hand, const GraspSettings& settings) {
  m_arm = &arm;
  m_settings = settings;
  m_closure = 0.0;
  m_status = Status::kOk;
  m_failedPhase = GraspPhase::kIdle;
  m_phase = GraspPhase::kIdle;
  const Eigen::Vector3d dir(approachDir_base.x(), approachDir_base.y(), 0.0);
  const GraspSettings& s = settings;
  const bool settingsOk = std::isfinite(s.preshapeHeight_m) && std::isfinite(s.preshapeBack_m) &&
                          positiveFinite(s.preshapeDuration_s) && positiveFinite(s.approachSpeed_m_per_s) &&
                          positiveFinite(s.approachMaxTravel_m) && positiveFinite(s.approachTimeout_s) &&
                          positiveFinite(s.wristForceThreshold_N) && positiveFinite(s.closeRate_per_s) &&
                          positiveFinite(s.closeTimeout_s) && positiveFinite(s.fingerForceThreshold_N);
  if (!settingsOk || !p_base_contact.allFinite() || !dir.allFinite() || !(dir.norm() > 1e-9) ||
      !R_base_hand.allFinite() || !q_current.head(static_cast<Eigen::Index>(arm.dof())).allFinite()) {
    fail(Status::kInvalidArgument);
    return m_status;
  }
  m_q = q_current;
  arm.clampToLimits(m_q);
  m_contact = p_base_contact;
  m_forward = dir / dir.norm();
  m_R = R_base_hand;
  m_preshape = m_contact + Eigen::Vector3d(0.0, 0.0, s.preshapeHeight_m) - s.preshapeBack_m * m_forward;

  IkTarget target;
  target.T_base_tip.R = m_R;
  target.T_base_tip.p = m_preshape;
  target.mode = IkMode::kPose;
  // The preshape must be reachable before the hand sets off.
  IkResult r;
  const Status st = solveIk(IkInput{arm, target, m_q}, s.ik, m_ikWorkspace, r);
  if (st != Status::kOk) {
    fail(st);
    return m_status;
  }
  Pose3 T;
  arm.forwardUnchecked(m_q, T);
  m_hand = T.p;
  m_startR = T.R;
  enter(GraspPhase::kMoveToPreshape);
  return Status::kOk;
}

void GraspSequence::fail(Status status) {
  m_failedPhase = m_phase;
  m_phase = GraspPhase::kFailed;
  m_status = status;
}

void GraspSequence::enter(GraspPhase phase) {
  m_phase = phase;
  m_phaseTime_s = 0.0;
  m_phaseStart = m_hand;
}

void GraspSequence::rebase(const Pose3& T) {
  m_contact = T.apply(m_contact);
  m_preshape = T.apply(m_preshape);
  m_hand = T.apply(m_hand);
  m_phaseStart = T.apply(m_phaseStart);
  m_forward = T.R * m_forward;
  m_R = T.R * m_R;
  m_startR = T.R * m_startR;
}

namespace {

// Minimum-jerk progress 0..1 of a rest-to-rest motion at fraction u of its time.
double minimumJerk(double u) {
  const double v = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
  return v * v * v * (10.0 - 15.0 * v + 6.0 * v * v);
}

}  // namespace

Status GraspSequence::track(const Eigen::Vector3d& p_target) { return track(p_target, m_R, false); }

// tolerant: a solve that misses still moves the arm to its best (in-limit)
// answer (on the way to the preshape, whose own solve succeeded at start).
Status GraspSequence::track(const Eigen::Vector3d& p_target, const Eigen::Matrix3d& R_target, bool tolerant) {
  IkTarget target;
  target.T_base_tip.R = R_target;
  target.T_base_tip.p = p_target;
  target.mode = IkMode::kPose;
  IkResult r;
  const Status st = solveIk(IkInput{*m_arm, target, m_q}, m_settings.trackingIk, m_ikWorkspace, r);
  if (st != Status::kOk && !(tolerant && st == Status::kNotConverged)) return st;
  m_q = r.q;
  m_hand = p_target;
  return Status::kOk;
}

void GraspSequence::fillCommand(GraspCommand& command) const {
  command.q = m_q;
  command.handClosure = m_closure;
  command.p_base_hand = m_hand;
  command.phase = m_phase;
}

Status GraspSequence::tick(const GraspInput& input, GraspCommand& command) {
  if (m_phase == GraspPhase::kFailed || m_phase == GraspPhase::kDone || m_phase == GraspPhase::kIdle) {
    fillCommand(command);
    return m_status;
  }
  if (!positiveFinite(input.dt_s) || !std::isfinite(input.wristForce_N) || !std::isfinite(input.fingerForce_N)) {
    fillCommand(command);
    return Status::kInvalidArgument;  // a bad sample does not end the sequence
  }
  const GraspSettings& s = m_settings;
  m_phaseTime_s += input.dt_s;
  switch (m_phase) {
    case GraspPhase::kMoveToPreshape: {
      const double k = minimumJerk(m_phaseTime_s / s.preshapeDuration_s);
      const Eigen::Vector3d turn = rotationVector(m_startR.transpose() * m_R);
      const double angle = turn.norm();
      const Eigen::Matrix3d R =
          angle > 1e-12 ? Eigen::Matrix3d(m_startR * rotationAboutAxis(turn / angle, k * angle)) : m_R;
      const Status st = track(m_phaseStart + k * (m_preshape - m_phaseStart), R, true);
      if (st != Status::kOk) {
        fail(st);
        break;
      }
      if (m_phaseTime_s >= s.preshapeDuration_s) {
        m_hand = m_preshape;
        enter(GraspPhase::kApproachDown);
      }
      break;
    }
    case GraspPhase::kApproachDown:
    case GraspPhase::kApproachForward: {
      if (input.wristForce_N > s.wristForceThreshold_N) {
        // Contact: stop here (no further motion this tick).
        enter(m_phase == GraspPhase::kApproachDown ? GraspPhase::kApproachForward : GraspPhase::kClosing);
        break;
      }
      if (m_phaseTime_s > s.approachTimeout_s) {
        fail(Status::kTimeout);
        break;
      }
      const Eigen::Vector3d dir =
          m_phase == GraspPhase::kApproachDown ? Eigen::Vector3d(0.0, 0.0, -1.0) : m_forward;
      const double travel = std::fmin(s.approachSpeed_m_per_s * m_phaseTime_s, s.approachMaxTravel_m);
      const Status st = track(m_phaseStart + travel * dir);
      if (st != Status::kOk) fail(st);
      break;
    }
    case GraspPhase::kClosing: {
      if (input.fingerForce_N > s.fingerForceThreshold_N) {
        enter(GraspPhase::kDone);
        break;
      }
      if (m_phaseTime_s > s.closeTimeout_s) {
        fail(Status::kTimeout);
        break;
      }
      m_closure = std::fmin(1.0, m_closure + s.closeRate_per_s * input.dt_s);
      break;
    }
    default:
      break;
  }
  fillCommand(command);
  return m_status;
}

}  // namespace namo::control
