#include "port/host/scene_io.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/geometry/mesh.hpp"
#include "port/host/json_util.hpp"
#include "port/host/obj_mesh.hpp"
#include "port/host/text.hpp"

namespace namo::port::host {

using nlohmann::json;
using planner::Scene;
using planner::SceneObject;

bool setName(planner::Name& name, std::string_view text) {
  name = planner::Name{};
  if (text.size() + 1 > sizeof name.text) return false;
  for (std::size_t i = 0; i < text.size(); ++i) name.text[i] = text[i];
  return true;
}

int findObject(const Scene& scene, std::string_view id) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (id == scene.objects[i].id.text) return static_cast<int>(i);
  }
  return -1;
}

namespace {

using json_util::Failure;
using json_util::fail;
using json_util::typeName;

// Scene values beyond the checker's limits are rejected while parsing (the
// checker repeats the test for scenes built in code).
constexpr double kMaxNumber = planner::SceneCheckSettings{}.maxCoordinate;
constexpr double kMaxMass = planner::SceneCheckSettings{}.maxMass;

double number(const json& v, const std::string& where, double limit = kMaxNumber) {
  if (!v.is_number()) fail(where + ": expected a number, got " + typeName(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(where + ": not a finite number");
  if (std::fabs(d) > limit) {
    std::ostringstream os;
    os << where << ": " << d << " is out of range (|value| <= " << limit << ")";
    fail(os.str());
  }
  return d;
}

const json& member(const json& obj, const char* key, const std::string& where) {
  auto it = obj.find(key);
  if (it == obj.end()) fail(where + (where.empty() ? "" : ".") + key + ": required field is missing");
  return *it;
}

const json* optional(const json& obj, const char* key) {
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

// [n numbers] exactly (or minCount..maxCount).
void numbers(const json& v, const std::string& where, std::size_t minCount, std::size_t maxCount,
             double* out, const char* shape) {
  if (!v.is_array() || v.size() < minCount || v.size() > maxCount) {
    fail(where + ": expected " + shape + (v.is_array() ? "" : ", got " + typeName(v)));
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number()) fail(where + ": expected " + shape + " numbers");
    out[i] = number(v[i], where + "[" + std::to_string(i) + "]");
  }
}

std::string str(const json& v, const std::string& where) {
  if (!v.is_string()) fail(where + ": expected a string, got " + typeName(v));
  return v.get<std::string>();
}

void parseFootprint(const json& fp, const std::string& where, SceneObject& out) {
  const std::string fw = where + ".footprint";
  if (!fp.is_array()) fail(fw + ": expected an array of [x, y] points, got " + typeName(fp));
  if (fp.size() < 3) fail(fw + ": needs at least 3 points, got " + std::to_string(fp.size()));
  if (fp.size() > limits::kMaxFootprintVertices) {
    fail(fw + ": " + std::to_string(fp.size()) + " points exceed the capacity of " +
         std::to_string(limits::kMaxFootprintVertices) + " (limits::kMaxFootprintVertices)");
  }
  out.footprint.clear();
  for (std::size_t k = 0; k < fp.size(); ++k) {
    const std::string pw = fw + "[" + std::to_string(k) + "]";
    const json& p = fp[k];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      fail(pw + ": expected [x, y] numbers");
    }
    const geometry::Vec2 v{number(p[0], pw + "[0]"), number(p[1], pw + "[1]")};
    (void)out.footprint.pushBack(v);  // size checked above
  }
}

// Largest distance [m] from a vertex of either convex polygon to the other's outline.
double hullDisagreement(const geometry::PolygonBase& a, const geometry::PolygonBase& b) {
  double worst = 0.0;
  for (const geometry::Vec2& v : a) worst = std::fmax(worst, std::fabs(geometry::signedDistance(b, v)));
  for (const geometry::Vec2& v : b) worst = std::fmax(worst, std::fabs(geometry::signedDistance(a, v)));
  return worst;
}

// "mesh", "pose", "friction" (spec: objects with a mesh). The footprint, when
// the file has none, is the hull of the posed vertices on the floor (the
// model-frame hull placed by the pose: geometry::uprightFootprint); when it
// has one, the two agree within 1 cm. Height defaults to the mesh's z range.
void parseMesh(const json& o, const json& mesh, const std::string& where, const std::string& baseDir,
               SceneObject& out, ObjectExtras& extra) {
  extra.mesh = str(mesh, where + ".mesh");
  if (extra.mesh.empty()) fail(where + ".mesh: must not be empty");
  const json* pose = optional(o, "pose");
  if (pose == nullptr) fail(where + ".pose: required with a mesh");
  double T[3] = {};
  numbers(*pose, where + ".pose", 3, 3, T, "[x, y, yaw]");
  extra.T_world_model = {T[0], T[1], T[2]};
  const std::string path = extra.mesh[0] == '/' || baseDir.empty() ? extra.mesh : baseDir + "/" + extra.mesh;
  extra.meshPath = path;
  try {
    extra.vertices_model = readObjFile(path).vertices;
  } catch (const std::exception& e) {
    fail(where + ".mesh: " + e.what());
  }
  const std::vector<geometry::Vec3>& v = extra.vertices_model;
  if (v.size() < 3) fail(where + ".mesh: " + path + ": needs at least 3 vertices, got " + std::to_string(v.size()));
  if (v.size() > limits::kMaxMeshVertices) {
    fail(where + ".mesh: " + path + ": " + std::to_string(v.size()) + " vertices exceed the capacity of " +
         std::to_string(limits::kMaxMeshVertices) + " (limits::kMaxMeshVertices)");
  }
  double zMin = 1e300;
  double zMax = -1e300;
  extra.graspable = false;
  for (const geometry::Vec3& p : v) {
    if (!(std::fabs(p.x) <= kMaxNumber && std::fabs(p.y) <= kMaxNumber && std::fabs(p.z) <= kMaxNumber)) {
      fail(where + ".mesh: " + path + ": a vertex is not finite or beyond |value| <= " + std::to_string(kMaxNumber));
    }
    zMin = std::fmin(zMin, p.z);
    zMax = std::fmax(zMax, p.z);
    if (p.z >= 0.5 && p.z <= 1.0) extra.graspable = true;  // planar pose: z is the world's
  }
  out.zMin = zMin;
  out.zMax = zMax;
  auto ws = std::make_unique<geometry::MeshWorkspace>();
  geometry::Polygon hull;
  const common::Status s = geometry::uprightFootprint(v.data(), v.size(), extra.T_world_model, *ws, hull);
  if (s != common::Status::kOk) {
    fail(where + ".mesh: " + path + ": no footprint from its vertices (" + common::toString(s) + ")");
  }
  if (out.footprint.empty()) {
    if (hull.size() > limits::kMaxFootprintVertices) {
      fail(where + ".mesh: " + path + ": its footprint has " + std::to_string(hull.size()) +
           " vertices, more than " + std::to_string(limits::kMaxFootprintVertices) + " (limits::kMaxFootprintVertices)");
    }
    (void)out.footprint.assign(hull.data(), hull.size());
    return;
  }
  geometry::Polygon given;
  if (geometry::convexHull(out.footprint.data(), out.footprint.size(), given) != common::Status::kOk) return;
  const double off = hullDisagreement(hull, given);
  if (off > 0.01) {
    std::ostringstream os;
    os << where << ".footprint: differs from the hull of the posed mesh by " << off << " m (at most 0.01)";
    fail(os.str());
  }
}

void parseObject(const json& o, const std::string& where, const std::string& baseDir, SceneObject& out,
                 ObjectExtras& extra) {
  if (!o.is_object()) fail(where + ": expected an object, got " + typeName(o));
  const std::string id = str(member(o, "id", where), where + ".id");
  if (id.empty()) fail(where + ".id: must not be empty");
  if (!setName(out.id, id)) {
    fail(where + ".id: " + inQuotes(id) + " is longer than " + std::to_string(limits::kMaxIdLength - 1) +
         " characters (limits::kMaxIdLength)");
  }
  const json& mv = member(o, "movable", where);
  if (!mv.is_boolean()) fail(where + ".movable: expected true or false, got " + typeName(mv));
  out.movable = mv.get<bool>();
  out.objectClass = planner::ObjectClass::kSmall;
  if (const json* c = optional(o, "class")) {
    const std::string cls = str(*c, where + ".class");
    if (cls == "small") {
      out.objectClass = planner::ObjectClass::kSmall;
    } else if (cls == "large") {
      out.objectClass = planner::ObjectClass::kLarge;
    } else {
      fail(where + ".class: expected \"small\" or \"large\", got \"" + printable(cls) + "\"");
    }
  }
  const json* mesh = optional(o, "mesh");
  if (mesh == nullptr || optional(o, "footprint") != nullptr) parseFootprint(member(o, "footprint", where), where, out);
  out.zMin = 0.0;
  out.zMax = 0.8;
  if (mesh != nullptr) parseMesh(o, *mesh, where, baseDir, out, extra);
  if (const json* h = optional(o, "height")) {
    double z[2] = {0.0, 0.0};
    numbers(*h, where + ".height", 2, 2, z, "[zmin, zmax]");
    if (z[0] > z[1]) fail(where + ".height: zmin > zmax");
    out.zMin = z[0];
    out.zMax = z[1];
  }
  out.mass = 0.0;
  if (const json* m = optional(o, "mass")) {
    out.mass = number(*m, where + ".mass", kMaxMass);
    if (out.mass < 0.0) fail(where + ".mass: must not be negative");
  }
  if (out.movable && !extra.graspable) {
    out.movable = false;
    extra.leftFixed = true;
  }
  if (const json* f = optional(o, "friction")) {
    extra.friction = number(*f, where + ".friction", 10.0);
    if (extra.friction < 0.0) fail(where + ".friction: must not be negative");
  }
  out.friction = static_cast<float>(extra.friction);  // the planner's work (planner::SceneObject)
}

void parseSceneJson(const json& j, const std::string& baseDir, Scene& scene, std::vector<ObjectExtras>& extras) {
  if (!j.is_object()) fail("expected a JSON object at the top level, got " + typeName(j));
  const json& ver = member(j, "namo_scene", "");
  if (!ver.is_number_integer() || ver.get<long long>() != 1) {
    fail("namo_scene: expected format version 1, got " + printable(ver.dump()));
  }
  const std::string name = str(member(j, "name", ""), "name");
  if (name.empty()) fail("name: must not be empty");
  if (!setName(scene.name, name)) {
    fail("name: " + inQuotes(name) + " is longer than " + std::to_string(limits::kMaxIdLength - 1) +
         " characters (limits::kMaxIdLength)");
  }
  double b[4] = {};
  numbers(member(j, "bounds", ""), "bounds", 4, 4, b, "[xmin, ymin, xmax, ymax]");
  if (!(b[0] < b[2]) || !(b[1] < b[3])) fail("bounds: expected xmin < xmax and ymin < ymax");
  scene.bounds = {{b[0], b[1]}, {b[2], b[3]}};

  const json& robot = member(j, "robot", "");
  if (!robot.is_object()) fail("robot: expected an object, got " + typeName(robot));
  double pose[3] = {};
  numbers(member(robot, "pose", "robot"), "robot.pose", 3, 3, pose, "[x, y, yaw]");
  scene.robot.start = {pose[0], pose[1], pose[2]};
  scene.robot.radius = 0.3;
  scene.robot.reach = 0.8;
  if (const json* r = optional(robot, "radius")) {
    scene.robot.radius = number(*r, "robot.radius");
    if (!(scene.robot.radius > 0.0)) fail("robot.radius: must be positive");
  }
  if (const json* r = optional(robot, "reach")) {
    scene.robot.reach = number(*r, "robot.reach");
    if (!(scene.robot.reach > 0.0)) fail("robot.reach: must be positive");
  }

  double goal[3] = {};
  const json& g = member(j, "goal", "");
  numbers(g, "goal", 2, 3, goal, "[x, y] or [x, y, yaw]");
  scene.goal = {goal[0], goal[1]};
  scene.goalHasYaw = g.size() == 3;
  scene.goalYaw = scene.goalHasYaw ? goal[2] : 0.0;
  scene.goalTolerance = 0.1;
  if (const json* t = optional(j, "goal_tolerance")) {
    scene.goalTolerance = number(*t, "goal_tolerance");
    if (scene.goalTolerance < 0.0) fail("goal_tolerance: must not be negative");
  }

  const json& objs = member(j, "objects", "");
  if (!objs.is_array()) fail("objects: expected an array, got " + typeName(objs));
  if (objs.size() > limits::kMaxObjects) {
    fail("objects: " + std::to_string(objs.size()) + " objects exceed the capacity of " +
         std::to_string(limits::kMaxObjects) + " (limits::kMaxObjects)");
  }
  scene.objects.clear();
  for (std::size_t i = 0; i < objs.size(); ++i) {
    SceneObject o;
    ObjectExtras extra;
    parseObject(objs[i], "objects[" + std::to_string(i) + "]", baseDir, o, extra);
    extras.push_back(std::move(extra));
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      if (std::string_view(scene.objects[k].id.text) == o.id.text) {
        fail("objects[" + std::to_string(i) + "].id: " + inQuotes(o.id.text) + " is already used by objects[" +
             std::to_string(k) + "]");
      }
    }
    (void)scene.objects.pushBack(o);  // size checked above
  }
}

std::string objectLabel(const Scene& scene, std::int32_t i) {
  std::string s = "objects[" + std::to_string(i) + "]";
  if (i >= 0 && static_cast<std::size_t>(i) < scene.objects.size()) {
    s += " " + inQuotes(scene.objects[static_cast<std::size_t>(i)].id.text);
  }
  return s;
}

}  // namespace

std::string describeSceneIssue(const Scene& scene, const planner::SceneIssue& is) {
  using K = planner::SceneIssueKind;
  std::ostringstream os;
  os.precision(6);
  std::string field = is.field;
  // "objects[].x" -> "objects[3].x" (+ "[k]" for a vertex).
  const auto pos = field.find("objects[]");
  if (pos != std::string::npos && is.object >= 0) {
    field.replace(pos, 9, "objects[" + std::to_string(is.object) + "]");
    if (is.vertex >= 0) field += "[" + std::to_string(is.vertex) + "]";
  }
  switch (is.kind) {
    case K::kNone: return "ok";
    case K::kObjectsOverlap:
      os << objectLabel(scene, is.object) << " and " << objectLabel(scene, is.other)
         << " overlap at the start (" << is.value << " m^2 in common)";
      return os.str();
    case K::kRobotInsideObject:
      os << "robot.pose: the robot (radius " << scene.robot.radius << " m) starts inside "
         << objectLabel(scene, is.object) << " (torso centre " << is.value << " m from it)";
      return os.str();
    case K::kRobotOutsideBounds:
      os << "robot.pose: the robot (radius " << scene.robot.radius
         << " m) does not fit inside the bounds at its start";
      return os.str();
    case K::kGoalOutsideBounds:
      os << "goal: (" << scene.goal.x << ", " << scene.goal.y << ")";
      if (!(is.value > 0.0)) {
        os << " is outside the bounds";
      } else {
        os << " is " << is.value << " m from the bounds: the robot (radius " << scene.robot.radius
           << " m) cannot stand within goal_tolerance " << scene.goalTolerance << " m of it";
      }
      return os.str();
    case K::kGoalBlocked:
      os << "goal: (" << scene.goal.x << ", " << scene.goal.y << ")";
      if (!(is.value > 0.0)) {
        os << " is inside static " << objectLabel(scene, is.object);
      } else {
        os << " is " << is.value << " m from static " << objectLabel(scene, is.object) << ": the robot (radius "
           << scene.robot.radius << " m) cannot stand within goal_tolerance " << scene.goalTolerance << " m of it";
      }
      return os.str();
    case K::kReachBelowRadius:
      os << "robot.reach: " << scene.robot.reach << " m is below robot.radius " << scene.robot.radius
         << " m: no grasp point would be within reach";
      return os.str();
    case K::kObjectOutsideBounds:
      os << field << ": " << objectLabel(scene, is.object) << " lies wholly outside the bounds [" << scene.bounds.min.x
         << ", " << scene.bounds.min.y << ", " << scene.bounds.max.x << ", " << scene.bounds.max.y << "]";
      return os.str();
    case K::kDuplicateId:
      os << field << ": duplicate id, also used by " << objectLabel(scene, is.other);
      return os.str();
    default:
      os << field << ": " << planner::toString(is.kind);
      if (is.kind == K::kNonFinite || is.kind == K::kOutOfRange) os << " (" << is.value << ")";
      return os.str();
  }
}

bool parseScene(std::string_view text, Scene& scene, std::string& error, const SceneLoadOptions& options,
                std::string_view source, std::vector<ObjectExtras>* extras) {
  const std::string prefix = source.empty() ? std::string() : std::string(source) + ": ";
  scene = Scene{};
  std::vector<ObjectExtras> local;
  std::vector<ObjectExtras>& out = extras != nullptr ? *extras : local;
  out.clear();
  const std::size_t slash = source.rfind('/');
  const std::string baseDir = slash == std::string_view::npos ? std::string() : std::string(source.substr(0, slash));
  try {
    json j;
    std::string perr;
    if (!json_util::parseText(text, j, perr)) {
      error = prefix + perr;
      return false;
    }
    parseSceneJson(j, baseDir, scene, out);
  } catch (const Failure& f) {
    error = prefix + f.what();
    return false;
  } catch (const std::exception& e) {
    error = prefix + "unexpected error: " + e.what();
    return false;
  }
  if (options.validate) {
    auto ws = std::make_unique<planner::SceneCheckWorkspace>();
    const planner::SceneIssue is = planner::checkScene(scene, *ws, options.check);
    if (!is.ok()) {
      error = prefix + describeSceneIssue(scene, is);
      return false;
    }
  }
  return true;
}

std::vector<planner::MeshView> meshViews(const std::vector<ObjectExtras>& extras) {
  std::vector<planner::MeshView> views(extras.size());
  for (std::size_t i = 0; i < extras.size(); ++i) {
    if (extras[i].mesh.empty()) continue;
    views[i].vertices_model = extras[i].vertices_model.data();
    views[i].count = static_cast<std::uint32_t>(extras[i].vertices_model.size());
    views[i].T_world_model = extras[i].T_world_model;
  }
  return views;
}

bool loadSceneFile(const std::string& path, Scene& scene, std::string& error, const SceneLoadOptions& options,
                   std::vector<ObjectExtras>* extras) {
  std::string text;
  if (!json_util::readFile(path, text, error)) return false;
  return parseScene(text, scene, error, options, path, extras);
}

namespace {

std::string num(double v) { return json(v).dump(); }

std::string point(const geometry::Vec2& p) {
  std::string s;
  s += '[';
  s += num(p.x);
  s += ", ";
  s += num(p.y);
  s += ']';
  return s;
}

}  // namespace

std::string sceneToJson(const Scene& scene) { return sceneToJson(scene, {}); }

std::string sceneToJson(const Scene& scene, const std::vector<ObjectExtras>& extras) {
  std::ostringstream os;
  os << "{\n";
  os << "  \"namo_scene\": 1,\n";
  os << "  \"name\": " << jsonString(scene.name.text) << ",\n";
  os << "  \"bounds\": [" << num(scene.bounds.min.x) << ", " << num(scene.bounds.min.y) << ", "
     << num(scene.bounds.max.x) << ", " << num(scene.bounds.max.y) << "],\n";
  os << "  \"robot\": { \"pose\": [" << num(scene.robot.start.x) << ", " << num(scene.robot.start.y) << ", "
     << num(scene.robot.start.yaw) << "], \"radius\": " << num(scene.robot.radius)
     << ", \"reach\": " << num(scene.robot.reach) << " },\n";
  os << "  \"goal\": [" << num(scene.goal.x) << ", " << num(scene.goal.y);
  if (scene.goalHasYaw) os << ", " << num(scene.goalYaw);
  os << "],\n";
  os << "  \"goal_tolerance\": " << num(scene.goalTolerance) << ",\n";
  os << "  \"objects\": [";
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const ObjectExtras* x = i < extras.size() ? &extras[i] : nullptr;
    const bool movable = o.movable || (x != nullptr && x->leftFixed);
    os << (i == 0 ? "\n" : ",\n");
    os << "    { \"id\": " << jsonString(o.id.text)
       << ", \"movable\": " << (movable ? "true" : "false");
    if (movable) os << ", \"class\": \"" << (o.objectClass == planner::ObjectClass::kLarge ? "large" : "small") << "\"";
    if (x != nullptr && !x->mesh.empty()) {
      const geometry::Pose2& T = x->T_world_model;
      os << ", \"mesh\": " << jsonString(x->mesh) << ", \"pose\": [" << num(T.x) << ", " << num(T.y) << ", "
         << num(T.yaw) << "]";
    }
    if (x != nullptr && x->friction != ObjectExtras{}.friction) {
      os << ", \"friction\": " << num(x->friction);
    } else if (x == nullptr && o.friction != SceneObject{}.friction) {
      os << ", \"friction\": " << num(static_cast<double>(o.friction));  // reads back as the same float
    }
    os << ",\n      \"footprint\": [";
    for (std::size_t k = 0; k < o.footprint.size(); ++k) os << (k ? ", " : "") << point(o.footprint[k]);
    os << "]";
    if (o.zMin != 0.0 || o.zMax != 0.8) os << ", \"height\": [" << num(o.zMin) << ", " << num(o.zMax) << "]";
    if (o.mass > 0.0) os << ", \"mass\": " << num(o.mass);
    os << " }";
  }
  os << (scene.objects.empty() ? "]\n" : "\n  ]\n");
  os << "}\n";
  return os.str();
}

bool saveSceneFile(const std::string& path, const Scene& scene, std::string& error) {
  return json_util::writeFile(path, sceneToJson(scene), error);
}

}  // namespace namo::port::host
