#include "tools/mesh_prep/voxel_reduce.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

namespace namo::tools::mesh_prep {
namespace {

using geometry::Vec3;
using port::host::ObjMesh;

double axis(const Vec3& p, int a) { return a == 0 ? p.x : (a == 1 ? p.y : p.z); }

// Clips a convex polygon against the closed half-space sign * (p[a] - c) >= 0.
void clipAxis(std::vector<Vec3>& poly, int a, double c, double sign, std::vector<Vec3>& tmp) {
  tmp.clear();
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = poly[i];
    const Vec3& q = poly[(i + 1) % n];
    const double dp = sign * (axis(p, a) - c);
    const double dq = sign * (axis(q, a) - c);
    if (dp >= 0.0) tmp.push_back(p);
    if ((dp > 0.0 && dq < 0.0) || (dp < 0.0 && dq > 0.0)) {
      const double t = dp / (dp - dq);
      Vec3 x = p + (q - p) * t;
      // Put the crossing exactly on the plane (rounding could leave it a
      // hair outside and lose thin slivers in the next clip).
      if (a == 0) x.x = c;
      if (a == 1) x.y = c;
      if (a == 2) x.z = c;
      tmp.push_back(x);
    }
  }
  poly.swap(tmp);
}

// For every voxel the triangle meets: a surface point inside that voxel.
template <class Visit>
void forEachVoxelOfTriangle(const Vec3& a, const Vec3& b, const Vec3& c, double voxel, Visit visit) {
  const VoxelKey ka = voxelOf(a, voxel);
  const VoxelKey kb = voxelOf(b, voxel);
  const VoxelKey kc = voxelOf(c, voxel);
  VoxelKey lo{};
  VoxelKey hi{};
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::min({ka[i], kb[i], kc[i]});
    hi[i] = std::max({ka[i], kb[i], kc[i]});
  }
  std::vector<Vec3> poly;
  std::vector<Vec3> tmp;
  for (std::int64_t ix = lo[0]; ix <= hi[0]; ++ix) {
    for (std::int64_t iy = lo[1]; iy <= hi[1]; ++iy) {
      for (std::int64_t iz = lo[2]; iz <= hi[2]; ++iz) {
        const VoxelKey key{ix, iy, iz};
        poly.assign({a, b, c});
        for (int ax = 0; ax < 3 && !poly.empty(); ++ax) {
          const double l = static_cast<double>(key[ax]) * voxel;
          const double h = static_cast<double>(key[ax] + 1) * voxel;
          clipAxis(poly, ax, l, 1.0, tmp);
          if (!poly.empty()) clipAxis(poly, ax, h, -1.0, tmp);
        }
        if (poly.empty()) continue;
        Vec3 m{};
        for (const Vec3& p : poly) m = m + p;
        m = m * (1.0 / static_cast<double>(poly.size()));
        // Clamp into the closed box against rounding; a centroid on the upper
        // face means the part lies in that face: the neighbour owns it.
        const double los[3] = {static_cast<double>(ix) * voxel, static_cast<double>(iy) * voxel,
                               static_cast<double>(iz) * voxel};
        m.x = std::clamp(m.x, los[0], los[0] + voxel);
        m.y = std::clamp(m.y, los[1], los[1] + voxel);
        m.z = std::clamp(m.z, los[2], los[2] + voxel);
        if (voxelOf(m, voxel) != key) continue;
        visit(key, m);
      }
    }
  }
}

}  // namespace

VoxelKey voxelOf(const Vec3& p, double voxel) {
  return {static_cast<std::int64_t>(std::floor(p.x / voxel)),
          static_cast<std::int64_t>(std::floor(p.y / voxel)),
          static_cast<std::int64_t>(std::floor(p.z / voxel))};
}

std::set<VoxelKey> touchedVoxels(const ObjMesh& mesh, double voxel) {
  std::set<VoxelKey> out;
  for (const Vec3& v : mesh.vertices) out.insert(voxelOf(v, voxel));
  for (const auto& t : mesh.triangles) {
    forEachVoxelOfTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]], voxel,
                           [&](const VoxelKey& k, const Vec3&) { out.insert(k); });
  }
  return out;
}

ObjMesh voxelReduce(const ObjMesh& mesh, const VoxelReduceSettings& settings, VoxelReduceStats* stats) {
  const double voxel = settings.voxel;
  if (!(voxel > 0.0) || !std::isfinite(voxel)) throw std::invalid_argument("voxel must be > 0");
  // 1. Cluster original vertices per voxel; keep the one nearest the mean.
  struct Cluster {
    Vec3 sum{};
    std::size_t count = 0;
    std::size_t best = 0;
    bool sample = false;
    Vec3 samplePoint{};
  };
  std::map<VoxelKey, Cluster> clusters;
  std::vector<VoxelKey> keyOf(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    keyOf[i] = voxelOf(mesh.vertices[i], voxel);
    Cluster& c = clusters[keyOf[i]];
    c.sum = c.sum + mesh.vertices[i];
    ++c.count;
  }
  std::map<VoxelKey, double> bestD2;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    Cluster& c = clusters[keyOf[i]];
    const Vec3 d = mesh.vertices[i] - c.sum * (1.0 / static_cast<double>(c.count));
    const double d2 = d.x * d.x + d.y * d.y + d.z * d.z;
    auto it = bestD2.find(keyOf[i]);
    if (it == bestD2.end() || d2 < it->second) {  // ties: lowest index
      bestD2[keyOf[i]] = d2;
      c.best = i;
    }
  }
  // 2. Voxels the surface crosses without a vertex: one surface sample each.
  std::size_t samples = 0;
  for (const auto& t : mesh.triangles) {
    forEachVoxelOfTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]], voxel,
                           [&](const VoxelKey& k, const Vec3& p) {
                             auto it = clusters.find(k);
                             if (it != clusters.end()) return;
                             Cluster c;
                             c.sample = true;
                             c.samplePoint = p;
                             clusters.emplace(k, c);
                             ++samples;
                           });
  }
  // 3. Output in voxel order (deterministic); faces onto representatives.
  ObjMesh out;
  std::map<VoxelKey, std::uint32_t> outIndex;
  for (const auto& [key, c] : clusters) {
    outIndex[key] = static_cast<std::uint32_t>(out.vertices.size());
    out.vertices.push_back(c.sample ? c.samplePoint : mesh.vertices[c.best]);
  }
  std::set<std::array<std::uint32_t, 3>> seen;
  for (const auto& t : mesh.triangles) {
    const std::array<std::uint32_t, 3> r{outIndex[keyOf[t[0]]], outIndex[keyOf[t[1]]],
                                         outIndex[keyOf[t[2]]]};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    std::array<std::uint32_t, 3> sorted = r;
    std::sort(sorted.begin(), sorted.end());
    if (!seen.insert(sorted).second) continue;
    out.triangles.push_back(r);
  }
  if (stats != nullptr) {
    stats->inputVertices = mesh.vertices.size();
    stats->inputTriangles = mesh.triangles.size();
    stats->outputVertices = out.vertices.size();
    stats->outputTriangles = out.triangles.size();
    stats->touchedVoxels = clusters.size();
    stats->samplesAdded = samples;
  }
  return out;
}

}  // namespace namo::tools::mesh_prep
