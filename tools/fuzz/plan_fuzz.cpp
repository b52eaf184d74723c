// libFuzzer target for the plan reader (port/host/plan_io) and, on what it
// accepts, the core plan checker: against the paper's Figure 1 scene (when
// the text names it) or Figure 4 (a large table and a small chair: both
// action spaces), any bytes must give a
// plan or a message, never a crash or a hang; an accepted plan must check
// to a verdict and survive a write/read round trip.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "core/planner/plan.hpp"
#include "core/planner/plan_check.hpp"
#include "core/planner/scene.hpp"
#include "port/host/plan_io.hpp"
#include "port/host/scene_io.hpp"

namespace {

// data/scenes/figure1_chair.scene.json and figure4_table_chair.scene.json.
constexpr const char* kFigure1 = R"({
  "namo_scene": 1,
  "name": "figure1_chair",
  "bounds": [0, 0, 5, 5],
  "robot": {"pose": [0.8, 2.5, 0.0], "radius": 0.3, "reach": 0.8},
  "goal": [4.2, 2.5],
  "goal_tolerance": 0.1,
  "objects": [
    {"id": "wall_door_s", "movable": false, "footprint": [[2.5, 0.0], [2.6, 0.0], [2.6, 2.0], [2.5, 2.0]]},
    {"id": "wall_door_n", "movable": false, "footprint": [[2.5, 3.0], [2.6, 3.0], [2.6, 5.0], [2.5, 5.0]]},
    {"id": "chair", "movable": true, "class": "small", "footprint": [[2.3, 2.25], [2.8, 2.25], [2.8, 2.75], [2.3, 2.75]], "height": [0, 0.9], "mass": 6.0},
    {"id": "bed", "movable": false, "footprint": [[0.1, 3.6], [1.5, 3.6], [1.5, 4.9], [0.1, 4.9]]},
    {"id": "table", "movable": true, "class": "large", "footprint": [[3.4, 3.6], [4.6, 3.6], [4.6, 4.4], [3.4, 4.4]], "height": [0, 0.75], "mass": 25.0},
    {"id": "shelf", "movable": false, "footprint": [[3.6, 0.1], [4.8, 0.1], [4.8, 0.5], [3.6, 0.5]]}
  ]
})";

constexpr const char* kFigure4 = R"({
  "namo_scene": 1,
  "name": "figure4_table_chair",
  "bounds": [0, 0, 7, 5],
  "robot": {"pose": [1.0, 2.5, 0.0], "radius": 0.3, "reach": 0.8},
  "goal": [6.3, 4.3],
  "goal_tolerance": 0.1,
  "objects": [
    {"id": "wall_s", "movable": false, "footprint": [[3.0, 0.0], [3.1, 0.0], [3.1, 1.9], [3.0, 1.9]]},
    {"id": "wall_n", "movable": false, "footprint": [[3.0, 3.1], [3.1, 3.1], [3.1, 5.0], [3.0, 5.0]]},
    {"id": "table", "movable": true, "class": "large", "footprint": [[2.3, 1.8], [2.9, 1.8], [2.9, 3.2], [2.3, 3.2]], "height": [0, 0.75], "mass": 20.0},
    {"id": "corridor_s", "movable": false, "footprint": [[3.1, 1.6], [5.0, 1.6], [5.0, 1.7], [3.1, 1.7]]},
    {"id": "corridor_n", "movable": false, "footprint": [[3.1, 3.3], [5.0, 3.3], [5.0, 3.4], [3.1, 3.4]]},
    {"id": "chair", "movable": true, "class": "small", "footprint": [[4.0, 2.25], [4.5, 2.25], [4.5, 2.75], [4.0, 2.75]], "height": [0, 0.9], "mass": 6.0}
  ]
})";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace namo;
  const auto load = [](const char* text) {
    auto s = std::make_unique<planner::Scene>();
    std::string error;
    if (!port::host::parseScene(text, *s, error)) __builtin_trap();
    return s;
  };
  static auto figure1 = load(kFigure1);
  static auto figure4 = load(kFigure4);
  static auto plan = std::make_unique<planner::Plan>();
  static auto again = std::make_unique<planner::Plan>();
  static auto ws = std::make_unique<planner::PlanCheckWorkspace>();
  std::string error;
  port::host::PlanReadInfo info;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const planner::Scene* scene = text.find("\"figure1_chair\"") != std::string_view::npos ? figure1.get() : figure4.get();
  if (!port::host::parsePlan(text, *scene, *plan, error, &info)) {
    if (error.empty() || info.kind == port::host::PlanReadError::kNone) __builtin_trap();
    return 0;
  }
  const planner::PlanCheckResult r = planner::checkPlan(*scene, *plan, *ws);
  if (port::host::describePlanCheck(*scene, *plan, r).empty()) __builtin_trap();
  // Plans naming unknown objects are written with an empty id; the others
  // must read back as they were written.
  if (!info.unknownObject.empty()) return 0;
  const std::string json = port::host::planToJson(*scene, *plan, info.outcome, info.errorMessage);
  if (!port::host::parsePlan(json, *scene, *again, error)) __builtin_trap();
  if (port::host::planToJson(*scene, *again, info.outcome, info.errorMessage) != json) __builtin_trap();
  return 0;
}
