#include "core/exec/localiser.hpp"

#include <cmath>

#include "core/common/dmath.hpp"

namespace namo::exec {

using common::Status;
using geometry::Pose2;

namespace {

// a moved by k of the way towards b (yaw along the shorter arc).
void approach(const Pose2& b, double k, Pose2* a) {
  a->x += k * (b.x - a->x);
  a->y += k * (b.y - a->y);
  a->yaw = common::wrapAngle(a->yaw + k * common::wrapAngle(b.yaw - a->yaw));
}

bool finite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

}  // namespace

Status Localiser::configure(const LocaliserSettings& settings) {
  if (!(settings.gain > 0.0 && settings.gain <= 1.0) || !(settings.smoothingTime_s >= 0.0) ||
      !(settings.dt_s > 0.0)) {
    return Status::kInvalidArgument;
  }
  m_settings = settings;
  m_history.clear();
  m_T_world_odom = Pose2{};
  m_T_world_odom_target = Pose2{};
  m_T_odom_torso = Pose2{};
  return Status::kOk;
}

Status Localiser::tick(std::int64_t timeUs, const Pose2& T_odom_torso) {
  const bool good = finite(T_odom_torso);
  if (good) m_T_odom_torso = T_odom_torso;
  m_history.pushOverwrite({timeUs, m_T_odom_torso});
  const double k = m_settings.dt_s / (m_settings.smoothingTime_s + m_settings.dt_s);
  approach(m_T_world_odom_target, k, &m_T_world_odom);
  return good ? Status::kOk : Status::kInvalidArgument;
}

const Pose2& Localiser::odometryAt(std::int64_t timeUs) const {
  std::size_t best = m_history.size() - 1;
  for (std::size_t k = m_history.size(); k-- > 0;) {
    best = k;
    if (m_history[k].timeUs <= timeUs) break;
  }
  return m_history[best].T_odom_torso;
}

void Localiser::observe(std::int64_t frameUs, const Pose2& T_world_torso) {
  // A non-finite sighting would poison the target, and through the filter
  // every later pose.
  if (m_history.empty() || !finite(T_world_torso)) return;
  const Pose2 measured = T_world_torso.compose(odometryAt(frameUs).inverse());
  approach(measured, m_settings.gain, &m_T_world_odom_target);
}

}  // namespace namo::exec
