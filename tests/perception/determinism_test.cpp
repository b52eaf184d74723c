// Cross-target determinism: labelling and pose fitting of a fixed seeded
// input hash to the same value on x86-64, aarch64 and Cortex-M7. The input
// uses only portable arithmetic (test_rng.hpp); the hash covers outcomes,
// labels, poses and residuals bit for bit.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>

#include "core/common/hash.hpp"
#include "core/perception/marker_labeler.hpp"
#include "core/perception/world_model.hpp"
#include "tests/perception/synthetic_scene.hpp"

namespace namo::perception {
namespace {

using common::Status;

// Measured on x86-64 (GCC 12, -O3); the lead checks it on aarch64.
constexpr std::uint64_t kGoldenLabelHash = 0xdc28d03407f9e476ULL;

MarkerLabeler g_labeler;
LabelWorkspace g_workspace;
LabelResult g_result;
synth::Scene g_scene;
MarkerFrame g_frame;
synth::TrueLabel g_truth[limits::kMaxMarkersPerFrame];

void addTransform(common::Hash64& h, const RigidTransform3& T) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) h.add(T.rotation(r, c));
    h.add(T.translation(r));
  }
}

TEST(PerceptionDeterminism, LabelAndFitHashMatchesGolden) {
  const std::uint64_t seed = 0x5eed2007;
  std::printf("seed=0x%" PRIx64 "\n", seed);
  synth::Rng rng(seed);
  synth::makeTemplates(rng, 10, 4, 8, 0.03, &g_scene);
  ASSERT_EQ(g_labeler.configure(g_scene.templates, 10, LabelSettings{}), Status::kOk);
  synth::FrameOptions options;
  options.missingProbability = 0.15;
  common::Hash64 hash;
  std::size_t seen = 0;
  for (int f = 0; f < 300; ++f) {
    if (f % 25 == 0) synth::placeObjects(rng, &g_scene);
    synth::makeFrame(rng, g_scene, options, f, &g_frame, g_truth);
    ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
    for (std::size_t k = 0; k < g_result.objectCount; ++k) {
      const ObjectObservation& o = g_result.objects[k];
      hash.addU64(static_cast<std::uint64_t>(o.outcome));
      hash.addU64(o.matchedCount);
      for (const std::int16_t i : o.frameIndex) hash.add(static_cast<std::int64_t>(i));
      if (!o.seen()) continue;
      ++seen;
      addTransform(hash, o.T_tracker_model);
      hash.add(o.rmsResidual);
      hash.add(o.rotationSigma);
      hash.add(planarPose(o.T_tracker_model).yaw);  // dmath datan2
    }
  }
  std::printf("seen %zu of 3000 object-frames, hash=0x%016" PRIx64 "\n", seen, hash.value());
  EXPECT_GT(seen, 2500u);
  EXPECT_EQ(hash.value(), kGoldenLabelHash) << std::hex << "got 0x" << hash.value();
}

}  // namespace
}  // namespace namo::perception
