// Lattice walks of whole NAMO plans: every navigate step's query made as
// `namo walk` makes it (solveWalk from where the robot stands after the
// previous step, the objects where the plan has moved them, exact clearance,
// the walk budget of 20000 expansions), on the main job's Figure 4 scene
// (data/scenes/figure4_table_chair.scene.json) and on 400 m^2 building
// floors (the planner's 400 m^2 preset: 100 movables, seeds 1 to 3 as in
// planner_bench's targets). A walk that finds no path leaves the robot on
// the plan's pose, as if it had. BM_PlanWalks times all the walks of a plan,
// BM_LongestWalk the one whose plan path is the longest. Counters: walks,
// expansions (summed), max_expansions (the largest walk), failed (walks that
// found no path within the budget), path_m (the longest plan path [m]).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/exec/walk_policy.hpp"
#include "core/planner/namo_planner.hpp"
#include "port/host/scene_io.hpp"
#include "tools/scene_gen/building.hpp"

namespace namo::locomotion {
namespace {

using geometry::Pose2;

// One navigate step of a plan: the world it walks in and its query.
struct WalkStep {
  std::vector<Pose2> motion;  // every object's motion since the scene start
  exec::WalkInput input;      // obstacles filled in when it runs
  double planPath_m = 0.0;    // length of the plan's own path for the step
};

struct PlanWalks {
  std::unique_ptr<planner::Scene> scene = std::make_unique<planner::Scene>();
  std::vector<WalkStep> steps;
  std::string error;  // why the plan could not be walked, or empty
};

NavWorkspace g_walkWs;
NavResult g_walkResult;
NavObstacles g_walkObstacles;
exec::WalkResult g_walk;

exec::WalkSettings walkSettings() {  // as namo walk
  exec::WalkSettings ws;
  ws.nav.clearanceMargin = 0.0;
  ws.nav.expansionBudget = 20000;
  ws.retreat_m = 0.0;
  ws.preferredExtraClearance_m = 0.0;
  ws.escapeShrink_m = 0.0;
  return ws;
}

common::Status buildWorld(const planner::Scene& scene, const WalkStep& step) {
  return exec::buildNavObstacles(scene, step.motion.data(), -1, g_walkObstacles);
}

// The step's walk in the world buildWorld made.
common::Status walk(const WalkStep& step) {
  exec::WalkInput in = step.input;
  in.obstacles = &g_walkObstacles;
  exec::WalkWorkspace ws{g_walkWs, g_walkResult};
  return exec::solveWalk(in, walkSettings(), ws, g_walk);
}

// The navigate queries of the scene's plan, the robot walking each as planned.
void collectSteps(const planner::Plan& plan, PlanWalks& w) {
  const planner::Scene& scene = *w.scene;
  std::vector<Pose2> motion(scene.objects.size());
  Pose2 robot = scene.robot.start;
  for (std::size_t si = 0; si < plan.steps.size(); ++si) {
    const planner::PlanStep& step = plan.steps[si];
    const Pose2* poses = plan.poses.data() + step.firstPose;
    const Pose2 a = poses[0];
    const Pose2 b = poses[step.poseCount - 1];
    if (step.type == planner::StepType::kManipulate) {
      if (step.object >= 0) motion[step.object] = b.compose(a.inverse()).compose(motion[step.object]);
      robot = b;
      continue;
    }
    const bool last = si + 1 == plan.steps.size();
    WalkStep ws;
    ws.motion = motion;
    ws.input.start_world = robot;
    ws.input.target_world = last ? Pose2{scene.goal.x, scene.goal.y, scene.goalHasYaw ? scene.goalYaw : 0.0} : b;
    ws.input.robotRadius_m = scene.robot.radius;
    ws.input.goalTolerance_m = last ? scene.goalTolerance : 0.05;
    ws.input.goalHasYaw = last ? scene.goalHasYaw : true;
    ws.input.yawTolerance_rad = NavQuery{}.yawTolerance;
    ws.input.exactTarget = !last;
    for (std::uint32_t i = 1; i < step.poseCount; ++i) {
      ws.planPath_m += geometry::norm(poses[i].position() - poses[i - 1].position());
    }
    w.steps.push_back(ws);
    const bool walked = buildWorld(scene, ws) == common::Status::kOk && walk(ws) == common::Status::kOk;
    robot = walked ? g_walk.path_world[g_walk.path_world.size() - 1] : ws.input.target_world;
  }
}

// 0: Figure 4; 1..3: a 400 m^2 floor with 100 movables, seed 1..3.
const PlanWalks& planWalks(int which) {
  static std::unique_ptr<PlanWalks> cache[4];
  if (cache[which] != nullptr) return *cache[which];
  cache[which] = std::make_unique<PlanWalks>();
  PlanWalks& w = *cache[which];
  if (which == 0) {
    if (!port::host::loadSceneFile(NAMO_BENCH_DATA_DIR "/scenes/figure4_table_chair.scene.json", *w.scene, w.error)) {
      return w;
    }
  } else {
    const tools::BuildingSpec spec{400.0, 100, 1 + (which - 1) * 15 / 7, static_cast<std::uint64_t>(which)};
    if (!tools::generateBuilding(spec, *w.scene, w.error)) return w;
  }
  static auto namoWs = std::make_unique<planner::NamoWorkspace400>();
  planner::NamoSettings settings;
  settings.resolution = planner::resolutionToFit(w.scene->bounds, settings.resolution, limits::kGridCells400);
  auto plan = std::make_unique<planner::Plan>();
  if (planner::planNamo(*w.scene, settings, *namoWs, *plan) != common::Status::kOk) {
    w.error = "no NAMO plan";
    return w;
  }
  collectSteps(*plan, w);
  return w;
}

const char* const kSceneNames[] = {"figure4", "floor400_seed1", "floor400_seed2", "floor400_seed3"};

// Times the walks of scene `which`: all, or the longest only.
void timeWalks(benchmark::State& state, int which, bool longestOnly) {
  const PlanWalks& w = planWalks(which);
  state.SetLabel(kSceneNames[which]);
  if (!w.error.empty() || w.steps.empty()) {
    state.SkipWithError(w.error.empty() ? "no walks" : w.error.c_str());
    return;
  }
  std::size_t first = 0;
  std::size_t last = w.steps.size();
  if (longestOnly) {
    for (std::size_t i = 1; i < w.steps.size(); ++i) {
      if (w.steps[i].planPath_m > w.steps[first].planPath_m) first = i;
    }
    last = first + 1;
  }
  std::int64_t expansions = 0;
  std::int64_t maxExpansions = 0;
  int failed = 0;
  for (auto _ : state) {
    expansions = 0;
    maxExpansions = 0;
    failed = 0;
    for (std::size_t i = first; i < last; ++i) {
      state.PauseTiming();  // the obstacles are the executive's work, not the walk's
      const common::Status built = buildWorld(*w.scene, w.steps[i]);
      state.ResumeTiming();
      const common::Status s = built == common::Status::kOk ? walk(w.steps[i]) : built;
      failed += s == common::Status::kOk ? 0 : 1;
      expansions += g_walk.expansions;
      maxExpansions = g_walk.expansions > maxExpansions ? g_walk.expansions : maxExpansions;
    }
  }
  double longest = 0.0;
  for (std::size_t i = first; i < last; ++i) longest = std::fmax(longest, w.steps[i].planPath_m);
  state.counters["walks"] = static_cast<double>(last - first);
  state.counters["expansions"] = static_cast<double>(expansions);
  state.counters["max_expansions"] = static_cast<double>(maxExpansions);
  state.counters["failed"] = failed;
  state.counters["path_m"] = longest;
}

void BM_PlanWalks(benchmark::State& state) { timeWalks(state, static_cast<int>(state.range(0)), false); }
BENCHMARK(BM_PlanWalks)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_LongestWalk(benchmark::State& state) { timeWalks(state, static_cast<int>(state.range(0)), true); }
BENCHMARK(BM_LongestWalk)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace namo::locomotion
