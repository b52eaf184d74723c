// Seeded synthetic tracker frames for labelling tests and benchmarks:
// random rigid marker templates placed on a floor grid, observed with noise,
// occlusions, spurious markers and shuffled order, with the true labels.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/limits.hpp"
#include "core/perception/marker_frame.hpp"
#include "core/perception/marker_template.hpp"
#include "core/perception/rigid_fit.hpp"
#include "tests/perception/test_rng.hpp"

namespace namo::perception::synth {

// Who a frame marker really is.
struct TrueLabel {
  int object = -1;  // -1: spurious
  int marker = -1;
};

struct FrameOptions {
  double noiseSigma = 0.001;        // [m] per axis
  double missingProbability = 0.1;  // per marker
  std::size_t maxSpurious = 8;      // uniform in 0 .. maxSpurious per frame
  bool shuffle = true;
};

struct Scene {
  std::size_t objectCount = 0;
  MarkerTemplate templates[limits::kMaxTrackedObjects];
  RigidTransform3 T_world_model[limits::kMaxTrackedObjects];
};

// Random templates of minMarkers..maxMarkers markers inside a box of
// 0.2..0.5 m, markers at least minSeparation apart.
inline void makeTemplates(Rng& rng, std::size_t objectCount, std::size_t minMarkers, std::size_t maxMarkers,
                          double minSeparation, Scene* scene) {
  scene->objectCount = objectCount;
  for (std::size_t k = 0; k < objectCount; ++k) {
    MarkerTemplate& t = scene->templates[k];
    t.count = minMarkers + rng.index(maxMarkers - minMarkers + 1);
    const double hx = rng.uniform(0.1, 0.25);
    const double hy = rng.uniform(0.1, 0.25);
    const double hz = rng.uniform(0.05, 0.25);
    for (std::size_t i = 0; i < t.count;) {
      const double x = rng.uniform(-hx, hx);
      const double y = rng.uniform(-hy, hy);
      const double z = rng.uniform(-hz, hz);
      const Eigen::Vector3d p(x, y, z);
      bool farEnough = true;
      for (std::size_t j = 0; j < i; ++j) farEnough = farEnough && (p - t.p_model[j]).norm() >= minSeparation;
      if (!farEnough) continue;
      t.p_model[i++] = p;
    }
  }
}

// Objects on a 4-column grid of 1.5 m cells in a 6 m x 5 m x 2 m room,
// random yaw, tilt up to 0.2 rad, height 0.3 .. 1.0 m.
inline void placeObjects(Rng& rng, Scene* scene) {
  for (std::size_t k = 0; k < scene->objectCount; ++k) {
    const double cx = 0.9 + 1.5 * static_cast<double>(k % 4) + rng.uniform(-0.15, 0.15);
    const double cy = 0.9 + 1.5 * static_cast<double>((k / 4) % 3) + rng.uniform(-0.15, 0.15);
    const double cz = 0.3 + rng.uniform(0.0, 0.7) + 2.0 * static_cast<double>(k / 12);
    scene->T_world_model[k].rotation = rng.yawRotation(0.2);
    scene->T_world_model[k].translation = Eigen::Vector3d(cx, cy, cz);
  }
}

// One observed frame of the scene; truth[i] says who frame marker i is.
inline void makeFrame(Rng& rng, const Scene& scene, const FrameOptions& options, std::int64_t frameNumber,
                      MarkerFrame* frame, TrueLabel* truth) {
  frame->frameNumber = frameNumber;
  frame->time = static_cast<double>(frameNumber) / 30.0;
  frame->count = 0;
  for (std::size_t k = 0; k < scene.objectCount; ++k) {
    const MarkerTemplate& t = scene.templates[k];
    for (std::size_t i = 0; i < t.count; ++i) {
      if (rng.uniform() < options.missingProbability) continue;
      if (frame->count == limits::kMaxMarkersPerFrame) return;
      const Eigen::Vector3d p = scene.T_world_model[k].apply(t.p_model[i]) + rng.noise(options.noiseSigma);
      frame->markers[frame->count] = Marker{p.x(), p.y(), p.z()};
      frame->valid[frame->count] = true;
      truth[frame->count] = TrueLabel{static_cast<int>(k), static_cast<int>(i)};
      ++frame->count;
    }
  }
  const std::size_t spurious = options.maxSpurious == 0 ? 0 : rng.index(options.maxSpurious + 1);
  for (std::size_t s = 0; s < spurious && frame->count < limits::kMaxMarkersPerFrame; ++s) {
    const double x = rng.uniform(0.0, 6.0);
    const double y = rng.uniform(0.0, 5.0);
    const double z = rng.uniform(0.0, 2.0);
    frame->markers[frame->count] = Marker{x, y, z};
    frame->valid[frame->count] = true;
    truth[frame->count] = TrueLabel{};
    ++frame->count;
  }
  if (options.shuffle) {
    for (std::size_t i = frame->count; i > 1; --i) {
      const std::size_t j = rng.index(i);
      const Marker m = frame->markers[i - 1];
      frame->markers[i - 1] = frame->markers[j];
      frame->markers[j] = m;
      const TrueLabel l = truth[i - 1];
      truth[i - 1] = truth[j];
      truth[j] = l;
    }
  }
  for (std::size_t i = frame->count; i < limits::kMaxMarkersPerFrame; ++i) frame->valid[i] = false;
}

}  // namespace namo::perception::synth
