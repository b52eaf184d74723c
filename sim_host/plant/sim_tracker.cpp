#include "sim_host/plant/sim_tracker.hpp"

#include <cmath>

namespace namo::sim_host {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

Status SimTracker::configure(const planner::Scene& scene, const exec::TrackingTemplates& templates,
                             const TrackerSettings& settings, const SimTruth& truth) {
  if (templates.objectCount != scene.objects.size() || !(settings.frameRate_Hz > 0.0)) {
    return Status::kInvalidArgument;
  }
  m_scene = &scene;
  m_truth = &truth;
  m_templates = &templates;
  m_settings = settings;
  m_rng = SimRandom(settings.seed * 2 + 2);
  m_frameIndex = 0;
  m_faultUs = -1;
  m_faultObject = -1;
  // Columns: robot, objects, spurious; then a fixed shuffle.
  m_columns = 0;
  const auto add = [this](std::int32_t body, std::size_t marker) {
    if (m_columns >= limits::kMaxMarkersPerFrame) return Status::kCapacityExceeded;
    m_columnBody[m_columns] = body;
    m_columnMarker[m_columns++] = static_cast<std::int8_t>(marker);
    return Status::kOk;
  };
  for (std::size_t m = 0; m < templates.robot.count; ++m) NAMO_TRY(add(-1, m));
  for (std::size_t i = 0; i < templates.objectCount; ++i) {
    for (std::size_t m = 0; m < templates.objects[i].count; ++m) NAMO_TRY(add(static_cast<std::int32_t>(i), m));
  }
  for (std::size_t k = 0; k < settings.spuriousSlots; ++k) NAMO_TRY(add(-2, 0));
  for (std::size_t k = m_columns; k > 1; --k) {
    const std::size_t j = static_cast<std::size_t>(m_rng.next() % k);
    const std::int32_t b = m_columnBody[k - 1];
    const std::int8_t mk = m_columnMarker[k - 1];
    m_columnBody[k - 1] = m_columnBody[j];
    m_columnMarker[k - 1] = m_columnMarker[j];
    m_columnBody[j] = b;
    m_columnMarker[j] = mk;
  }
  return Status::kOk;
}

void SimTracker::triggerFaults(std::int64_t nowUs, std::int32_t* swapObject) {
  *swapObject = -1;
  const std::size_t n = m_scene->objects.size();
  if (m_settings.fault == TrackerFault::kOcclude && m_faultUs < 0 &&
      static_cast<double>(nowUs) > m_settings.occludeAfter_s * 1e6) {
    for (std::size_t i = 0; i < n; ++i) {
      if (m_templates->objects[i].count == 0) continue;
      if (geometry::norm(m_truth->objectCentroid(i) - m_truth->trueTorso().position()) < m_settings.occludeNear_m) {
        m_faultUs = nowUs;
        m_faultObject = static_cast<std::int32_t>(i);
        break;
      }
    }
  }
  if (m_settings.fault == TrackerFault::kSwap && static_cast<double>(nowUs) >= m_settings.swapAt_s * 1e6) {
    for (std::size_t i = 0; i < n && *swapObject < 0; ++i) {
      if (m_templates->objects[i].count > 0) *swapObject = static_cast<std::int32_t>(i);
    }
    if (m_faultUs < 0) {
      m_faultUs = nowUs;
      m_faultObject = *swapObject;
    }
  }
}

perception::Marker SimTracker::spurious() {
  const geometry::Box2& b = m_scene->bounds;
  const double ux = m_rng.uniform();  // sequenced draws (argument order is unspecified)
  const double uy = m_rng.uniform();
  const double uz = m_rng.uniform();
  return {b.min.x + ux * (b.max.x - b.min.x), b.min.y + uy * (b.max.y - b.min.y), uz * m_settings.spuriousHeight_m};
}

// One column's marker; false when the tracker does not see it.
bool SimTracker::render(std::size_t c, std::int32_t swapObject, bool occluding, perception::Marker* marker) {
  const std::int32_t body = m_columnBody[c];
  const std::size_t mk = static_cast<std::size_t>(m_columnMarker[c]);
  const bool noise = m_settings.noise;
  if (body == -2) {
    *marker = spurious();
    return noise && m_rng.uniform() < 0.5;
  }
  const perception::MarkerTemplate& tm = body == -1 ? m_templates->robot : m_templates->objects[body];
  Eigen::Vector3d local = tm.p_model[mk];
  std::int32_t renderOn = body;
  // Marker 0 of the robot and of the swap object trade bodies: the moved
  // sticker sits near the other body's first marker.
  if (swapObject >= 0 && mk == 0 && (body == -1 || body == swapObject)) {
    renderOn = body == -1 ? swapObject : -1;
    const perception::MarkerTemplate& other = renderOn == -1 ? m_templates->robot : m_templates->objects[renderOn];
    local = other.p_model[0] + Eigen::Vector3d(0.05, 0.03, 0.0);
  }
  const Pose2 T = renderOn == -1 ? m_truth->trueTorso() : m_truth->objectMotion(static_cast<std::size_t>(renderOn));
  const Vec2 xy = T.apply({local.x(), local.y()});
  Eigen::Vector3d p(xy.x, xy.y, local.z());
  bool valid = true;
  if (noise) {
    const double nx = m_rng.normal();  // sequenced draws (argument order is unspecified)
    const double ny = m_rng.normal();
    const double nz = m_rng.normal();
    p += Eigen::Vector3d(nx, ny, nz) * m_settings.markerNoise_m;
    if (m_rng.uniform() < m_settings.markerDropout) valid = false;
    if (body >= 0 && geometry::norm(xy - m_truth->trueTorso().position()) < m_settings.occlusionRadius_m &&
        m_rng.uniform() < m_settings.occlusionNearRobot) {
      valid = false;
    }
  }
  if (occluding && body == m_faultObject) valid = false;
  *marker = {p.x(), p.y(), p.z()};
  return valid;
}

Status SimTracker::poll(std::int64_t nowUs, perception::MarkerFrame* frame) {
  if (m_truth == nullptr) return Status::kInvalidArgument;
  const double t = static_cast<double>(m_frameIndex) / m_settings.frameRate_Hz;
  const double tq = m_hook != nullptr ? m_hook->quantizeTime(t) : t;
  const std::int64_t due = static_cast<std::int64_t>(std::llround(tq * 1e6));
  if (nowUs < due) return Status::kNotFound;
  frame->frameNumber = m_frameIndex + 1;
  frame->time = tq;
  frame->count = m_columns;
  const bool dropFrame = m_settings.noise && m_rng.uniform() < m_settings.frameDropout;
  std::int32_t swapObject = -1;
  triggerFaults(nowUs, &swapObject);
  const bool occluding = m_settings.fault == TrackerFault::kOcclude && m_faultUs >= 0 &&
                         static_cast<double>(nowUs - m_faultUs) < m_settings.occlusionTime_s * 1e6;
  for (std::size_t c = 0; c < m_columns; ++c) {
    perception::Marker m;
    const bool valid = render(c, swapObject, occluding, &m) && !dropFrame;
    frame->valid[c] = valid;
    frame->markers[c] = valid ? m : perception::Marker{};
  }
  for (std::size_t c = m_columns; c < limits::kMaxMarkersPerFrame; ++c) {
    frame->valid[c] = false;
    frame->markers[c] = perception::Marker{};
  }
  if (m_hook != nullptr) m_hook->onFrame(frame);
  ++m_frameIndex;
  return Status::kOk;
}

}  // namespace namo::sim_host
