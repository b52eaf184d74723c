// `namo render SCENE.json [PLAN.json] -o OUT.svg|OUT.png`: draws the scene
// (and plan) with cairo. Exit 0, or 2 on unreadable input / output.
#include <cstdio>
#include <memory>
#include <string>

#include "port/host/plan_io.hpp"
#include "port/host/render.hpp"
#include "port/host/scene_io.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

void registerCommand_render(CLI::App& app) {
  struct Args {
    std::string scene;
    std::string plan;
    std::string out;
    double scale = 120.0;
    bool noCspace = false;
    bool noLabels = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("render", "draw a scene and optionally a plan (SVG or PNG)");
  cmd->add_option("scene", args->scene, "scene file (*.scene.json)")->required();
  cmd->add_option("plan", args->plan, "plan file (*.plan.json)");
  cmd->add_option("-o,--output", args->out, "output image, .svg or .png")->required();
  cmd->add_option("--scale", args->scale, "pixels per metre")->check(CLI::Range(5.0, 1000.0));
  cmd->add_flag("--no-cspace", args->noCspace, "leave out the robot-radius C-space outlines");
  cmd->add_flag("--no-labels", args->noLabels, "leave out object ids");
  cmd->callback([args] {
    auto scene = std::make_unique<planner::Scene>();
    std::string error;
    if (!port::host::loadSceneFile(args->scene, *scene, error)) {
      std::fprintf(stderr, "namo render: %s\n", error.c_str());
      setExitCode(kExitBadInput);
      return;
    }
    std::unique_ptr<planner::Plan> plan;
    port::host::PlanReadInfo info;
    if (!args->plan.empty()) {
      plan = std::make_unique<planner::Plan>();
      if (!port::host::loadPlanFile(args->plan, *scene, *plan, error, &info)) {
        std::fprintf(stderr, "namo render: %s\n", error.c_str());
        setExitCode(kExitBadInput);
        return;
      }
    }
    port::host::RenderOptions options;
    options.pixelsPerMetre = args->scale;
    options.cspace = !args->noCspace;
    options.labels = !args->noLabels;
    options.planOutcome = info.outcome;
    if (!port::host::renderToFile(*scene, plan.get(), args->out, error, options)) {
      std::fprintf(stderr, "namo render: %s\n", error.c_str());
      setExitCode(kExitBadInput);
      return;
    }
    std::printf("wrote %s\n", args->out.c_str());
    setExitCode(kExitOk);
  });
}

}  // namespace namo::sim_host
