// Mesh vertex reduction on a voxel grid for object models: the result keeps
// at least one vertex in every voxel (default 0.5 m) that the surface passes
// through, and at most one per voxel. Hulls and contact points computed from
// the result therefore differ from the original's by less than a voxel
// diagonal, at a fraction of the vertices.
//
// Method: vertex clustering plus surface samples. A voxel that holds original
// vertices keeps the one nearest their mean (faces are re-indexed onto these
// representatives, degenerate and duplicate faces dropped). A voxel the
// surface crosses without holding a vertex gets a sample: each triangle is
// clipped exactly against every voxel of its bounding box (closed box,
// Sutherland-Hodgman), and the clipped polygon's centroid, a surface point
// inside the voxel, becomes that voxel's vertex (faceless).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <set>

#include "port/host/obj_mesh.hpp"

namespace namo::tools::mesh_prep {

using VoxelKey = std::array<std::int64_t, 3>;  // floor(p / voxel) per axis

struct VoxelReduceSettings {
  double voxel = 0.5;  // [m] edge of the cubic voxels, grid anchored at the origin
};

struct VoxelReduceStats {
  std::size_t inputVertices = 0;
  std::size_t inputTriangles = 0;
  std::size_t outputVertices = 0;
  std::size_t outputTriangles = 0;
  std::size_t touchedVoxels = 0;  // voxels the surface (or a vertex) meets
  std::size_t samplesAdded = 0;   // vertices created inside vertex-free voxels
};

[[nodiscard]] VoxelKey voxelOf(const geometry::Vec3& p, double voxel);

// Voxels whose closed box a triangle's clipped part has its centroid in
// (the definition of "touched" the reduction uses), plus voxels of vertices.
[[nodiscard]] std::set<VoxelKey> touchedVoxels(const port::host::ObjMesh& mesh, double voxel);

// Throws std::invalid_argument when voxel is not positive and finite.
[[nodiscard]] port::host::ObjMesh voxelReduce(const port::host::ObjMesh& mesh,
                                              const VoxelReduceSettings& settings,
                                              VoxelReduceStats* stats = nullptr);

}  // namespace namo::tools::mesh_prep
