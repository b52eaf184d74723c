#include "sim_host/mujoco/mujoco_scene.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/geometry/hull.hpp"
#include "core/geometry/polygon.hpp"

namespace namo::sim_host::mujoco {

namespace {

namespace fs = std::filesystem;
using geometry::Vec2;

// The hands' wrist links (the robot port's wrist frames), common::Side order.
constexpr const char* kWristBody[2] = {"L_WRIST_Y_S", "R_WRIST_Y_S"};
constexpr const char* kSideName[2] = {"l", "r"};

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// The footprint's convex hull (CCW), as the planner sees it; empty if degenerate.
geometry::Polygon hullOf(const planner::SceneObject& o) {
  geometry::Polygon hull;
  if (geometry::convexHull(o.footprint.data(), o.footprint.size(), hull) != common::Status::kOk) hull.clear();
  return hull;
}

// The hull extruded from z0 to z1, as a vertex list around `origin`.
std::string extrusion(const geometry::Polygon& hull, const Vec2& origin, double z0, double z1) {
  std::string v;
  for (double z : {z0, z1}) {
    for (std::size_t k = 0; k < hull.size(); ++k) {
      v += num(hull[k].x - origin.x) + " " + num(hull[k].y - origin.y) + " " + num(z) + " ";
    }
  }
  return v;
}

void appendStatic(std::ostringstream& x, std::size_t i, const planner::SceneObject& o, const geometry::Polygon& hull,
                  const SceneModelSettings& s) {
  x << "    <geom name=\"obj_" << i << "\" type=\"mesh\" mesh=\"mesh_" << i << "\" contype=\"4\" conaffinity=\"5\""
    << " friction=\"" << num(s.objectFriction) << " 0.005 0.0001\" rgba=\"0.56 0.56 0.56 1\"/>\n";
  (void)o;
  (void)hull;
}

// The grasp rail: one box per hull edge (CCW: outward is the edge's right),
// reaching railWidth_m out from the outline and 1 cm in, in the body frame at c.
void appendRail(std::ostringstream& x, std::size_t i, const geometry::Polygon& hull, const Vec2& c, const planner::SceneObject& o,
                const SceneModelSettings& s) {
  if (!(s.railWidth_m > 0.0)) return;
  double top = s.railContactHeight_m;
  top = top < o.zMin ? o.zMin : (top > o.zMax ? o.zMax : top);
  top -= s.railHandDepth_m;
  if (top - s.railThickness_m < o.zMin) return;
  const double inset = 0.01;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Vec2 a = hull[k];
    const Vec2 b = hull[(k + 1) % hull.size()];
    const Vec2 e = b - a;
    const double len = geometry::norm(e);
    if (len < 1e-6) continue;
    const Vec2 out{e.y / len, -e.x / len};
    const double mid = 0.5 * (s.railWidth_m - inset);
    const Vec2 p = (a + b) * 0.5 + out * mid - c;
    const double yaw = std::atan2(e.y, e.x);
    x << "      <geom name=\"rail_" << i << "_" << k << "\" type=\"box\" size=\"" << num(0.5 * len) << " "
      << num(0.5 * (s.railWidth_m + inset)) << " " << num(0.5 * s.railThickness_m) << "\" pos=\"" << num(p.x) << " "
      << num(p.y) << " " << num(top - 0.5 * s.railThickness_m) << "\" euler=\"0 0 " << num(yaw)
      << "\" contype=\"" << kRailContype << "\" conaffinity=\"0\" mass=\"0\" friction=\"" << num(s.objectFriction)
      << " 0.005 0.0001\" rgba=\"0.6 0.45 0.3 1\"/>\n";
  }
}

// A free body at the hull's centroid: its mass, the extrusion, the casters.
void appendMovable(std::ostringstream& x, std::size_t i, const planner::SceneObject& o, const geometry::Polygon& hull,
                   const SceneModelSettings& s) {
  const Vec2 c = geometry::centroid(hull);
  const double mass = o.mass > 0.0 ? o.mass : s.defaultMass_kg;
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    xmin = std::fmin(xmin, hull[k].x);
    xmax = std::fmax(xmax, hull[k].x);
    ymin = std::fmin(ymin, hull[k].y);
    ymax = std::fmax(ymax, hull[k].y);
  }
  const double h = o.zMax - o.zMin;
  const double wx = xmax - xmin;
  const double wy = ymax - ymin;
  // A solid box's inertia about the centre of its bounding box.
  x << "    <body name=\"" << objectBodyName(i) << "\" pos=\"" << num(c.x) << " " << num(c.y) << " 0\">\n"
    << "      <freejoint name=\"" << objectBodyName(i) << "\"/>\n"
    << "      <inertial pos=\"0 0 " << num(o.zMin + 0.5 * h) << "\" mass=\"" << num(mass) << "\" diaginertia=\""
    << num(mass * (wy * wy + h * h) / 12.0) << " " << num(mass * (wx * wx + h * h) / 12.0) << " "
    << num(mass * (wx * wx + wy * wy) / 12.0) << "\"/>\n"
    << "      <geom name=\"obj_" << i << "\" type=\"mesh\" mesh=\"mesh_" << i << "\" contype=\"4\" conaffinity=\"5\""
    << " friction=\"" << num(s.objectFriction) << " 0.005 0.0001\" rgba=\"0.97 0.78 0.5 1\"/>\n";
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Vec2 toCentre = c - hull[k];
    const double d = geometry::norm(toCentre);
    const Vec2 p = d > 2.0 * s.casterInset_m ? hull[k] + toCentre * (s.casterInset_m / d) : c;
    x << "      <geom name=\"caster_" << i << "_" << k << "\" type=\"sphere\" size=\"" << num(s.casterRadius_m)
      << "\" pos=\"" << num(p.x - c.x) << " " << num(p.y - c.y) << " " << num(o.zMin + s.casterRadius_m)
      << "\" contype=\"8\" conaffinity=\"0\" priority=\"1\" friction=\"" << num(s.casterFriction)
      << " 0.005 0.0001\" mass=\"0\" rgba=\"0.2 0.2 0.2 1\"/>\n";
  }
  appendRail(x, i, hull, c, o, s);
  x << "    </body>\n";
}

std::string readAll(const fs::path& p, bool* ok) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  *ok = static_cast<bool>(f) || f.eof();
  return ss.str();
}

// A file into the virtual file system under its base name (MuJoCo looks
// files up there by base name).
bool addVfsFile(mjVFS* vfs, const std::string& name, const std::string& data, std::string* error) {
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(data.size())) != 0) {
    *error = "the MuJoCo virtual file system refused " + name + " (full, or a repeated name)";
    return false;
  }
  const int k = mj_findFileVFS(vfs, name.c_str());
  std::memcpy(vfs->filedata[k], data.data(), data.size());
  return true;
}

bool addRobotFiles(mjVFS* vfs, const std::string& dir, std::string* error) {
  std::error_code ec;
  const fs::path xml = fs::path(dir) / "xml" / "jvrc1.xml";
  const fs::path meshes = fs::path(dir) / "meshes";
  if (!fs::is_regular_file(xml, ec) || !fs::is_directory(meshes, ec)) {
    *error = dir + ": not a JVRC-1 MJCF folder (expected xml/jvrc1.xml and meshes/)";
    return false;
  }
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(meshes, ec)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  files.push_back(xml);
  for (const fs::path& p : files) {
    bool ok = false;
    const std::string data = readAll(p, &ok);
    if (!ok) {
      *error = p.string() + ": cannot read";
      return false;
    }
    if (!addVfsFile(vfs, p.filename().string(), data, error)) return false;
  }
  return true;
}

}  // namespace

std::string objectBodyName(std::size_t i) { return "obj_" + std::to_string(i); }

std::string sceneXml(const planner::Scene& scene, const SceneModelSettings& s) {
  std::ostringstream x;
  x << "<mujoco model=\"namo " << scene.name.text << "\">\n"
    << "  <include file=\"jvrc1.xml\"/>\n"
    // Room for the contacts of many objects (the robot's file allows 100).
    << "  <size njmax=\"4000\" nconmax=\"1000\"/>\n"
    << "  <visual><headlight diffuse=\"0.6 0.6 0.6\" ambient=\"0.35 0.35 0.35\" specular=\"0 0 0\"/>"
    << "<global offwidth=\"1280\" offheight=\"960\"/><quality shadowsize=\"4096\"/></visual>\n"
    << "  <asset>\n"
    << "    <texture type=\"2d\" name=\"floor\" builtin=\"checker\" rgb1=\"0.86 0.86 0.84\" rgb2=\"0.78 0.78 0.76\""
    << " width=\"512\" height=\"512\"/>\n"
    << "    <material name=\"floor\" texture=\"floor\" texrepeat=\"2 2\" texuniform=\"true\"/>\n";
  std::vector<geometry::Polygon> hulls;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const planner::SceneObject& o = scene.objects[i];
    hulls.push_back(hullOf(o));
    const Vec2 origin = o.movable ? geometry::centroid(hulls.back()) : Vec2{};
    x << "    <mesh name=\"mesh_" << i << "\" vertex=\"" << extrusion(hulls.back(), origin, o.zMin, o.zMax) << "\"/>\n";
  }
  x << "  </asset>\n  <worldbody>\n"
    << "    <light pos=\"" << num(0.5 * (scene.bounds.min.x + scene.bounds.max.x)) << " "
    << num(0.5 * (scene.bounds.min.y + scene.bounds.max.y)) << " 6\" dir=\"0 0 -1\" directional=\"true\""
    << " diffuse=\"0.5 0.5 0.5\" castshadow=\"false\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"0 0 0.25\" material=\"floor\" contype=\"2\" conaffinity=\"9\""
    << " friction=\"" << num(s.floorFriction) << " 0.005 0.0001\"/>\n";
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const planner::SceneObject& o = scene.objects[i];
    if (o.movable) {
      appendMovable(x, i, o, hulls[i], s);
    } else {
      appendStatic(x, i, o, hulls[i], s);
    }
  }
  x << "  </worldbody>\n  <equality>\n";
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (!scene.objects[i].movable) continue;
    for (int h = 0; h < 2; ++h) {
      x << "    <weld name=\"weld_" << kSideName[h] << "_" << i << "\" body1=\"" << kWristBody[h] << "\" body2=\""
        << objectBodyName(i) << "\" active=\"false\"/>\n";
    }
  }
  x << "  </equality>\n</mujoco>\n";
  return x.str();
}

mjModel* buildSceneModel(const planner::Scene& scene, const SceneModelSettings& s, SceneIds* ids, std::string* error) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (hullOf(scene.objects[i]).size() < 3) {
      *error = std::string("object ") + scene.objects[i].id.text + ": its footprint has no area";
      return nullptr;
    }
  }
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mjModel* m = nullptr;
  if (addRobotFiles(vfs.get(), s.robotDir, error) && addVfsFile(vfs.get(), "namo_scene.xml", sceneXml(scene, s), error)) {
    char message[1024] = {};
    m = mj_loadXML("namo_scene.xml", vfs.get(), message, sizeof message);
    if (m == nullptr) *error = std::string("MuJoCo: ") + message;
  }
  mj_deleteVFS(vfs.get());
  if (m == nullptr) return nullptr;
  *ids = SceneIds{};
  ids->floorGeom = mj_name2id(m, mjOBJ_GEOM, "floor");
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const bool movable = scene.objects[i].movable;
    ids->objectGeom.push_back(mj_name2id(m, mjOBJ_GEOM, ("obj_" + std::to_string(i)).c_str()));
    ids->objectBody.push_back(movable ? mj_name2id(m, mjOBJ_BODY, objectBodyName(i).c_str()) : -1);
    for (int h = 0; h < 2; ++h) {
      const std::string weld = std::string("weld_") + kSideName[h] + "_" + std::to_string(i);
      ids->weld[h].push_back(movable ? mj_name2id(m, mjOBJ_EQUALITY, weld.c_str()) : -1);
    }
  }
  return m;
}

}  // namespace namo::sim_host::mujoco
