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
#include "port/host/text.hpp"

namespace namo::port::host {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

double parseDouble(const std::string& source, const char* text, const std::string& where) {
  const char* begin = text;
  while (*begin == ' ' || *begin == '\t' || *begin == '\n' || *begin == '\r') ++begin;
  const char* end = begin;
  while (*end != '\0') ++end;
  double v = 0.0;
  const auto r = std::from_chars(begin, end, v);
  if (r.ec != std::errc() || !std::isfinite(v)) fail(source, "bad number " + inQuotes(text) + " in " + where);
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
    model.links.push_back(requiredAttribute(source, l, "name", "<link>"));
  }
  for (const auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    UrdfJoint joint;
    joint.name = requiredAttribute(source, j, "name", "<joint>");
    const std::string where = "joint " + inQuotes(joint.name);
    joint.type = requiredAttribute(source, j, "type", where);
    const auto* parent = j->FirstChildElement("parent");
    const auto* child = j->FirstChildElement("child");
    if (!parent || !child) fail(source, where + " needs <parent> and <child>");
    joint.parent = requiredAttribute(source, parent, "link", where + " <parent>");
    joint.child = requiredAttribute(source, child, "link", where + " <child>");
    if (const auto* o = j->FirstChildElement("origin")) {
      if (const char* xyz = o->Attribute("xyz")) parseTriple(source, xyz, joint.xyz_m, where + " origin xyz");
      if (const char* rpy = o->Attribute("rpy")) parseTriple(source, rpy, joint.rpy_rad, where + " origin rpy");
    }
    if (const auto* a = j->FirstChildElement("axis")) {
      if (const char* xyz = a->Attribute("xyz")) parseTriple(source, xyz, joint.axis, where + " axis");
    }
    const auto* limit = j->FirstChildElement("limit");
    if (joint.type == "revolute" || joint.type == "prismatic") {
      if (limit == nullptr) fail(source, where + " (" + inQuotes(joint.type) + ") needs <limit>");
      joint.lower = limit->Attribute("lower") ? parseDouble(source, limit->Attribute("lower"), where + " lower") : 0.0;
      joint.upper = limit->Attribute("upper") ? parseDouble(source, limit->Attribute("upper"), where + " upper") : 0.0;
      if (joint.lower > joint.upper) fail(source, where + " has lower > upper");
    } else if (joint.type == "continuous") {
      joint.lower = -control::kUnlimited;
      joint.upper = control::kUnlimited;
    }
    if (limit != nullptr && limit->Attribute("velocity")) {
      joint.velocity = parseDouble(source, limit->Attribute("velocity"), where + " velocity");
    }
    model.joints.push_back(joint);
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
    return std::find(model.links.begin(), model.links.end(), l) != model.links.end();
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
  const common::Status st = control::Chain::build(loaded->spec, &loaded->chain);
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

}  // namespace namo::port::host
