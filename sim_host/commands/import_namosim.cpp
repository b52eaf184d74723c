// `namo import-namosim FILE.svg [-o SCENE.json]`: converts a namosim SVG
// scene (lengths in cm) into a scene file (stdout without -o, a file
// atomically). Notes on what was approximated go to stderr. Exit 0, or 2 on
// unreadable or invalid input (the SVG, a flag, or the scene it gives).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/common/limits.hpp"
#include "port/host/namosim_import.hpp"
#include "port/host/scene_io.hpp"
#include "port/host/text.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

namespace {

struct ImportArgs {
  std::string svg;
  std::string out;
  port::host::NamosimImportOptions options;
  bool quiet = false;
};

// A scene name: what a Name holds and JSON can carry unchanged.
bool nameOk(const std::string& name, std::string* why) {
  if (name.size() > limits::kMaxIdLength - 1) {
    *why = "is longer than " + std::to_string(limits::kMaxIdLength - 1) + " bytes (limits::kMaxIdLength)";
    return false;
  }
  if (!port::host::isValidUtf8(name)) {
    *why = "is not valid UTF-8";
    return false;
  }
  for (const char c : name) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
      *why = "contains a control character";
      return false;
    }
  }
  return true;
}

void runImport(ImportArgs& args) {
  std::string why;
  if (!args.options.name.empty() && !nameOk(args.options.name, &why)) {
    fail("import-namosim", kExitBadInput, "--name " + port::host::inQuotes(args.options.name) + " " + why);
    return;
  }
  if (!args.out.empty() && sameFile(args.out, args.svg)) {
    fail("import-namosim", kExitBadInput, "-o " + args.out + ": is the input SVG; refusing to overwrite it");
    return;
  }
  auto scene = std::make_unique<planner::Scene>();
  std::string error;
  std::vector<std::string> notes;
  if (!port::host::importNamosim(args.svg, *scene, error, args.options, &notes)) {
    fail("import-namosim", kExitBadInput, port::host::printable(error, 400));
    return;
  }
  if (!args.quiet) {
    for (const std::string& n : notes) std::fprintf(stderr, "note: %s\n", port::host::printable(n, 200).c_str());
  }
  if (args.out.empty()) {
    std::fputs(port::host::sceneToJson(*scene).c_str(), stdout);
  } else if (!port::host::saveSceneFile(args.out, *scene, error)) {
    fail("import-namosim", kExitBadInput, "-o: " + error);
    return;
  } else if (!args.quiet) {
    std::fprintf(stderr, "wrote %s (%zu objects)\n", args.out.c_str(), scene->objects.size());
  }
  setExitCode(kExitOk);
}

}  // namespace

void registerCommand_import_namosim(CLI::App& app) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* cmd = app.add_subcommand("import-namosim", "convert a namosim SVG scene into a scene file");
  cmd->add_option("svg", args->svg, "namosim scene (*.svg)")->required();
  cmd->add_option("-o,--output", args->out, "scene file to write (default: stdout)");
  cmd->add_option("--name", args->options.name,
                  "scene name, at most 31 bytes of UTF-8 (default: the file's base name)");
  cmd->add_option("--robot", args->options.robot,
                  "agent id to import (default: the first; the other robots stay as static obstacles)");
  cmd->add_option("--reach", args->options.reach, "robot reach [m]; 0: max(0.8, radius + 0.5)")
      ->check(finiteIn(0.0, 100.0));
  cmd->add_option("--large-above", args->options.largeAbove,
                  "movable objects longer than this [m] are large (two hands); 0: all small")
      ->check(finiteIn(0.0, 1000.0));
  cmd->add_option("--units", args->options.metresPerUnit, "metres per SVG user unit (namosim: 0.01)")
      ->check(finiteIn(1e-6, 1000.0));
  cmd->add_flag("-q,--quiet", args->quiet, "no notes on stderr");
  describeExitCodes(cmd);
  cmd->callback([args] { runImport(*args); });
}

}  // namespace namo::sim_host
