// Hand compliance (paper 6.4): a per-axis spring-damper that turns the
// measured wrist force into an offset added to the desired hand position
// before IK. Axes 0, 1 are planar and axis 2 vertical, in whatever frame the
// caller gives forces in (world or torso-yaw frame; the offset comes back in
// the same frame).
//
// Update, per axis, with time step dt:
//   x_d(t+dt) = x(t) + dt (1/c) (F - k (x_d(t) - x_ref))
// Offsets are relative to the reference (uncompliant) hand position x_ref,
// so with o = x_d - x_ref:  o(t+dt) = x(t) - x_ref + dt/c (F - k o(t)).
// How x(t) is read: by default x(t) is the commanded compliant position at t,
// x_d(t) (the hand tracks its command under stiff position control), which
// makes this explicit Euler for c o' = F - k o: steady state o = F / k,
// stable for dt k / c < 2 and monotone for dt k / c <= 1. updateMeasured()
// instead takes x(t) from measurement (FK of measured joints minus x_ref).
// Offsets and their rates are clamped per axis.
#pragma once

#include <Eigen/Core>

#include "core/common/status.hpp"

namespace namo::control {

struct ComplianceSettings {
  Eigen::Vector3d stiffness_N_per_m{1000.0, 1000.0, 200.0};  // k: planar, planar, vertical
  // c: time constants c/k of 0.1 s planar and 0.2 s vertical; at 200 Hz
  // dt k / c = 0.05 and 0.025, far inside the stable, monotone range.
  Eigen::Vector3d damping_Ns_per_m{100.0, 100.0, 40.0};
  Eigen::Vector3d maxOffset_m{0.10, 0.10, 0.08};        // |o| per axis
  Eigen::Vector3d maxRate_m_per_s{0.30, 0.30, 0.20};    // |do/dt| per axis
};

class Compliance {
 public:
  // Validates (all entries finite and > 0); the offset resets to zero.
  [[nodiscard]] common::Status configure(const ComplianceSettings& settings);

  // One step with x(t) = x_d(t). force_N: measured force on the hand [N].
  // kInvalidArgument (state unchanged) for non-finite input, dt <= 0, or a
  // dt that makes an axis unstable (dt k / c >= 2).
  [[nodiscard]] common::Status update(const Eigen::Vector3d& force_N, double dt_s);
  // One step with x(t) - x_ref given from measurement [m].
  [[nodiscard]] common::Status updateMeasured(const Eigen::Vector3d& force_N, double dt_s,
                                              const Eigen::Vector3d& measuredOffset_m);

  // Offset to add to the desired hand position [m].
  [[nodiscard]] const Eigen::Vector3d& offset() const { return m_offset; }
  [[nodiscard]] const ComplianceSettings& settings() const { return m_settings; }
  void reset() { m_offset.setZero(); }

 private:
  [[nodiscard]] common::Status step(const Eigen::Vector3d& force_N, double dt_s, const Eigen::Vector3d& x);

  ComplianceSettings m_settings;
  Eigen::Vector3d m_offset = Eigen::Vector3d::Zero();
};

}  // namespace namo::control
