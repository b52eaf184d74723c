// tools/mesh_prep (voxel reduction) and port/host/obj_mesh on a generated
// table mesh. HOST_ONLY: host tool code.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "port/host/obj_mesh.hpp"
#include "tools/mesh_prep/voxel_reduce.hpp"

namespace namo::tools::mesh_prep {
namespace {

using geometry::Vec3;
using port::host::ObjMesh;

// Grid-tessellated parallelogram origin + [0, 1] u + [0, 1] v, step cells.
void addPatch(ObjMesh& m, Vec3 origin, Vec3 u, Vec3 v, int nu, int nv) {
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      m.vertices.push_back(origin + u * (static_cast<double>(i) / nu) + v * (static_cast<double>(j) / nv));
    }
  }
  const auto row = static_cast<std::uint32_t>(nu + 1);
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const std::uint32_t a = base + static_cast<std::uint32_t>(j) * row + static_cast<std::uint32_t>(i);
      m.triangles.push_back({a, a + 1, a + row + 1});
      m.triangles.push_back({a, a + row + 1, a + row});
    }
  }
}

// A 1.6 m x 0.8 m table, 0.76 m high, finely tessellated (5 cm), plus one
// large slanted triangle without interior vertices: a voxel-coverage trap.
ObjMesh makeTable() {
  ObjMesh m;
  addPatch(m, {0, 0, 0.76}, {1.6, 0, 0}, {0, 0.8, 0}, 32, 16);  // top
  addPatch(m, {0, 0, 0.72}, {0, 0.8, 0}, {1.6, 0, 0}, 16, 32);  // underside
  const double legs[4][2] = {{0.02, 0.02}, {1.53, 0.02}, {1.53, 0.73}, {0.02, 0.73}};
  for (const auto& l : legs) {
    const Vec3 o{l[0], l[1], 0.0};
    addPatch(m, o, {0.05, 0, 0}, {0, 0, 0.72}, 1, 15);
    addPatch(m, o + Vec3{0.05, 0, 0}, {0, 0.05, 0}, {0, 0, 0.72}, 1, 15);
    addPatch(m, o + Vec3{0.05, 0.05, 0}, {-0.05, 0, 0}, {0, 0, 0.72}, 1, 15);
    addPatch(m, o + Vec3{0, 0.05, 0}, {0, -0.05, 0}, {0, 0, 0.72}, 1, 15);
  }
  const auto b = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.push_back({-1.0, -1.0, 0.1});
  m.vertices.push_back({3.0, -0.7, 0.4});
  m.vertices.push_back({-0.8, 2.2, 1.9});
  m.triangles.push_back({b, b + 1, b + 2});
  return m;
}

// Voxels hit by a dense barycentric sampling of every triangle (an
// independent notion of "the surface passes through").
std::set<VoxelKey> sampledVoxels(const ObjMesh& m, double voxel) {
  std::set<VoxelKey> out;
  for (const auto& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]];
    const Vec3 b = m.vertices[t[1]];
    const Vec3 c = m.vertices[t[2]];
    const int n = 120;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const double u = static_cast<double>(i) / n;
        const double v = static_cast<double>(j) / n;
        out.insert(voxelOf(a + (b - a) * u + (c - a) * v, voxel));
      }
    }
  }
  return out;
}

TEST(MeshPrep, ReducesVerticesAndKeepsEveryTouchedVoxel) {
  const ObjMesh table = makeTable();
  VoxelReduceStats stats;
  const ObjMesh reduced = voxelReduce(table, {0.5}, &stats);
  std::printf("mesh_prep: %zu -> %zu vertices (%zu samples), %zu -> %zu triangles, %zu voxels\n",
              stats.inputVertices, stats.outputVertices, stats.samplesAdded, stats.inputTriangles,
              stats.outputTriangles, stats.touchedVoxels);
  EXPECT_EQ(stats.inputVertices, table.vertices.size());
  EXPECT_EQ(stats.outputVertices, reduced.vertices.size());
  EXPECT_LT(reduced.vertices.size() * 10, table.vertices.size());
  EXPECT_GT(stats.samplesAdded, 5u);  // the big triangle's vertex-free voxels
  // At most one vertex per voxel...
  std::map<VoxelKey, int> perVoxel;
  for (const Vec3& v : reduced.vertices) ++perVoxel[voxelOf(v, 0.5)];
  for (const auto& [key, count] : perVoxel) EXPECT_EQ(count, 1);
  // ...and at least one in every voxel the surface passes through.
  const std::set<VoxelKey> sampled = sampledVoxels(table, 0.5);
  for (const VoxelKey& k : sampled) {
    EXPECT_EQ(perVoxel.count(k), 1u) << k[0] << " " << k[1] << " " << k[2];
  }
  EXPECT_EQ(reduced.vertices.size(), touchedVoxels(table, 0.5).size());
  EXPECT_GE(reduced.vertices.size(), sampled.size());
  // Faces refer to kept vertices only.
  for (const auto& t : reduced.triangles) {
    for (std::uint32_t i : t) EXPECT_LT(i, reduced.vertices.size());
  }
  // Deterministic.
  const ObjMesh again = voxelReduce(table, {0.5});
  ASSERT_EQ(again.vertices.size(), reduced.vertices.size());
  for (std::size_t i = 0; i < again.vertices.size(); ++i) EXPECT_EQ(again.vertices[i], reduced.vertices[i]);
  EXPECT_THROW((void)voxelReduce(table, {0.0}), std::invalid_argument);
}

TEST(ObjMesh, RoundTripAndFaceForms) {
  const ObjMesh table = makeTable();
  std::stringstream ss;
  port::host::writeObj(ss, table, "generated table\nsecond line");
  const ObjMesh back = port::host::readObj(ss, "roundtrip");
  ASSERT_EQ(back.vertices.size(), table.vertices.size());
  for (std::size_t i = 0; i < back.vertices.size(); ++i) ASSERT_EQ(back.vertices[i], table.vertices[i]);
  ASSERT_EQ(back.triangles, table.triangles);

  std::istringstream in(
      "# quad and relative indices\n"
      "o thing\nv 0 0 0\nv 1 0 0 1.0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
      "f 1/1/1 2//1 3/1 4   # quad\r\n"
      "f -4 -3 -1\n");
  const ObjMesh m = port::host::readObj(in, "inline");
  ASSERT_EQ(m.vertices.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
  EXPECT_EQ(m.triangles[2], (std::array<std::uint32_t, 3>{0, 1, 3}));
  std::istringstream badIndex("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 5\n");
  EXPECT_THROW((void)port::host::readObj(badIndex, "bad"), std::runtime_error);
  std::istringstream badNumber("v 0 nan 0\n");
  EXPECT_THROW((void)port::host::readObj(badNumber, "bad"), std::runtime_error);
  std::istringstream shortFace("v 0 0 0\nv 1 0 0\nf 1 2\n");
  EXPECT_THROW((void)port::host::readObj(shortFace, "bad"), std::runtime_error);
}

}  // namespace
}  // namespace namo::tools::mesh_prep
