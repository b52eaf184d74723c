// Locomotion figures: lattice navigation query times on a Figure-1-like
// scene (5 m x 5 m room, a wall with a gap between robot and goal), on
// Figure-4-like targets (a cluttered room) and straight walks onto a pose,
// expansions per second, the cost of the preview gains and of one
// preview-control tick. The walks of whole plans are in plan_walks.cpp.
#include <benchmark/benchmark.h>

#include <cstdio>

#include "core/locomotion/nav_lattice.hpp"
#include "core/locomotion/walk_generator.hpp"
#include "tests/locomotion/nav_test_scenes.hpp"

namespace namo::locomotion {
namespace {

NavWorkspace g_ws;
// As the Cortex-M7 image's: node positions replayed, not kept (24 B a node).
NavWorkspaceN<limits::kMaxNavNodes, limits::kNavHashSlots, limits::kMaxNavOpen, limits::kNavHeuristicCells, false>
    g_replayWs;
NavResult g_result;

struct Query {
  const char* name;
  geometry::Pose2 start;
  geometry::Vec2 goal;
};

// Figure 4-like targets: the robot at one spot, goals spread over the room.
const Query kFigure4Queries[] = {
    {"fig4_a", {0.5, 0.5, 0.0}, {4.5, 4.5}}, {"fig4_b", {0.5, 0.5, 0.0}, {2.0, 3.4}},
    {"fig4_c", {0.5, 0.5, 0.0}, {4.6, 2.6}}, {"fig4_d", {0.5, 0.5, 0.0}, {0.6, 4.5}},
    {"fig4_e", {0.5, 0.5, 0.0}, {3.2, 0.5}}, {"fig4_f", {0.5, 0.5, 0.0}, {3.0, 3.1}},
};

void runQuery(benchmark::State& state, const test_scenes::TestScene& scene, const Query& q,
              double weight, NavWorkspaceBase* ws = &g_ws, bool walkGoal = false) {
  static NavObstacles obs;
  if (test_scenes::toObstacles(scene, &obs) != common::Status::kOk) {
    state.SkipWithError("scene");
    return;
  }
  NavQuery query;
  query.start_world = q.start;
  query.goal_world = q.goal;
  if (walkGoal) {  // a walk onto a plan pose: 5 cm, the start's heading
    query.goalTolerance = 0.05;
    query.goalHasYaw = true;
    query.goalYaw = q.start.yaw;
  }
  NavSettings settings;
  settings.heuristicWeight = weight;
  std::size_t expansions = 0;
  common::Status status = common::Status::kInternal;
  for (auto _ : state) {
    status = planNavigation({obs, query}, settings, *ws, g_result);
    expansions += g_result.expansions;
    benchmark::DoNotOptimize(g_result.cost);
  }
  state.counters["status"] = static_cast<double>(status);
  state.counters["expansions"] = static_cast<double>(g_result.expansions);
  state.counters["nodes"] = static_cast<double>(g_result.nodes);
  state.counters["poses"] = static_cast<double>(g_result.path.poses_world.size());
  state.counters["cost"] = static_cast<double>(g_result.cost);
  state.counters["expansions_per_s"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
}

void BM_NavFigure1(benchmark::State& state) {
  const Query q{"fig1", {0.8, 1.2, 0.0}, {4.2, 3.8}};
  runQuery(state, test_scenes::figure1Scene(), q, static_cast<double>(state.range(0)) / 10.0);
}
BENCHMARK(BM_NavFigure1)->Arg(10)->Arg(15)->Arg(20)->Unit(benchmark::kMillisecond);

// The same queries with replayed positions: the time a walk up the parent
// chain per expansion adds.
void BM_NavFigure1Replayed(benchmark::State& state) {
  const Query q{"fig1", {0.8, 1.2, 0.0}, {4.2, 3.8}};
  runQuery(state, test_scenes::figure1Scene(), q, static_cast<double>(state.range(0)) / 10.0, &g_replayWs);
}
BENCHMARK(BM_NavFigure1Replayed)->Arg(10)->Arg(15)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_NavFigure4(benchmark::State& state) {
  const Query& q = kFigure4Queries[state.range(0)];
  state.SetLabel(q.name);
  runQuery(state, test_scenes::figure4Scene(), q, 1.5);
}
BENCHMARK(BM_NavFigure4)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

// A straight walk of `range` cm in an empty room onto a pose (5 cm, the
// start's heading), as a walk before a manipulation: expansions should grow
// with the steps, not with the area the heuristic leaves open.
void BM_NavStraight(benchmark::State& state) {
  test_scenes::TestScene room;
  room.bounds = {{0.0, 0.0}, {5.0, 5.0}};
  const double length = static_cast<double>(state.range(0)) / 100.0;
  const Query q{"straight", {1.0, 2.5, 0.0}, {1.0 + length, 2.5}};
  runQuery(state, room, q, 1.5, &g_ws, true);
}
BENCHMARK(BM_NavStraight)->Arg(50)->Arg(130)->Arg(300)->Unit(benchmark::kMillisecond);

void BM_PreviewGains(benchmark::State& state) {
  static PreviewGains gains;
  for (auto _ : state) {
    benchmark::DoNotOptimize(computePreviewGains(PreviewSettings{}, &gains));
  }
  state.counters["riccati_iterations"] = gains.iterations;
}
BENCHMARK(BM_PreviewGains)->Unit(benchmark::kMicrosecond);

void BM_PreviewTick(benchmark::State& state) {
  static PreviewGains gains;
  (void)computePreviewGains(PreviewSettings{}, &gains);
  static PreviewController c;
  (void)c.reset(&gains, {0.0, 0.0}, {0.0, 0.0});
  double z = 0.0;
  for (auto _ : state) {
    z = z > 0.1 ? 0.0 : z + 1e-4;
    c.tick({z, -z});
    benchmark::DoNotOptimize(c.state());
  }
}
BENCHMARK(BM_PreviewTick);

// One walk tick: ZMP reference lookup for the horizon's newest sample plus
// the controller.
void BM_WalkTick(benchmark::State& state) {
  static PreviewGains gains;
  (void)computePreviewGains(PreviewSettings{}, &gains);
  static WalkPlan plan;
  static common::FixedVector<geometry::Pose2, limits::kMaxNavPathPoses> path;
  path.clear();
  geometry::Pose2 p{0.0, 0.0, 0.0};
  NavAction a{NavActionKind::kForward, 2};
  for (int i = 0; i < 100; ++i) {
    (void)path.pushBack(p);
    p = applyNavAction(p, a);
  }
  (void)planFootsteps(path, FootstepSettings{}, &plan);
  WalkGenerator gen;
  WalkSample s;
  (void)gen.start(&plan, &gains);
  for (auto _ : state) {
    if (gen.done()) (void)gen.start(&plan, &gains);
    (void)gen.tick(&s);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_WalkTick);

}  // namespace
}  // namespace namo::locomotion

BENCHMARK_MAIN();
