// The MuJoCo model of a NAMO scene: the JVRC-1 MJCF (data/robots/jvrc1_mj,
// unchanged) on a floor, with every scene object built from its footprint:
//   - a static object is a fixed mesh geom, the footprint's convex hull (the
//     planner's shape) extruded from zMin to zMax;
//   - a movable object is a free body with the scene's mass (defaultMass_kg
//     when the scene gives none), the same extrusion as its collision shape,
//     standing on four caster spheres near its corners. Only the casters
//     touch the floor, with casterFriction (MuJoCo's higher geom priority
//     makes it the contact's friction): a pushed or pulled object slides
//     with a resistance of casterFriction x its weight, as the kinematic
//     plant's objects do.
//   - for every movable object and hand, an inactive weld (MuJoCo equality
//     constraint) between the hand's wrist link and the object: the plant's
//     grasp model switches it on and off (mujoco_plant.hpp).
// Contact filtering: the robot collides with itself (as its MJCF says), the
// floor, and every object; objects collide with each other and the static
// ones, but their bodies not with the floor (the casters carry them).
// The MJCF and its meshes are read from robotDir into a MuJoCo virtual file
// system, with the generated scene file that includes the robot's, so no
// file is written. Host only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/planner/scene.hpp"

namespace namo::sim_host::mujoco {

struct SceneModelSettings {
  std::string robotDir;             // holds xml/jvrc1.xml and meshes/ (data/robots/jvrc1_mj)
  double floorFriction = 1.0;       // sliding friction of the floor with the feet (MuJoCo's default)
  double casterFriction = 0.1;      // an object's casters on the floor (the kinematic plant's caster friction)
  double casterRadius_m = 0.025;
  double casterInset_m = 0.04;      // caster centres this far inside the hull's corners
  double defaultMass_kg = 5.0;      // for movable objects whose scene mass is 0 (as the kinematic plant)
  double objectFriction = 0.5;      // hands, feet and objects against objects
  // A grasp rail around each movable object, felt by the hands only (the
  // kinematic plant's rail at the planner's 0.7 m contact height): a ledge
  // along each hull edge, its top the contact height less the hand's depth
  // below the wrist frame the grasp places (JVRC-1's fingers at the grasp
  // pose: 0.12-0.15 m below the wrist origin, measured), so the wrist comes
  // to rest on the contact height. railWidth_m 0: no rail.
  double railContactHeight_m = 0.7;
  double railHandDepth_m = 0.15;
  double railWidth_m = 0.06;        // out from the outline
  double railThickness_m = 0.02;
};

// The collision bit of the rails; only the hands' geoms have it in their affinity.
constexpr int kRailContype = 16;

// Ids of what the plant reads and switches, from a built model.
struct SceneIds {
  std::vector<int> objectBody;      // per scene object: its free body, -1 for a static one
  std::vector<int> objectGeom;      // per scene object: its collision mesh geom
  std::vector<int> weld[2];         // [side][object]: the weld equality, -1 for a static one
  int floorGeom = -1;
};

// The scene as MJCF text (it includes "jvrc1.xml").
[[nodiscard]] std::string sceneXml(const planner::Scene& scene, const SceneModelSettings& settings);

// Loads the robot files and the scene into a model (the caller frees it with
// mj_deleteModel). nullptr with *error saying what (a missing file, MuJoCo's
// own message).
[[nodiscard]] mjModel* buildSceneModel(const planner::Scene& scene, const SceneModelSettings& settings,
                                       SceneIds* ids, std::string* error);

// The body name of scene object i ("obj_<i>"), the names MuJoCo knows it by.
[[nodiscard]] std::string objectBodyName(std::size_t i);

}  // namespace namo::sim_host::mujoco
