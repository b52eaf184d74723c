// End-to-end runs through the host simulator (sim_host/sim/run.cpp): the
// paper's scenes reach the goal with drift and noise on, without collisions,
// and `namo replay` reproduces the live run's bits from its files. On
// aarch64 (under qemu) only the Figure 1 test runs (tests/exec/CMakeLists.txt).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "port/host/scene_io.hpp"
#include "sim_host/sim/run.hpp"

namespace namo::sim_host {
namespace {

// Hash of the live Figure 1 run with seed 11 (executive events and
// commands): x86-64 and aarch64 must both give it, so that the replay
// identity below also holds across targets. After an intended change of
// behaviour (core, firmware, sim plant), paste the value the failure prints.
constexpr std::uint64_t kFigure1Seed11Hash = 0x1cb872cfc471ff04ull;

// One directory per process: builds for several targets (or two build
// trees) may run this test at the same time.
std::string runDirFor(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("namo_exec_sim_test_" + std::to_string(static_cast<long>(::getpid())) + "_" + name))
      .string();
}

// Runs a scene into runDirFor(name); the directory is removed afterwards
// unless `keep`.
SimSummary simulate(const std::string& scene, const std::string& name, std::uint64_t seed,
                    SimFault fault = SimFault::kNone, int* exitCode = nullptr,
                    bool keep = false) {
  SimOptions o;
  o.plant = PlantKind::kKinematic;  // these tests pin the kinematic plant's runs and hashes
  o.scenePath = scene;
  o.runDir = runDirFor(name);
  std::filesystem::remove_all(o.runDir);
  o.seed = seed;
  o.fault = fault;
  o.pictures = false;
  o.progress = false;
  std::printf("scene %s seed %" PRIu64 " fault %s\n", scene.c_str(), seed, toString(fault));
  SimSummary s;
  const int code = runSimulation(o, &s);
  if (exitCode != nullptr) *exitCode = code;
  if (!keep) std::filesystem::remove_all(o.runDir);
  return s;
}

TEST(Sim, Figure1ReachesTheGoalAndReplaysBitIdentically) {
  int code = -1;
  const SimSummary s =
      simulate("data/scenes/figure1_chair.scene.json", "fig1", 11, SimFault::kNone, &code, true);
  EXPECT_EQ(code, 0);
  EXPECT_TRUE(s.goalReached) << s.status;
  EXPECT_EQ(s.moved, "chair");
  EXPECT_EQ(s.robotCollisionTicks, 0);
  EXPECT_EQ(s.objectCollisionTicks, 0);
  std::uint64_t replay = 0;
  std::uint64_t live = 0;
  const std::string dir = runDirFor("fig1");
  EXPECT_EQ(runReplay(dir, false, &replay, &live), 0);
  EXPECT_EQ(replay, live);
  EXPECT_EQ(live, s.hash);
  EXPECT_EQ(s.hash, kFigure1Seed11Hash) << "actual live hash: 0x" << std::hex << s.hash;
  if (!HasFailure()) std::filesystem::remove_all(dir);  // kept for a look when it failed
}

// result.txt reports where the moved chair ended against where the plan put
// it (issue 15): on Figure 1 kinematic the carry follows the plan, so the
// chair must end within 3 cm and 0.02 rad of it (seed 1: 9 mm, 0.0008 rad),
// after a planned move of more than 0.5 m; the line's numbers are the run's.
// Also the ZMP and tilt lines: the kinematic plant's pelvis stays upright.
TEST(Sim, Figure1ResultTxtCarriesTheChairsFinalPoseNearThePlan) {
  int code = -1;
  const SimSummary s = simulate("data/scenes/figure1_chair.scene.json", "fig1_pose", 1, SimFault::kNone, &code, true);
  EXPECT_EQ(code, 0);
  std::ifstream in(runDirFor("fig1_pose") + "/result.txt");
  std::string line, objectLine, zmpLine, tiltLine;
  while (std::getline(in, line)) {
    if (line.rfind("object chair final pose: ", 0) == 0) objectLine = line;
    if (line.rfind("zmp over ", 0) == 0) zmpLine = line;
    if (line.rfind("torso tilt: largest ", 0) == 0) tiltLine = line;
  }
  ASSERT_FALSE(objectLine.empty()) << "no object line in result.txt";
  EXPECT_FALSE(zmpLine.empty());
  EXPECT_FALSE(tiltLine.empty());
  double tx = 0, ty = 0, tyaw = 0, px = 0, py = 0, pyaw = 0, dist = 0, dyaw = 0;
  ASSERT_EQ(std::sscanf(objectLine.c_str(),
                        "object chair final pose: true x %lf y %lf yaw %lf rad; planned x %lf y %lf yaw %lf rad; "
                        "error %lf m %lf rad",
                        &tx, &ty, &tyaw, &px, &py, &pyaw, &dist, &dyaw),
            8)
      << objectLine;
  EXPECT_EQ(objectLine.find("did not end"), std::string::npos) << objectLine;
  EXPECT_LT(dist, 0.03) << objectLine;
  EXPECT_LT(dyaw, 0.02) << objectLine;
  EXPECT_NEAR(dist, std::hypot(tx - px, ty - py), 2e-4);
  // The chair's start: its footprint's centroid in the scene (a box).
  ASSERT_EQ(s.placements.size(), 1u);
  const PlacementError& e = s.placements[0];
  EXPECT_NEAR(e.truth.x, tx, 1e-4);
  EXPECT_NEAR(e.planned.y, py, 1e-4);
  std::string error;
  planner::Scene scene;
  ASSERT_TRUE(port::host::loadSceneFile("data/scenes/figure1_chair.scene.json", scene, error)) << error;
  const geometry::Vec2 start = geometry::centroid(scene.objects[static_cast<std::size_t>(e.object)].footprint);
  EXPECT_GT(std::hypot(px - start.x, py - start.y), 0.5) << "the plan moves the chair";
  EXPECT_GT(s.metrics.zmpTicks, 10000);
  EXPECT_LT(s.metrics.maxTilt_rad, 1e-6);
  if (!HasFailure()) std::filesystem::remove_all(runDirFor("fig1_pose"));
}

// truth.csv's est_* columns are the executive's own estimate of the robot,
// beside the plant's truth: on the kinematic plant the localiser follows the
// true robot through the whole run (seed 2: within 1 cm), and the robot
// walks more than 2 m, so constant or misplaced columns fail.
TEST(Sim, TruthCsvEstimateFollowsTheTrueRobot) {
  int code = -1;
  (void)simulate("data/scenes/figure1_chair.scene.json", "fig1_truth", 2, SimFault::kNone, &code, true);
  EXPECT_EQ(code, 0);
  std::ifstream in(runDirFor("fig1_truth") + "/truth.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::size_t cols[6] = {column("true_x"), column("true_y"), column("true_yaw"),
                               column("est_x"),  column("est_y"),  column("est_yaw")};
  for (std::size_t c : cols) ASSERT_LT(c, names.size()) << line;
  int rows = 0;
  double worst_m = 0.0, worstYaw_rad = 0.0, travel_m = 0.0, x0 = 0.0, y0 = 0.0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::atof(cell.c_str()));
    ASSERT_EQ(v.size(), names.size()) << line;
    if (rows++ == 0) x0 = v[cols[0]], y0 = v[cols[1]];
    worst_m = std::fmax(worst_m, std::hypot(v[cols[3]] - v[cols[0]], v[cols[4]] - v[cols[1]]));
    worstYaw_rad = std::fmax(worstYaw_rad, std::fabs(std::remainder(v[cols[5]] - v[cols[2]], 2.0 * M_PI)));
    travel_m = std::fmax(travel_m, std::hypot(v[cols[0]] - x0, v[cols[1]] - y0));
  }
  std::printf("truth.csv: %d rows, estimate within %.4f m, %.4f rad; travel %.2f m\n", rows, worst_m, worstYaw_rad,
              travel_m);
  EXPECT_GT(rows, 1000);
  EXPECT_GT(travel_m, 2.0);
  EXPECT_LT(worst_m, 0.02);
  EXPECT_LT(worstYaw_rad, 0.02);
  if (!HasFailure()) std::filesystem::remove_all(runDirFor("fig1_truth"));
}

// Mesh scenes (issue 16 item 2): every NAMO plan of the run is made on the
// meshes posed where they are tracked (kPlanBegin's a), the grasps close on
// mesh contacts (the chair's back, 0.5 to 1.0 m high), the goal is reached
// without contact, and the run directory (scene.json with its meshes/
// copies) replays to the same bits.
TEST(Sim, MeshScenesReachTheGoalOnTheirMeshesAndReplay) {
  for (const char* name : {"figure1_chair_mesh", "figure4_table_chair_mesh", "two_doors_stool_chair_mesh"}) {
    SCOPED_TRACE(name);
    int code = -1;
    const SimSummary s =
        simulate(std::string("data/scenes/") + name + ".scene.json", name, 3, SimFault::kNone, &code, true);
    EXPECT_EQ(code, 0);
    EXPECT_TRUE(s.goalReached) << s.status;
    EXPECT_EQ(s.robotCollisionTicks, 0);
    EXPECT_EQ(s.objectCollisionTicks, 0);
    const std::string dir = runDirFor(name);
    std::ifstream log(dir + "/events.log");
    std::string line;
    int plans = 0;
    while (std::getline(log, line)) {
      if (line.find(" plan_begin ") == std::string::npos) continue;
      ++plans;
      EXPECT_EQ(line.find(" a=0.000000"), std::string::npos) << line;  // meshes posed
    }
    EXPECT_GE(plans, 1);
    EXPECT_TRUE(std::filesystem::exists(dir + "/meshes/chair.obj"));
    std::uint64_t replay = 0;
    std::uint64_t live = 0;
    EXPECT_EQ(runReplay(dir, false, &replay, &live), 0);
    EXPECT_EQ(replay, s.hash);
    if (!HasFailure()) std::filesystem::remove_all(dir);
  }
}

// Figure 4 with drift and noise (seed 1, the main job's), driven by joint
// targets alone: every tick the commanded joints put the soles where the
// executive asked (relative to the pelvis) and, walking, the whole-body COM
// where the walk asked; the knees bend and straighten in joints.csv.
TEST(Sim, Figure4MovesTheTableAndTheChairWithEveryJointCommanded) {
  int code = -1;
  const SimSummary s =
      simulate("data/scenes/figure4_table_chair.scene.json", "fig4", 1, SimFault::kNone, &code, true);
  EXPECT_EQ(code, 0);
  EXPECT_TRUE(s.goalReached) << s.status;
  EXPECT_EQ(s.moved, "table,chair");
  EXPECT_EQ(s.robotCollisionTicks, 0);
  EXPECT_EQ(s.objectCollisionTicks, 0);
  EXPECT_GT(s.posture.walkingTicks, 10000);
  EXPECT_LT(s.posture.footPosition_m, 1e-3);
  EXPECT_LT(s.posture.footAngle_rad, 0.01);
  EXPECT_LT(s.posture.comAsked_m, 5e-3);
  std::printf("%s\n", describe(s.posture).c_str());
  // joints.csv: a header naming the URDF joints, one row a tick; the knees move.
  std::FILE* f = std::fopen((runDirFor("fig4") + "/joints.csv").c_str(), "r");
  ASSERT_NE(f, nullptr);
  char header[4096];
  ASSERT_NE(std::fgets(header, sizeof header, f), nullptr);
  const std::string h = header;
  EXPECT_EQ(h.rfind("t,", 0), 0u);
  EXPECT_NE(h.find(",R_KNEE,"), std::string::npos);
  EXPECT_NE(h.find(",L_ANKLE_P,"), std::string::npos);
  int knee = -1;
  int column = 0;
  for (std::size_t i = 0, start = 0; i <= h.size(); ++i) {
    if (i == h.size() || h[i] == ',' || h[i] == '\n') {
      if (h.compare(start, i - start, "R_KNEE") == 0) knee = column;
      ++column;
      start = i + 1;
    }
  }
  ASSERT_GT(knee, 0);
  double lo = 1e9;
  double hi = -1e9;
  char row[8192];
  while (std::fgets(row, sizeof row, f) != nullptr) {
    const char* p = row;
    for (int c = 0; c < knee; ++c) p = std::strchr(p, ',') + 1;
    const double q = std::strtod(p, nullptr);
    lo = std::fmin(lo, q);
    hi = std::fmax(hi, q);
  }
  std::fclose(f);
  EXPECT_GT(hi - lo, 0.2) << "R_KNEE " << lo << " .. " << hi;
  if (!HasFailure()) std::filesystem::remove_all(runDirFor("fig4"));
}

// Seeds that used to fail: 2 (the sway brushed the table while turning away
// after the release), 5 (the generated chair template failed the labeler's
// heading gate, so the chair was never seen) and 12 (backing out of the
// release towards the corridor wall).
TEST(Sim, Figure4ReachesTheGoalWithoutCollisionOnOtherSeeds) {
  for (std::uint64_t seed : {2u, 5u, 12u}) {
    const SimSummary s = simulate("data/scenes/figure4_table_chair.scene.json", "fig4_seed", seed);
    EXPECT_TRUE(s.goalReached) << "seed " << seed << ": " << s.status;
    EXPECT_EQ(s.robotCollisionTicks, 0) << "seed " << seed;
    EXPECT_EQ(s.objectCollisionTicks, 0) << "seed " << seed;
  }
}

// Each fault: the goal, or a clear stop; never a collision.
SimSummary expectFaultHandled(SimFault f, std::uint64_t seed) {
  const SimSummary s = simulate("data/scenes/figure1_chair.scene.json", toString(f), seed, f);
  EXPECT_TRUE(s.goalReached || (s.status != "done" && !s.status.empty())) << toString(f);
  EXPECT_EQ(s.robotCollisionTicks, 0) << toString(f);
  EXPECT_EQ(s.objectCollisionTicks, 0) << toString(f);
  std::printf("fault %s seed %llu: %s, status %s, replans %d%s\n", toString(f),
              static_cast<unsigned long long>(seed), s.goalReached ? "goal reached" : "stopped", s.status.c_str(),
              s.replans, s.faultInfo.c_str());
  return s;
}

TEST(Sim, TrackerLosingAnObjectFor2sEndsAtTheGoalWithoutCollision) {
  EXPECT_TRUE(expectFaultHandled(SimFault::kOcclude, 21).goalReached);
}

TEST(Sim, SwappedMarkerEndsAtTheGoalWithoutCollision) {
  EXPECT_TRUE(expectFaultHandled(SimFault::kSwap, 21).goalReached);
}

// A 10 cm slip during the carry: the executive sees the object off plan,
// replans and still reaches the goal. The slip must have happened and been
// answered by a replan; a run that stops with the replan or time budget
// spent fails here (seed 21 once did; it was accepted as "cannot be
// recovered" by a test that could not fail).
TEST(Sim, SlippedObjectIsReplannedAndTheGoalReachedWithoutCollision) {
  for (const std::uint64_t seed : {2u, 21u}) {
    const SimSummary s = expectFaultHandled(SimFault::kSlip, seed);
    // " fault slip at T s", T = -1 when it never happened.
    EXPECT_NE(s.faultInfo.find("slip at"), std::string::npos) << "seed " << seed;
    EXPECT_EQ(s.faultInfo.find("at -"), std::string::npos) << "seed " << seed << ": the slip never happened";
    EXPECT_TRUE(s.goalReached) << "seed " << seed << ": " << s.status;
    EXPECT_EQ(s.status, "done") << "seed " << seed;
    EXPECT_GE(s.replans, 1) << "seed " << seed;
  }
}

// The events of a kept run directory, one line each.
std::string eventsOf(const std::string& name) {
  std::ifstream in(runDirFor(name) + "/events.log");
  std::stringstream ss;
  ss << in.rdbuf();
  std::filesystem::remove_all(runDirFor(name));
  return ss.str();
}

// Figure 4, seed 2: the table slips 10 cm towards the robot pulling it,
// into its margin (before the walk watch: 235 contact ticks at the release
// and a wedged replan). The executive sees it within a tracker frame, the
// hands take the table back while the walk stops, and the goal is reached.
// (The slip goes along the table's motion in the tick it fires; since the
// grasp aims at the settle's mean estimate, seed 1's fires 80 ms later,
// sideways into the chair, and no longer tests this.)
TEST(Sim, HeldObjectSlippingIntoTheRobotIsTakenBackAndTheGoalReached) {
  int code = -1;
  const SimSummary s = simulate("data/scenes/figure4_table_chair.scene.json", "fig4_slip", 2, SimFault::kSlip, &code, true);
  const std::string events = eventsOf("fig4_slip");
  const std::size_t at = events.find("held_slipped");
  ASSERT_NE(at, std::string::npos);
  const std::string slipped = events.substr(at, events.find('\n', at) - at);
  EXPECT_NE(slipped.find("value=1"), std::string::npos) << slipped;  // into the robot's margin
  EXPECT_TRUE(s.goalReached) << s.status;
  EXPECT_EQ(s.robotCollisionTicks, 0);
  EXPECT_EQ(s.objectCollisionTicks, 0);
  EXPECT_EQ(code, 0);
}

// Suite scene gen_014, seed 3: at 10 s an object (objects[6]) is pushed
// onto the path of the walk under way. The walk stops at its next footstep,
// NAMO replans around it, the goal is reached. (gen_000 seed 3 was the
// scene until MANIP-SEARCH ordered by least work: the robot now walks
// straight to box_0, so the bump pushes box_0 away from it, onto no walk.)
TEST(Sim, ObjectBumpedOntoTheWalkStopsItAndTheGoalIsReached) {
  int code = -1;
  const SimSummary s = simulate("data/scenes/gen_014_m07.scene.json", "gen14_bump", 3, SimFault::kBump, &code, true);
  const std::string events = eventsOf("gen14_bump");
  EXPECT_NE(events.find("walk_stopped"), std::string::npos);
  EXPECT_TRUE(s.goalReached) << s.status;
  EXPECT_EQ(s.robotCollisionTicks, 0);
  EXPECT_EQ(s.objectCollisionTicks, 0);
  EXPECT_EQ(code, 0);
}

// Figure 4, seed 2: the table is bumped 4.7 cm away just as the hands come
// down on it, so they find nothing and the grasp times out. The executive
// opens them, replans from where the table is now and reaches the goal
// (before: the run ended there, status timeout, exit 5).
TEST(Sim, AGraspOnAnObjectBumpedOffItsContactsReplansAndTheGoalIsReached) {
  int code = -1;
  const SimSummary s = simulate("data/scenes/figure4_table_chair.scene.json", "fig4_bump", 2, SimFault::kBump, &code, true);
  const std::string events = eventsOf("fig4_bump");
  EXPECT_NE(events.find("status=timeout"), std::string::npos) << "the bump must meet the grasp";
  EXPECT_NE(events.find("replan"), std::string::npos);
  EXPECT_TRUE(s.goalReached) << s.status;
  EXPECT_EQ(s.robotCollisionTicks, 0);
  EXPECT_EQ(s.objectCollisionTicks, 0);
  EXPECT_EQ(code, 0);
}

// Suite scene gen_000, seed 1: the box slips 10 cm towards the robot in the
// pull; the hands take back what they can reach, the robot lets go 0.295 m
// from it and steps back. Leading with the sole on the box's side keeps the
// first shift of the COM away from it (before: 88 contact ticks).
TEST(Sim, RetreatAfterASlipIntoTheRobotLeadsAwayFromTheObject) {
  int code = -1;
  const SimSummary s = simulate("data/scenes/gen_000_m01.scene.json", "gen0_slip", 1, SimFault::kSlip, &code);
  EXPECT_TRUE(s.goalReached) << s.status;
  EXPECT_EQ(s.robotCollisionTicks, 0);
  EXPECT_EQ(s.objectCollisionTicks, 0);
  EXPECT_EQ(code, 0);
}

// Figure 4, the chair 50 % heavier (seed 6): least work pulls it towards
// the robot and releases it 0.304 m from the torso, inside the plain disc.
// The walk to the goal used to be planned with the 3 cm smaller escape disc
// the whole way and passed the chair at 0.276 m (426 robot ticks against
// it); it now steps out of the disc first and keeps the plain disc after.
TEST(Sim, HeavyChairReleasedBesideTheRobotIsWalkedPastWithoutContact) {
  int code = -1;
  const SimSummary s = simulate("data/scenes/figure4_table_chair.scene.json", "fig4_heavy", 6, SimFault::kHeavy, &code);
  EXPECT_TRUE(s.goalReached) << s.status;
  EXPECT_EQ(s.robotCollisionTicks, 0);
  EXPECT_EQ(s.objectCollisionTicks, 0);
  EXPECT_EQ(code, 0);
}

// Figure 1: the grip gives way on the chair, the only object in the way,
// and cannot be taken again. The replan plans the chair once more; the
// fresh grasp times out finding no hold, the chair is then fixed, and the
// run ends with a status that says so (no plan without it), exit 5, never
// `collision` with nothing touched.
TEST(Sim, GripThatGaveWayEndsWithAClearStatusNotCollision) {
  for (const std::uint64_t seed : {1u, 2u}) {
    int code = -1;
    const SimSummary s = simulate("data/scenes/figure1_chair.scene.json", "grip_slip", seed, SimFault::kGripSlip, &code);
    EXPECT_FALSE(s.goalReached) << "seed " << seed;
    EXPECT_EQ(s.status, "no_solution") << "seed " << seed;
    EXPECT_EQ(s.replans, 2) << "seed " << seed << ": after the grip gave way, and after the fresh grasp";
    EXPECT_EQ(s.robotCollisionTicks, 0) << "seed " << seed;
    EXPECT_EQ(s.objectCollisionTicks, 0) << "seed " << seed;
    EXPECT_EQ(code, 5) << "seed " << seed;
  }
}

}  // namespace
}  // namespace namo::sim_host
