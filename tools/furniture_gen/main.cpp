// namo_furniture_gen: writes furniture meshes, every part an axis-aligned
// box, as Wavefront OBJ into a directory (data/meshes/ in the repository):
// chairs with backs, stools and tables in several sizes. Model frame: the
// footprint centred on the origin, x across the front, y front to back,
// z up with the floor at 0 [m]. Usage:
//   namo_furniture_gen [--out data/meshes]
// The paper grasps at mesh vertices 0.5 to 1.0 m high: chairs have them
// on the back, tables at the top, stools (0.45 m) none.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "port/host/obj_mesh.hpp"

namespace {

using namo::geometry::Vec3;
using namo::port::host::ObjMesh;

// Adds the box [x0, x1] x [y0, y1] x [z0, z1], each face a grid of quads
// at most kCell on a side (two triangles each, outward), so that contacts,
// which are mesh vertices, can be found near any point of the outline as
// on a scanned mesh. Vertices on shared face edges repeat.
constexpr double kCell = 0.05;  // [m]

int cells(double length) { return std::max(1, static_cast<int>(std::ceil(length / kCell - 1e-9))); }

// One face: origin o, edge vectors u and v (u x v points outwards).
void addFace(ObjMesh& m, Vec3 o, Vec3 u, Vec3 v, int nu, int nv) {
  const auto b = static_cast<std::uint32_t>(m.vertices.size());
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      const double s = static_cast<double>(i) / nu;
      const double t = static_cast<double>(j) / nv;
      m.vertices.push_back({o.x + u.x * s + v.x * t, o.y + u.y * s + v.y * t, o.z + u.z * s + v.z * t});
    }
  }
  const auto row = static_cast<std::uint32_t>(nu + 1);
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const std::uint32_t k = b + static_cast<std::uint32_t>(j) * row + static_cast<std::uint32_t>(i);
      m.triangles.push_back({k, k + 1, k + row + 1});
      m.triangles.push_back({k, k + row + 1, k + row});
    }
  }
}

void addBox(ObjMesh& m, double x0, double y0, double z0, double x1, double y1, double z1) {
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  const double dz = z1 - z0;
  const int nx = cells(dx);
  const int ny = cells(dy);
  const int nz = cells(dz);
  addFace(m, {x0, y0, z0}, {0, dy, 0}, {dx, 0, 0}, ny, nx);  // bottom (-z)
  addFace(m, {x0, y0, z1}, {dx, 0, 0}, {0, dy, 0}, nx, ny);  // top (+z)
  addFace(m, {x0, y0, z0}, {dx, 0, 0}, {0, 0, dz}, nx, nz);  // front (-y)
  addFace(m, {x0, y1, z0}, {0, 0, dz}, {dx, 0, 0}, nz, nx);  // back (+y)
  addFace(m, {x0, y0, z0}, {0, 0, dz}, {0, dy, 0}, nz, ny);  // left (-x)
  addFace(m, {x1, y0, z0}, {0, dy, 0}, {0, 0, dz}, ny, nz);  // right (+x)
}

// Four square legs of side `leg` under a w x d top at height h.
void addLegs(ObjMesh& m, double w, double d, double h, double leg) {
  for (int k = 0; k < 4; ++k) {
    const double x = k & 1 ? w / 2 - leg : -w / 2;
    const double y = k & 2 ? d / 2 - leg : -d / 2;
    addBox(m, x, y, 0.0, x + leg, y + leg, h);
  }
}

// Seat at `seat` [m] on legs; with back > seat, a back rest along +y up to it.
ObjMesh chair(double w, double d, double seat, double back) {
  ObjMesh m;
  const double t = 0.04;  // seat and back thickness
  addLegs(m, w, d, seat - t, 0.04);
  addBox(m, -w / 2, -d / 2, seat - t, w / 2, d / 2, seat);
  if (back > seat) addBox(m, -w / 2, d / 2 - t, seat, w / 2, d / 2, back);
  return m;
}

ObjMesh table(double w, double d, double h) {
  ObjMesh m;
  addLegs(m, w, d, h - 0.04, 0.06);
  addBox(m, -w / 2, -d / 2, h - 0.04, w / 2, d / 2, h);
  return m;
}

struct Item {
  const char* name;
  ObjMesh mesh;
  const char* what;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write furniture meshes (parts as boxes) as OBJ files"};
  std::string out = "data/meshes";
  app.add_option("--out", out, "output directory (must exist)");
  CLI11_PARSE(app, argc, argv);
  const std::vector<Item> items = {
      {"chair_small", chair(0.40, 0.40, 0.42, 0.80), "chair 0.40 x 0.40 m, seat 0.42 m, back to 0.80 m"},
      {"chair", chair(0.50, 0.50, 0.45, 0.90), "chair 0.50 x 0.50 m, seat 0.45 m, back to 0.90 m"},
      {"chair_large", chair(0.60, 0.55, 0.47, 1.00), "chair 0.60 x 0.55 m, seat 0.47 m, back to 1.00 m"},
      {"stool", chair(0.35, 0.35, 0.45, 0.0), "stool 0.35 x 0.35 m, 0.45 m high (no vertex 0.5 to 1.0 m)"},
      {"stool_large", chair(0.50, 0.50, 0.45, 0.0), "stool 0.50 x 0.50 m, 0.45 m high (no vertex 0.5 to 1.0 m)"},
      {"table_small", table(0.80, 0.60, 0.72), "table 0.80 x 0.60 m, 0.72 m high"},
      {"table", table(1.20, 0.80, 0.75), "table 1.20 x 0.80 m, 0.75 m high"},
      {"table_large", table(1.40, 0.60, 0.75), "table 1.40 x 0.60 m, 0.75 m high"},
  };
  try {
    for (const Item& it : items) {
      const std::string path = out + "/" + it.name + ".obj";
      namo::port::host::writeObjFile(path, it.mesh,
                                     std::string(it.what) + "\nnamo_furniture_gen (tools/furniture_gen); model frame: "
                                                            "footprint centred on the origin, z up, floor z = 0 [m]");
      std::printf("%s: %zu vertices, %zu triangles\n", path.c_str(), it.mesh.vertices.size(), it.mesh.triangles.size());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "namo_furniture_gen: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
