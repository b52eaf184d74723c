#include "port/host/obj_mesh.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "port/host/atomic_file.hpp"
#include "port/host/text.hpp"

namespace namo::port::host {
namespace {

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& what) {
  throw std::runtime_error(name + ":" + std::to_string(line) + ": " + what);
}

double parseDouble(const std::string& tok, const std::string& name, std::size_t line) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (end == tok.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    fail(name, line, "bad number " + inQuotes(tok));
  }
  return v;
}

// Vertex index of a face token ("i", "i/t", "i//n", "i/t/n") as 0-based.
std::uint32_t parseIndex(const std::string& tok, std::size_t vertexCount, const std::string& name,
                         std::size_t line) {
  const std::string head = tok.substr(0, tok.find('/'));
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(head.c_str(), &end, 10);
  if (head.empty() || *end != '\0' || errno == ERANGE || v == 0) {
    fail(name, line, "bad face index " + inQuotes(tok));
  }
  const long long count = static_cast<long long>(vertexCount);
  const long long idx = v > 0 ? v - 1 : count + v;
  if (idx < 0 || idx >= count) fail(name, line, "face index " + tok + " out of range");
  return static_cast<std::uint32_t>(idx);
}

}  // namespace

ObjMesh readObj(std::istream& in, const std::string& name) {
  ObjMesh mesh;
  std::string text;
  std::size_t lineNo = 0;
  std::vector<std::uint32_t> face;
  while (std::getline(in, text)) {
    ++lineNo;
    const std::size_t hash = text.find('#');
    if (hash != std::string::npos) text.resize(hash);
    std::istringstream ss(text);
    std::string kw;
    if (!(ss >> kw)) continue;
    if (kw == "v") {
      std::string t[3];
      if (!(ss >> t[0] >> t[1] >> t[2])) fail(name, lineNo, "vertex needs x y z");
      mesh.vertices.push_back({parseDouble(t[0], name, lineNo), parseDouble(t[1], name, lineNo),
                               parseDouble(t[2], name, lineNo)});
    } else if (kw == "f") {
      face.clear();
      std::string tok;
      while (ss >> tok) face.push_back(parseIndex(tok, mesh.vertices.size(), name, lineNo));
      if (face.size() < 3) fail(name, lineNo, "face needs at least 3 vertices");
      for (std::size_t i = 1; i + 1 < face.size(); ++i) {
        mesh.triangles.push_back({face[0], face[i], face[i + 1]});
      }
    }
    // Anything else (vt, vn, o, g, s, usemtl, mtllib, l, p) carries nothing
    // the planner uses.
  }
  if (in.bad()) fail(name, lineNo, "read error");
  return mesh;
}

ObjMesh readObjFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return readObj(in, path);
}

void writeObj(std::ostream& out, const ObjMesh& mesh, const std::string& comment) {
  if (!comment.empty()) {
    std::istringstream lines(comment);
    std::string l;
    while (std::getline(lines, l)) out << "# " << l << "\n";
  }
  char buf[96];
  for (const auto& v : mesh.vertices) {
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", v.x, v.y, v.z);
    out << buf;
  }
  for (const auto& t : mesh.triangles) {
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
}

void writeObjFile(const std::string& path, const ObjMesh& mesh, const std::string& comment) {
  std::ostringstream out;
  writeObj(out, mesh, comment);
  std::string error;
  if (!writeFileAtomically(path, out.str(), error)) throw std::runtime_error(error);
}

}  // namespace namo::port::host
