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
  // COM-ZMP feedback (opt-in: comGain > 0 selects it; see updateWithCom).
  // Stable for a stiff position-controlled body iff comGain > zmpGain > 0.
  double comGain = 0.0;      // [1/s]
  double zmpGain = 0.0;      // [1/s]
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
  // COM-ZMP feedback (comGain > 0; after Choi et al. 2007, "Posture/
  // walking control for humanoid robot based on kinematic resolution of
  // CoM Jacobian with embedded motion"): with c the measured whole-body COM
  // and c_p the pattern's,
  //   d(k+1) = clamp(d(k) + dt (comGain (c_p - c) + zmpGain e_f(k+1)), +-maxOffset)
  // The COM term makes the body reach the pattern's COM against the servo
  // lag and joint compliance (position-controlled joints under load hold
  // 0.01 to 0.02 rad off their targets: 1 to 2 cm at the COM); the ZMP term
  // moves the COM towards a ZMP that runs ahead of the model's, early,
  // before the body lags. With a body that follows its commands
  // (c = c_p + d + b, p = p_target + d - zc/g d'' + z) the loop is
  //   (zmpGain zc/g) d'' + d' + (comGain - zmpGain) d = zmpGain z - comGain b,
  // stable iff comGain > zmpGain > 0 (the low-pass adds a pole at 1/filterTime).
  // Without comGain it is update(). Its state carries across walks and
  // standing (holdsAcrossPhases), so the command never jumps.
  [[nodiscard]] geometry::Vec2 updateWithCom(const geometry::Vec2& zmpMeasured_world,
                                             const geometry::Vec2& zmpTarget_world,
                                             const geometry::Vec2& comMeasured_world,
                                             const geometry::Vec2& comPattern_world);
  [[nodiscard]] bool holdsAcrossPhases() const { return m_configured && m_settings.enabled && m_settings.comGain > 0.0; }
  [[nodiscard]] geometry::Vec2 offset() const { return m_offset; }

 private:
  BalancerSettings m_settings;
  bool m_configured = false;
  geometry::Vec2 m_filtered;
  geometry::Vec2 m_offset;
};

}  // namespace namo::locomotion
