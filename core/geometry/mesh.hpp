// From an object's mesh to what the planner needs: the ground-plane hull of
// the posed mesh (footprint) and the contact points of paper section 4.4.
// Mesh vertices are in the model frame [m]; outputs in the world frame [m].
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/hull.hpp"
#include "core/geometry/polygon.hpp"
#include "core/geometry/vec3.hpp"

namespace namo::geometry {

using ContactPoints = common::FixedVector<Vec3, limits::kMaxContactPoints>;

struct MeshProjectionSettings {
  // true: BFP approximate hull (O(n + k), bound reported); false: exact hull.
  bool approximate = true;
  BfpSettings bfp;
  // simplifyConvex tolerance [m] applied to the hull (0: off). Removes the
  // nearly collinear vertices rounding leaves on straight sides of a rotated
  // mesh, which would otherwise multiply into C-space vertices; added to
  // the bound.
  double simplifyTolerance = 1e-4;
};

struct MeshProjectionResult {
  // Every projected vertex is within this distance [m] of the hull: BFP
  // bound plus simplifyTolerance (0 for an exact, unsimplified hull).
  double bound = 0.0;
  std::size_t strips = 0;  // BFP strips used (0 exact)
};

// Projected points and hull scratch (about 115 KiB), caller-owned; firmware
// allocates it statically. The exact hull sorts `projected` in place.
struct MeshWorkspace {
  Vec2 projected[limits::kMaxMeshVertices];
  std::uint32_t index[limits::kMaxMeshVertices];  // contact search: band vertex ids
  BfpWorkspace bfp;
  common::FixedVector<Vec2, 2 * limits::kMaxBfpStrips + 8> scratch;  // hull before simplification
};

// Ground hull of the mesh at pose T_world_model: every vertex mapped to the
// world, dropped onto z = 0, hulled, simplified. Errors as convexHull
// (kCapacityExceeded also when count > kMaxMeshVertices).
[[nodiscard]] common::Status projectMeshHull(const Vec3* vertices_model, std::size_t count,
                                             const Pose3& T_world_model,
                                             const MeshProjectionSettings& settings,
                                             MeshWorkspace& workspace, PolygonBase& hull_world,
                                             MeshProjectionResult& result);
// Planar pose plus model origin height z [m] (objects standing on the floor).
[[nodiscard]] common::Status projectMeshHull(const Vec3* vertices_model, std::size_t count,
                                             const Pose2& T_world_model, double z,
                                             const MeshProjectionSettings& settings,
                                             MeshWorkspace& workspace, PolygonBase& hull_world,
                                             MeshProjectionResult& result);

// The paper's contact rule for one reference point (section 4.4): the mesh
// vertex (world frame) nearest ref_world in x-y among those whose world z
// lies in [minHeight, maxHeight]; ties keep the lowest vertex index.
// kNotFound when no vertex is in the band (the object cannot be grasped),
// kInvalidArgument on a non-finite vertex or count > 0 with no vertices.
[[nodiscard]] common::Status nearestBandVertex(const Vec3* vertices_model, std::size_t count,
                                               const Pose3& T_world_model, double minHeight, double maxHeight,
                                               const Vec2& ref_world, Vec3* vertex_world);

// Least distance [m] from p_world to a posed mesh vertex whose world z lies
// in [minHeight, maxHeight]; +inf when none does (or count is 0).
[[nodiscard]] double bandVertexDistance(const Vec3* vertices_model, std::size_t count, const Pose3& T_world_model,
                                        double minHeight, double maxHeight, const Vec3& p_world);

struct ContactSettings {
  double spacing = 0.2;     // [m] arc length between reference points on the hull
  double minHeight = 0.5;   // [m] world z band of graspable vertices
  double maxHeight = 1.0;   // [m]
  std::size_t startVertex = 0;  // hull vertex where the walk starts
};

// Contact candidates (paper 4.4): walk the hull perimeter CCW from
// startVertex, a reference point every `spacing` (the first at the vertex),
// and for each the mesh vertex nearest in x-y among those with z in
// [minHeight, maxHeight], as nearestBandVertex but over the band gathered
// once. Ties keep the lowest vertex index. One contact
// per reference point, in walk order (the same mesh vertex may repeat).
//   kInvalidArgument  hull has < 2 vertices, a non-finite input, spacing <= 0,
//                     minHeight > maxHeight, startVertex >= hull size
//   kNotFound         no vertex in the height band
//   kCapacityExceeded count > kMaxMeshVertices or more reference points than
//                     contacts can hold (contacts left empty)
[[nodiscard]] common::Status contactPoints(const PolygonBase& hull_world,
                                           const Vec3* vertices_model, std::size_t count,
                                           const Pose3& T_world_model,
                                           const ContactSettings& settings,
                                           MeshWorkspace& workspace,
                                           common::VectorBase<Vec3>& contacts_world);

}  // namespace namo::geometry
