#include "core/exec/plan_scene.hpp"

#include <cmath>

namespace namo::exec {

using common::Status;

namespace {

bool finitePose(const geometry::Pose2& T) { return std::isfinite(T.x) && std::isfinite(T.y) && std::isfinite(T.yaw); }

// Poses an object's mesh and puts its ground hull in the footprint; false:
// the hull does not fit one (the footprint then unspecified).
bool poseMesh(const planner::MeshView& start, const geometry::Pose2& motion, geometry::MeshWorkspace& ws,
              planner::MeshView& posed, planner::SceneObject& object) {
  posed = start;
  posed.T_world_model = motion.compose(start.T_world_model);
  geometry::Polygon hull;
  const Status s = geometry::uprightFootprint(start.vertices_model, start.count, posed.T_world_model, ws, hull);
  return s == Status::kOk && object.footprint.assign(hull.data(), hull.size()) == Status::kOk;
}

}  // namespace

bool hasMeshes(const planner::Scene& scene) {
  if (scene.meshes == nullptr) return false;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.meshes[i].count > 0) return true;
  }
  return false;
}

Status solvePlanScene(const PlanSceneInput& in, PlanSceneWorkspace& ws, PlanSceneResult& result) {
  if (in.scene == nullptr || in.motion_world == nullptr || result.scene == nullptr) return Status::kInvalidArgument;
  const planner::Scene& scene = *in.scene;
  const bool meshes = hasMeshes(scene);
  if (meshes && scene.objects.size() > limits::kMaxPlanMeshes) return Status::kCapacityExceeded;
  if (meshes && (ws.mesh == nullptr || result.meshes == nullptr)) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (!finitePose(in.motion_world[i])) return Status::kInvalidArgument;
  }
  planner::Scene& out = *result.scene;
  out = scene;
  out.meshes = meshes ? result.meshes : nullptr;
  out.robot.start = in.T_world_start;
  result.meshesPosed = 0;
  result.hullFallbacks = 0;
  for (std::size_t i = 0; i < out.objects.size(); ++i) {
    const planner::MeshView none;
    const planner::MeshView& start = meshes ? scene.meshes[i] : none;
    if (meshes) result.meshes[i] = start;
    if (!scene.objects[i].movable) continue;
    const geometry::Pose2& T = in.motion_world[i];
    planner::SceneObject& o = out.objects[i];
    if (start.count > 0) {
      ++result.meshesPosed;
      if (poseMesh(start, T, *ws.mesh, result.meshes[i], o)) continue;
      ++result.hullFallbacks;
      o.footprint = scene.objects[i].footprint;
    }
    for (std::size_t k = 0; k < o.footprint.size(); ++k) o.footprint[k] = T.apply(scene.objects[i].footprint[k]);
  }
  return Status::kOk;
}

}  // namespace namo::exec
