// Where the robot is in the world. The robot's own motion estimate gives
// its odometry, T_odom_torso, every control tick; the tracker sees the torso
// now and then (T_world_torso at a frame's time). The localiser keeps the
// world-from-odometry transform T_world_odom:
//   - each sighting pulls a target estimate by `gain` towards
//     T_world_torso(frame) * T_odom_torso(frame)^-1, with the odometry at the
//     frame's time taken from a short history (frames arrive late);
//   - the applied transform follows the target through a first-order filter
//     at the tick rate, so the commanded torso motion stays smooth (a jump
//     would show as a ZMP spike).
// The torso estimate is T_world_odom * T_odom_torso(now). World frame, [m],
// [rad]; no heap.
#pragma once

#include <cstdint>

#include "core/common/limits.hpp"
#include "core/common/ring_buffer.hpp"
#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::exec {

struct LocaliserSettings {
  double gain = 0.2;              // per sighting, (0, 1]
  double smoothingTime_s = 0.5;   // first-order filter of the applied transform, >= 0
  double dt_s = 0.005;            // the control tick, > 0
};

class Localiser {
 public:
  // kInvalidArgument for a gain outside (0, 1], a negative smoothing time or
  // a non-positive tick. Forgets everything.
  [[nodiscard]] common::Status configure(const LocaliserSettings& settings);

  // One control tick with the odometry at timeUs. Non-finite odometry is
  // refused with kInvalidArgument; the last good pose is kept (and recorded).
  [[nodiscard]] common::Status tick(std::int64_t timeUs, const geometry::Pose2& T_odom_torso);
  // A tracker sighting of the torso at frameUs (ignored before the first
  // tick, and when not finite).
  void observe(std::int64_t frameUs, const geometry::Pose2& T_world_torso);

  [[nodiscard]] const geometry::Pose2& worldFromOdom() const { return m_T_world_odom; }
  [[nodiscard]] const geometry::Pose2& odometry() const { return m_T_odom_torso; }
  [[nodiscard]] geometry::Pose2 torso() const { return m_T_world_odom.compose(m_T_odom_torso); }

 private:
  struct Sample {
    std::int64_t timeUs = 0;
    geometry::Pose2 T_odom_torso;
  };
  // The newest odometry not after timeUs (the oldest kept if all are later).
  [[nodiscard]] const geometry::Pose2& odometryAt(std::int64_t timeUs) const;

  LocaliserSettings m_settings;
  common::RingBuffer<Sample, limits::kOdometryHistory> m_history;
  geometry::Pose2 m_T_world_odom;         // applied (smoothed)
  geometry::Pose2 m_T_world_odom_target;  // from the tracker
  geometry::Pose2 m_T_odom_torso;         // now
};

}  // namespace namo::exec
