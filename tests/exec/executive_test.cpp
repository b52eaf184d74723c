#include "core/exec/executive.hpp"

#include <gtest/gtest.h>

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/common/dmath.hpp"
#include "firmware/generated/figure1_scene.hpp"
#include "firmware/main_loop.hpp"
#include "sim_host/plant/kinematic_plant.hpp"
#include "sim_host/plant/sim_tracker.hpp"
#include "sim_host/plant/templates.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::exec {
namespace {

using common::Status;

// Hash of the executive's events and commands on the compiled-in Figure 1
// scene with seed 7 (drift and noise on). The same on every target.
constexpr std::uint64_t kGoldenFigure1Hash = 0x152e6293a359de62ull;  // same on x86-64 and aarch64

class CountingSink final : public EventSink {
 public:
  void onEvent(const Event& e) override {
    ++count;
    if (e.type == EventType::kReplan) ++replans;
    if (e.type == EventType::kGoalReached) goal = true;
    if (e.type == EventType::kNavBegin && navBegins == 0) firstNavTarget = {e.a, e.b, e.c};
    if (e.type == EventType::kNavBegin) ++navBegins;
  }
  int count = 0;
  int replans = 0;
  bool goal = false;
  int navBegins = 0;
  geometry::Pose2 firstNavTarget;  // the first walk's target (Figure 1: to the chair's grasp)
};

// Static: the workspaces are large (as on the firmware).
SeparatePlanningMemory<planner::NamoWorkspace25, locomotion::NavWorkspace> g_planning;
ExecWorkspace g_ws(g_planning);
Executive g_exec;
sim_host::KinematicPlant g_plant;
sim_host::SimTracker g_tracker;
TrackingTemplates g_templates;
planner::Scene g_scene;

struct RunOutcome {
  Status status = Status::kInternal;
  ExecResult result;
  std::uint64_t hash = 0;
  sim_host::SimCollisions collisions;
  double trueGoalDistance = 0.0;
  double chairMoved = 0.0;
  int events = 0;
  int replans = 0;
  int navBegins = 0;
  std::size_t allocations = 0;
  geometry::Pose2 firstNavTarget;
};

// The kinematic plant and the tracker on g_scene for `seed` (noise on),
// after g_exec is configured.
void configureWorld(std::uint64_t seed) {
  sim_host::PlantSettings ps;
  ps.seed = seed;
  ASSERT_EQ(g_plant.configure(g_scene, g_exec.model(), g_exec.initialJoints(), ps), Status::kOk);
  sim_host::TrackerSettings ts;
  ts.seed = seed;
  ASSERT_EQ(g_tracker.configure(g_scene, g_templates, ts, g_plant), Status::kOk);
}

// configureWorld(seed) and a 150 s main loop over g_exec, the plant and the
// tracker.
struct TestRun {
  explicit TestRun(std::uint64_t seed) { configureWorld(seed); }
  port::VirtualClock clock;
  port::NullLogSink log;
  firmware::LoopSettings settings = [] {
    firmware::LoopSettings ls;
    ls.maxTicks = 200 * 150;
    return ls;
  }();
  firmware::MainLoop loop{settings, {clock, g_tracker, g_plant, log, &g_exec}};
};

// displaceAfterPlan: moves the chair in the true world right after the
// first plan, so the plan no longer matches the world.
// growBounds [m]: pushes the scene's upper bounds out by that much.
// gripSlipOnce: the plant's grip gives way late in the first carry, and a
// fresh grasp holds again.
RunOutcome runFigure1(std::uint64_t seed, bool noise, geometry::Vec2 displaceAfterPlan = {}, bool countAllocations = false,
                      double growBounds = 0.0, bool gripSlipOnce = false, const ExecSettings& es = ExecSettings{}) {
  RunOutcome out;
  EXPECT_EQ(firmware::generated::figure1Scene(&g_scene), Status::kOk);
  g_scene.bounds.max.x += growBounds;
  g_scene.bounds.max.y += growBounds;
  EXPECT_EQ(sim_host::generateTemplates(g_scene, seed, &g_templates), Status::kOk);
  CountingSink sink;
  EXPECT_EQ(g_exec.configure(g_scene, g_templates, es, &g_ws, &sink), Status::kOk);
  sim_host::PlantSettings ps;
  ps.seed = seed;
  ps.noise = noise;
  if (gripSlipOnce) {
    ps.fault = sim_host::PlantFault::kGripSlip;
    ps.gripSlipOnce = true;
  }
  EXPECT_EQ(g_plant.configure(g_scene, g_exec.model(), g_exec.initialJoints(), ps), Status::kOk);
  sim_host::TrackerSettings ts;
  ts.seed = seed;
  ts.noise = noise;
  EXPECT_EQ(g_tracker.configure(g_scene, g_templates, ts, g_plant), Status::kOk);
  port::VirtualClock clock;
  port::NullLogSink log;
  firmware::LoopSettings ls;
  ls.maxTicks = 200 * 150;  // 150 s
  firmware::MainLoop loop(ls, {clock, g_tracker, g_plant, log, &g_exec});
  int chair = -1;
  for (std::size_t i = 0; i < g_scene.objects.size(); ++i) {
    const char* id = g_scene.objects[i].id.text;
    if (id[0] == 'c' && id[1] == 'h' && id[2] == 'a' && id[3] == 'i' && id[4] == 'r' && id[5] == 0) chair = static_cast<int>(i);
  }
  EXPECT_GE(chair, 0);
  const geometry::Vec2 chair0 = g_plant.objectCentroid(static_cast<std::size_t>(chair));
  bool displaced = displaceAfterPlan.x == 0.0 && displaceAfterPlan.y == 0.0;
  {
    test::AllocationCounter counter;
    while (loop.stats().ticks < ls.maxTicks) {
      out.status = loop.tick();
      if (out.status != Status::kOk) break;
      if (!displaced && g_exec.result().plans > 0) {
        g_plant.displaceObject(static_cast<std::size_t>(chair), displaceAfterPlan);
        displaced = true;
      }
      if (g_exec.finished()) break;
    }
    if (countAllocations) out.allocations = counter.count();
  }
  out.result = g_exec.result();
  out.hash = g_exec.hash();
  out.collisions = g_plant.collisions();
  out.trueGoalDistance = geometry::norm(g_plant.trueRobot().position() - g_scene.goal);
  out.chairMoved = geometry::norm(g_plant.objectCentroid(static_cast<std::size_t>(chair)) - chair0);
  out.events = sink.count;
  out.replans = sink.replans;
  out.navBegins = sink.navBegins;
  out.firstNavTarget = sink.firstNavTarget;
  return out;
}

TEST(Executive, Figure1ReachesTheGoalWithDriftAndNoise) {
  const std::uint64_t seed = 7;
  std::printf("seed %" PRIu64 "\n", seed);
  const RunOutcome r = runFigure1(seed, true);
  EXPECT_EQ(r.status, Status::kOk);
  EXPECT_EQ(r.result.phase, Phase::kDone) << toString(r.result.phase) << " " << common::toString(r.result.status);
  EXPECT_LE(r.trueGoalDistance, g_scene.goalTolerance);
  EXPECT_EQ(r.result.manipulations, 1);
  EXPECT_GT(r.chairMoved, 0.5);
  EXPECT_EQ(r.collisions.robotTicks, 0);
  EXPECT_EQ(r.collisions.objectTicks, 0);
  std::printf("exec time %.1f s, replans %d, events %d, min clearance %.3f m, hash 0x%016" PRIx64 "\n",
              1e-6 * static_cast<double>(r.result.endUs - r.result.startUs), r.replans, r.events,
              r.collisions.minRobotClearance, r.hash);
}

TEST(Executive, SameInputsGiveTheSameBitsAndTheGoldenHash) {
  const RunOutcome a = runFigure1(7, true);
  const RunOutcome b = runFigure1(7, true);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.result.endUs, b.result.endUs);
  EXPECT_EQ(a.hash, kGoldenFigure1Hash) << std::hex << "0x" << a.hash;
  const RunOutcome c = runFigure1(8, true);
  EXPECT_NE(a.hash, c.hash) << "the seed must change the run";
}

// Walk re-aiming (ExecSettings::walkReaimStep) limited to plans that move
// nothing leaves Figure 1, whose plan moves the chair, as it was (the golden
// run); on every walk the plant's drift gets re-aimed against and the run
// changes, still reaching the goal.
TEST(Executive, WalkReaimingWaitsForPlansThatMoveNothing) {
  ExecSettings es;
  es.walkReaimStep = 0.02;
  es.walkReaimFreePlansOnly = true;
  const RunOutcome onlyFree = runFigure1(7, true, {}, false, 0.0, false, es);
  EXPECT_EQ(onlyFree.hash, kGoldenFigure1Hash) << std::hex << "0x" << onlyFree.hash;
  es.walkReaimFreePlansOnly = false;
  const RunOutcome every = runFigure1(7, true, {}, false, 0.0, false, es);
  EXPECT_NE(every.hash, kGoldenFigure1Hash);
  EXPECT_EQ(every.result.phase, Phase::kDone) << toString(every.result.phase);
}

// 6 m x 6 m is more than NamoWorkspace25 holds at 5 cm: the executive
// plans on a coarser grid, as `namo plan` does, instead of failing with
// capacity_exceeded.
TEST(Executive, SceneLargerThanTheWorkspaceIsPlannedCoarser) {
  const RunOutcome r = runFigure1(7, true, {}, false, 1.0);
  EXPECT_EQ(r.result.phase, Phase::kDone) << toString(r.result.phase) << " " << common::toString(r.result.status);
  EXPECT_LE(r.trueGoalDistance, g_scene.goalTolerance);
  EXPECT_EQ(r.collisions.robotTicks, 0);
}

TEST(Executive, RunsWithoutHeapAllocation) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  const RunOutcome r = runFigure1(7, true, {}, true);
  EXPECT_EQ(r.result.phase, Phase::kDone);
  EXPECT_EQ(r.allocations, 0u);
}

TEST(Executive, ReplansWhenTheObjectIsNotWherePlanned) {
  // The chair is pushed 0.12 m sideways after planning (the plan allows 0.05).
  const RunOutcome r = runFigure1(7, true, {0.0, -0.12});
  EXPECT_GE(r.replans, 1);
  EXPECT_EQ(r.result.phase, Phase::kDone) << common::toString(r.result.status);
  EXPECT_LE(r.trueGoalDistance, g_scene.goalTolerance);
  EXPECT_EQ(r.collisions.robotTicks, 0);
  EXPECT_EQ(r.collisions.objectTicks, 0);
}

// The grip gives way on the chair (the only object in the way) late in the
// first carry. A grip that slipped once may hold when taken afresh: the
// replan plans the chair again, the second grasp holds and the goal is
// reached (before, the chair was planned as fixed at once: no_solution).
TEST(Executive, GripThatGaveWayOnceIsTakenAgainAndTheGoalReached) {
  const RunOutcome r = runFigure1(7, true, {}, false, 0.0, true);
  EXPECT_EQ(r.result.phase, Phase::kDone) << common::toString(r.result.status);
  EXPECT_GE(r.replans, 1);
  EXPECT_EQ(r.result.manipulations, 2) << "the carry that lost the chair, and the one after the fresh grasp";
  EXPECT_LE(r.trueGoalDistance, g_scene.goalTolerance);
  EXPECT_EQ(r.collisions.robotTicks, 0);
  EXPECT_EQ(r.collisions.objectTicks, 0);
}

// ExecSettings::graspStandBack: the walk to the chair's grasp aims 5 cm
// behind the plan's grasp pose along its heading (physics: where the
// walk's last COM, 3 cm ahead of the feet, and the true torso then stand),
// and the run still reaches the goal with the chair moved, without a touch.
TEST(Executive, GraspStandBackAimsTheWalkToAGraspBehindThePlansPose) {
  const RunOutcome plain = runFigure1(7, true);
  ExecSettings es;
  es.graspStandBack = 0.05;
  const RunOutcome back = runFigure1(7, true, {}, false, 0.0, false, es);
  const geometry::Pose2 a = plain.firstNavTarget;
  const geometry::Pose2 b = back.firstNavTarget;
  EXPECT_NEAR(b.yaw, a.yaw, 1e-12);
  EXPECT_NEAR(b.x, a.x - 0.05 * common::dcos(a.yaw), 1e-9);
  EXPECT_NEAR(b.y, a.y - 0.05 * common::dsin(a.yaw), 1e-9);
  EXPECT_EQ(back.result.phase, Phase::kDone) << toString(back.result.phase);
  EXPECT_LE(back.trueGoalDistance, g_scene.goalTolerance);
  EXPECT_GT(back.chairMoved, 0.5);
  EXPECT_EQ(back.collisions.robotTicks, 0);
}

// ExecSettings::goalAcceptMargin: the goal counts as reached only that far
// inside its tolerance by the estimate; a run that stopped nearer the edge
// (kinematic Figure 1 ends 0.047-0.052 m off, the final walk's tolerance
// being 0.05 m) walks to the goal once more and ends inside the margin.
TEST(Executive, GoalAcceptMarginWalksOnceMoreFromNearTheToleranceEdge) {
  ExecSettings es;
  es.goalAcceptMargin = 0.05;  // accept 0.05 m of the 0.1 m
  int edgeRuns = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const RunOutcome plain = runFigure1(seed, true);
    const RunOutcome strict = runFigure1(seed, true, {}, false, 0.0, false, es);
    std::printf("seed %" PRIu64 ": estimate %.4f m in %d walks, with the margin %.4f m in %d\n", seed,
                plain.result.goalDistance, plain.navBegins, strict.result.goalDistance, strict.navBegins);
    ASSERT_EQ(plain.result.phase, Phase::kDone);
    ASSERT_EQ(strict.result.phase, Phase::kDone) << toString(strict.result.phase);
    EXPECT_LE(strict.trueGoalDistance, g_scene.goalTolerance);
    EXPECT_EQ(strict.collisions.robotTicks, 0);
    if (plain.result.goalDistance <= 0.05) {
      EXPECT_EQ(strict.hash, plain.hash) << "inside the margin: nothing changes";
      continue;
    }
    ++edgeRuns;
    EXPECT_GT(strict.navBegins, plain.navBegins);
    EXPECT_LE(strict.result.goalDistance, 0.05);
  }
  EXPECT_GE(edgeRuns, 1) << "no seed ended near the edge: the test shows nothing";
}

// ExecSettings::graspRewalkBeyond: a walk to a grasp that ended with the
// contact farther off than that is walked once more before the grasp. The
// kinematic walk ends a few mm off, so at 1 mm the chair's grasp gets one
// such walk (one more walk begun, not two) and the run goes on as before:
// one carry, the chair moved, the goal, no touch.
TEST(Executive, GraspRewalkWalksOnceMoreToAGraspPoseWhenTheContactIsOff) {
  const RunOutcome plain = runFigure1(7, true);
  ExecSettings es;
  es.graspRewalkBeyond = 0.001;
  const RunOutcome again = runFigure1(7, true, {}, false, 0.0, false, es);
  std::printf("walks begun %d, with the re-walk %d\n", plain.navBegins, again.navBegins);
  EXPECT_EQ(again.navBegins, plain.navBegins + 1);
  EXPECT_NE(again.hash, plain.hash);
  EXPECT_EQ(again.result.phase, Phase::kDone) << toString(again.result.phase);
  EXPECT_EQ(again.result.manipulations, 1);
  EXPECT_GT(again.chairMoved, 0.5);
  EXPECT_LE(again.trueGoalDistance, g_scene.goalTolerance);
  EXPECT_EQ(again.collisions.robotTicks, 0);
  // Off (0), or the contact within the threshold: no walk more.
  es.graspRewalkBeyond = 0.5;
  EXPECT_EQ(runFigure1(7, true, {}, false, 0.0, false, es).hash, plain.hash);
}

TEST(Executive, RefusesInconsistentSettings) {
  ASSERT_EQ(firmware::generated::figure1Scene(&g_scene), Status::kOk);
  ASSERT_EQ(sim_host::generateTemplates(g_scene, 1, &g_templates), Status::kOk);
  CountingSink sink;
  ExecSettings es;
  es.controlPeriodUs = 4000;  // preview.dt stays 5 ms
  EXPECT_EQ(g_exec.configure(g_scene, g_templates, es, &g_ws, &sink), Status::kInvalidArgument);
  es = ExecSettings{};
  es.localisationGain = 0.0;
  EXPECT_EQ(g_exec.configure(g_scene, g_templates, es, &g_ws, &sink), Status::kInvalidArgument);
  for (double* v : {&es.tiltGain, &es.tiltDamping, &es.tiltTime}) {
    es = ExecSettings{};
    *v = -0.1;  // foot tilt control: a gain, damping or time below 0
    EXPECT_EQ(g_exec.configure(g_scene, g_templates, es, &g_ws, &sink), Status::kInvalidArgument);
  }
  // Planting towards the measured feet: shares past 1 or below 0, negative
  // or non-finite dead bands and ease times.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double* v : {&es.planting.yawShare, &es.planting.positionShare}) {
    for (const double bad : {-0.1, 1.1, nan}) {
      es = ExecSettings{};
      *v = bad;
      EXPECT_EQ(g_exec.configure(g_scene, g_templates, es, &g_ws, &sink), Status::kInvalidArgument);
    }
  }
  for (double* v : {&es.planting.deadBand_rad, &es.planting.deadBand_m, &es.planting.easeTime_s}) {
    for (const double bad : {-0.1, nan, std::numeric_limits<double>::infinity()}) {
      es = ExecSettings{};
      *v = bad;
      EXPECT_EQ(g_exec.configure(g_scene, g_templates, es, &g_ws, &sink), Status::kInvalidArgument);
    }
  }
  // The stand-back before a grasp outside [0, 0.1] m or not finite.
  for (const double bad : {-0.01, 0.25, nan}) {
    es = ExecSettings{};
    es.graspStandBack = bad;
    EXPECT_EQ(g_exec.configure(g_scene, g_templates, es, &g_ws, &sink), Status::kInvalidArgument);
  }
  // Walk re-aiming: a negative or non-finite step bound or dead band.
  for (double* v : {&es.walkReaimStep, &es.walkReaimDeadBand}) {
    for (const double bad : {-0.01, nan, std::numeric_limits<double>::infinity()}) {
      es = ExecSettings{};
      *v = bad;
      EXPECT_EQ(g_exec.configure(g_scene, g_templates, es, &g_ws, &sink), Status::kInvalidArgument);
    }
  }
  TrackingTemplates wrong = g_templates;
  wrong.objectCount = 1;
  EXPECT_EQ(g_exec.configure(g_scene, wrong, ExecSettings{}, &g_ws, &sink), Status::kInvalidArgument);
  EXPECT_EQ(g_exec.configure(g_scene, g_templates, ExecSettings{}, &g_ws, nullptr), Status::kInvalidArgument);
}

TEST(Executive, TrackerSeesEveryBodyOfThePlant) {
  ASSERT_EQ(firmware::generated::figure1Scene(&g_scene), Status::kOk);
  ASSERT_EQ(sim_host::generateTemplates(g_scene, 3, &g_templates), Status::kOk);
  CountingSink sink;
  ASSERT_EQ(g_exec.configure(g_scene, g_templates, ExecSettings{}, &g_ws, &sink), Status::kOk);
  ASSERT_EQ(g_plant.configure(g_scene, g_exec.model(), g_exec.initialJoints(), sim_host::PlantSettings{}), Status::kOk);
  sim_host::TrackerSettings ts;
  ts.seed = 3;
  ts.markerDropout = 0.0;
  ts.occlusionNearRobot = 0.0;
  ts.frameDropout = 0.0;
  ASSERT_EQ(g_tracker.configure(g_scene, g_templates, ts, g_plant), Status::kOk);
  WorldEstimate world;
  ASSERT_EQ(world.configure(g_templates, perception::LabelSettings{}), Status::kOk);
  static perception::MarkerFrame frame;
  static perception::LabelWorkspace ws;
  ASSERT_EQ(g_tracker.poll(0, &frame), Status::kOk);
  ASSERT_EQ(world.update(frame, 0, &ws), Status::kOk);
  EXPECT_TRUE(world.robotSeenThisFrame());
  // The markers ride on the torso (pelvis), a few cm behind the COM at the start pose.
  EXPECT_NEAR(world.robot().pose.x, g_plant.trueTorso().x, 0.005);
  EXPECT_NEAR(world.robot().pose.y, g_plant.trueTorso().y, 0.005);
  EXPECT_NEAR(world.robot().pose.yaw, g_plant.trueTorso().yaw, 0.02);
  for (std::size_t i = 0; i < g_scene.objects.size(); ++i) {
    if (!g_scene.objects[i].movable) continue;
    EXPECT_GE(world.object(i).lastSeenUs, 0) << i;
    // Not moved since the start: the estimated motion keeps the footprint in place.
    for (std::size_t k = 0; k < g_scene.objects[i].footprint.size(); ++k) {
      const geometry::Vec2 p = g_scene.objects[i].footprint[k];
      EXPECT_LT(geometry::norm(world.object(i).pose.apply(p) - p), 0.01) << i << " vertex " << k;
    }
  }
}

}  // namespace
}  // namespace namo::exec

namespace namo::exec {
namespace {

// Which object each hand is in a grasp of (what the physics plant takes
// for the grasp's own contacts): none before the first grasp, the chair in
// the right hand (one hand for a small object) from the grasp's start
// through the carry, until the release has drawn the open hand back
// (opened over 0.5 s, drawn back 10 cm over 0.5 s), then none while the arms swing to ready; the
// left hand never.
TEST(Executive, AHandIsInAGraspOfTheChairFromItsGraspUntilItsDrawBackEnds) {
  const std::uint64_t seed = 7;
  ASSERT_EQ(firmware::generated::figure1Scene(&g_scene), Status::kOk);
  ASSERT_EQ(sim_host::generateTemplates(g_scene, seed, &g_templates), Status::kOk);
  CountingSink sink;
  ExecSettings es;
  es.releaseRetract = 0.1;  // physics' draw-back (no carry reach: the kinematic plant's run stays as it is)
  ASSERT_EQ(g_exec.configure(g_scene, g_templates, es, &g_ws, &sink), Status::kOk);
  TestRun run(seed);
  std::int32_t chair = -1;
  for (std::size_t i = 0; i < g_scene.objects.size(); ++i) {
    if (std::string(g_scene.objects[i].id.text) == "chair") chair = static_cast<std::int32_t>(i);
  }
  ASSERT_GE(chair, 0);
  std::int64_t graspStartUs = -1, releaseStartUs = -1, freedUs = -1;
  int wrongTicks = 0;
  while (run.loop.stats().ticks < run.settings.maxTicks && !g_exec.finished()) {
    ASSERT_EQ(run.loop.tick(), Status::kOk);
    const std::int64_t t = run.loop.lastCommand().timeUs;
    const Phase phase = g_exec.phase();
    const std::int32_t right = g_exec.handGraspObject(common::Side::kRight);
    if (g_exec.handGraspObject(common::Side::kLeft) != -1) ++wrongTicks;
    if (phase == Phase::kGrasp && graspStartUs < 0) graspStartUs = t;
    if (phase == Phase::kRelease && releaseStartUs < 0) releaseStartUs = t;
    if (phase == Phase::kRelease && right == -1 && freedUs < 0) freedUs = t;
    const bool manipulating = phase == Phase::kGrasp || phase == Phase::kCarry || phase == Phase::kRelease;
    const bool expectChair = manipulating && freedUs < 0;
    if (right != (expectChair ? chair : -1)) ++wrongTicks;
    if (freedUs == t) {
      EXPECT_EQ(run.loop.lastCommand().grip[common::index(common::Side::kRight)], 0.0);  // open by then
    }
  }
  EXPECT_EQ(g_exec.result().phase, Phase::kDone);
  EXPECT_EQ(g_exec.result().manipulations, 1);
  ASSERT_GE(graspStartUs, 0);
  ASSERT_GE(releaseStartUs, 0);
  ASSERT_GE(freedUs, 0);
  EXPECT_EQ(wrongTicks, 0);
  // Freed when the draw-back ends: 1.0 s into the release (the tick it is reached).
  EXPECT_NEAR(1e-6 * static_cast<double>(freedUs - releaseStartUs), 1.0, 0.0051);
}

// armsReadyByNextGrasp (physics' arms): on Figure 1 (one one-hand grasp)
// the free arms tuck at the rate limit once the plan is made, walk tucked
// to the chair, begin its grasp tucked and end its release tucked.
TEST(Executive, ArmsWalkTuckedToAOneHandGraspAndMoveAtTheirRateBetween) {
  const std::uint64_t seed = 7;
  ASSERT_EQ(firmware::generated::figure1Scene(&g_scene), Status::kOk);
  ASSERT_EQ(sim_host::generateTemplates(g_scene, seed, &g_templates), Status::kOk);
  CountingSink sink;
  ExecSettings es;
  static const JointValue tucked[6] = {{"R_SHOULDER_P", 0.0}, {"R_SHOULDER_R", 0.08}, {"R_ELBOW_P", -0.5},
                                       {"L_SHOULDER_P", 0.0}, {"L_SHOULDER_R", -0.08}, {"L_ELBOW_P", -0.5}};
  es.armsReadyAfterOneHand = tucked;
  es.armsReadyByNextGrasp = true;
  es.armsReadyRate = 0.5;
  ASSERT_EQ(g_exec.configure(g_scene, g_templates, es, &g_ws, &sink), Status::kOk);
  TestRun run(seed);
  const int elbow = static_cast<int>(g_exec.model().findJoint("R_ELBOW_P").valueOr(0));
  const double ready = ArmsSettings{}.ready[2].value_rad;  // R_ELBOW_P
  double last = ready;
  double walkedTuckedS = 0.0, fastestBetween = 0.0, atGraspStart = 0.0;
  bool grasped = false, released = false;
  while (run.loop.stats().ticks < run.settings.maxTicks && !g_exec.finished()) {
    ASSERT_EQ(run.loop.tick(), Status::kOk);
    const Phase phase = g_exec.phase();
    const double q = run.loop.lastCommand().jointTarget(elbow);
    if (phase == Phase::kGrasp && !grasped) atGraspStart = q;
    if (phase == Phase::kGrasp) grasped = true;
    if (phase == Phase::kRelease) released = true;
    const bool between = phase == Phase::kWalk || phase == Phase::kSettle;
    if (between && !grasped && q == -0.5) walkedTuckedS += 0.005;
    if (between) fastestBetween = std::fmax(fastestBetween, std::fabs(q - last) / 0.005);
    last = q;
  }
  EXPECT_EQ(g_exec.result().phase, Phase::kDone);
  EXPECT_EQ(g_exec.result().manipulations, 1);
  EXPECT_GT(walkedTuckedS, 5.0) << "the walk to the chair, tucked";
  EXPECT_EQ(atGraspStart, -0.5) << "the grasp begins tucked";
  EXPECT_TRUE(released);
  EXPECT_EQ(last, -0.5) << "tucked after the release, at the goal";
  EXPECT_GT(fastestBetween, 0.4) << "the tuck moved at its rate";
  EXPECT_LE(fastestBetween, 0.5 + 1e-9);
}

}  // namespace
}  // namespace namo::exec
