// Perception benchmarks (Google Benchmark; figures, not pass/fail):
//  - BM_LabelFrame: label + fit one frame of 10 objects of 6 markers
//  - BM_WorldModelUpdate: the same frame all the way into the world model
//  - BM_TrcParse: TRC reader throughput (bytes/s) on an in-memory file
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>
#include <vector>

#include "core/perception/marker_labeler.hpp"
#include "core/perception/world_model.hpp"
#include "port/host/obj_mesh.hpp"
#include "port/host/trc_reader.hpp"
#include "port/host/trc_writer.hpp"
#include "tests/perception/synthetic_scene.hpp"

namespace {

using namespace namo;
using namespace namo::perception;

MarkerLabeler g_labeler;
LabelWorkspace g_workspace;
LabelResult g_result;
synth::Scene g_scene;
MarkerFrame g_frames[64];
synth::TrueLabel g_truth[limits::kMaxMarkersPerFrame];

void setUpScene(std::size_t spurious) {
  synth::Rng rng(12345);
  synth::makeTemplates(rng, 10, 6, 6, 0.03, &g_scene);
  synth::placeObjects(rng, &g_scene);
  synth::FrameOptions options;
  options.maxSpurious = spurious;
  for (std::size_t f = 0; f < 64; ++f) synth::makeFrame(rng, g_scene, options, static_cast<std::int64_t>(f), &g_frames[f], g_truth);
  if (g_labeler.configure(g_scene.templates, 10, LabelSettings{}) != common::Status::kOk) std::abort();
}

void BM_LabelFrame(benchmark::State& state) {
  setUpScene(static_cast<std::size_t>(state.range(0)));
  std::size_t f = 0;
  std::size_t seen = 0;
  for (auto _ : state) {
    const common::Status s = g_labeler.label(g_frames[f++ & 63], g_workspace, g_result);
    benchmark::DoNotOptimize(s);
    seen += g_result.seenCount;
  }
  state.counters["seen_per_frame"] = static_cast<double>(seen) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_LabelFrame)->Arg(0)->Arg(8)->Unit(benchmark::kMicrosecond);

// 10 objects of 6 markers with 8-vertex box meshes (3 static), plus a
// 4-marker robot: one frame all the way into the world model. Objects move
// every frame (a new pose each time), so their hull, C-space polygon and
// contacts are recomputed every frame: the worst case.
WorldModelUpdater g_updater;
WorldModelWorkspace g_worldWorkspace;
WorldModel g_world;
geometry::Vec3 g_box[8];
std::vector<geometry::Vec3> g_chair;  // data/meshes/chair.obj when range(1) is 1

void BM_WorldModelUpdate(benchmark::State& state) {
  synth::Rng rng(777);
  static synth::Scene scene;
  synth::makeTemplates(rng, 11, 6, 6, 0.03, &scene);  // 10 objects + robot
  scene.templates[10].count = 4;
  int c = 0;
  for (double z : {0.0, 0.8}) {
    for (double y : {-0.3, 0.3}) {
      for (double x : {-0.4, 0.4}) g_box[c++] = {x, y, z};
    }
  }
  static ObjectModel objects[10];
  for (int k = 0; k < 10; ++k) {
    objects[k].movable = k >= 3;
    objects[k].markers = scene.templates[k];
    objects[k].mesh = g_box;
    objects[k].meshCount = 8;
    if (state.range(1) == 1) {
      if (g_chair.empty()) g_chair = port::host::readObjFile("data/meshes/chair.obj").vertices;
      objects[k].mesh = g_chair.data();
      objects[k].meshCount = g_chair.size();
    }
  }
  RobotModel robot;
  robot.markers = scene.templates[10];
  WorldModelSettings settings;
  if (state.range(3) == 1) settings.uprightTolerance = 0.0;  // every object posed whole: the direct path
  if (g_updater.configure(objects, 10, robot, settings, g_worldWorkspace) != common::Status::kOk) std::abort();
  g_updater.reset(g_world);
  synth::FrameOptions options;
  options.maxSpurious = static_cast<std::size_t>(state.range(0));
  for (std::size_t f = 0; f < 64; ++f) {
    synth::placeObjects(rng, &scene);
    for (std::size_t k = 0; k < 10 && state.range(2) == 1; ++k) {  // furniture: upright, on the floor
      scene.T_world_model[k].rotation = rng.yawRotation(0.0);
      scene.T_world_model[k].translation.z() = 0.0;
    }
    synth::makeFrame(rng, scene, options, static_cast<std::int64_t>(f), &g_frames[f], g_truth);
  }
  std::size_t f = 0;
  double time = 0.0;
  for (auto _ : state) {
    MarkerFrame& frame = g_frames[f++ & 63];
    frame.time = time;
    time += 1.0 / 30.0;
    const common::Status s = g_updater.update(frame, g_worldWorkspace, g_world);
    benchmark::DoNotOptimize(s);
  }
  std::size_t seen = 0;
  for (std::size_t k = 0; k < 10; ++k) seen += g_world.objects[k].seenThisFrame ? 1 : 0;
  state.counters["seen_last_frame"] = static_cast<double>(seen);
}
// range(0): spurious markers; range(1): 1 = every object the generated
// chair mesh (986 vertices, run from the repository root), 0 = 8-vertex
// boxes; range(2): 1 = objects upright on the floor (furniture; the fitted
// pose tilts by the marker noise only), 0 = tilted up to 0.2 rad and lifted
// 0.3 to 1 m (the labeller's scene: every object takes the direct path);
// range(3): 1 = the direct path forced (uprightTolerance 0), for comparison.
BENCHMARK(BM_WorldModelUpdate)
    ->Args({0, 0, 0, 0})
    ->Args({8, 0, 0, 0})
    ->Args({0, 1, 0, 0})
    ->Args({0, 0, 1, 0})
    ->Args({0, 1, 1, 0})
    ->Args({0, 1, 1, 1})
    ->Unit(benchmark::kMicrosecond);

std::string makeTrc(std::size_t markers, std::size_t frames) {
  std::ostringstream out;
  port::host::TrcWriteSettings settings;
  settings.dataRate = 100.0;
  settings.numFrames = static_cast<long>(frames);
  settings.decimals = 3;
  for (std::size_t i = 0; i < markers; ++i) settings.markerNames.push_back("M" + std::to_string(i));
  port::host::TrcWriter writer;
  if (writer.begin(out, settings) != common::Status::kOk) std::abort();
  synth::Rng rng(7);
  MarkerFrame frame;
  frame.count = markers;
  for (std::size_t f = 0; f < frames; ++f) {
    frame.frameNumber = static_cast<std::int64_t>(f + 1);
    frame.time = static_cast<double>(f) / 100.0;
    for (std::size_t i = 0; i < markers; ++i) {
      const double x = rng.uniform(-2.0, 2.0);
      const double y = rng.uniform(0.0, 2.0);
      const double z = rng.uniform(-2.0, 2.0);
      frame.markers[i] = Marker{x, y, z};
      frame.valid[i] = rng.uniform() > 0.02;
    }
    if (writer.write(frame) != common::Status::kOk) std::abort();
  }
  return out.str();
}

void BM_TrcParse(benchmark::State& state) {
  const std::string text = makeTrc(41, 2000);
  MarkerFrame frame;
  for (auto _ : state) {
    std::istringstream in(text);
    port::host::TrcReader reader;
    if (reader.open(in, "bench.trc") != common::Status::kOk) std::abort();
    std::size_t n = 0;
    while (reader.next(&frame) == common::Status::kOk) ++n;
    benchmark::DoNotOptimize(n);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(text.size()));
  state.counters["file_MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_TrcParse)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
