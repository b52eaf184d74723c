// A simulated motion-capture tracker (port::TrackerSource): 30 Hz frames of
// every template's markers, the robot's on the true torso and each object's
// on its true pose, with noise, dropouts, occlusion near the robot and
// spurious reflections, in a fixed shuffled column order. Whatever plant
// moves the world (kinematic or physics) tells it the truth through
// SimTruth. Faults it injects: occlude (the first object the robot comes
// near is lost for occlusionTime_s), swap (a marker of the robot and of the
// first tracked object trade places from swapAt_s on). Deterministic for a
// seed; portable (no heap).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/exec/world_estimate.hpp"
#include "core/geometry/vec2.hpp"
#include "core/perception/marker_frame.hpp"
#include "core/planner/scene.hpp"
#include "port/tracker_source.hpp"
#include "sim_host/plant/sim_random.hpp"

namespace namo::sim_host {

// The true world, as the plant moving it knows it.
class SimTruth {
 public:
  [[nodiscard]] virtual geometry::Pose2 trueTorso() const = 0;                     // T_world_torso
  [[nodiscard]] virtual geometry::Pose2 objectMotion(std::size_t object) const = 0;  // since the start
  [[nodiscard]] virtual geometry::Vec2 objectCentroid(std::size_t object) const = 0;

 protected:
  ~SimTruth() = default;
};

enum class TrackerFault : std::uint8_t { kNone = 0, kOcclude = 1, kSwap = 2 };

struct TrackerSettings {
  std::uint64_t seed = 1;
  bool noise = true;                 // false: every marker exact, none lost
  double frameRate_Hz = 30.0;
  double markerNoise_m = 0.001;      // per axis
  double markerDropout = 0.03;       // per marker and frame
  double occlusionNearRobot = 0.3;   // dropout of object markers within occlusionRadius_m of the torso
  double occlusionRadius_m = 0.5;
  double frameDropout = 0.01;        // a whole frame without markers
  std::size_t spuriousSlots = 2;     // columns of spurious reflections
  double spuriousHeight_m = 2.0;     // they appear up to this high
  TrackerFault fault = TrackerFault::kNone;
  double occludeAfter_s = 1.0;       // occlude: from this time on, the first object within
  double occludeNear_m = 1.2;        // this distance of the torso ...
  double occlusionTime_s = 2.0;      // ... is lost this long
  double swapAt_s = 5.0;
};

// Receives every rendered frame before it is delivered (the host quantizes
// it to the TRC text and records it).
class FrameHook {
 public:
  // The frame time [s] as the recording will hold it.
  [[nodiscard]] virtual double quantizeTime(double timeS) = 0;
  // Positions rounded as recorded, then recorded.
  virtual void onFrame(perception::MarkerFrame* frame) = 0;

 protected:
  ~FrameHook() = default;
};

class SimTracker final : public port::TrackerSource {
 public:
  // kInvalidArgument for templates that do not match the scene;
  // kCapacityExceeded beyond limits::kMaxMarkersPerFrame columns. The
  // scene, templates and truth must outlive the tracker.
  [[nodiscard]] common::Status configure(const planner::Scene& scene, const exec::TrackingTemplates& templates,
                                         const TrackerSettings& settings, const SimTruth& truth);
  void setFrameHook(FrameHook* hook) { m_hook = hook; }

  // port::TrackerSource: frame k is due at round(t_k 1e6) us, t_k = k / rate.
  [[nodiscard]] common::Status poll(std::int64_t nowUs, perception::MarkerFrame* frame) override;
  [[nodiscard]] bool finished() const override { return false; }

  [[nodiscard]] std::size_t markerColumns() const { return m_columns; }
  // Which body a column shows: -2 spurious, -1 robot, else the object index.
  [[nodiscard]] std::int32_t columnBody(std::size_t column) const { return m_columnBody[column]; }
  [[nodiscard]] std::int64_t faultUs() const { return m_faultUs; }
  [[nodiscard]] std::int32_t faultObject() const { return m_faultObject; }

 private:
  void triggerFaults(std::int64_t nowUs, std::int32_t* swapObject);
  [[nodiscard]] perception::Marker spurious();
  [[nodiscard]] bool render(std::size_t column, std::int32_t swapObject, bool occluding, perception::Marker* marker);

  const planner::Scene* m_scene = nullptr;
  const SimTruth* m_truth = nullptr;
  const exec::TrackingTemplates* m_templates = nullptr;
  TrackerSettings m_settings;
  SimRandom m_rng;
  FrameHook* m_hook = nullptr;
  std::int64_t m_frameIndex = 0;
  std::size_t m_columns = 0;
  std::int32_t m_columnBody[limits::kMaxMarkersPerFrame] = {};
  std::int8_t m_columnMarker[limits::kMaxMarkersPerFrame] = {};
  std::int64_t m_faultUs = -1;
  std::int32_t m_faultObject = -1;
};

}  // namespace namo::sim_host
