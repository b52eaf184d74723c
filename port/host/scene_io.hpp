// Scene files (*.scene.json, ../shared/spec/scene-plan.md version 1) to and
// from planner::Scene. Host only. Every failure is a message naming the
// field, e.g. "objects[3].footprint[2]: expected [x, y] numbers"; nothing
// throws out of these functions.
#pragma once

#include <string>
#include <string_view>

#include "core/planner/scene.hpp"
#include "core/planner/scene_check.hpp"

namespace namo::port::host {

struct SceneLoadOptions {
  // Run planner::checkScene (overlaps, robot inside an object, goal outside
  // the bounds, ...). Off only for tools that repair scenes.
  bool validate = true;
  planner::SceneCheckSettings check;
};

// Parses JSON text into `scene` (which is cleared first). Returns true, or
// false with `error` set. `source` prefixes messages (a file name).
[[nodiscard]] bool parseScene(std::string_view text, planner::Scene& scene, std::string& error,
                              const SceneLoadOptions& options = {}, std::string_view source = "");

// Reads and parses a file; the message starts with the path.
[[nodiscard]] bool loadSceneFile(const std::string& path, planner::Scene& scene, std::string& error,
                                 const SceneLoadOptions& options = {});

// Readable message for a failed planner::checkScene, naming the field and
// objects by id, e.g. "objects[2] 'chair' and objects[5] 'table' overlap at
// the start (0.0123 m^2)".
[[nodiscard]] std::string describeSceneIssue(const planner::Scene& scene, const planner::SceneIssue& issue);

// Scene to JSON text (one object per line, numbers in shortest round-trip
// form). Optional fields are written when they differ from the defaults.
[[nodiscard]] std::string sceneToJson(const planner::Scene& scene);
[[nodiscard]] bool saveSceneFile(const std::string& path, const planner::Scene& scene, std::string& error);

// Index of the object with this id, or -1.
[[nodiscard]] int findObject(const planner::Scene& scene, std::string_view id);

// Copies a name into a fixed Name; false when it does not fit.
[[nodiscard]] bool setName(planner::Name& name, std::string_view text);

}  // namespace namo::port::host
