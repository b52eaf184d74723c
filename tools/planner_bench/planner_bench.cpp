// Benchmarks of planNamo on scenes built in code (tests/planner/test_scenes.hpp).
// Prints the planner's fixed state size first, then per scene the time and
// counters: expansions, manipulations, solved (1) or not (0).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

#include "core/planner/namo_planner.hpp"
#include "tests/planner/test_scenes.hpp"

namespace {

using namespace namo;

template <class Ws>
void runScene(benchmark::State& state, const planner::Scene& scene, const planner::NamoSettings& settings) {
  auto ws = std::make_unique<Ws>();
  auto plan = std::make_unique<planner::Plan>();
  common::Status s = common::Status::kInternal;
  for (auto _ : state) {
    s = planner::planNamo(scene, settings, *ws, *plan);
    benchmark::DoNotOptimize(s);
  }
  int manip = 0;
  for (const planner::PlanStep& st : plan->steps) manip += st.type == planner::StepType::kManipulate ? 1 : 0;
  state.counters["expansions"] = static_cast<double>(plan->stats.expansions);
  state.counters["manipulations"] = manip;
  state.counters["solved"] = s == common::Status::kOk ? 1 : 0;
  state.counters["objects"] = static_cast<double>(scene.objects.size());
}

void BM_Figure1(benchmark::State& state) {
  planner::Scene scene;
  test::figure1(scene);
  runScene<planner::NamoWorkspace25>(state, scene, {});
}
BENCHMARK(BM_Figure1)->Unit(benchmark::kMicrosecond);

void BM_Figure4(benchmark::State& state) {
  planner::Scene scene;
  test::figure4(scene);
  runScene<planner::NamoWorkspace25>(state, scene, {});
}
BENCHMARK(BM_Figure4)->Unit(benchmark::kMicrosecond);

// Movable objects in a 5 m x 5 m room (25 m^2), seeded layouts.
void BM_Objects25m2(benchmark::State& state) {
  planner::Scene scene;
  test::clutterScene(scene, static_cast<int>(state.range(0)), 5.0, static_cast<std::uint64_t>(state.range(1)));
  runScene<planner::NamoWorkspace25>(state, scene, {});
}
BENCHMARK(BM_Objects25m2)
    ->ArgsProduct({{1, 5, 10, 20, 30}, {1, 2, 3}})
    ->ArgNames({"movable", "seed"})
    ->Unit(benchmark::kMicrosecond);

// Ten movable objects, room side 5, 7, 10 m at 5 cm.
void BM_GridSide(benchmark::State& state) {
  planner::Scene scene;
  test::clutterScene(scene, 10, static_cast<double>(state.range(0)), 1);
  runScene<planner::NamoWorkspace100>(state, scene, {});
}
BENCHMARK(BM_GridSide)->Arg(5)->Arg(7)->Arg(10)->ArgName("side_m")->Unit(benchmark::kMicrosecond);

// Figure 1 at resolutions 10, 5 and 2.5 cm (cells x 4 each halving).
void BM_Resolution(benchmark::State& state) {
  planner::Scene scene;
  test::figure1(scene);
  planner::NamoSettings s;
  s.resolution = static_cast<double>(state.range(0)) / 1000.0;
  runScene<planner::NamoWorkspace100>(state, scene, s);
}
BENCHMARK(BM_Resolution)->Arg(100)->Arg(50)->Arg(25)->ArgName("res_mm")->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  std::printf("planner state: NamoWorkspace25 %zu bytes (%.1f KiB, %zu cells), NamoWorkspace100 %zu bytes "
              "(%.1f KiB, %zu cells), Plan %zu bytes\n",
              sizeof(planner::NamoWorkspace25), sizeof(planner::NamoWorkspace25) / 1024.0,
              limits::kGridCells25, sizeof(planner::NamoWorkspace100),
              sizeof(planner::NamoWorkspace100) / 1024.0, limits::kGridCells100, sizeof(planner::Plan));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
