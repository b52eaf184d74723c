#include "core/exec/world_estimate.hpp"

#include "core/common/dmath.hpp"

namespace namo::exec {

using common::Status;

geometry::Pose2 planarPose(const perception::RigidTransform3& T) {
  return {T.translation.x(), T.translation.y(), common::datan2(T.rotation(1, 0), T.rotation(0, 0))};
}

Status WorldEstimate::configure(const TrackingTemplates& templates, const perception::LabelSettings& settings) {
  if (templates.objectCount > limits::kMaxObjects) return Status::kCapacityExceeded;
  // Labeller slot 0 is the robot, then every object with markers.
  static_assert(limits::kMaxTrackedObjects >= 1, "robot slot");
  m_objectCount = templates.objectCount;
  std::size_t slots = 1;
  for (std::size_t i = 0; i < templates.objectCount; ++i) {
    m_objects[i] = TrackedBody{};
    m_slotOfObject[i] = -1;
    if (templates.objects[i].count == 0) continue;
    if (slots >= limits::kMaxTrackedObjects) return Status::kCapacityExceeded;
    m_slotOfObject[i] = static_cast<std::int16_t>(slots++);
    m_objects[i].tracked = true;
  }
  // The labeller copies the templates: assemble them in slot order first.
  perception::MarkerTemplate* ordered = m_ordered;
  ordered[0] = templates.robot;
  for (std::size_t i = 0; i < templates.objectCount; ++i) {
    if (m_slotOfObject[i] >= 0) ordered[m_slotOfObject[i]] = templates.objects[i];
  }
  m_robot = TrackedBody{};
  m_robot.tracked = true;
  return m_labeler.configure(ordered, slots, settings);
}

Status WorldEstimate::update(const perception::MarkerFrame& frame, std::int64_t frameUs,
                             perception::LabelWorkspace* workspace) {
  m_robotSeenNow = false;
  m_seenLastFrame = 0;
  if (workspace == nullptr) return Status::kInvalidArgument;
  const Status s = m_labeler.label(frame, *workspace, m_result);
  if (s != Status::kOk) return s;
  if (m_result.objects[0].seen()) {
    m_robot.pose = planarPose(m_result.objects[0].T_tracker_model);
    m_robot.lastSeenUs = frameUs;
    m_robotSeenNow = true;
    ++m_seenLastFrame;
  }
  for (std::size_t i = 0; i < m_objectCount; ++i) {
    const std::int16_t slot = m_slotOfObject[i];
    if (slot < 0 || !m_result.objects[slot].seen()) continue;
    m_objects[i].pose = planarPose(m_result.objects[slot].T_tracker_model);
    m_objects[i].lastSeenUs = frameUs;
    ++m_seenLastFrame;
  }
  return Status::kOk;
}

}  // namespace namo::exec
