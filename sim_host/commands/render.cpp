// `namo render SCENE.json [PLAN.json] -o OUT.svg|OUT.png`: draws the scene
// (and plan) with cairo; the image is written atomically. Exit 0, or 2 on
// unreadable input or an unwritable output.
#include <cstdio>
#include <memory>
#include <string>

#include "port/host/plan_io.hpp"
#include "port/host/render.hpp"
#include "port/host/scene_io.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

namespace {

struct RenderArgs {
  std::string scene;
  std::string plan;
  std::string out;
  double scale = 120.0;
  bool noCspace = false;
  bool noLabels = false;
  bool quiet = false;
};

void runRender(const RenderArgs& args) {
  if (sameFile(args.out, args.scene) || (!args.plan.empty() && sameFile(args.out, args.plan))) {
    fail("render", kExitBadInput, "-o " + args.out + ": is an input file; refusing to overwrite it");
    return;
  }
  auto scene = std::make_unique<planner::Scene>();
  std::string error;
  if (!port::host::loadSceneFile(args.scene, *scene, error)) {
    fail("render", kExitBadInput, error);
    return;
  }
  std::unique_ptr<planner::Plan> plan;
  port::host::PlanReadInfo info;
  if (!args.plan.empty()) {
    plan = std::make_unique<planner::Plan>();
    if (!port::host::loadPlanFile(args.plan, *scene, *plan, error, &info)) {
      fail("render", kExitBadInput, error);
      return;
    }
  }
  port::host::RenderOptions options;
  options.pixelsPerMetre = args.scale;
  options.cspace = !args.noCspace;
  options.labels = !args.noLabels;
  options.planOutcome = info.outcome;
  if (!port::host::renderToFile(*scene, plan.get(), args.out, error, options)) {
    fail("render", kExitBadInput, "-o: " + error);
    return;
  }
  if (!args.quiet) std::printf("wrote %s\n", args.out.c_str());
  setExitCode(kExitOk);
}

}  // namespace

void registerCommand_render(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "draw a scene and optionally a plan (SVG or PNG)");
  cmd->add_option("scene", args->scene, "scene file (*.scene.json)")->required();
  cmd->add_option("plan", args->plan, "plan file (*.plan.json)");
  cmd->add_option("-o,--output", args->out, "output image, .svg or .png (PNG: at most 8192 px a side)")->required();
  cmd->add_option("--scale", args->scale, "pixels per metre")->check(finiteIn(5.0, 1000.0));
  cmd->add_flag("--no-cspace", args->noCspace, "leave out the robot-radius C-space outlines");
  cmd->add_flag("--no-labels", args->noLabels, "leave out object ids");
  cmd->add_flag("-q,--quiet", args->quiet, "no \"wrote\" line");
  describeExitCodes(cmd);
  cmd->callback([args] { runRender(*args); });
}

}  // namespace namo::sim_host
