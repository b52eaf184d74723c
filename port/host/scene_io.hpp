// Scene files (*.scene.json, ../shared/spec/scene-plan.md version 1) to and
// from planner::Scene. Host only. Every failure is a message naming the
// field, e.g. "objects[3].footprint[2]: expected [x, y] numbers"; nothing
// throws out of these functions.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/vec2.hpp"
#include "core/geometry/vec3.hpp"

#include "core/planner/scene.hpp"
#include "core/planner/scene_check.hpp"

namespace namo::port::host {

struct SceneLoadOptions {
  // Run planner::checkScene (overlaps, robot inside an object, goal outside
  // the bounds, ...). Off only for tools that repair scenes.
  bool validate = true;
  planner::SceneCheckSettings check;
};

// What a scene file says about an object beyond planner::SceneObject
// (spec/scene-plan.md, "Objects with a mesh"): its mesh, pose and friction.
struct ObjectExtras {
  std::string mesh;                            // OBJ path as written (relative to the scene file); empty: none
  std::string meshPath;                        // the OBJ as opened (mesh resolved against the scene file's folder)
  geometry::Pose2 T_world_model;               // with a mesh
  std::vector<geometry::Vec3> vertices_model;  // the OBJ's vertices [m]
  double friction = 0.1;                       // sliding friction with the floor (spec default)
  // A mesh vertex lies 0.5 to 1.0 m high (world z): the object can be
  // grasped by the paper's contact rule. True for objects without a mesh.
  bool graspable = true;
  // Movable in the file but not graspable: loaded as fixed (movable false),
  // since no plan may manipulate it.
  bool leftFixed = false;
};

// Parses JSON text into `scene` (which is cleared first). Returns true, or
// false with `error` set. `source` prefixes messages (a file name).
// Mesh paths resolve against the directory of `source`; extras, when
// given, receives one entry per object.
[[nodiscard]] bool parseScene(std::string_view text, planner::Scene& scene, std::string& error,
                              const SceneLoadOptions& options = {}, std::string_view source = "",
                              std::vector<ObjectExtras>* extras = nullptr);

// Reads and parses a file; the message starts with the path.
[[nodiscard]] bool loadSceneFile(const std::string& path, planner::Scene& scene, std::string& error,
                                 const SceneLoadOptions& options = {}, std::vector<ObjectExtras>* extras = nullptr);

// Scene::meshes for the extras' meshes (one per object; count 0 without a
// mesh). Valid while `extras` lives and is not changed.
[[nodiscard]] std::vector<planner::MeshView> meshViews(const std::vector<ObjectExtras>& extras);

// Readable message for a failed planner::checkScene, naming the field and
// objects by id, e.g. "objects[2] 'chair' and objects[5] 'table' overlap at
// the start (0.0123 m^2)".
[[nodiscard]] std::string describeSceneIssue(const planner::Scene& scene, const planner::SceneIssue& issue);

// Scene to JSON text (one object per line, numbers in shortest round-trip
// form). Optional fields are written when they differ from the defaults.
[[nodiscard]] std::string sceneToJson(const planner::Scene& scene);
// The same with each object's extras (one per object, as loaded): its mesh
// path as given there, pose and friction, and "movable": true for an object
// the loader left fixed; read back, it loads as the scene it came from did.
[[nodiscard]] std::string sceneToJson(const planner::Scene& scene, const std::vector<ObjectExtras>& extras);
[[nodiscard]] bool saveSceneFile(const std::string& path, const planner::Scene& scene, std::string& error);

// Index of the object with this id, or -1.
[[nodiscard]] int findObject(const planner::Scene& scene, std::string_view id);

// Copies a name into a fixed Name; false when it does not fit.
[[nodiscard]] bool setName(planner::Name& name, std::string_view text);

}  // namespace namo::port::host
