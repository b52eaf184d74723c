// Physics speed: JVRC-1 in the MuJoCo plant standing in the Figure 4 scene
// (the table and the chair as free bodies on casters, the walls fixed) and
// in an empty room, one iteration a 5 ms control tick (5 physics steps of
// 1 ms, sensors read). The figure is `realtime_x`: simulated seconds per
// wall second on one core (wall time: UseRealTime). The whole `namo sim --plant mujoco` run prints
// its own (result.txt, "x real time"), with the executive and tracker in.
#include <benchmark/benchmark.h>

#include <string>

#include "port/host/scene_io.hpp"
#include "sim_host/mujoco/mujoco_plant.hpp"
#include "tests/control/jvrc1_robot.hpp"
#include "tests/exec/leg_poses.hpp"

namespace namo::sim_host::mujoco {
namespace {

using common::Status;
using geometry::Pose2;

const control::test::Jvrc1Robot& robot() { return control::test::jvrc1(); }

planner::Scene g_scene;  // static: scenes are large

// Standing at the scene's start, the soles 0.18 m apart.
control::ModelJointVector standing() {
  control::ModelJointVector q = robot().ready();
  const Pose2 soles[2] = {{0.0, 0.09, 0.0}, {0.0, -0.09, 0.0}};
  const double lift[2] = {0.0, 0.0};
  (void)exec::test::setLegs(robot().legs, Pose2{}, soles, lift, q);
  return q;
}

void stand(benchmark::State& state, const char* scenePath) {
  std::string error;
  g_scene = planner::Scene{};
  if (scenePath != nullptr && !port::host::loadSceneFile(scenePath, g_scene, error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  if (scenePath == nullptr) {
    g_scene.bounds = {{-2.0, -2.0}, {4.0, 2.0}};
    g_scene.robot.radius = 0.3;
  }
  const control::ModelJointVector q = standing();
  MujocoPlantSettings s;
  s.scene.robotDir = "data/robots/jvrc1_mj";
  static MujocoPlant plant;
  if (!robot().ok || !plant.configure(g_scene, robot().model, q, s, &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  port::RobotCommand c;
  c.jointCount = robot().model.dof();
  for (std::size_t i = 0; i < c.jointCount; ++i) c.jointTarget_rad[i] = q(static_cast<int>(i));
  port::RobotSensors sensors;
  for (auto _ : state) {
    if (plant.write(c) != Status::kOk || plant.read(&sensors) != Status::kOk) state.SkipWithError("plant");
    benchmark::DoNotOptimize(sensors);
  }
  state.counters["realtime_x"] =
      benchmark::Counter(1e-6 * static_cast<double>(s.dtUs) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.counters["fell"] = plant.fall().fell ? 1.0 : 0.0;
}

void BM_StandFigure4(benchmark::State& state) { stand(state, "data/scenes/figure4_table_chair.scene.json"); }
void BM_StandEmptyRoom(benchmark::State& state) { stand(state, nullptr); }

// 10 s of simulated time each (2000 ticks).
BENCHMARK(BM_StandFigure4)->Iterations(2000)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StandEmptyRoom)->Iterations(2000)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace namo::sim_host::mujoco

BENCHMARK_MAIN();
