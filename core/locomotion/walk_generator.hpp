// Walking pattern at the control rate: the preview controller run on a
// WalkPlan's ZMP reference. One tick() per control period (5 ms default)
// gives the COM, the torso pose and the model ZMP; nothing is stored per
// tick, so a walk of any length runs in constant memory.
// The torso carries the COM: torso xy = COM xy, torso yaw from the plan.
// The controller runs relative to the walk's first ZMP point: the truncated
// preview sum does not balance the state gain exactly, so absolute world
// coordinates would leak into the COM as a start-up transient.
#pragma once

#include <cstdint>

#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"
#include "core/locomotion/footsteps.hpp"
#include "core/locomotion/preview_control.hpp"

namespace namo::locomotion {

struct WalkSample {
  std::int64_t tick = 0;
  double t = 0.0;                      // [s] since the walk start
  geometry::Vec2 zmpReference_world;   // r(k) [m]
  geometry::Vec2 zmpModel_world;       // cart-table ZMP of the COM state [m]
  geometry::Vec2 com_world;            // [m]
  geometry::Vec2 comVelocity_world;    // [m/s]
  geometry::Vec2 comAcceleration_world;  // [m/s^2]
  geometry::Pose2 T_world_torso;       // xy = COM, yaw = planned torso yaw
};

class WalkGenerator {
 public:
  // The COM starts at rest over the initial ZMP point. Both pointers must
  // outlive the generator. kInvalidArgument for an empty plan or gains.
  [[nodiscard]] common::Status start(const WalkPlan* plan, const PreviewGains* gains);
  // The plan changed from the next tick on (stopWalk): the preview takes
  // its new future and the walk its new end. kInvalidArgument when not started.
  [[nodiscard]] common::Status planChanged();
  // True once the tick at or past plan->duration has been produced.
  [[nodiscard]] bool done() const { return m_done; }
  // The state at the current tick, then advances one period.
  [[nodiscard]] common::Status tick(WalkSample* sample);
  [[nodiscard]] std::int64_t tickCount() const;

 private:
  const WalkPlan* m_plan = nullptr;
  const PreviewGains* m_gains = nullptr;
  PreviewController m_controller;
  geometry::Vec2 m_origin_world;  // first ZMP point [m]
  std::int64_t m_tick = 0;
  std::int64_t m_lastTick = 0;
  bool m_done = true;
};

}  // namespace namo::locomotion
