// libFuzzer target for the scene loader (port/host/scene_io) and, on what it
// accepts, the core checkers: any bytes must give a scene or a message,
// never a crash or a hang; an accepted scene must survive a write/read round
// trip unchanged and its trivial plan must check without crashing.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "core/planner/plan.hpp"
#include "core/planner/plan_check.hpp"
#include "core/planner/scene.hpp"
#include "port/host/scene_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace namo;
  static auto scene = std::make_unique<planner::Scene>();
  static auto again = std::make_unique<planner::Scene>();
  static auto plan = std::make_unique<planner::Plan>();
  static auto ws = std::make_unique<planner::PlanCheckWorkspace>();
  std::string error;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (!port::host::parseScene(text, *scene, error)) {
    if (error.empty()) __builtin_trap();  // every refusal says why
    return 0;
  }
  const std::string json = port::host::sceneToJson(*scene);
  if (!port::host::parseScene(json, *again, error)) __builtin_trap();
  if (port::host::sceneToJson(*again) != json) __builtin_trap();
  // Walk straight from the start to the goal: valid or not, checking it must
  // terminate with a verdict.
  *plan = planner::Plan{};
  (void)plan->poses.pushBack(scene->robot.start);
  (void)plan->poses.pushBack({scene->goal.x, scene->goal.y, 0.0});
  planner::PlanStep step;
  step.poseCount = 2;
  (void)plan->steps.pushBack(step);
  (void)planner::checkPlan(*scene, *plan, *ws);
  return 0;
}
