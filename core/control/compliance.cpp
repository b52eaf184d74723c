#include "core/control/compliance.hpp"

#include <cmath>

namespace namo::control {

using common::Status;

namespace {
bool positive(const Eigen::Vector3d& v) { return v.allFinite() && (v.array() > 0.0).all(); }
}  // namespace

Status Compliance::configure(const ComplianceSettings& settings) {
  if (!positive(settings.stiffness_N_per_m) || !positive(settings.damping_Ns_per_m) ||
      !positive(settings.maxOffset_m) || !positive(settings.maxRate_m_per_s)) {
    return Status::kInvalidArgument;
  }
  m_settings = settings;
  m_offset.setZero();
  return Status::kOk;
}

Status Compliance::update(const Eigen::Vector3d& force_N, double dt_s) {
  return step(force_N, dt_s, m_offset);
}

Status Compliance::updateMeasured(const Eigen::Vector3d& force_N, double dt_s,
                                  const Eigen::Vector3d& measuredOffset_m) {
  if (!measuredOffset_m.allFinite()) return Status::kInvalidArgument;
  return step(force_N, dt_s, measuredOffset_m);
}

Status Compliance::step(const Eigen::Vector3d& force_N, double dt_s, const Eigen::Vector3d& x) {
  if (!force_N.allFinite() || !std::isfinite(dt_s) || !(dt_s > 0.0)) return Status::kInvalidArgument;
  const ComplianceSettings& s = m_settings;
  for (int a = 0; a < 3; ++a) {
    if (!(dt_s * s.stiffness_N_per_m(a) / s.damping_Ns_per_m(a) < 2.0)) return Status::kInvalidArgument;
  }
  for (int a = 0; a < 3; ++a) {
    const double k = s.stiffness_N_per_m(a);
    const double c = s.damping_Ns_per_m(a);
    double next = x(a) + dt_s / c * (force_N(a) - k * m_offset(a));
    const double maxStep = s.maxRate_m_per_s(a) * dt_s;
    next = std::fmin(std::fmax(next, m_offset(a) - maxStep), m_offset(a) + maxStep);
    m_offset(a) = std::fmin(std::fmax(next, -s.maxOffset_m(a)), s.maxOffset_m(a));
  }
  return Status::kOk;
}

}  // namespace namo::control
