// `namo plan SCENE.json [-o PLAN.json]`: runs NAMO-PLAN on a scene file and
// writes the plan (stdout by default). Exit 0 solved, 3 no_plan, 4 budget
// exhausted (status error, code budget_exhausted), 2 bad input (the message
// names the field or line), 1 any other planner error (status error).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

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
  long long budget = 0;
  int maxDepth = -1;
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

}  // namespace

void registerCommand_plan(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "plan a NAMO scene (NAMO-PLAN) and write the plan");
  cmd->add_option("scene", args->scene, "scene file (*.scene.json)")->required();
  cmd->add_option("-o,--output", args->output, "plan file to write (default: stdout)");
  cmd->add_option("--resolution", args->resolution,
                  "grid resolution [m] (default 0.05, coarser when a large scene needs it)")
      ->check(CLI::PositiveNumber)
      ->each([args](const std::string&) { args->resolutionGiven = true; });
  cmd->add_option("--budget", args->budget, "work budget in expansions (default: planner's)");
  cmd->add_option("--max-depth", args->maxDepth, "most manipulations in a plan (default: planner's)");
  cmd->add_flag("-q,--quiet", args->quiet, "no summary on stderr");
  cmd->callback([args] {
    auto scene = std::make_unique<planner::Scene>();
    std::string error;
    if (!port::host::loadSceneFile(args->scene, *scene, error)) {
      std::fprintf(stderr, "bad input: %s\n", error.c_str());
      setExitCode(kExitBadInput);
      return;
    }
    planner::NamoSettings settings;
    settings.resolution = args->resolution;
    if (!args->resolutionGiven) {
      // A scene larger than the biggest preset (400 m^2 at 5 cm) is planned
      // on a coarser grid rather than refused: the smallest resolution, in
      // 5 mm steps, whose grid fits.
      const double res = planner::resolutionToFit(scene->bounds, settings.resolution, limits::kGridCells400);
      if (res != settings.resolution) {
        if (!args->quiet) {
          std::fprintf(stderr, "%s: more than %zu cells at %.3f m: planning at %.3f m\n", args->scene.c_str(),
                       limits::kGridCells400, settings.resolution, res);
        }
        settings.resolution = res;
      }
    }
    if (args->budget > 0) settings.maxExpansions = args->budget;
    if (args->maxDepth >= 0) settings.maxDepth = args->maxDepth;
    auto plan = std::make_unique<planner::Plan>();
    const common::Status status = runPlanner(*scene, settings, *plan);
    if (status == common::Status::kInvalidArgument || status == common::Status::kDegenerate) {
      std::fprintf(stderr, "bad input: %s: the planner refused the scene (%s)\n", args->scene.c_str(),
                   common::toString(status));
      setExitCode(kExitBadInput);
      return;
    }
    std::string message;
    if (status == common::Status::kBudgetExhausted) {
      message = "work budget of " + std::to_string(settings.maxExpansions) + " expansions exhausted";
    } else if (status == common::Status::kCapacityExceeded) {
      message = "a fixed capacity of the planner is too small for this scene (grid cells, objects, "
                "grasps, plan poses or avoid list)";
    }
    if (args->output.empty()) {
      std::fputs(port::host::planToJson(*scene, *plan, status, message).c_str(), stdout);
    } else if (!port::host::savePlanFile(args->output, *scene, *plan, status, error, message)) {
      std::fprintf(stderr, "cannot write plan: %s\n", error.c_str());
      setExitCode(kExitFailure);
      return;
    }
    if (!args->quiet) {
      std::fprintf(stderr, "%s: %s, %zu steps, %lld expansions, %lld us\n", scene->name.text,
                   port::host::outcomeName(status), plan->steps.size(),
                   static_cast<long long>(plan->stats.expansions),
                   static_cast<long long>(plan->stats.planTimeUs));
    }
    if (status == common::Status::kOk) {
      setExitCode(kExitOk);
    } else if (status == common::Status::kNoSolution) {
      setExitCode(kExitNoPlan);
    } else {
      setExitCode(status == common::Status::kBudgetExhausted ? kExitBudget : kExitFailure);
    }
  });
}

}  // namespace namo::sim_host
