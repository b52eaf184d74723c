// libFuzzer target for the OBJ mesh reader (port/host/obj_mesh): any bytes
// must give a mesh or a std::runtime_error "name:line: what", never a crash
// or a hang; every face index must name a vertex, every vertex be finite,
// and a mesh must survive a write/read round trip unchanged.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "port/host/obj_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace namo;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  port::host::ObjMesh mesh;
  try {
    mesh = port::host::readObj(in, "fuzz.obj");
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind("fuzz.obj:", 0) != 0) __builtin_trap();
    return 0;
  }
  for (const auto& v : mesh.vertices) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) __builtin_trap();
  }
  for (const auto& t : mesh.triangles) {
    for (std::uint32_t i : t) {
      if (i >= mesh.vertices.size()) __builtin_trap();
    }
  }
  std::ostringstream out;
  port::host::writeObj(out, mesh, "");
  std::istringstream back(out.str());
  const port::host::ObjMesh again = port::host::readObj(back, "again.obj");
  if (again.vertices.size() != mesh.vertices.size() || again.triangles != mesh.triangles) __builtin_trap();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (again.vertices[i].x != mesh.vertices[i].x || again.vertices[i].y != mesh.vertices[i].y ||
        again.vertices[i].z != mesh.vertices[i].z) {
      __builtin_trap();
    }
  }
  return 0;
}
