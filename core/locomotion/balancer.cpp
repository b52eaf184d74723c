#include "core/locomotion/balancer.hpp"

#include <cmath>

namespace namo::locomotion {

using common::Status;

namespace {
bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }
double clampAbs(double v, double limit) { return v > limit ? limit : (v < -limit ? -limit : v); }
}  // namespace

Status ZmpBalancer::configure(const BalancerSettings& s) {
  m_configured = false;
  if (!positiveFinite(s.dt) || !positiveFinite(s.gain) || !positiveFinite(s.filterTime) ||
      !positiveFinite(s.maxOffset) || !positiveFinite(s.comHeight) || !positiveFinite(s.gravity)) {
    return Status::kInvalidArgument;
  }
  if (s.gain >= s.filterTime * s.gravity / s.comHeight) return Status::kInvalidArgument;
  if (s.dt > s.filterTime) return Status::kInvalidArgument;  // the Euler filter would overshoot
  // The COM-ZMP law: off (0), or comGain > zmpGain > 0 (its stability).
  const bool comLawOff = s.comGain == 0.0 && s.zmpGain == 0.0;
  if (!comLawOff && !(std::isfinite(s.comGain) && s.zmpGain > 0.0 && s.comGain > s.zmpGain)) {
    return Status::kInvalidArgument;
  }
  m_settings = s;
  m_configured = true;
  reset();
  return Status::kOk;
}

void ZmpBalancer::reset() {
  m_filtered = {};
  m_offset = {};
}

geometry::Vec2 ZmpBalancer::update(const geometry::Vec2& measured, const geometry::Vec2& target) {
  if (!m_configured || !m_settings.enabled) return {};
  if (!geometry::isFinite(measured) || !geometry::isFinite(target)) return m_offset;  // hold on bad data
  const double a = m_settings.dt / m_settings.filterTime;
  const geometry::Vec2 e = measured - target;
  m_filtered = m_filtered + (e - m_filtered) * a;
  const double step = m_settings.dt * m_settings.gain;
  m_offset.x = clampAbs(m_offset.x - step * m_filtered.x, m_settings.maxOffset);
  m_offset.y = clampAbs(m_offset.y - step * m_filtered.y, m_settings.maxOffset);
  return m_offset;
}

geometry::Vec2 ZmpBalancer::updateWithCom(const geometry::Vec2& measured, const geometry::Vec2& target,
                                          const geometry::Vec2& com, const geometry::Vec2& comPattern) {
  if (!m_configured || !m_settings.enabled) return {};
  if (!(m_settings.comGain > 0.0)) return update(measured, target);
  if (!geometry::isFinite(measured) || !geometry::isFinite(target) || !geometry::isFinite(com) ||
      !geometry::isFinite(comPattern)) {
    return m_offset;  // hold on bad data
  }
  m_filtered = m_filtered + (measured - target - m_filtered) * (m_settings.dt / m_settings.filterTime);
  const geometry::Vec2 rate = (comPattern - com) * m_settings.comGain + m_filtered * m_settings.zmpGain;
  m_offset.x = clampAbs(m_offset.x + m_settings.dt * rate.x, m_settings.maxOffset);
  m_offset.y = clampAbs(m_offset.y + m_settings.dt * rate.y, m_settings.maxOffset);
  return m_offset;
}

}  // namespace namo::locomotion
