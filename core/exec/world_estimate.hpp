// The executive's planar belief of the world, refreshed from tracker frames
// (labeller + rigid fit of core/perception) at 30 Hz. core/perception has no
// world model yet, so this is the executive's own small one: the robot's
// torso pose and, per scene object with a marker template, its planar
// displacement since the scene start. Objects not seen keep their last
// estimate and an age. World frame, [m], [rad].
//
// Model frames (how the templates must be given):
//   robot:  the torso frame (x forward, y left, z up from the floor under the
//           torso centre);
//   object: the world frame at the scene start, so that the fitted
//           T_world_model is the object's motion since the start, applied to
//           its scene footprint.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"
#include "core/perception/marker_frame.hpp"
#include "core/perception/marker_labeler.hpp"
#include "core/perception/marker_template.hpp"

namespace namo::exec {

// Marker templates of a run: the robot's and one per scene object
// (count 0: the object carries no markers, e.g. a wall).
struct TrackingTemplates {
  perception::MarkerTemplate robot;
  perception::MarkerTemplate objects[limits::kMaxObjects];
  std::size_t objectCount = 0;  // == scene object count
};

struct TrackedBody {
  geometry::Pose2 pose;          // robot: T_world_torso; object: motion since the start
  std::int64_t lastSeenUs = -1;  // -1: never seen
  bool tracked = false;          // has a template
  [[nodiscard]] double ageS(std::int64_t nowUs) const {
    return lastSeenUs < 0 ? 1e9 : 1e-6 * static_cast<double>(nowUs - lastSeenUs);
  }
};

class WorldEstimate {
 public:
  // kInvalidArgument for a bad template (see perception::validateTemplate),
  // kCapacityExceeded beyond kMaxTrackedObjects templates.
  [[nodiscard]] common::Status configure(const TrackingTemplates& templates,
                                         const perception::LabelSettings& settings);
  // Labels one frame and updates the bodies seen in it (time of the frame [us]).
  [[nodiscard]] common::Status update(const perception::MarkerFrame& frame, std::int64_t frameUs,
                                      perception::LabelWorkspace* workspace);

  [[nodiscard]] const TrackedBody& robot() const { return m_robot; }
  [[nodiscard]] const TrackedBody& object(std::size_t i) const { return m_objects[i]; }
  [[nodiscard]] std::size_t objectCount() const { return m_objectCount; }
  [[nodiscard]] bool robotSeenThisFrame() const { return m_robotSeenNow; }
  [[nodiscard]] std::size_t seenLastFrame() const { return m_seenLastFrame; }

 private:
  perception::MarkerLabeler m_labeler;
  perception::LabelResult m_result;
  perception::MarkerTemplate m_ordered[limits::kMaxTrackedObjects];  // configure() scratch
  std::int16_t m_slotOfObject[limits::kMaxObjects] = {};  // labeller slot, -1 none
  TrackedBody m_robot;
  TrackedBody m_objects[limits::kMaxObjects];
  std::size_t m_objectCount = 0;
  bool m_robotSeenNow = false;
  std::size_t m_seenLastFrame = 0;
};

// Planar pose (x, y, yaw about z) of a 3D rigid transform.
[[nodiscard]] geometry::Pose2 planarPose(const perception::RigidTransform3& T);

}  // namespace namo::exec
