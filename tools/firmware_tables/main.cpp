// firmware_tables: a scene file to the C++ header the firmware compiles in
// (firmware/generated/*.hpp): a function that fills a planner::Scene with
// the scene's numbers written exactly (%.17g round-trips doubles).
//   firmware_tables --scene data/scenes/figure1_chair.scene.json
//                   --name figure1 --out firmware/generated/figure1_scene.hpp
// --check compares with the existing file instead of writing (exit 1 when
// they differ).
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "core/planner/scene.hpp"
#include "port/host/scene_io.hpp"

namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string generate(const namo::planner::Scene& s, const std::string& source, const std::string& name) {
  std::ostringstream o;
  o << "// GENERATED FILE: do not edit. Written by tools/firmware_tables from\n//   " << source
    << "\n// Regenerate: cmake --build <build dir> --target regen_firmware_tables\n"
    << "// The test firmware_tables_current fails when this file differs from what\n"
    << "// the tool generates now.\n#pragma once\n\n#include \"core/common/status.hpp\"\n"
    << "#include \"core/planner/scene.hpp\"\n\nnamespace namo::firmware::generated {\n\n"
    << "// Scene \"" << s.name.text << "\": " << s.objects.size() << " objects.\n"
    << "[[nodiscard]] inline common::Status " << name << "Scene(planner::Scene* scene) {\n"
    << "  using common::Status;\n"
    << "  // Field by field: a Scene temporary would take its whole size (52 KiB) of stack.\n"
    << "  scene->name = planner::Name{};\n  scene->robot = planner::RobotSpec{};\n  scene->objects.clear();\n"
    << "  const char* sceneName = \"" << s.name.text
    << "\";\n  for (std::size_t i = 0; sceneName[i] != 0 && i + 1 < limits::kMaxIdLength; ++i) scene->name.text[i] = sceneName[i];\n"
    << "  scene->bounds = {{" << num(s.bounds.min.x) << ", " << num(s.bounds.min.y) << "}, {" << num(s.bounds.max.x)
    << ", " << num(s.bounds.max.y) << "}};\n"
    << "  scene->robot.start = {" << num(s.robot.start.x) << ", " << num(s.robot.start.y) << ", "
    << num(s.robot.start.yaw) << "};\n"
    << "  scene->robot.radius = " << num(s.robot.radius) << ";\n  scene->robot.reach = " << num(s.robot.reach)
    << ";\n  scene->goal = {" << num(s.goal.x) << ", " << num(s.goal.y) << "};\n  scene->goalHasYaw = "
    << (s.goalHasYaw ? "true" : "false") << ";\n  scene->goalYaw = " << num(s.goalYaw)
    << ";\n  scene->goalTolerance = " << num(s.goalTolerance) << ";\n";
  for (const namo::planner::SceneObject& ob : s.objects) {
    o << "  {\n    planner::SceneObject o;\n    const char* id = \"" << ob.id.text
      << "\";\n    for (std::size_t i = 0; id[i] != 0 && i + 1 < limits::kMaxIdLength; ++i) o.id.text[i] = id[i];\n"
      << "    o.movable = " << (ob.movable ? "true" : "false") << ";\n    o.objectClass = planner::ObjectClass::"
      << (ob.objectClass == namo::planner::ObjectClass::kLarge ? "kLarge" : "kSmall") << ";\n"
      << "    o.zMin = " << num(ob.zMin) << ";\n    o.zMax = " << num(ob.zMax) << ";\n    o.mass = " << num(ob.mass)
      << ";\n    const double v[][2] = {";
    for (std::size_t k = 0; k < ob.footprint.size(); ++k) {
      o << (k ? ", " : "") << "{" << num(ob.footprint[k].x) << ", " << num(ob.footprint[k].y) << "}";
    }
    o << "};\n    for (const auto& p : v) NAMO_TRY(o.footprint.pushBack({p[0], p[1]}));\n"
      << "    NAMO_TRY(scene->objects.pushBack(o));\n  }\n";
  }
  o << "  return Status::kOk;\n}\n\n}  // namespace namo::firmware::generated\n";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"scene file to compiled-in firmware tables"};
  std::string scenePath, out, name = "builtin";
  bool check = false;
  app.add_option("--scene", scenePath, "scene file")->required();
  app.add_option("--out", out, "header to write")->required();
  app.add_option("--name", name, "function prefix (NAMEScene)");
  app.add_flag("--check", check, "compare with --out instead of writing");
  CLI11_PARSE(app, argc, argv);
  namo::planner::Scene scene;
  std::string error;
  if (!namo::port::host::loadSceneFile(scenePath, scene, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  const std::string text = generate(scene, scenePath, name);
  if (check) {
    std::ifstream in(out, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    if (ss.str() != text) {
      std::fprintf(stderr, "%s differs from what tools/firmware_tables generates from %s\n", out.c_str(),
                   scenePath.c_str());
      return 1;
    }
    std::printf("%s is current\n", out.c_str());
    return 0;
  }
  std::ofstream f(out, std::ios::binary);
  f << text;
  if (!f) {
    std::fprintf(stderr, "cannot write %s\n", out.c_str());
    return 2;
  }
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
