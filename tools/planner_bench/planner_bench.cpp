// Benchmarks of planNamo: the paper's Figures 1 and 4 and clutter in one
// room (tests/planner/test_scenes.hpp), Figures 1 and 4 from data/scenes
// with footprints and with meshes, and building floors of rooms and
// corridors (tools/scene_gen/building.hpp) against floor area and number of
// movables. Each line: CPU time and counters: expansions, manipulations,
// solved (1) or not (0), objects (walls included), cells of the grid, the
// resolution it was planned at [mm] (coarser when the floor exceeds the
// 400 m^2 preset), and the memory the plan used [KiB]: the grid's share of
// the workspace (NamoWorkspace400's bytes a cell times the cells) plus the
// part that does not scale with the grid. tools/planner_bench/plot_scaling.py
// turns the JSON output into the scaling plot.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/exec/plan_scene.hpp"
#include "core/planner/namo_planner.hpp"
#include "port/host/scene_io.hpp"
#include "tests/planner/test_scenes.hpp"
#include "tools/scene_gen/building.hpp"

namespace {

using namespace namo;

// Bytes of NamoWorkspace400 per grid cell (everything but the fixed state).
constexpr double kBytesPerCell =
    static_cast<double>(sizeof(planner::NamoWorkspace400) - sizeof(planner::NamoFixedState)) / limits::kGridCells400;

planner::NamoWorkspace400& workspace() {
  static auto ws = std::make_unique<planner::NamoWorkspace400>();
  return *ws;
}

void runScene(benchmark::State& state, const planner::Scene& scene, planner::NamoSettings settings) {
  settings.resolution = planner::resolutionToFit(scene.bounds, settings.resolution, limits::kGridCells400);
  auto plan = std::make_unique<planner::Plan>();
  common::Status s = common::Status::kInternal;
  for (auto _ : state) {
    s = planner::planNamo(scene, settings, workspace(), *plan);
    benchmark::DoNotOptimize(s);
  }
  int manip = 0;
  for (const planner::PlanStep& st : plan->steps) manip += st.type == planner::StepType::kManipulate ? 1 : 0;
  const double cells = std::ceil((scene.bounds.max.x - scene.bounds.min.x) / settings.resolution) *
                       std::ceil((scene.bounds.max.y - scene.bounds.min.y) / settings.resolution);
  state.counters["expansions"] = static_cast<double>(plan->stats.expansions);
  state.counters["manipulations"] = manip;
  state.counters["solved"] = s == common::Status::kOk ? 1 : 0;
  state.counters["objects"] = static_cast<double>(scene.objects.size());
  state.counters["cells"] = cells;
  state.counters["resolution_mm"] = settings.resolution * 1000.0;
  state.counters["memory_KiB"] = (cells * kBytesPerCell + sizeof(planner::NamoFixedState)) / 1024.0;
}

void BM_Figure1(benchmark::State& state) {
  auto scene = std::make_unique<planner::Scene>();
  test::figure1(*scene);
  runScene(state, *scene, {});
}
BENCHMARK(BM_Figure1)->Unit(benchmark::kMicrosecond);

void BM_Figure4(benchmark::State& state) {
  auto scene = std::make_unique<planner::Scene>();
  test::figure4(*scene);
  runScene(state, *scene, {});
}
BENCHMARK(BM_Figure4)->Unit(benchmark::kMicrosecond);

// A scene file with its meshes (Scene::meshes set); false: skipped with the error.
struct SceneFile {
  std::unique_ptr<planner::Scene> scene = std::make_unique<planner::Scene>();
  std::vector<port::host::ObjectExtras> extras;
  std::vector<planner::MeshView> meshes;
};
bool loadSceneFile(benchmark::State& state, const char* path, SceneFile* f) {
  std::string error;
  if (!port::host::loadSceneFile(path, *f->scene, error, {}, &f->extras)) {
    state.SkipWithError(error.c_str());
    return false;
  }
  f->meshes = port::host::meshViews(f->extras);
  f->scene->meshes = f->meshes.data();
  return true;
}

// The scene files of Figures 1 and 4, footprint and mesh versions side by
// side (run from the repository root): the mesh versions take contacts at
// mesh vertices 0.5 to 1.0 m high, the footprint ones at hand height.
void BM_SceneFile(benchmark::State& state, const char* path) {
  SceneFile file;
  if (!loadSceneFile(state, path, &file)) return;
  const planner::Scene* scene = file.scene.get();
  runScene(state, *scene, {});
}
BENCHMARK_CAPTURE(BM_SceneFile, figure1_chair, "data/scenes/figure1_chair.scene.json")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SceneFile, figure1_chair_mesh, "data/scenes/figure1_chair_mesh.scene.json")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SceneFile, figure4_table_chair, "data/scenes/figure4_table_chair.scene.json")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SceneFile, figure4_table_chair_mesh, "data/scenes/figure4_table_chair_mesh.scene.json")
    ->Unit(benchmark::kMicrosecond);

// The executive's replan input (core/exec/plan_scene.hpp) for the same
// files, every movable object moved 1 cm and turned 5 mrad about the world
// origin (tracker noise): footprints moved, meshes posed and their upright
// footprints placed. Planning itself is BM_SceneFile.
void BM_ReplanScene(benchmark::State& state, const char* path) {
  SceneFile file;
  if (!loadSceneFile(state, path, &file)) return;
  const planner::Scene* scene = file.scene.get();
  const std::vector<geometry::Pose2> motion(scene->objects.size(), geometry::Pose2{0.01, 0.0, 0.005});
  auto out = std::make_unique<planner::Scene>();
  std::vector<planner::MeshView> posed(limits::kMaxPlanMeshes);
  auto meshWs = std::make_unique<geometry::MeshWorkspace>();
  exec::PlanSceneWorkspace ws{meshWs.get()};
  exec::PlanSceneResult r;
  r.scene = out.get();
  r.meshes = posed.data();
  for (auto _ : state) {
    if (exec::solvePlanScene({scene, motion.data(), scene->robot.start}, ws, r) != common::Status::kOk) {
      state.SkipWithError("solvePlanScene failed");
      return;
    }
    benchmark::DoNotOptimize(out->objects[0].footprint.data());
  }
  state.counters["meshes"] = static_cast<double>(r.meshesPosed);
}
BENCHMARK_CAPTURE(BM_ReplanScene, figure1_chair, "data/scenes/figure1_chair.scene.json")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReplanScene, figure1_chair_mesh, "data/scenes/figure1_chair_mesh.scene.json")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReplanScene, figure4_table_chair, "data/scenes/figure4_table_chair.scene.json")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReplanScene, figure4_table_chair_mesh, "data/scenes/figure4_table_chair_mesh.scene.json")
    ->Unit(benchmark::kMicrosecond);

// Movable objects in a 5 m x 5 m room (25 m^2), seeded layouts.
void BM_Objects25m2(benchmark::State& state) {
  auto scene = std::make_unique<planner::Scene>();
  test::clutterScene(*scene, static_cast<int>(state.range(0)), 5.0, static_cast<std::uint64_t>(state.range(1)));
  runScene(state, *scene, {});
}
BENCHMARK(BM_Objects25m2)
    ->ArgsProduct({{1, 5, 10, 20, 30}, {1, 2, 3}})
    ->ArgNames({"movable", "seed"})
    ->Unit(benchmark::kMicrosecond);

// A building floor: area [m^2], movables, blocked doorways, seed.
void BM_Building(benchmark::State& state) {
  auto scene = std::make_unique<planner::Scene>();
  const tools::BuildingSpec spec{static_cast<double>(state.range(0)), static_cast<int>(state.range(1)),
                                 static_cast<int>(state.range(2)), static_cast<std::uint64_t>(state.range(3))};
  std::string why;
  if (!tools::generateBuilding(spec, *scene, why)) {
    state.SkipWithError(why.c_str());
    return;
  }
  runScene(state, *scene, {});
}

// The targets: 100 movables on 400 m^2 needing 1 to 16 moved, 10 movables
// on 25 m^2 (two doorways there, so 1 or 2 moved).
void targets(benchmark::internal::Benchmark* b) {
  for (int seed = 1; seed <= 8; ++seed) b->Args({400, 100, 1 + (seed - 1) * 15 / 7, seed});
  for (int seed = 1; seed <= 8; ++seed) b->Args({25, 10, 1 + seed % 2, seed});
}
// The sweeps: area at 10 movables, movables at 400 m^2; 2 blocked doorways.
void sweeps(benchmark::internal::Benchmark* b) {
  for (int area : {25, 100, 400, 1600}) {
    for (int seed = 1; seed <= 3; ++seed) b->Args({area, 10, 2, seed});
  }
  for (int movables : {10, 30, 100, 300}) {
    for (int seed = 1; seed <= 3; ++seed) b->Args({400, movables, 2, seed});
  }
}
BENCHMARK(BM_Building)->Apply(targets)->ArgNames({"area", "movables", "blocked", "seed"})->Unit(benchmark::kMillisecond)
    ->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_Building)->Name("BM_BuildingSweep")->Apply(sweeps)->ArgNames({"area", "movables", "blocked", "seed"})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  std::printf("planner workspace: NamoWorkspace400 %zu bytes (%.1f MiB, %zu cells, %.1f B a cell), fixed state %zu "
              "bytes, Plan %zu bytes, Scene %zu bytes\n",
              sizeof(planner::NamoWorkspace400), sizeof(planner::NamoWorkspace400) / 1048576.0, limits::kGridCells400,
              kBytesPerCell, sizeof(planner::NamoFixedState), sizeof(planner::Plan), sizeof(planner::Scene));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
