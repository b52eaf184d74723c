// The simulated tracker on its own (sim_host/plant/sim_tracker.hpp), over
// a scripted truth: frames due at the frame rate, markers where the
// templates put them on the true bodies, dropouts and noise at their
// rates, the occlusion and swap faults, the same frames for the same seed.
#include "sim_host/plant/sim_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "sim_host/plant/templates.hpp"

namespace namo::sim_host {
namespace {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

class ScriptedTruth final : public SimTruth {
 public:
  Pose2 torso;
  Pose2 motion[4];
  [[nodiscard]] Pose2 trueTorso() const override { return torso; }
  [[nodiscard]] Pose2 objectMotion(std::size_t i) const override { return motion[i]; }
  [[nodiscard]] Vec2 objectCentroid(std::size_t i) const override { return motion[i].apply(centroid[i]); }
  Vec2 centroid[4];  // at the start
};

// Static: scenes, templates and frames are large.
planner::Scene g_scene;
exec::TrackingTemplates g_templates;
exec::TrackingTemplates g_wrongTemplates;
ScriptedTruth g_truth;
SimTracker g_tracker;
SimTracker g_other;
perception::MarkerFrame g_frame;
perception::MarkerFrame g_otherFrame;

void addBox(bool movable, double x0, double y0, double x1, double y1) {
  planner::SceneObject o;
  o.movable = movable;
  for (const Vec2& p : {Vec2{x0, y0}, Vec2{x1, y0}, Vec2{x1, y1}, Vec2{x0, y1}}) {
    ASSERT_EQ(o.footprint.pushBack(p), Status::kOk);
  }
  ASSERT_EQ(g_scene.objects.pushBack(o), Status::kOk);
  g_truth.centroid[g_scene.objects.size() - 1] = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
}

// Two movable boxes (one near the robot's start) and a wall.
void scene() {
  g_scene = planner::Scene{};
  g_scene.bounds = {{-1.0, -2.0}, {5.0, 2.0}};
  g_truth = ScriptedTruth{};
  addBox(true, 0.6, -0.3, 1.0, 0.3);
  addBox(true, 3.0, 1.0, 3.5, 1.5);
  addBox(false, 4.5, -2.0, 5.0, 2.0);
  ASSERT_EQ(generateTemplates(g_scene, 7, &g_templates), Status::kOk);
}

TrackerSettings exact() {
  TrackerSettings s;
  s.noise = false;
  return s;
}

// Distance [m] from a seen marker to the nearest template marker of its body on the truth.
double offTemplate(std::int32_t body, const perception::Marker& m) {
  const perception::MarkerTemplate& t = body == -1 ? g_templates.robot : g_templates.objects[body];
  const Pose2 T = body == -1 ? g_truth.trueTorso() : g_truth.objectMotion(static_cast<std::size_t>(body));
  double best = 1e9;
  for (std::size_t k = 0; k < t.count; ++k) {
    const Vec2 xy = T.apply({t.p_model[k].x(), t.p_model[k].y()});
    best = std::fmin(best, std::sqrt((m.x - xy.x) * (m.x - xy.x) + (m.y - xy.y) * (m.y - xy.y) +
                                     (m.z - t.p_model[k].z()) * (m.z - t.p_model[k].z())));
  }
  return best;
}

TEST(SimTracker, FramesAreDueAtTheFrameRate) {
  scene();
  ASSERT_EQ(g_tracker.configure(g_scene, g_templates, exact(), g_truth), Status::kOk);
  ASSERT_EQ(g_tracker.poll(0, &g_frame), Status::kOk);
  EXPECT_EQ(g_frame.frameNumber, 1);
  EXPECT_EQ(g_frame.time, 0.0);
  EXPECT_EQ(g_tracker.poll(0, &g_frame), Status::kNotFound);
  EXPECT_EQ(g_tracker.poll(33332, &g_frame), Status::kNotFound);
  ASSERT_EQ(g_tracker.poll(33333, &g_frame), Status::kOk);  // round(1e6 / 30)
  EXPECT_EQ(g_frame.frameNumber, 2);
  EXPECT_NEAR(g_frame.time, 1.0 / 30.0, 1e-15);
  // A late poll gets the next frame due, one per poll: none is skipped.
  ASSERT_EQ(g_tracker.poll(200000, &g_frame), Status::kOk);
  EXPECT_EQ(g_frame.frameNumber, 3);
  EXPECT_NEAR(g_frame.time, 2.0 / 30.0, 1e-15);
  EXPECT_FALSE(g_tracker.finished());
}

TEST(SimTracker, ExactMarkersAreTheTemplatesOnTheTrueBodies) {
  scene();
  g_truth.torso = {0.1, -0.2, 0.3};
  g_truth.motion[0] = {0.4, 0.1, 0.2};
  ASSERT_EQ(g_tracker.configure(g_scene, g_templates, exact(), g_truth), Status::kOk);
  // Columns: 5 of the robot, 5 per movable object (none on the wall), 2 spurious.
  EXPECT_EQ(g_templates.objects[2].count, 0u);
  const std::size_t expected = g_templates.robot.count + g_templates.objects[0].count + g_templates.objects[1].count + 2;
  ASSERT_EQ(g_tracker.markerColumns(), expected);
  for (std::int64_t nowUs : {0, 33333}) {
    ASSERT_EQ(g_tracker.poll(nowUs, &g_frame), Status::kOk);
    ASSERT_EQ(g_frame.count, expected);
    int counts[3] = {};  // robot, object 0, object 1
    for (std::size_t c = 0; c < g_frame.count; ++c) {
      const std::int32_t body = g_tracker.columnBody(c);
      if (body == -2) {
        EXPECT_FALSE(g_frame.valid[c]) << "no spurious reflections without noise";
        continue;
      }
      ASSERT_TRUE(g_frame.valid[c]) << "column " << c;
      ++counts[body + 1];
      EXPECT_LT(offTemplate(body, g_frame.markers[c]), 1e-12) << "column " << c << " body " << body;
    }
    EXPECT_EQ(counts[0], static_cast<int>(g_templates.robot.count));
    EXPECT_EQ(counts[1], static_cast<int>(g_templates.objects[0].count));
    EXPECT_EQ(counts[2], static_cast<int>(g_templates.objects[1].count));
    // The truth moves between the frames: the next frame shows it.
    g_truth.torso = {1.5, 0.5, -1.0};
    g_truth.motion[1] = {-0.5, -0.5, 0.1};
  }
}

TEST(SimTracker, SameSeedSameFramesOtherSeedOtherFrames) {
  scene();
  TrackerSettings s;
  s.seed = 3;
  std::printf("[seed] SimTracker.SameSeedSameFramesOtherSeedOtherFrames: 3 and 4\n");
  ASSERT_EQ(g_tracker.configure(g_scene, g_templates, s, g_truth), Status::kOk);
  ASSERT_EQ(g_other.configure(g_scene, g_templates, s, g_truth), Status::kOk);
  for (int k = 0; k < 30; ++k) {
    const std::int64_t now = k * 33334;
    ASSERT_EQ(g_tracker.poll(now, &g_frame), Status::kOk);
    ASSERT_EQ(g_other.poll(now, &g_otherFrame), Status::kOk);
    ASSERT_EQ(std::memcmp(g_frame.valid, g_otherFrame.valid, sizeof g_frame.valid), 0);
    for (std::size_t c = 0; c < g_frame.count; ++c) {
      ASSERT_EQ(g_frame.markers[c].x, g_otherFrame.markers[c].x);
      ASSERT_EQ(g_frame.markers[c].z, g_otherFrame.markers[c].z);
    }
  }
  ASSERT_EQ(g_tracker.configure(g_scene, g_templates, s, g_truth), Status::kOk);
  s.seed = 4;
  ASSERT_EQ(g_other.configure(g_scene, g_templates, s, g_truth), Status::kOk);
  bool sameOrder = true;
  for (std::size_t c = 0; c < g_tracker.markerColumns(); ++c) {
    sameOrder = sameOrder && g_tracker.columnBody(c) == g_other.columnBody(c);
  }
  ASSERT_EQ(g_tracker.poll(0, &g_frame), Status::kOk);
  ASSERT_EQ(g_other.poll(0, &g_otherFrame), Status::kOk);
  bool sameMarkers = true;
  for (std::size_t c = 0; c < g_frame.count; ++c) sameMarkers = sameMarkers && g_frame.markers[c].x == g_otherFrame.markers[c].x;
  EXPECT_FALSE(sameOrder && sameMarkers);
}

TEST(SimTracker, NoiseAndDropoutsAtTheirRates) {
  scene();
  // The robot far from both objects (no occlusion near it), then over object 0.
  TrackerSettings s;
  s.seed = 11;
  std::printf("[seed] SimTracker.NoiseAndDropoutsAtTheirRates: 11\n");
  for (bool near : {false, true}) {
    g_truth.torso = near ? Pose2{0.8, 0.0, 0.0} : Pose2{2.0, -1.5, 0.0};
    ASSERT_EQ(g_tracker.configure(g_scene, g_templates, s, g_truth), Status::kOk);
    int seen[3] = {};
    int shown[3] = {};
    double sq = 0.0;
    int n = 0;
    const int frames = 600;
    for (int k = 0; k < frames; ++k) {
      ASSERT_EQ(g_tracker.poll(k * 33334, &g_frame), Status::kOk);
      for (std::size_t c = 0; c < g_frame.count; ++c) {
        const std::int32_t body = g_tracker.columnBody(c);
        const int slot = body == -2 ? 2 : (body == 0 ? 1 : (body == -1 ? 0 : -1));
        if (slot < 0) continue;
        ++shown[slot];
        if (!g_frame.valid[c]) continue;
        ++seen[slot];
        if (body == -1) {
          const double d = offTemplate(-1, g_frame.markers[c]);
          sq += d * d;
          ++n;
        }
      }
    }
    const double robotRate = static_cast<double>(seen[0]) / shown[0];
    const double objectRate = static_cast<double>(seen[1]) / shown[1];
    const double spuriousRate = static_cast<double>(seen[2]) / shown[2];
    // Per marker: 3 % dropout and 1 % whole frames; object markers within
    // 0.5 m of the torso: 30 % more; spurious columns show half the time.
    const double base = (1.0 - s.markerDropout) * (1.0 - s.frameDropout);
    std::printf("[tracker] robot %s: seen robot %.3f, object %.3f, spurious %.3f; marker error rms %.2f mm\n",
                near ? "over object 0" : "far", robotRate, objectRate, spuriousRate, 1e3 * std::sqrt(sq / n));
    EXPECT_NEAR(robotRate, base, 0.015);
    EXPECT_NEAR(objectRate, near ? base * (1.0 - s.occlusionNearRobot) : base, 0.03);
    EXPECT_NEAR(spuriousRate, 0.5 * (1.0 - s.frameDropout), 0.05);
    // 1 mm per axis: the 3D error's rms is sqrt(3) mm.
    EXPECT_NEAR(std::sqrt(sq / n), std::sqrt(3.0) * s.markerNoise_m, 0.2e-3);
  }
}

TEST(SimTracker, OccludeFaultHidesTheFirstObjectNearTheRobot) {
  scene();
  g_truth.torso = {0.0, 0.0, 0.0};  // object 0's centre 0.8 m away, object 1's 3.4 m
  TrackerSettings s = exact();
  s.fault = TrackerFault::kOcclude;
  ASSERT_EQ(g_tracker.configure(g_scene, g_templates, s, g_truth), Status::kOk);
  std::int64_t firstHidden = -1;
  std::int64_t lastHidden = -1;
  for (int k = 0; k < 150; ++k) {
    const std::int64_t now = k * 33334;
    ASSERT_EQ(g_tracker.poll(now, &g_frame), Status::kOk);
    for (std::size_t c = 0; c < g_frame.count; ++c) {
      const std::int32_t body = g_tracker.columnBody(c);
      if (body == -2) continue;
      if (body != 0) {
        ASSERT_TRUE(g_frame.valid[c]) << "only object 0 is hidden";
      } else if (!g_frame.valid[c]) {
        if (firstHidden < 0) firstHidden = now;
        lastHidden = now;
      }
    }
  }
  EXPECT_EQ(g_tracker.faultObject(), 0);
  EXPECT_EQ(g_tracker.faultUs(), firstHidden);
  // From the first frame after 1 s on, for 2 s.
  EXPECT_GT(firstHidden, 1000000);
  EXPECT_LE(firstHidden, 1000000 + 33334);
  EXPECT_LT(lastHidden - firstHidden, 2000000);
  EXPECT_GE(lastHidden - firstHidden, 2000000 - 33334);
}

TEST(SimTracker, SwapFaultMovesARobotMarkerOntoTheFirstObject) {
  scene();
  g_truth.torso = {2.0, -1.0, 0.0};
  TrackerSettings s = exact();
  s.fault = TrackerFault::kSwap;
  s.swapAt_s = 0.5;
  ASSERT_EQ(g_tracker.configure(g_scene, g_templates, s, g_truth), Status::kOk);
  for (int k = 0; k < 30; ++k) {
    const std::int64_t now = k * 33334;
    ASSERT_EQ(g_tracker.poll(now, &g_frame), Status::kOk);
    int offRobot = 0;
    int offObject = 0;
    for (std::size_t c = 0; c < g_frame.count; ++c) {
      const std::int32_t body = g_tracker.columnBody(c);
      if (body == -1 && offTemplate(-1, g_frame.markers[c]) > 0.05) ++offRobot;
      if (body == 0 && offTemplate(0, g_frame.markers[c]) > 0.05) ++offObject;
    }
    const bool swapped = static_cast<double>(now) >= s.swapAt_s * 1e6;
    EXPECT_EQ(offRobot, swapped ? 1 : 0) << "frame " << k;
    EXPECT_EQ(offObject, swapped ? 1 : 0) << "frame " << k;
  }
  EXPECT_EQ(g_tracker.faultObject(), 0);
}

TEST(SimTracker, RefusesTemplatesThatDoNotMatchTheScene) {
  scene();
  g_wrongTemplates = g_templates;
  g_wrongTemplates.objectCount = 2;
  EXPECT_EQ(g_tracker.configure(g_scene, g_wrongTemplates, exact(), g_truth), Status::kInvalidArgument);
  TrackerSettings s = exact();
  s.frameRate_Hz = 0.0;
  EXPECT_EQ(g_tracker.configure(g_scene, g_templates, s, g_truth), Status::kInvalidArgument);
  SimTracker unconfigured;
  EXPECT_EQ(unconfigured.poll(0, &g_frame), Status::kInvalidArgument);
}

}  // namespace
}  // namespace namo::sim_host
