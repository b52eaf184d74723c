// `namo plan SCENE.json [-o PLAN.json]`: runs NAMO-PLAN on a scene file and
// writes the plan (stdout by default, a file atomically). Exit 0 solved,
// 3 no_plan, 4 budget or capacity exhausted (status error: the plan file
// says which), 2 bad input (the message names the field, line or flag),
// 5 an internal planner error or a start wedged inside the clearance
// (status error).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/planner/namo_planner.hpp"
#include "port/host/plan_io.hpp"
#include "port/host/scene_io.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

namespace {

struct PlanArgs {
  std::string scene;
  std::string output;
  double resolution = 0.05;
  bool resolutionGiven = false;
  long long budget = planner::NamoSettings{}.maxExpansions;
  int maxDepth = planner::NamoSettings{}.maxDepth;
  bool quiet = false;
};

// Smallest preset that holds the scene's grid; only planNamo is timed (the
// workspace is allocated and zeroed before the clock starts).
common::Status runPlanner(const planner::Scene& scene, const planner::NamoSettings& settings,
                          planner::Plan& plan) {
  const double w = std::ceil((scene.bounds.max.x - scene.bounds.min.x) / settings.resolution);
  const double h = std::ceil((scene.bounds.max.y - scene.bounds.min.y) / settings.resolution);
  std::unique_ptr<planner::NamoWorkspace25> small;
  std::unique_ptr<planner::NamoWorkspace400> large;
  planner::NamoWorkspaceBase* ws = nullptr;
  if (w * h <= static_cast<double>(limits::kGridCells25)) {
    small = std::make_unique<planner::NamoWorkspace25>();
    ws = small.get();
  } else {
    large = std::make_unique<planner::NamoWorkspace400>();
    ws = large.get();
  }
  const auto t0 = std::chrono::steady_clock::now();
  const common::Status status = planner::planNamo(scene, settings, *ws, plan);
  const auto t1 = std::chrono::steady_clock::now();
  plan.stats.planTimeUs = std::chrono::duration_cast<std::chrono::microseconds>(t1 - t0).count();
  return status;
}

void runPlan(const PlanArgs& args) {
  if (!args.output.empty() && sameFile(args.output, args.scene)) {
    fail("plan", kExitBadInput, "-o " + args.output + ": is the input scene; refusing to overwrite it");
    return;
  }
  auto scene = std::make_unique<planner::Scene>();
  std::string error;
  std::vector<port::host::ObjectExtras> extras;
  if (!port::host::loadSceneFile(args.scene, *scene, error, {}, &extras)) {
    fail("plan", kExitBadInput, error);
    return;
  }
  // Contacts on mesh objects at their vertices 0.5 to 1.0 m high (paper 4.4).
  const std::vector<planner::MeshView> meshes = port::host::meshViews(extras);
  scene->meshes = meshes.data();
  // The paper's contact rule: a mesh object with no vertex 0.5 to 1.0 m
  // high cannot be grasped; the loader made it fixed, say which.
  for (std::size_t i = 0; i < scene->objects.size() && !args.quiet; ++i) {
    if (!extras[i].leftFixed) continue;
    std::fprintf(stderr, "namo plan: objects[%zu] '%s': no mesh vertex 0.5 to 1.0 m high, cannot be grasped: planned around\n",
                 i, scene->objects[i].id.text);
  }
  planner::NamoSettings settings;
  settings.resolution = args.resolution;
  if (!args.resolutionGiven) {
    // A scene larger than the biggest preset (400 m^2 at 5 cm) is planned
    // on a coarser grid rather than refused: the smallest resolution, in
    // 5 mm steps, whose grid fits.
    const double res = planner::resolutionToFit(scene->bounds, settings.resolution, limits::kGridCells400);
    if (res != settings.resolution) {
      if (!args.quiet) {
        std::fprintf(stderr, "namo plan: %s: more than %zu cells at %.3f m: planning at %.3f m\n",
                     args.scene.c_str(), limits::kGridCells400, settings.resolution, res);
      }
      settings.resolution = res;
    }
  }
  settings.maxExpansions = args.budget;
  settings.maxDepth = args.maxDepth;
  auto plan = std::make_unique<planner::Plan>();
  const common::Status status = runPlanner(*scene, settings, *plan);
  if (status == common::Status::kInvalidArgument || status == common::Status::kDegenerate) {
    fail("plan", kExitBadInput,
         args.scene + ": the planner refused the scene at --resolution " + std::to_string(settings.resolution) +
             " m (" + common::toString(status) + ")");
    return;
  }
  std::string message;
  if (status == common::Status::kBudgetExhausted) {
    message = "work budget of " + std::to_string(settings.maxExpansions) + " expansions exhausted (--budget)";
  } else if (status == common::Status::kCollision) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "robot.pose: the start is closer than radius - %.3f m to an object or the bounds, and no move of "
                  "at most %.3f m along the clearance gradient clears it",
                  settings.pathSlack, 2.0 * geometry::kClearanceSlack_m);
    message = text;
  } else if (status == common::Status::kCapacityExceeded) {
    message = "a fixed capacity of the planner is too small for this scene (grid cells at --resolution " +
              std::to_string(settings.resolution) + " m, objects, grasps, plan poses or avoid list; README, Limits)";
  }
  if (args.output.empty()) {
    std::fputs(port::host::planToJson(*scene, *plan, status, message).c_str(), stdout);
  } else if (!port::host::savePlanFile(args.output, *scene, *plan, status, error, message)) {
    fail("plan", kExitBadInput, "-o: " + error);
    return;
  }
  if (!args.quiet) {
    std::fprintf(stderr, "%s: %s, %zu steps, %lld expansions, %lld us\n", scene->name.text,
                 port::host::outcomeName(status), plan->steps.size(), static_cast<long long>(plan->stats.expansions),
                 static_cast<long long>(plan->stats.planTimeUs));
    if (!message.empty()) std::fprintf(stderr, "namo plan: %s\n", message.c_str());
  }
  if (status == common::Status::kOk) {
    setExitCode(kExitOk);
  } else if (status == common::Status::kNoSolution) {
    setExitCode(kExitNoPlan);
  } else {
    setExitCode(status == common::Status::kBudgetExhausted || status == common::Status::kCapacityExceeded
                    ? kExitBudget
                    : kExitExecutionFailed);
  }
}

}  // namespace

void registerCommand_plan(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "plan a NAMO scene (NAMO-PLAN) and write the plan");
  cmd->add_option("scene", args->scene, "scene file (*.scene.json)")->required();
  cmd->add_option("-o,--output", args->output, "plan file to write (default: stdout)");
  cmd->add_option("--resolution", args->resolution,
                  "grid resolution [m]; without it, 0.05 or coarser when a large scene needs it")
      ->check(finiteIn(0.005, 1.0))
      ->each([args](const std::string&) { args->resolutionGiven = true; });
  cmd->add_option("--budget", args->budget, "work budget in search expansions")
      ->check(integerIn(1, kMaxPlanBudget));
  cmd->add_option("--max-depth", args->maxDepth, "most manipulations in a plan")
      ->check(integerIn(0, static_cast<long long>(limits::kMaxPlanDepth)));
  cmd->add_flag("-q,--quiet", args->quiet, "no summary on stderr");
  describeExitCodes(cmd);
  cmd->callback([args] { runPlan(*args); });
}

}  // namespace namo::sim_host
