#include "port/host/urdf_chain.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/common/limits.hpp"
#include "port/host/obj_mesh.hpp"
#include "port/host/text.hpp"

namespace namo::port::host {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

double parseDouble(const std::string& source, const char* text, const std::string& where) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  const char* begin = text;
  while (space(*begin)) ++begin;
  const char* end = begin;
  while (*end != '\0') ++end;
  while (end > begin && space(end[-1])) --end;
  double v = 0.0;
  const auto r = std::from_chars(begin, end, v);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) {
    fail(source, "bad number " + inQuotes(text) + " in " + where);
  }
  if (std::fabs(v) > kMaxUrdfValue) {
    fail(source, inQuotes(text) + " in " + where + " is out of range (|value| <= 1e6)");
  }
  return v;
}

void parseTriple(const std::string& source, const char* text, double out[3], const std::string& where) {
  std::istringstream in{std::string(text)};
  std::string token;
  int n = 0;
  while (in >> token) {
    if (n == 3) fail(source, "more than 3 numbers in " + where);
    out[n++] = parseDouble(source, token.c_str(), where);
  }
  if (n != 3) fail(source, "expected 3 numbers in " + where);
}

std::string requiredAttribute(const std::string& source, const tinyxml2::XMLElement* e,
                              const char* name, const std::string& where) {
  const char* v = e->Attribute(name);
  if (v == nullptr) fail(source, std::string("missing attribute '") + name + "' in " + where);
  return v;
}

// xyz and rpy of an optional <origin> child.
void parseOrigin(const std::string& source, const tinyxml2::XMLElement* parent, double xyz[3], double rpy[3],
                 const std::string& where) {
  const auto* o = parent->FirstChildElement("origin");
  if (o == nullptr) return;
  if (const char* v = o->Attribute("xyz")) parseTriple(source, v, xyz, where + " origin xyz");
  if (const char* v = o->Attribute("rpy")) parseTriple(source, v, rpy, where + " origin rpy");
}

double optionalNumber(const std::string& source, const tinyxml2::XMLElement* e, const char* name, double fallback,
                      const std::string& where) {
  const char* v = e->Attribute(name);
  return v == nullptr ? fallback : parseDouble(source, v, where + " " + name);
}

UrdfInertial parseInertial(const std::string& source, const tinyxml2::XMLElement* link, const std::string& where) {
  UrdfInertial in;
  const auto* e = link->FirstChildElement("inertial");
  if (e == nullptr) return in;
  parseOrigin(source, e, in.xyz_m, in.rpy_rad, where + " inertial");
  const auto* mass = e->FirstChildElement("mass");
  if (mass == nullptr) fail(source, where + " <inertial> needs <mass>");
  in.mass_kg = parseDouble(source, requiredAttribute(source, mass, "value", where + " <mass>").c_str(),
                           where + " mass");
  if (in.mass_kg < 0.0) fail(source, where + " has a negative mass");
  const auto* inertia = e->FirstChildElement("inertia");
  if (inertia == nullptr) fail(source, where + " <inertial> needs <inertia>");
  const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
  for (int k = 0; k < 6; ++k) {
    in.inertia_kg_m2[k] = parseDouble(
        source, requiredAttribute(source, inertia, names[k], where + " <inertia>").c_str(), where + " " + names[k]);
  }
  return in;
}

std::vector<UrdfGeometry> parseGeometries(const std::string& source, const tinyxml2::XMLElement* link,
                                          const char* element, const std::string& where) {
  std::vector<UrdfGeometry> out;
  for (const auto* e = link->FirstChildElement(element); e; e = e->NextSiblingElement(element)) {
    UrdfGeometry g;
    parseOrigin(source, e, g.xyz_m, g.rpy_rad, where + " <" + element + ">");
    if (const auto* geometry = e->FirstChildElement("geometry")) {
      if (const auto* mesh = geometry->FirstChildElement("mesh")) {
        g.mesh = requiredAttribute(source, mesh, "filename", where + " <mesh>");
      }
    }
    out.push_back(g);
  }
  return out;
}

UrdfLink parseLink(const std::string& source, const tinyxml2::XMLElement* l) {
  UrdfLink link;
  link.name = requiredAttribute(source, l, "name", "<link>");
  const std::string where = "link " + inQuotes(link.name);
  link.inertial = parseInertial(source, l, where);
  link.visuals = parseGeometries(source, l, "visual", where);
  link.collisions = parseGeometries(source, l, "collision", where);
  return link;
}

UrdfJoint parseJoint(const std::string& source, const tinyxml2::XMLElement* j) {
  UrdfJoint joint;
  joint.name = requiredAttribute(source, j, "name", "<joint>");
  const std::string where = "joint " + inQuotes(joint.name);
  joint.type = requiredAttribute(source, j, "type", where);
  const auto* parent = j->FirstChildElement("parent");
  const auto* child = j->FirstChildElement("child");
  if (!parent || !child) fail(source, where + " needs <parent> and <child>");
  joint.parent = requiredAttribute(source, parent, "link", where + " <parent>");
  joint.child = requiredAttribute(source, child, "link", where + " <child>");
  parseOrigin(source, j, joint.xyz_m, joint.rpy_rad, where);
  if (const auto* a = j->FirstChildElement("axis")) {
    if (const char* xyz = a->Attribute("xyz")) parseTriple(source, xyz, joint.axis, where + " axis");
  }
  const auto* limit = j->FirstChildElement("limit");
  if (joint.type == "revolute" || joint.type == "prismatic") {
    if (limit == nullptr) fail(source, where + " (" + inQuotes(joint.type) + ") needs <limit>");
    joint.lower = optionalNumber(source, limit, "lower", 0.0, where);
    joint.upper = optionalNumber(source, limit, "upper", 0.0, where);
    if (joint.lower > joint.upper) fail(source, where + " has lower > upper");
  } else if (joint.type == "continuous") {
    joint.lower = -control::kUnlimited;
    joint.upper = control::kUnlimited;
  }
  if (limit != nullptr) {
    joint.velocity = optionalNumber(source, limit, "velocity", 0.0, where);
    joint.effort = optionalNumber(source, limit, "effort", 0.0, where);
  }
  if (const auto* m = j->FirstChildElement("mimic")) {
    joint.mimicJoint = requiredAttribute(source, m, "joint", where + " <mimic>");
    joint.mimicMultiplier = optionalNumber(source, m, "multiplier", 1.0, where + " mimic");
    joint.mimicOffset = optionalNumber(source, m, "offset", 0.0, where + " mimic");
  }
  return joint;
}

}  // namespace

UrdfModel parseUrdfText(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    fail(source, std::string("XML error: ") + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
  }
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) fail(source, "no <robot> element");
  UrdfModel model;
  model.robotName = robot->Attribute("name") ? robot->Attribute("name") : "";
  for (const auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    model.links.push_back(parseLink(source, l));
  }
  for (const auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    model.joints.push_back(parseJoint(source, j));
  }
  return model;
}

UrdfModel loadUrdfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parseUrdfText(text.str(), path);
}

UrdfChain extractChain(const UrdfModel& model, const std::string& baseLink,
                       const std::string& tipLink, const std::string& name) {
  const std::string source = model.robotName.empty() ? "urdf" : model.robotName;
  auto hasLink = [&](const std::string& l) {
    return std::any_of(model.links.begin(), model.links.end(), [&](const UrdfLink& k) { return k.name == l; });
  };
  if (!hasLink(baseLink)) fail(source, "no link " + inQuotes(baseLink));
  if (!hasLink(tipLink)) fail(source, "no link " + inQuotes(tipLink));
  std::map<std::string, const UrdfJoint*> jointOfChild;
  for (const UrdfJoint& j : model.joints) {
    if (!jointOfChild.emplace(j.child, &j).second) fail(source, "link " + inQuotes(j.child) + " has two parents");
  }
  // Links from a link up to the root, the link itself first.
  auto ancestry = [&](const std::string& link) {
    std::vector<std::string> up{link};
    while (true) {
      const auto it = jointOfChild.find(up.back());
      if (it == jointOfChild.end()) break;
      if (up.size() > model.links.size()) fail(source, "kinematic loop at " + inQuotes(link));
      up.push_back(it->second->parent);
    }
    return up;
  };
  const std::vector<std::string> upBase = ancestry(baseLink);
  const std::vector<std::string> upTip = ancestry(tipLink);
  std::size_t iBase = upBase.size();
  std::size_t iTip = 0;
  for (std::size_t t = 0; t < upTip.size() && iBase == upBase.size(); ++t) {
    const auto it = std::find(upBase.begin(), upBase.end(), upTip[t]);
    if (it != upBase.end()) {
      iBase = static_cast<std::size_t>(it - upBase.begin());
      iTip = t;
    }
  }
  if (iBase == upBase.size()) fail(source, "links " + inQuotes(baseLink) + " and " + inQuotes(tipLink) + " are not connected");
  UrdfChain chain;
  chain.name = name;
  chain.baseLink = baseLink;
  chain.tipLink = tipLink;
  for (std::size_t i = 0; i < iBase; ++i) chain.segments.push_back({*jointOfChild.at(upBase[i]), true});
  for (std::size_t i = iTip; i-- > 0;) chain.segments.push_back({*jointOfChild.at(upTip[i]), false});
  for (const UrdfChainSegment& s : chain.segments) {
    const std::string& t = s.joint.type;
    if (t != "revolute" && t != "continuous" && t != "prismatic" && t != "fixed") {
      fail(source, "joint " + inQuotes(s.joint.name) + " of type " + inQuotes(t) + " cannot be on a chain");
    }
  }
  return chain;
}

namespace {

control::JointType jointType(const std::string& t) {
  if (t == "revolute" || t == "continuous") return control::JointType::kRevolute;
  if (t == "prismatic") return control::JointType::kPrismatic;
  return control::JointType::kFixed;
}

}  // namespace

control::ChainSpec toChainSpec(const UrdfChain& chain) {
  if (chain.segments.size() > limits::kMaxChainSegments) {
    throw std::runtime_error("chain '" + chain.name + "' has " + std::to_string(chain.segments.size()) +
                             " segments; limits::kMaxChainSegments is " +
                             std::to_string(limits::kMaxChainSegments));
  }
  control::ChainSpec spec;
  spec.name = chain.name.c_str();
  spec.baseLink = chain.baseLink.c_str();
  spec.tipLink = chain.tipLink.c_str();
  spec.segmentCount = chain.segments.size();
  for (std::size_t i = 0; i < chain.segments.size(); ++i) {
    const UrdfJoint& j = chain.segments[i].joint;
    control::SegmentSpec& s = spec.segments[i];
    s.jointName = j.name.c_str();
    s.parentLink = j.parent.c_str();
    s.childLink = j.child.c_str();
    s.type = jointType(j.type);
    s.reversed = chain.segments[i].reversed;
    for (int k = 0; k < 3; ++k) {
      s.xyz_m[k] = j.xyz_m[k];
      s.rpy_rad[k] = j.rpy_rad[k];
      s.axis[k] = j.axis[k];
    }
    s.lower = j.lower;
    s.upper = j.upper;
    s.velocity = j.velocity;
  }
  return spec;
}

std::unique_ptr<LoadedChain> loadChain(const std::string& urdfPath, const std::string& baseLink,
                                       const std::string& tipLink) {
  auto loaded = std::make_unique<LoadedChain>();
  loaded->urdf = extractChain(loadUrdfFile(urdfPath), baseLink, tipLink, baseLink + "->" + tipLink);
  loaded->spec = toChainSpec(loaded->urdf);
  const common::Status st = control::Chain::build(loaded->spec, loaded->chain);
  if (st != common::Status::kOk) {
    throw std::runtime_error(urdfPath + ": chain " + baseLink + " -> " + tipLink + ": " + common::toString(st));
  }
  return loaded;
}

namespace {

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "kUnlimited" : "-kUnlimited";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s(buf);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string triple(const double v[3]) { return "{" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + "}"; }

}  // namespace

std::string generateChainHeader(const std::vector<UrdfChain>& chains, const std::string& urdfPath,
                                const std::string& chainListPath) {
  std::ostringstream o;
  o << "// GENERATED FILE: do not edit. Written by tools/urdf_chain_gen from\n"
    << "//   " << urdfPath << "\n"
    << "// with the chains listed in " << chainListPath << ".\n"
    << "// Regenerate: cmake --build <build dir> --target regen_control_chains\n"
    << "// The test control_generated_chains_current fails when this file differs\n"
    << "// from what the tool generates now.\n"
    << "#pragma once\n\n"
    << "#include \"core/control/chain_spec.hpp\"\n\n"
    << "namespace namo::control::generated {\n";
  for (const UrdfChain& c : chains) {
    if (c.segments.size() > limits::kMaxChainSegments) {
      throw std::runtime_error("chain '" + c.name + "' exceeds limits::kMaxChainSegments");
    }
    std::size_t dof = 0;
    for (const auto& s : c.segments) dof += (jointType(s.joint.type) != control::JointType::kFixed) ? 1 : 0;
    o << "\n// " << c.baseLink << " -> " << c.tipLink << ": " << c.segments.size() << " segments, "
      << dof << " moving joints:";
    for (const auto& s : c.segments) {
      if (jointType(s.joint.type) != control::JointType::kFixed) o << " " << s.joint.name;
    }
    o << ".\n";
    o << "inline constexpr ChainSpec " << c.name << " = {\n"
      << "    .name = \"" << c.name << "\",\n"
      << "    .baseLink = \"" << c.baseLink << "\",\n"
      << "    .tipLink = \"" << c.tipLink << "\",\n"
      << "    .segmentCount = " << c.segments.size() << ",\n"
      << "    .segments = {\n";
    for (const auto& s : c.segments) {
      const UrdfJoint& j = s.joint;
      const control::JointType t = jointType(j.type);
      const char* tname = t == control::JointType::kRevolute   ? "JointType::kRevolute"
                          : t == control::JointType::kPrismatic ? "JointType::kPrismatic"
                                                                : "JointType::kFixed";
      o << "        {.jointName = \"" << j.name << "\",\n"
        << "         .parentLink = \"" << j.parent << "\",\n"
        << "         .childLink = \"" << j.child << "\",\n"
        << "         .type = " << tname << ",\n"
        << "         .reversed = " << (s.reversed ? "true" : "false") << ",\n"
        << "         .xyz_m = " << triple(j.xyz_m) << ",\n"
        << "         .rpy_rad = " << triple(j.rpy_rad) << ",\n"
        << "         .axis = " << triple(j.axis) << ",\n"
        << "         .lower = " << num(j.lower) << ",\n"
        << "         .upper = " << num(j.upper) << ",\n"
        << "         .velocity = " << num(j.velocity) << "},\n";
    }
    o << "    },\n};\n";
  }
  o << "\n}  // namespace namo::control::generated\n";
  return o.str();
}

namespace {

std::string fileStem(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\:");
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

const UrdfLink& findUrdfLink(const UrdfModel& model, const std::string& name) {
  for (const UrdfLink& l : model.links) {
    if (l.name == name) return l;
  }
  fail(model.robotName.empty() ? "urdf" : model.robotName, "no link " + inQuotes(name));
}

// The <visual> or <collision> of `link` whose mesh has the stem of objPath.
const UrdfGeometry& meshGeometry(const UrdfLink& link, const std::string& objPath) {
  const std::string stem = fileStem(objPath);
  for (const auto* list : {&link.visuals, &link.collisions}) {
    for (const UrdfGeometry& g : *list) {
      if (!g.mesh.empty() && fileStem(g.mesh) == stem) return g;
    }
  }
  throw std::runtime_error(objPath + ": link '" + link.name + "' has no visual or collision mesh named '" + stem +
                           ".*'");
}

}  // namespace

UrdfSole measureSole(const UrdfModel& model, const std::string& ankleLink, const std::string& objPath) {
  const UrdfLink& link = findUrdfLink(model, ankleLink);
  const UrdfGeometry& g = meshGeometry(link, objPath);
  const ObjMesh mesh = readObjFile(objPath);
  if (mesh.vertices.empty()) throw std::runtime_error(objPath + ": no vertices");
  const Eigen::Matrix3d R = control::rotationFromRpy(g.rpy_rad[0], g.rpy_rad[1], g.rpy_rad[2]);
  const Eigen::Vector3d t(g.xyz_m[0], g.xyz_m[1], g.xyz_m[2]);
  std::vector<Eigen::Vector3d> v;
  double zMin = INFINITY;
  for (const geometry::Vec3& p : mesh.vertices) {
    v.push_back(R * Eigen::Vector3d(p.x, p.y, p.z) + t);
    zMin = std::fmin(zMin, v.back().z());
  }
  UrdfSole sole;
  sole.ankleLink = ankleLink;
  sole.meshPath = objPath;
  sole.xyz_m[2] = zMin;
  sole.xMin_m = sole.yMin_m = INFINITY;
  sole.xMax_m = sole.yMax_m = -INFINITY;
  for (const Eigen::Vector3d& p : v) {
    if (p.z() > zMin + 1e-6) continue;
    ++sole.faceVertices;
    sole.xMin_m = std::fmin(sole.xMin_m, p.x());
    sole.xMax_m = std::fmax(sole.xMax_m, p.x());
    sole.yMin_m = std::fmin(sole.yMin_m, p.y());
    sole.yMax_m = std::fmax(sole.yMax_m, p.y());
  }
  return sole;
}

namespace {

const char* jointTypeName(control::JointType t) {
  return t == control::JointType::kRevolute    ? "JointType::kRevolute"
         : t == control::JointType::kPrismatic ? "JointType::kPrismatic"
                                               : "JointType::kFixed";
}

// Inertia about the COM in the link frame: R I R^T for an <inertial> origin
// with rotation R (exactly the given numbers when rpy is zero).
void linkInertia(const UrdfInertial& in, double out[6]) {
  for (int k = 0; k < 6; ++k) out[k] = in.inertia_kg_m2[k];
  if (in.rpy_rad[0] == 0.0 && in.rpy_rad[1] == 0.0 && in.rpy_rad[2] == 0.0) return;
  const double* i = in.inertia_kg_m2;
  Eigen::Matrix3d I;
  I << i[0], i[1], i[2], i[1], i[3], i[4], i[2], i[4], i[5];
  const Eigen::Matrix3d R = control::rotationFromRpy(in.rpy_rad[0], in.rpy_rad[1], in.rpy_rad[2]);
  const Eigen::Matrix3d J = R * I * R.transpose();
  const double rotated[6] = {J(0, 0), J(0, 1), J(0, 2), J(1, 1), J(1, 2), J(2, 2)};
  for (int k = 0; k < 6; ++k) out[k] = rotated[k];
}

std::string soleInitializer(const UrdfSole& s) {
  return "{.ankleLink = \"" + s.ankleLink + "\", .xyz_m = " + triple(s.xyz_m) + ",\n               .xMin_m = " +
         num(s.xMin_m) + ", .xMax_m = " + num(s.xMax_m) + ",\n               .yMin_m = " + num(s.yMin_m) +
         ", .yMax_m = " + num(s.yMax_m) + "}";
}

void writeModelLinks(std::ostringstream& o, const UrdfModel& model, const std::string& cppName) {
  o << "\n// Links in URDF order: mass [kg], COM in the link frame [m], inertia about\n"
    << "// the COM in link axes [kg m^2] (ixx ixy ixz iyy iyz izz).\n"
    << "inline constexpr LinkSpec " << cppName << "Links[] = {\n";
  for (const UrdfLink& l : model.links) {
    double inertia[6];
    linkInertia(l.inertial, inertia);
    o << "    {.name = \"" << l.name << "\", .mass_kg = " << num(l.inertial.mass_kg)
      << ", .com_m = " << triple(l.inertial.xyz_m) << ",\n     .inertia_kg_m2 = {" << num(inertia[0]);
    for (int k = 1; k < 6; ++k) o << ", " << num(inertia[k]);
    o << "}},\n";
  }
  o << "};\n";
}

void writeModelJoints(std::ostringstream& o, const UrdfModel& model, const std::string& cppName) {
  o << "\n// Joints in URDF order (the model joint order is that of the moving ones).\n"
    << "inline constexpr JointSpec " << cppName << "Joints[] = {\n";
  for (const UrdfJoint& j : model.joints) {
    const control::JointType t = jointType(j.type);
    if (t == control::JointType::kFixed && j.type != "fixed") {
      throw std::runtime_error("joint '" + j.name + "' has type '" + j.type + "', which the model cannot hold");
    }
    o << "    {.name = \"" << j.name << "\", .type = " << jointTypeName(t) << ", .parentLink = \"" << j.parent
      << "\", .childLink = \"" << j.child << "\",\n"
      << "     .xyz_m = " << triple(j.xyz_m) << ", .rpy_rad = " << triple(j.rpy_rad)
      << ", .axis = " << triple(j.axis) << ",\n"
      << "     .lower = " << num(j.lower) << ", .upper = " << num(j.upper) << ", .velocity = " << num(j.velocity)
      << ", .effort = " << num(j.effort) << ",\n"
      << "     .mimicJoint = \"" << j.mimicJoint << "\", .mimicMultiplier = " << num(j.mimicMultiplier)
      << ", .mimicOffset = " << num(j.mimicOffset) << "},\n";
  }
  o << "};\n";
}

}  // namespace

std::string generateModelHeader(const UrdfModel& model, const std::string& cppName, const UrdfSole& left,
                                const UrdfSole& right, const std::string& urdfPath) {
  std::size_t moving = 0;
  for (const UrdfJoint& j : model.joints) moving += jointType(j.type) != control::JointType::kFixed ? 1 : 0;
  std::ostringstream o;
  o << "// GENERATED FILE: do not edit. Written by tools/urdf_chain_gen from\n"
    << "//   " << urdfPath << "\n"
    << "// (" << model.links.size() << " links, " << model.joints.size() << " joints, " << moving
    << " of them moving) and the sole meshes\n"
    << "//   left:  " << left.meshPath << " (" << left.faceVertices << " vertices on the sole face)\n"
    << "//   right: " << right.meshPath << " (" << right.faceVertices << " vertices on the sole face)\n"
    << "// Regenerate: cmake --build <build dir> --target regen_control_chains\n"
    << "// The test control_generated_model_current fails when this file differs\n"
    << "// from what the tool generates now.\n"
    << "#pragma once\n\n"
    << "#include \"core/control/robot_model_spec.hpp\"\n\n"
    << "namespace namo::control::generated {\n";
  writeModelLinks(o, model, cppName);
  writeModelJoints(o, model, cppName);
  o << "\n// Soles: origin under the ankle link origin on the lowest face of the\n"
    << "// foot mesh, axes parallel to the ankle link; contact face in the sole frame.\n"
    << "inline constexpr RobotModelSpec " << cppName << "Model = {\n"
    << "    .name = \"" << model.robotName << "\",\n"
    << "    .linkCount = " << model.links.size() << ",\n"
    << "    .links = " << cppName << "Links,\n"
    << "    .jointCount = " << model.joints.size() << ",\n"
    << "    .joints = " << cppName << "Joints,\n"
    << "    .soles = {" << soleInitializer(left) << ",\n"
    << "              " << soleInitializer(right) << "},\n"
    << "};\n\n"
    << "}  // namespace namo::control::generated\n";
  return o.str();
}

}  // namespace namo::port::host
