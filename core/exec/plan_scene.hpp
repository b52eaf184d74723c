// The planner's scene from the executive's belief: what `namo plan` is given
// for a scene file with every object at its estimated pose (paper section 4
// in the loop). A footprint object's start footprint is moved by its
// estimated motion. A mesh object (Scene::meshes) is posed at
// motion * T_world_model(start); its footprint is the mesh's upright
// footprint there (geometry::uprightFootprint, as the scene loader has it),
// and its
// contacts are the posed mesh's vertices 0.5 to 1.0 m high (the planner's
// rule, through the scene's MeshView). Static objects stay as given.
#pragma once

#include <cstddef>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/mesh.hpp"
#include "core/geometry/vec2.hpp"
#include "core/planner/scene.hpp"

namespace namo::exec {

struct PlanSceneInput {
  const planner::Scene* scene = nullptr;          // the run's scene: start poses, meshes optional
  const geometry::Pose2* motion_world = nullptr;  // per object: its estimated motion since the start
  geometry::Pose2 T_world_start;                  // the plan's robot start
};

// Caller-owned. mesh: needed only when the scene has a mesh (115 KiB, host).
struct PlanSceneWorkspace {
  geometry::MeshWorkspace* mesh = nullptr;
};

struct PlanSceneResult {
  planner::Scene* scene = nullptr;  // written; its meshes point at `meshes`
  planner::MeshView* meshes = nullptr;  // caller's array of kMaxPlanMeshes (may be null without meshes)
  std::size_t meshesPosed = 0;
  // Mesh objects whose placed hull did not fit a footprint (a scene file
  // with such a mesh is refused, so none at the start): they keep their
  // start footprint moved by the motion, the same hull up to rounding.
  std::size_t hullFallbacks = 0;
};

// True when some object of the scene has a mesh.
[[nodiscard]] bool hasMeshes(const planner::Scene& scene);

//   kInvalidArgument   a null input, a mesh scene without a mesh workspace or
//                      mesh array, a non-finite motion
//   kCapacityExceeded  a mesh scene of more than kMaxPlanMeshes objects
[[nodiscard]] common::Status solvePlanScene(const PlanSceneInput& input, PlanSceneWorkspace& workspace,
                                            PlanSceneResult& result);

}  // namespace namo::exec
