// Online ZMP balancer (paper 6.1): corrects the planned torso position from
// the measured ZMP so that the ZMP error shrinks.
//
// Law, per horizontal axis, with e = p_measured - p_target [m] (p_target is
// the model ZMP of the planned motion):
//   e_f(k+1)   = e_f(k) + (dt / filterTime) (e(k) - e_f(k))   low-pass
//   d(k+1)     = clamp(d(k) - dt * gain * e_f(k+1), +-maxOffset)
//   torso_cmd  = torso_planned + d
// The ZMP follows the COM at low frequency (p = c - zc/g c''), so moving the
// torso against the error cancels slow errors: model offsets, COM bias,
// floor tilt. The cart-table zero at +sqrt(g/zc) makes plain integral
// feedback unstable; the filter restores stability: with the plant
// p = d - zc/g d'' the loop polynomial is
//   (filterTime - gain zc/g) s^2 + s + gain,
// stable iff gain < filterTime g / zc. Defaults gain 1 /s, filterTime 0.2 s
// (limit 2.4 /s at zc = 0.814 m): poles at -1.2 and -7.4 rad/s.
#pragma once

#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::locomotion {

struct BalancerSettings {
  bool enabled = true;       // false: the offset stays 0 (runs that show what the balancer does)
  double dt = 0.005;         // [s]
  double gain = 1.0;         // [1/s]
  double filterTime = 0.2;   // [s]
  double maxOffset = 0.05;   // [m] per axis
  double comHeight = 0.814;  // [m] for the stability check
  double gravity = 9.8;      // [m/s^2]
};

class ZmpBalancer {
 public:
  // kInvalidArgument for non-finite or non-positive values, or a gain at or
  // beyond the stability limit filterTime * g / zc.
  [[nodiscard]] common::Status configure(const BalancerSettings& settings);
  void reset();
  // One control period; returns the torso offset d to add [m], world frame.
  [[nodiscard]] geometry::Vec2 update(const geometry::Vec2& zmpMeasured_world,
                                      const geometry::Vec2& zmpTarget_world);
  [[nodiscard]] geometry::Vec2 offset() const { return m_offset; }

 private:
  BalancerSettings m_settings;
  bool m_configured = false;
  geometry::Vec2 m_filtered;
  geometry::Vec2 m_offset;
};

}  // namespace namo::locomotion
