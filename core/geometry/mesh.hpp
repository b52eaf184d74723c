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

// --- upright meshes: pose-independent work done once ------------------------
// An object that stands upright (model z along world z) has a world hull
// that is its model-frame hull placed by the planar pose, and contacts at
// the same mesh vertices the direct computation picks; so the projection,
// hull, BFP and the grouping of vertices by x-y are done once per mesh and a
// frame costs O(hull + columns) instead of O(vertices) transformed.

// The mesh dropped onto its model x-y plane, hulled as projectMeshHull does
// (BFP or exact, simplified), and the mesh's extent (what a tilt can move).
struct UprightHull {
  Polygon hull_model;
  MeshProjectionResult projection;
  double radiusXy = 0.0;  // [m] max |(x, y)| of a vertex, model frame
  double maxAbsZ = 0.0;   // [m] max |z| of a vertex, model frame
};

// projectMeshHull at the identity pose, plus the extent. Errors as
// projectMeshHull.
[[nodiscard]] common::Status prepareUprightHull(const Vec3* vertices_model, std::size_t count,
                                                const MeshProjectionSettings& settings, MeshWorkspace& workspace,
                                                UprightHull& hull);

// hull_world = the hull of hull_model's vertices placed at the planar pose
// (re-hulled, so it starts at its lowest-x vertex as projectMeshHull's does
// and rounding cannot leave it non-convex).
[[nodiscard]] common::Status placeUprightHull(const PolygonBase& hull_model, const Pose2& T_world_model,
                                              PolygonBase& hull_world);

// The footprint of a mesh standing upright at a planar pose: its exact
// (unsimplified) model-frame ground hull, placed by the pose. Scene files'
// objects with a mesh and the executive's replans take it, so both have the
// same bits for the same pose; unlike the exact hull of the placed vertices,
// a turn by a few mrad (tracker noise) leaves the straight sides of a box-part
// mesh straight instead of splitting them at the vertices along them.
// Errors as projectMeshHull and placeUprightHull.
[[nodiscard]] common::Status uprightFootprint(const Vec3* vertices_model, std::size_t count,
                                              const Pose2& T_world_model, MeshWorkspace& workspace,
                                              PolygonBase& hull_world);

// Mesh vertices with the same model x-y: whichever of them are in the band,
// the contact rule sees one point, so the search runs over columns.
// ids[first .. first + count) are the column's vertex ids, ascending.
struct MeshColumn {
  Vec2 xy_model;
  std::uint32_t first = 0;
  std::uint32_t count = 0;
};

// The columns of every vertex, sorted by x then y, appended to ids and
// columns. kCapacityExceeded when ids or columns run out (both then back at
// their sizes on entry); kInvalidArgument on a non-finite vertex or a null
// mesh; kCapacityExceeded when count > kMaxMeshVertices.
[[nodiscard]] common::Status buildMeshColumns(const Vec3* vertices_model, std::size_t count,
                                              common::VectorBase<std::uint16_t>& ids,
                                              common::VectorBase<MeshColumn>& columns);

// contactPoints for the mesh at Pose3::fromPose2(T_world_model, z), over its
// buildMeshColumns: the same contacts bit for bit (per column its lowest
// in-band vertex, ties between columns to the lowest vertex id).
[[nodiscard]] common::Status contactPointsUpright(const PolygonBase& hull_world, const Vec3* vertices_model,
                                                  const MeshColumn* columns, std::size_t columnCount,
                                                  const std::uint16_t* ids, const Pose2& T_world_model, double z,
                                                  const ContactSettings& settings, MeshWorkspace& workspace,
                                                  common::VectorBase<Vec3>& contacts_world);

}  // namespace namo::geometry
