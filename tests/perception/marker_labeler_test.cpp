// Labelling: seeded synthetic frames with noise, occlusions and spurious
// markers must never produce a wrong label; ambiguous and under-observed
// objects must come out "not seen".
#include "core/perception/marker_labeler.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "tests/perception/synthetic_scene.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::perception {
namespace {

using common::Status;
using synth::Rng;

// Large objects live in static storage, as on the firmware.
MarkerLabeler g_labeler;
LabelWorkspace g_workspace;
LabelResult g_result;
synth::Scene g_scene;
MarkerFrame g_frame;
synth::TrueLabel g_truth[limits::kMaxMarkersPerFrame];

struct Tally {
  std::size_t objectFrames = 0;
  std::size_t observable = 0;  // at least 3 of its markers in the frame
  std::size_t seen = 0;
  std::size_t seenObservable = 0;
  std::size_t wrongLabels = 0;
  std::size_t badPoses = 0;
  std::size_t outcomes[6] = {};
};

void check(const synth::Scene& scene, const MarkerFrame& frame, const synth::TrueLabel* truth,
           const LabelResult& result, Tally* tally) {
  for (std::size_t k = 0; k < scene.objectCount; ++k) {
    std::size_t visible = 0;
    for (std::size_t i = 0; i < frame.count; ++i) visible += truth[i].object == static_cast<int>(k) ? 1 : 0;
    const ObjectObservation& o = result.objects[k];
    ++tally->objectFrames;
    ++tally->outcomes[static_cast<int>(o.outcome)];
    if (visible >= 3) ++tally->observable;
    if (!o.seen()) continue;
    ++tally->seen;
    if (visible >= 3) ++tally->seenObservable;
    for (std::size_t b = 0; b < scene.templates[k].count; ++b) {
      if (o.frameIndex[b] < 0) continue;
      const synth::TrueLabel& t = truth[static_cast<std::size_t>(o.frameIndex[b])];
      if (t.object != static_cast<int>(k) || t.marker != static_cast<int>(b)) {
        ++tally->wrongLabels;
        if (tally->wrongLabels <= 10) {  // details of the first few, for diagnosis
          std::printf("wrong: obj %zu matched %zu visible %zu -> truth obj %d marker %d\n", k, o.matchedCount, visible, t.object, t.marker);
          for (std::size_t x = 0; x < scene.templates[k].count; ++x)
            for (std::size_t y = x + 1; y < scene.templates[k].count; ++y)
              if (o.frameIndex[x] >= 0 && o.frameIndex[y] >= 0) {
                const Marker& mx = frame.markers[o.frameIndex[x]];
                const Marker& my = frame.markers[o.frameIndex[y]];
                const double dobs = Eigen::Vector3d(mx.x - my.x, mx.y - my.y, mx.z - my.z).norm();
                std::printf("   pair %zu-%zu template %.4f observed %.4f\n", x, y, (scene.templates[k].p_model[x] - scene.templates[k].p_model[y]).norm(), dobs);
              }
        }
      }
    }
    const RigidTransform3& truePose = scene.T_world_model[k];
    const double angle = synth::rotationAngle(truePose.rotation, o.T_tracker_model.rotation);
    const double offset = (truePose.translation - o.T_tracker_model.translation).norm();
    // Far outside what the noise explains (6 predicted sigma, 1 cm).
    if (angle > 6.0 * o.rotationSigma || offset > 0.01) {
      ++tally->badPoses;
      if (tally->badPoses <= 10) std::printf("bad pose: obj %zu matched %zu angle %.4f offset %.4f rms %.5f\n", k, o.matchedCount, angle, offset, o.rmsResidual);
    }
  }
}

void runSynthetic(std::uint64_t seed, std::size_t frames, const synth::FrameOptions& options,
                  const LabelSettings& settings, Tally* tally) {
  std::printf("seed=%llu frames=%zu\n", static_cast<unsigned long long>(seed), frames);
  Rng rng(seed);
  synth::makeTemplates(rng, 10, 4, 8, 0.03, &g_scene);
  ASSERT_EQ(g_labeler.configure(g_scene.templates, 10, settings), Status::kOk);
  for (std::size_t f = 0; f < frames; ++f) {
    if (f % 50 == 0) synth::placeObjects(rng, &g_scene);  // new poses now and then
    synth::makeFrame(rng, g_scene, options, static_cast<std::int64_t>(f), &g_frame, g_truth);
    ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
    check(g_scene, g_frame, g_truth, g_result, tally);
  }
}

void print(const Tally& t) {
  std::printf("object-frames %zu, observable %zu, seen %zu (%.4f of all, %.4f of observable), wrong labels %zu, "
              "bad poses %zu\n",
              t.objectFrames, t.observable, t.seen, static_cast<double>(t.seen) / static_cast<double>(t.objectFrames),
              static_cast<double>(t.seenObservable) / static_cast<double>(t.observable), t.wrongLabels, t.badPoses);
  for (int i = 0; i < 6; ++i) {
    std::printf("  %s: %zu\n", toString(static_cast<LabelOutcome>(i)), t.outcomes[i]);
  }
}

TEST(MarkerLabeler, TenThousandNoisyFramesWithoutAWrongLabel) {
  synth::FrameOptions options;  // 1 mm noise, 10% occlusion, 0..8 spurious
  Tally tally;
  runSynthetic(424242, 10000, options, LabelSettings{}, &tally);
  print(tally);
  EXPECT_EQ(tally.wrongLabels, 0u);
  EXPECT_EQ(tally.badPoses, 0u);
  // Most observable objects are labelled; the rest are refused, not guessed.
  EXPECT_GT(static_cast<double>(tally.seenObservable) / static_cast<double>(tally.observable), 0.92);
}

TEST(MarkerLabeler, HeavyOcclusionAndClutterStillNoWrongLabel) {
  synth::FrameOptions options;
  options.missingProbability = 0.35;
  options.maxSpurious = 40;
  options.noiseSigma = 0.0015;
  // Requiring 4 markers: no false triangles from spurious markers.
  LabelSettings four;
  four.minMatchedMarkers = 4;
  Tally tally;
  runSynthetic(99, 2000, options, four, &tally);
  print(tally);
  EXPECT_EQ(tally.wrongLabels, 0u);
  EXPECT_EQ(tally.badPoses, 0u);
  EXPECT_GT(tally.seen, tally.objectFrames / 4);
  // With 3 (the default) a few spurious-completed triangles slip through
  // in this much clutter: measured and bounded, not hidden.
  Tally three;
  runSynthetic(99, 2000, options, LabelSettings{}, &three);
  print(three);
  EXPECT_LE(three.wrongLabels, three.seen / 1000);
}

// Builds a frame holding the given objects' markers at their poses.
void frameOf(const MarkerTemplate* templates, const RigidTransform3* poses, std::size_t count, MarkerFrame* frame) {
  frame->count = 0;
  for (std::size_t k = 0; k < count; ++k) {
    for (std::size_t i = 0; i < templates[k].count; ++i) {
      const Eigen::Vector3d p = poses[k].apply(templates[k].p_model[i]);
      frame->markers[frame->count] = Marker{p.x(), p.y(), p.z()};
      frame->valid[frame->count] = true;
      ++frame->count;
    }
  }
}

MarkerTemplate scaleneTemplate() {
  MarkerTemplate t;
  t.count = 5;
  t.p_model[0] = {0.0, 0.0, 0.0};
  t.p_model[1] = {0.31, 0.0, 0.0};
  t.p_model[2] = {0.05, 0.23, 0.0};
  t.p_model[3] = {0.17, 0.11, 0.19};
  t.p_model[4] = {-0.08, 0.14, 0.07};
  return t;
}

TEST(MarkerLabeler, LabelsExactFrameAndOneToThreeMissingMarkers) {
  const MarkerTemplate t = scaleneTemplate();
  RigidTransform3 pose;
  pose.translation = {1.0, 2.0, 0.5};
  ASSERT_EQ(g_labeler.configure(&t, 1, LabelSettings{}), Status::kOk);
  for (std::size_t missing = 0; missing <= 3; ++missing) {
    frameOf(&t, &pose, 1, &g_frame);
    for (std::size_t i = 0; i < missing; ++i) g_frame.valid[2 * i % 5] = false;  // markers 0, 2, 4
    ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
    const ObjectObservation& o = g_result.objects[0];
    if (missing <= 2) {
      ASSERT_TRUE(o.seen()) << "missing " << missing << ": " << toString(o.outcome);
      EXPECT_EQ(o.matchedCount, 5 - missing);
      for (std::size_t b = 0; b < 5; ++b) {
        EXPECT_EQ(o.frameIndex[b], g_frame.valid[b] ? static_cast<int>(b) : -1);
      }
      EXPECT_LT((o.T_tracker_model.translation - pose.translation).norm(), 1e-9);
    } else {
      EXPECT_EQ(o.outcome, LabelOutcome::kTooFewMarkers);  // only 2 left
    }
  }
}

TEST(MarkerLabeler, SymmetricTemplateIsAmbiguousNotGuessed) {
  MarkerTemplate square;
  square.count = 4;
  square.p_model[0] = {0.0, 0.0, 0.0};
  square.p_model[1] = {0.3, 0.0, 0.0};
  square.p_model[2] = {0.3, 0.3, 0.0};
  square.p_model[3] = {0.0, 0.3, 0.0};
  ASSERT_EQ(g_labeler.configure(&square, 1, LabelSettings{}), Status::kOk);
  RigidTransform3 pose;
  frameOf(&square, &pose, 1, &g_frame);
  ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
  EXPECT_EQ(g_result.objects[0].outcome, LabelOutcome::kAmbiguous);
  EXPECT_EQ(g_result.seenCount, 0u);
}

// A pelvis-like layout is left-right symmetric: the mirrored labelling
// (left and right swapped) matches every distance, but no rotation maps
// the markers onto it, so the fit picks the true one.
TEST(MarkerLabeler, MirrorSymmetricLayoutIsResolvedByTheFit) {
  MarkerTemplate pelvis;
  pelvis.count = 5;
  pelvis.p_model[0] = {0.12, 0.0, 0.0};     // right ASIS
  pelvis.p_model[1] = {-0.12, 0.0, 0.0};    // left ASIS
  pelvis.p_model[2] = {0.05, -0.15, 0.04};  // right PSIS
  pelvis.p_model[3] = {-0.05, -0.15, 0.04}; // left PSIS
  pelvis.p_model[4] = {0.0, -0.17, -0.05};  // sacrum
  ASSERT_EQ(g_labeler.configure(&pelvis, 1, LabelSettings{}), Status::kOk);
  Rng rng(31);
  RigidTransform3 pose;
  pose.rotation = rng.rotation();
  pose.translation = {0.3, -0.2, 0.9};
  frameOf(&pelvis, &pose, 1, &g_frame);
  ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
  const ObjectObservation& o = g_result.objects[0];
  ASSERT_TRUE(o.seen()) << toString(o.outcome);
  for (int b = 0; b < 5; ++b) EXPECT_EQ(o.frameIndex[b], b);
  // Flattened onto one plane, the mirror is a rotation too: ambiguous.
  MarkerTemplate flat = pelvis;
  for (std::size_t i = 0; i < 5; ++i) flat.p_model[i].z() = 0.0;
  ASSERT_EQ(g_labeler.configure(&flat, 1, LabelSettings{}), Status::kOk);
  frameOf(&flat, &pose, 1, &g_frame);
  ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
  EXPECT_EQ(g_result.objects[0].outcome, LabelOutcome::kAmbiguous);
}

// A body that is not quite rigid (skin markers): one pair drifts out of
// tolerance, so the full labelling is not distance-consistent and two
// subsets tie. They agree on every marker, so the labels are certain.
TEST(MarkerLabeler, CompatibleSubsetsAreMergedNotAmbiguous) {
  MarkerTemplate t;
  t.count = 5;
  t.p_model[0] = {0.3, 0.0, 0.0};
  t.p_model[1] = {0.0, 0.25, 0.0};
  t.p_model[2] = {0.0, 0.0, 0.2};
  t.p_model[3] = {0.0, 0.0, 0.0};
  t.p_model[4] = {0.0, 0.15, 0.2};  // also perpendicular to x from marker 3
  ASSERT_EQ(g_labeler.configure(&t, 1, LabelSettings{}), Status::kOk);
  MarkerTemplate moved = t;
  // Marker 3 slides 10 mm away from marker 0: d(0,3) grows by 10 mm, beyond
  // the 6 mm tolerance; d(1,3) and d(2,3) (perpendicular) barely change.
  moved.p_model[3] = {-0.010, 0.0, 0.0};
  RigidTransform3 pose;
  pose.translation = {1.0, 1.0, 1.0};
  frameOf(&moved, &pose, 1, &g_frame);
  ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
  const ObjectObservation& o = g_result.objects[0];
  ASSERT_TRUE(o.seen()) << toString(o.outcome);
  EXPECT_EQ(o.matchedCount, 5u);  // {0,1,2,4} and {1,2,3,4} tie; their union fits
  for (int b = 0; b < 5; ++b) {
    if (o.frameIndex[b] >= 0) {
      EXPECT_EQ(o.frameIndex[b], b);
    }
  }
}

TEST(MarkerLabeler, TwoObjectsWithTheSameTemplateAreBothNotSeen) {
  const MarkerTemplate t[2] = {scaleneTemplate(), scaleneTemplate()};
  RigidTransform3 poses[2];
  poses[1].translation = {2.0, 0.0, 0.0};
  ASSERT_EQ(g_labeler.configure(t, 2, LabelSettings{}), Status::kOk);
  frameOf(t, poses, 2, &g_frame);
  ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
  EXPECT_FALSE(g_result.objects[0].seen());
  EXPECT_FALSE(g_result.objects[1].seen());
  // Only one copy in view: both templates claim it, a conflict.
  frameOf(t, poses, 1, &g_frame);
  ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
  EXPECT_EQ(g_result.objects[0].outcome, LabelOutcome::kConflict);
  EXPECT_EQ(g_result.objects[1].outcome, LabelOutcome::kConflict);
}

TEST(MarkerLabeler, MirrorImageIsRejectedByTheFit) {
  const MarkerTemplate t = scaleneTemplate();
  MarkerTemplate mirrored = t;
  for (std::size_t i = 0; i < t.count; ++i) mirrored.p_model[i].z() = -t.p_model[i].z();
  ASSERT_EQ(g_labeler.configure(&t, 1, LabelSettings{}), Status::kOk);
  RigidTransform3 pose;
  frameOf(&mirrored, &pose, 1, &g_frame);
  ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
  EXPECT_EQ(g_result.objects[0].outcome, LabelOutcome::kResidualTooHigh);
}

TEST(MarkerLabeler, ResultDoesNotDependOnMarkerOrder) {
  Rng rng(3);
  synth::makeTemplates(rng, 10, 4, 8, 0.03, &g_scene);
  synth::placeObjects(rng, &g_scene);
  ASSERT_EQ(g_labeler.configure(g_scene.templates, 10, LabelSettings{}), Status::kOk);
  synth::FrameOptions options;
  options.shuffle = false;
  synth::makeFrame(rng, g_scene, options, 0, &g_frame, g_truth);
  ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
  static LabelResult first;
  first = g_result;
  // Reverse the frame: labels follow the markers, poses stay bit-identical.
  static MarkerFrame reversed;
  reversed = g_frame;
  for (std::size_t i = 0; i < g_frame.count; ++i) reversed.markers[i] = g_frame.markers[g_frame.count - 1 - i];
  ASSERT_EQ(g_labeler.label(reversed, g_workspace, g_result), Status::kOk);
  ASSERT_GT(first.seenCount, 5u);
  EXPECT_EQ(first.seenCount, g_result.seenCount);
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_EQ(first.objects[k].outcome, g_result.objects[k].outcome);
    for (std::size_t b = 0; b < limits::kMaxMarkersPerObject; ++b) {
      const int f = first.objects[k].frameIndex[b];
      const int r = g_result.objects[k].frameIndex[b];
      EXPECT_EQ(f < 0 ? -1 : static_cast<int>(g_frame.count) - 1 - f, r);
    }
    EXPECT_TRUE(first.objects[k].T_tracker_model.rotation == g_result.objects[k].T_tracker_model.rotation);
  }
}

TEST(MarkerLabeler, RefusesBadInputAndTemplates) {
  MarkerTemplate t = scaleneTemplate();
  LabelSettings settings;
  ASSERT_EQ(g_labeler.configure(&t, 1, settings), Status::kOk);
  RigidTransform3 pose;
  frameOf(&t, &pose, 1, &g_frame);
  g_frame.markers[3].y = std::nan("");
  EXPECT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kInvalidArgument);
  EXPECT_EQ(g_result.seenCount, 0u);
  g_frame.valid[3] = false;  // an invalid marker may hold anything
  EXPECT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
  g_frame.count = limits::kMaxMarkersPerFrame + 1;
  EXPECT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kInvalidArgument);

  MarkerTemplate two = t;
  two.count = 2;
  EXPECT_EQ(g_labeler.configure(&two, 1, settings), Status::kInvalidArgument);
  MarkerTemplate line = t;
  for (std::size_t i = 0; i < line.count; ++i) line.p_model[i] = Eigen::Vector3d(0.1 * static_cast<double>(i), 0, 0);
  EXPECT_EQ(g_labeler.configure(&line, 1, settings), Status::kInvalidArgument);
  MarkerTemplate close = t;
  close.p_model[1] = close.p_model[0] + Eigen::Vector3d(0.002, 0, 0);
  EXPECT_EQ(g_labeler.configure(&close, 1, settings), Status::kInvalidArgument);
  LabelSettings bad = settings;
  bad.distanceTolerance = std::nan("");
  EXPECT_EQ(g_labeler.configure(&t, 1, bad), Status::kInvalidArgument);
  EXPECT_EQ(g_labeler.configure(&t, limits::kMaxTrackedObjects + 1, settings), Status::kCapacityExceeded);
}

TEST(MarkerLabeler, DenseCloudReportsCapacityNotOverflow) {
  const MarkerTemplate t = scaleneTemplate();
  ASSERT_EQ(g_labeler.configure(&t, 1, LabelSettings{}), Status::kOk);
  // 256 markers inside 10 cm: every pair is a neighbour pair (32640 > 8192).
  Rng rng(23);
  g_frame.count = limits::kMaxMarkersPerFrame;
  for (std::size_t i = 0; i < g_frame.count; ++i) {
    const Eigen::Vector3d p = rng.vector(0.05);
    g_frame.markers[i] = Marker{p.x(), p.y(), p.z()};
    g_frame.valid[i] = true;
  }
  EXPECT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kCapacityExceeded);
  EXPECT_EQ(g_result.seenCount, 0u);
}

TEST(MarkerLabeler, DenseClutterWithinCapacityKeepsTheLabel) {
  // 106 markers inside 5 cm, 2 m from the object: 5565 nearby pairs, within
  // kMaxLabelPairs but too many to keep the pairs beside the neighbour
  // lists (the labeller sweeps twice), every clutter marker crowded (more
  // neighbours than kMaxLabelCandidates), two bit-set words of markers.
  const MarkerTemplate t = scaleneTemplate();
  ASSERT_EQ(g_labeler.configure(&t, 1, LabelSettings{}), Status::kOk);
  RigidTransform3 pose;
  pose.translation = Eigen::Vector3d(1.0, 2.0, 0.5);
  frameOf(&t, &pose, 1, &g_frame);
  ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
  ASSERT_TRUE(g_result.objects[0].seen());
  static LabelResult alone;
  alone = g_result;
  Rng rng(41);
  const std::size_t objectMarkers = g_frame.count;
  for (std::size_t i = 0; i < 106; ++i) {
    const Eigen::Vector3d p = Eigen::Vector3d(3.0, 2.0, 0.5) + rng.vector(0.025);
    g_frame.markers[g_frame.count] = Marker{p.x(), p.y(), p.z()};
    g_frame.valid[g_frame.count] = true;
    ++g_frame.count;
  }
  ASSERT_GT(g_frame.count, 64u);
  ASSERT_EQ(g_labeler.label(g_frame, g_workspace, g_result), Status::kOk);
  EXPECT_GT(g_workspace.neighbourCount, 2u * 5461u);
  const ObjectObservation& o = g_result.objects[0];
  ASSERT_TRUE(o.seen()) << toString(o.outcome);
  for (std::size_t b = 0; b < t.count; ++b) {
    EXPECT_EQ(o.frameIndex[b], alone.objects[0].frameIndex[b]);
    EXPECT_LT(o.frameIndex[b], static_cast<std::int16_t>(objectMarkers));
  }
  EXPECT_TRUE(o.T_tracker_model.rotation == alone.objects[0].T_tracker_model.rotation);
  EXPECT_TRUE(o.T_tracker_model.translation == alone.objects[0].T_tracker_model.translation);
  EXPECT_EQ(o.rmsResidual, alone.objects[0].rmsResidual);
}

TEST(MarkerLabeler, LabelNeverAllocates) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  Rng rng(29);
  synth::makeTemplates(rng, 10, 6, 6, 0.03, &g_scene);
  synth::placeObjects(rng, &g_scene);
  ASSERT_EQ(g_labeler.configure(g_scene.templates, 10, LabelSettings{}), Status::kOk);
  synth::makeFrame(rng, g_scene, synth::FrameOptions{}, 0, &g_frame, g_truth);
  ::namo::test::AllocationCounter counter;
  const Status s = g_labeler.label(g_frame, g_workspace, g_result);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(s, Status::kOk);
}

}  // namespace
}  // namespace namo::perception
