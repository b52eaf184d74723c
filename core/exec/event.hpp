// Executive events: every transition of the executive (planning, each
// action's start and end, replans, failures) is one Event, delivered to an
// EventSink the caller provides. core/ never includes port/: the firmware
// adapts EventSink to port::LogSink (firmware/main_loop.cpp).
#pragma once

#include <cstdint>

#include "core/common/hash.hpp"
#include "core/common/status.hpp"

namespace namo::exec {

enum class EventType : std::uint8_t {
  kStart = 0,          // executive started (a = robot x, b = y, c = yaw)
  kPlanBegin = 1,      // NAMO planning starts (value: plans before; a: mesh objects posed, b: of them on a moved footprint)
  kPlanEnd = 2,        // NAMO planning done (status; a = steps, b = expansions)
  kNavBegin = 3,       // lattice query starts (step)
  kNavEnd = 4,         // lattice query done (status; a = poses, b = expansions)
  kStepBegin = 5,      // a plan step starts (step, object)
  kWalkBegin = 6,      // a walk starts (a = footsteps, b = duration [s])
  kWalkEnd = 7,        // a walk ended (a, b, c = robot pose estimate)
  kGraspBegin = 8,     // grasp sequence starts (object; a, b, c = contact)
  kGraspEnd = 9,       // grasp sequence ended (status)
  kReleaseEnd = 10,    // hands opened and arms back at the ready posture
  kStepEnd = 11,       // a plan step ended (step, object)
  kObjectDrift = 12,   // object not where the plan expects it (a = distance [m])
  kPathBlocked = 13,   // the navigation path cannot be planned in the current world
  kReplan = 14,        // NAMO replanning from the current state (value: replan count)
  kGoalReached = 15,   // final pose within the goal tolerance (a = distance [m])
  kFailed = 16,        // the executive stops (status says why)
  kIkWarning = 17,     // an arm solve did not converge (status; a = error [m])
  kObjectLost = 18,    // an object needed by the next step has not been seen recently (a = age [s])
  kGripLost = 19,      // a holding hand lost its grip during a carry: stop, release, replan
  kHeldSlipped = 20,   // the held object left the grasp (a = offset [m]; value 1: inside the margin):
                       // the carry stops at the next footstep, releases, replans
  kWalkStopped = 21,   // a walk under way stops at its next footstep (value: the object now on
                       // its path), then NAMO replans
  kGraspAdjust = 22,   // grasp positioning (grasp_positioning.hpp) before a grasp: value = adjusting walks
                       // before this check, a = contact's distance from the region centre [m], b = heading
                       // error [rad], c = GraspAdjust (1: a walk of that many steps follows)
};

[[nodiscard]] const char* toString(EventType type);

// One transition. Numbers a, b, c carry what the type's comment says.
struct Event {
  std::int64_t timeUs = 0;  // control clock [us]
  EventType type = EventType::kStart;
  common::Status status = common::Status::kOk;
  std::int32_t step = -1;    // plan step index, -1 when none
  std::int32_t object = -1;  // scene object index, -1 when none
  std::int32_t value = 0;
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
};

// Adds an event's fields to a hash (field by field: no padding bytes).
void hashEvent(const Event& event, common::Hash64* hash);

class EventSink {
 public:
  virtual void onEvent(const Event& event) = 0;

 protected:
  ~EventSink() = default;
};

// A sink that drops everything (tests, benchmarks).
class NullEventSink final : public EventSink {
 public:
  void onEvent(const Event&) override {}
};

}  // namespace namo::exec
