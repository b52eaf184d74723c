#include "core/exec/event.hpp"

namespace namo::exec {

const char* toString(EventType type) {
  switch (type) {
    case EventType::kStart: return "start";
    case EventType::kPlanBegin: return "plan_begin";
    case EventType::kPlanEnd: return "plan_end";
    case EventType::kNavBegin: return "nav_begin";
    case EventType::kNavEnd: return "nav_end";
    case EventType::kStepBegin: return "step_begin";
    case EventType::kWalkBegin: return "walk_begin";
    case EventType::kWalkEnd: return "walk_end";
    case EventType::kGraspBegin: return "grasp_begin";
    case EventType::kGraspEnd: return "grasp_end";
    case EventType::kReleaseEnd: return "release_end";
    case EventType::kStepEnd: return "step_end";
    case EventType::kObjectDrift: return "object_drift";
    case EventType::kPathBlocked: return "path_blocked";
    case EventType::kReplan: return "replan";
    case EventType::kGoalReached: return "goal_reached";
    case EventType::kFailed: return "failed";
    case EventType::kIkWarning: return "ik_warning";
    case EventType::kObjectLost: return "object_lost";
    case EventType::kGripLost: return "grip_lost";
    case EventType::kHeldSlipped: return "held_slipped";
    case EventType::kWalkStopped: return "walk_stopped";
    case EventType::kGraspAdjust: return "grasp_adjust";
  }
  return "?";
}

void hashEvent(const Event& e, common::Hash64* h) {
  h->add(e.timeUs);
  h->addU64(static_cast<std::uint64_t>(e.type));
  h->addU64(static_cast<std::uint64_t>(e.status));
  h->add(static_cast<std::int64_t>(e.step));
  h->add(static_cast<std::int64_t>(e.object));
  h->add(static_cast<std::int64_t>(e.value));
  h->add(e.a);
  h->add(e.b);
  h->add(e.c);
}

}  // namespace namo::exec
