// Host reader and writer for Wavefront OBJ meshes (vertices and faces only):
//   v x y z [w]         vertex [m] in the model frame (w, colours ignored)
//   f i j k ...         face; i may be "i", "i/t", "i//n" or "i/t/n", 1-based,
//                       negative = relative to the last vertex; polygons are
//                       fan-triangulated
// Other statements (vt, vn, o, g, s, usemtl, mtllib, l, p) are skipped.
// Errors throw std::runtime_error "<name>:<line>: <what>".
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "core/geometry/vec3.hpp"

namespace namo::port::host {

struct ObjMesh {
  std::vector<geometry::Vec3> vertices;                 // model frame [m]
  std::vector<std::array<std::uint32_t, 3>> triangles;  // 0-based vertex indices
};

[[nodiscard]] ObjMesh readObj(std::istream& in, const std::string& name);
[[nodiscard]] ObjMesh readObjFile(const std::string& path);

// Writes "v" lines with round-trip precision (%.17g), then "f" lines
// (1-based); comment lines (may be empty) go first, each prefixed "# ".
void writeObj(std::ostream& out, const ObjMesh& mesh, const std::string& comment);
void writeObjFile(const std::string& path, const ObjMesh& mesh, const std::string& comment);

}  // namespace namo::port::host
