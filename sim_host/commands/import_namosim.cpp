// `namo import-namosim FILE.svg [-o SCENE.json]`: converts a namosim SVG
// scene (lengths in cm) into a scene file (stdout without -o). Notes on what
// was approximated go to stderr. Exit 0, or 2 on unreadable or invalid input.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "port/host/namosim_import.hpp"
#include "port/host/scene_io.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

void registerCommand_import_namosim(CLI::App& app) {
  struct Args {
    std::string svg;
    std::string out;
    port::host::NamosimImportOptions options;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("import-namosim", "convert a namosim SVG scene into a scene file");
  cmd->add_option("svg", args->svg, "namosim scene (*.svg)")->required();
  cmd->add_option("-o,--output", args->out, "scene file to write (default: stdout)");
  cmd->add_option("--name", args->options.name, "scene name (default: the file's base name)");
  cmd->add_option("--robot", args->options.robot,
                  "agent id to import (default: the first; the other robots stay as static obstacles)");
  cmd->add_option("--reach", args->options.reach, "robot reach [m] (default: max(0.8, radius + 0.5))");
  cmd->add_option("--large-above", args->options.largeAbove,
                  "movable objects longer than this [m] are large (two hands); default: all small");
  cmd->add_option("--units", args->options.metresPerUnit, "metres per SVG user unit (namosim: 0.01)");
  cmd->add_flag("-q,--quiet", args->quiet, "no notes on stderr");
  cmd->callback([args] {
    auto scene = std::make_unique<planner::Scene>();
    std::string error;
    std::vector<std::string> notes;
    if (!port::host::importNamosim(args->svg, *scene, error, args->options, &notes)) {
      std::fprintf(stderr, "namo import-namosim: error: %s\n", error.c_str());
      setExitCode(kExitBadInput);
      return;
    }
    if (!args->quiet) {
      for (const std::string& n : notes) std::fprintf(stderr, "note: %s\n", n.c_str());
    }
    if (args->out.empty()) {
      std::fputs(port::host::sceneToJson(*scene).c_str(), stdout);
    } else if (!port::host::saveSceneFile(args->out, *scene, error)) {
      std::fprintf(stderr, "namo import-namosim: %s\n", error.c_str());
      setExitCode(kExitBadInput);
      return;
    } else {
      std::fprintf(stderr, "wrote %s (%zu objects)\n", args->out.c_str(), scene->objects.size());
    }
    setExitCode(kExitOk);
  });
}

}  // namespace namo::sim_host
