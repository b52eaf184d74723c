#include "core/control/leg_ik.hpp"

#include <cmath>
#include <cstring>

#include "core/common/dmath.hpp"

namespace namo::control {

using common::Side;
using common::Status;

namespace {

// The axes the closed form is written for, in chain order.
constexpr double kLegAxes[kLegDof][3] = {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}};
// Offsets between axes that should meet, beyond which the closed form is
// not a close enough start for the corrected passes [m].
constexpr double kMaxAxisOffset_m = 1e-6;

Eigen::Vector3d xyz(const JointSpec& j) { return {j.xyz_m[0], j.xyz_m[1], j.xyz_m[2]}; }

// The joint names, links and axes are the ones the closed form assumes.
Status checkLegJoints(const RobotModel& model, const char* pelvisLink, const LegJointNames& names, Side side,
                      std::size_t (&index)[kLegDof]) {
  for (std::size_t k = 0; k < kLegDof; ++k) {
    const common::Result<std::size_t> i = model.findJoint(names.joints[k]);
    if (!i.ok()) return Status::kNotFound;
    index[k] = i.value();
  }
  const char* ankle = model.linkName(model.sole(side).ankleLink);
  for (std::size_t k = 0; k < kLegDof; ++k) {
    const JointSpec& j = model.joint(index[k]);
    const char* parent = k == 0 ? pelvisLink : model.joint(index[k - 1]).childLink;
    if (std::strcmp(j.parentLink, parent) != 0 || j.type != JointType::kRevolute) return Status::kInvalidArgument;
    if (j.rpy_rad[0] != 0.0 || j.rpy_rad[1] != 0.0 || j.rpy_rad[2] != 0.0) return Status::kInvalidArgument;
    for (int c = 0; c < 3; ++c) {
      if (j.axis[c] != kLegAxes[k][c]) return Status::kInvalidArgument;
    }
  }
  if (std::strcmp(model.joint(index[kLegDof - 1]).childLink, ankle) != 0) return Status::kInvalidArgument;
  const bool meet = xyz(model.joint(index[1])).norm() <= kMaxAxisOffset_m &&
                    xyz(model.joint(index[2])).norm() <= kMaxAxisOffset_m &&
                    xyz(model.joint(index[5])).norm() <= kMaxAxisOffset_m;
  return meet ? Status::kOk : Status::kInvalidArgument;
}

Eigen::Matrix3d rotY(double a) { return rotationAboutAxis(Eigen::Vector3d::UnitY(), a); }
Eigen::Matrix3d rotX(double a) { return rotationAboutAxis(Eigen::Vector3d::UnitX(), a); }

// acos(x) for x in [-1, 1], with the cancellation in 1 - x^2 avoided.
double arcCos(double x) { return common::datan2(std::sqrt((1.0 - x) * (1.0 + x)), x); }

// Clamps x to [-1, 1]; sets `clamped` when it was outside.
double clampUnit(double x, bool& clamped) {
  if (x > 1.0 || x < -1.0) {
    clamped = true;
    return x > 1.0 ? 1.0 : -1.0;
  }
  return x;
}

// Up to four solutions for T_pelvis_ankle; `clamped` tells that the target
// is out of reach and the solutions are the nearest the closed form gives.
int closedForm(const LegModel::Leg& leg, const Pose3& T_pelvis_ankle, LegIkCandidate (&out)[4], bool& clamped) {
  const Eigen::Matrix3d& Ra = T_pelvis_ankle.R;
  const Eigen::Vector3d D = T_pelvis_ankle.p - leg.p_pelvis_hip;
  clamped = false;
  // Knee from the hip-ankle distance.
  const double cosKnee = clampUnit((D.squaredNorm() - leg.kneeBase_m2) / (2.0 * leg.kneeAmplitude_m2), clamped);
  const double alpha = arcCos(cosKnee);
  // The hip seen from the ankle, in the ankle frame.
  const Eigen::Vector3d r = Ra.transpose() * (-D);
  const double rho = std::sqrt(r.x() * r.x() + r.z() * r.z());
  const double psi = common::datan2(r.z(), r.x());
  int n = 0;
  for (double kneeSign : {1.0, -1.0}) {
    const double q4 = common::wrapAngle(leg.kneePhase_rad + kneeSign * alpha);
    // The hip seen from the ankle before the ankle's roll and pitch.
    const Eigen::Vector3d c = -(rotY(-q4) * leg.thigh_m + leg.shank_m);
    const double beta = arcCos(clampUnit(rho > 0.0 ? c.x() / rho : 2.0, clamped));
    for (double ankleSign : {1.0, -1.0}) {
      // Ry(q6) r has c's x: ankle pitch; then the roll turns c's yz onto it.
      const double q6 = common::wrapAngle(psi + ankleSign * beta);
      const Eigen::Vector3d w = rotY(q6) * r;
      const double q5 = -common::datan2(c.y() * w.z() - c.z() * w.y(), c.y() * w.y() + c.z() * w.z());
      // Hip rotation Ry(q1) Rx(q2) Rz(q3).
      const Eigen::Matrix3d Rh = Ra * rotY(-q6) * rotX(-q5) * rotY(-q4);
      const double q2 = common::datan2(-Rh(1, 2), std::sqrt(Rh(1, 0) * Rh(1, 0) + Rh(1, 1) * Rh(1, 1)));
      const double q3 = common::datan2(Rh(1, 0), Rh(1, 1));
      const double q1 = common::datan2(Rh(0, 2), Rh(2, 2));
      out[n++] = LegIkCandidate{{q1, q2, q3, q4, q5, q6}};
    }
  }
  return n;
}

// The ankle pose the closed form's geometry gives for q (axes meeting exactly).
Pose3 closedFormAnkle(const LegModel::Leg& leg, const JointVector& q) {
  const Eigen::Matrix3d Rh = rotY(q(0)) * rotX(q(1)) * rotationAboutAxis(Eigen::Vector3d::UnitZ(), q(2));
  const Eigen::Matrix3d Rk = Rh * rotY(q(3));
  return {Rk * rotX(q(4)) * rotY(q(5)), leg.p_pelvis_hip + Rh * leg.thigh_m + Rk * leg.shank_m};
}

// Sum of the amounts by which q leaves the limits beyond the tolerance.
double limitExcess(const Chain& chain, const LegIkCandidate& c, double tolerance) {
  double excess = 0.0;
  for (std::size_t k = 0; k < kLegDof; ++k) {
    const double below = chain.lower(k) - c.q[k], above = c.q[k] - chain.upper(k);
    if (below > tolerance) excess += below;
    if (above > tolerance) excess += above;
  }
  return excess;
}

// The in-limit candidate nearest to the seed, else the one least beyond
// the limits (ties: the earlier). `within` tells which.
int pickCandidate(const Chain& chain, const LegIkCandidate* c, int n, const double* seed, double tolerance,
                  bool& within) {
  int best = 0;
  double bestExcess = INFINITY, bestDistance = INFINITY;
  for (int i = 0; i < n; ++i) {
    const double excess = limitExcess(chain, c[i], tolerance);
    double distance = 0.0;
    for (std::size_t k = 0; k < kLegDof; ++k) distance += (c[i].q[k] - seed[k]) * (c[i].q[k] - seed[k]);
    if (excess < bestExcess || (excess == bestExcess && distance < bestDistance)) {
      best = i;
      bestExcess = excess;
      bestDistance = distance;
    }
  }
  within = bestExcess == 0.0;
  return best;
}

bool validSettings(const LegIkSettings& s) {
  bool ok = std::isfinite(s.positionTolerance_m) && s.positionTolerance_m > 0.0 &&
            std::isfinite(s.orientationTolerance_rad) && s.orientationTolerance_rad > 0.0 &&
            std::isfinite(s.limitTolerance_rad) && s.limitTolerance_rad >= 0.0 && s.maxRefinements >= 0 &&
            std::isfinite(s.refineBelow) && s.refineBelow >= 0.0;
  for (double v : s.nominal_rad) ok = ok && std::isfinite(v);
  return ok;
}

// FK errors of the sole at T_pelvis_sole for the target, into the result;
// true within tolerance.
bool measure(const Pose3& T, const LegIkInput& in, const LegIkSettings& s, LegIkResult& result) {
  result.positionError_m = (in.T_pelvis_sole.p - T.p).norm();
  result.orientationError_rad = rotationVector(in.T_pelvis_sole.R * T.R.transpose()).norm();
  return result.positionError_m <= s.positionTolerance_m && result.orientationError_rad <= s.orientationTolerance_rad;
}

}  // namespace

Status LegModel::buildLeg(const RobotModel& model, const char* pelvisLink, const LegJointNames& names, Side side,
                          Leg& leg) {
  std::size_t index[kLegDof];
  NAMO_TRY(checkLegJoints(model, pelvisLink, names, side, index));
  NAMO_TRY(model.buildChain(pelvisLink, model.linkName(model.sole(side).ankleLink), leg.chain));
  leg.T_ankle_sole = model.sole(side).T_ankle_sole;
  leg.T_sole_ankle = leg.T_ankle_sole.inverse();
  leg.p_pelvis_hip = xyz(model.joint(index[0])) + xyz(model.joint(index[1])) + xyz(model.joint(index[2]));
  leg.thigh_m = xyz(model.joint(index[3]));
  leg.shank_m = xyz(model.joint(index[4]));
  const Eigen::Vector3d& a = leg.thigh_m;
  const Eigen::Vector3d& b = leg.shank_m;
  // a . Ry(q) b = P cos q + Q sin q + a_y b_y = A cos(q - phase) + a_y b_y.
  const double P = a.x() * b.x() + a.z() * b.z();
  const double Q = a.x() * b.z() - a.z() * b.x();
  leg.kneeBase_m2 = a.squaredNorm() + b.squaredNorm() + 2.0 * a.y() * b.y();
  leg.kneeAmplitude_m2 = std::sqrt(P * P + Q * Q);
  leg.kneePhase_rad = common::datan2(Q, P);
  return leg.kneeAmplitude_m2 > 1e-9 ? Status::kOk : Status::kInvalidArgument;
}

Status LegModel::build(const RobotModel& model, const char* pelvisLink,
                       const LegJointNames (&names)[common::kSideCount], LegModel& out) {
  if (pelvisLink == nullptr) return Status::kInvalidArgument;
  // The pelvis frame must be the model's root frame (leg IK and the
  // whole-body COM then share it).
  ModelChain toPelvis;
  NAMO_TRY(model.buildChain(model.linkName(model.rootLink()), pelvisLink, toPelvis));
  Pose3 T_root_pelvis;
  NAMO_TRY(toPelvis.chain.forward(JointVector::Zero(), T_root_pelvis));
  if (toPelvis.chain.dof() != 0 || T_root_pelvis.p != Eigen::Vector3d::Zero() ||
      T_root_pelvis.R != Eigen::Matrix3d::Identity()) {
    return Status::kInvalidArgument;
  }
  for (Side side : {Side::kLeft, Side::kRight}) {
    NAMO_TRY(buildLeg(model, pelvisLink, names[common::index(side)], side, out.m_legs[common::index(side)]));
  }
  return Status::kOk;
}

Pose3 LegModel::T_pelvis_sole(Side side, const JointVector& q) const {
  Pose3 T_pelvis_ankle;
  leg(side).chain.chain.forwardUnchecked(q, T_pelvis_ankle);
  return T_pelvis_ankle * leg(side).T_ankle_sole;
}

void LegIkResult::writeTo(ModelJointVector& q_model) const {
  for (std::size_t k = 0; k < kLegDof; ++k) {
    q_model(static_cast<Eigen::Index>(modelJoint[k])) = q(static_cast<Eigen::Index>(k));
  }
}

Status solveLegIk(const LegIkInput& in, const LegIkSettings& settings, LegIkWorkspace& ws, LegIkResult& result) {
  result = LegIkResult{};
  if (!in.T_pelvis_sole.isFinite() || !validSettings(settings) ||
      (in.useSeed && !in.seed.head<kLegDof>().allFinite())) {
    return Status::kInvalidArgument;
  }
  const LegModel::Leg& leg = in.legs.leg(in.side);
  const Chain& chain = leg.chain.chain;
  for (std::size_t k = 0; k < kLegDof; ++k) result.modelJoint[k] = leg.chain.modelJoint[k];
  const double* seed = in.useSeed ? in.seed.data() : settings.nominal_rad;
  const Pose3 T_goal = in.T_pelvis_sole * leg.T_sole_ankle;  // the ankle link's target
  Pose3 T_closed = T_goal;  // what the closed form is asked for
  bool clamped = false, within = false;
  for (int pass = 0;; ++pass) {
    const int n = closedForm(leg, T_closed, ws.candidates, clamped);
    const LegIkCandidate& best =
        ws.candidates[pickCandidate(chain, ws.candidates, n, seed, settings.limitTolerance_rad, within)];
    for (std::size_t k = 0; k < kLegDof; ++k) result.q(static_cast<Eigen::Index>(k)) = best.q[k];
    chain.clampToLimits(result.q);
    Pose3 T_ankle;
    chain.forwardUnchecked(result.q, T_ankle);
    if (measure(T_ankle * leg.T_ankle_sole, in, settings, result)) return Status::kOk;
    const bool close = result.positionError_m <= settings.refineBelow &&
                       result.orientationError_rad <= settings.refineBelow;
    if (pass == settings.maxRefinements || !close) break;
    // The closed form missed by the offsets it ignores, FK(q) = FK_closed(q)
    // Offset(q): ask it for T_goal Offset(q)^-1 = T_goal FK(q)^-1 FK_closed(q).
    T_closed = T_goal * T_ankle.inverse() * closedFormAnkle(leg, result.q);
    result.refinements = pass + 1;
  }
  if (clamped) return Status::kOutOfRange;
  return within ? Status::kNotConverged : Status::kJointLimit;
}

}  // namespace namo::control
