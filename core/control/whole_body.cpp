#include "core/control/whole_body.hpp"

#include <cmath>

namespace namo::control {

using common::Side;
using common::Status;

namespace {

bool validInput(const WholeBodyInput& in) {
  bool ok = in.com_world_m.allFinite() && std::isfinite(in.pelvisYaw_rad) && std::isfinite(in.pelvisHeight_m) &&
            in.q.head(static_cast<Eigen::Index>(in.model.dof())).allFinite() &&
            (!in.usePelvisGuess || in.pelvisGuess_world_m.allFinite());
  for (const Pose3& T : in.T_world_sole) ok = ok && T.isFinite();
  return ok;
}

bool validSettings(const WholeBodySettings& s) {
  return std::isfinite(s.comTolerance_m) && s.comTolerance_m > 0.0 && s.maxIterations >= 1 &&
         std::isfinite(s.feetBoundMass_kg) && s.feetBoundMass_kg >= 0.0;
}

// One iterate at pelvis (x, y): both legs (seeded with the last legs in
// result.q), whole-body FK and COM. The first leg failure (left first) goes
// to legStatus; the return is the COM's status (bad loads).
Status evaluate(const WholeBodyInput& in, const WholeBodySettings& s, const Eigen::Vector2d& p,
                WholeBodyWorkspace& ws, WholeBodyResult& r, Status& legStatus) {
  r.T_world_pelvis.p = Eigen::Vector3d(p.x(), p.y(), in.pelvisHeight_m);
  const Pose3 T_pelvis_world = r.T_world_pelvis.inverse();
  legStatus = Status::kOk;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const std::size_t i = common::index(side);
    LegIkInput leg{in.legs, side, T_pelvis_world * in.T_world_sole[i]};
    leg.useSeed = true;
    in.legs.chain(side).gather(r.q, leg.seed);
    const Status st = solveLegIk(leg, s.leg, ws.leg, ws.legResult);
    if (st == Status::kInvalidArgument) return st;  // bad leg settings
    if (legStatus == Status::kOk) legStatus = st;
    ws.legResult.writeTo(r.q);
    r.solePositionError_m[i] = ws.legResult.positionError_m;
    r.soleOrientationError_rad[i] = ws.legResult.orientationError_rad;
  }
  NAMO_TRY(in.model.forwardKinematics(r.q, ws.poses));
  CenterOfMass com;
  NAMO_TRY(in.model.centerOfMass(ws.poses, in.loads, com));
  r.com_world_m = r.T_world_pelvis.apply(com.p_root_m);
  r.totalMass_kg = com.mass_kg;
  ++r.iterations;
  return Status::kOk;
}

// Broyden's update of the secant Jacobian B ~ d COM_xy / d pelvis_xy; back
// to the initial slope when it turns (near) singular.
void updateSlope(const Eigen::Vector2d& dp, const Eigen::Vector2d& dF, double initialSlope, Eigen::Matrix2d& B) {
  const double dp2 = dp.squaredNorm();
  if (dp2 > 0.0) B += ((dF - B * dp) * dp.transpose()) / dp2;
  const double det = B(0, 0) * B(1, 1) - B(0, 1) * B(1, 0);
  if (!(std::fabs(det) > 1e-6 * initialSlope * initialSlope)) B = initialSlope * Eigen::Matrix2d::Identity();
}

// The pelvis step that cancels the COM error F under the slope B.
Eigen::Vector2d secantStep(const Eigen::Matrix2d& B, const Eigen::Vector2d& F) {
  const double det = B(0, 0) * B(1, 1) - B(0, 1) * B(1, 0);
  return Eigen::Vector2d(-(B(1, 1) * F.x() - B(0, 1) * F.y()) / det, -(B(0, 0) * F.y() - B(1, 0) * F.x()) / det);
}

}  // namespace

Status solveWholeBody(const WholeBodyInput& in, const WholeBodySettings& s, WholeBodyWorkspace& ws,
                      WholeBodyResult& r) {
  r = WholeBodyResult{};
  if (!validInput(in) || !validSettings(s)) return Status::kInvalidArgument;
  r.q = in.q;
  r.T_world_pelvis.R = rotationAboutAxis(Eigen::Vector3d::UnitZ(), in.pelvisYaw_rad);
  Eigen::Vector2d p = in.usePelvisGuess ? in.pelvisGuess_world_m : in.com_world_m;
  Eigen::Matrix2d B = Eigen::Matrix2d::Identity();
  double slope0 = 1.0;
  Eigen::Vector2d pPrev = p, FPrev = Eigen::Vector2d::Zero();
  Status legs = Status::kOk;
  while (true) {
    NAMO_TRY(evaluate(in, s, p, ws, r, legs));
    const Eigen::Vector2d F = r.com_world_m.head<2>() - in.com_world_m;
    r.comError_m = F.norm();
    if (r.comError_m <= s.comTolerance_m) return legs;
    if (r.iterations >= s.maxIterations) return legs != Status::kOk ? legs : Status::kNotConverged;
    if (r.iterations == 1) {
      // A slope below a tenth would mean the pelvis hardly moves the COM:
      // the setting is wrong for this robot, so stay with plain steps.
      slope0 = 1.0 - s.feetBoundMass_kg / r.totalMass_kg;
      if (!(slope0 >= 0.1)) slope0 = 1.0;
      B = slope0 * Eigen::Matrix2d::Identity();
    } else {
      updateSlope(p - pPrev, F - FPrev, slope0, B);
    }
    pPrev = p;
    FPrev = F;
    p += secantStep(B, F);
  }
}

}  // namespace namo::control
