// Host simulation and replay of a whole NAMO run through the firmware loop
// (`namo sim`, `namo replay`). See sim_host/commands/sim.cpp for the files
// a run directory receives.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/exec/executive.hpp"
#include "sim_host/plant/kinematic_plant.hpp"
#include "sim_host/sim/run_metrics.hpp"
#include "sim_host/sim/trajectory.hpp"

// Builds with MuJoCo (the host) have the physics plant; cross builds only the kinematic one.
#ifndef NAMO_HAVE_MUJOCO
#define NAMO_HAVE_MUJOCO 0
#endif

namespace namo::sim_host {

// Faults a run can inject: the plant's (slip: the held object slips 10 cm;
// heavy: objects 50 % heavier than the scene says; grip-slip: the grip
// gives way during the first carry and that object cannot be gripped again;
// regrip: the same slip, but a fresh grasp holds; bump: an object pushed
// 20 cm at 10 s)
// or the tracker's (occlude: an object unseen for 2 s; swap: two bodies
// trade a marker).
enum class SimFault : std::uint8_t { kNone = 0, kSlip = 1, kOcclude = 2, kSwap = 3, kHeavy = 4, kGripSlip = 5, kBump = 6,
                                      kRegrip = 7 };
[[nodiscard]] const char* toString(SimFault fault);

// The world the firmware drives: MuJoCo's physics, or the kinematic plant
// (the robot follows its joint targets exactly; ARM builds, quick tests).
// Physics is the default wherever MuJoCo is built in: it is the stand-in for
// the real robot; the ARM builds have only the kinematic plant.
enum class PlantKind : std::uint8_t { kMujoco = 0, kKinematic = 1 };
[[nodiscard]] const char* toString(PlantKind plant);
inline constexpr PlantKind kDefaultPlant = NAMO_HAVE_MUJOCO ? PlantKind::kMujoco : PlantKind::kKinematic;

struct SimOptions {
  std::string scenePath;
  std::string runDir;
  std::uint64_t seed = 1;
  bool noise = true;
  SimFault fault = SimFault::kNone;
  bool pictures = true;
  bool progress = true;
  bool force = false;         // replace an existing run directory (once the new one is complete)
  double maxSimTime = 900.0;  // [s] of simulated time before giving up
  PlantKind plant = kDefaultPlant;
  std::string mjcfDir;        // the JVRC-1 MJCF folder (mujoco plant); empty: the repository's data/robots/jvrc1_mj
  bool balancer = true;       // false: the executive's ZMP balancer is off (its gain 0)
};

// What a run did (also written to RUN_DIR/result.txt).
struct SimSummary {
  bool goalReached = false;
  std::string status;          // executive status
  std::string moved;           // ids of the objects manipulated, comma-separated
  int replans = 0;
  int manipulations = 0;
  double planTimeS = 0.0;      // wall time in NAMO planning
  double navTimeS = 0.0;       // wall time in lattice queries
  double execTimeS = 0.0;      // simulated time from the start to the end
  std::int64_t robotCollisionTicks = 0;
  std::int64_t objectCollisionTicks = 0;
  double minRobotClearance = 0.0;
  std::uint64_t hash = 0;
  std::string faultInfo;
  PostureCheck posture;        // how the joint targets met what was asked
  bool fell = false;           // the robot fell (physics): the run ended there
  double fallTimeS = 0.0;
  std::string fallWhat;
  double wallTimeS = 0.0;      // wall time of the whole run loop
  double simTimeS = 0.0;       // simulated time of the run loop
  RunMetrics metrics;          // ZMP margin and error, torso tilt (result.txt)
  std::vector<PlacementError> placements;  // each manipulated object, true against planned (result.txt)
};

// The executive's settings for physics (`--plant mujoco`): kinematic runs
// keep the defaults. Each setting's reason and measurements are in run.cpp.
void forPhysics(exec::ExecSettings* es);

// "slip", "occlude", "swap", "heavy", "grip-slip", "bump", "regrip"; anything else is kNone.
SimFault parseFaultName(const std::string& name);


// Runs the simulation into a temporary sibling of runDir, renamed to runDir
// once complete. Exit code (sim_host/command.hpp): 0 goal reached without
// collision, 2 bad input or unwritable output, 3 the first plan found none,
// 4 a planner budget or capacity or --max-time ran out, 5 execution failed
// (collided, replans exhausted, object lost, goal not reached).
int runSimulation(const SimOptions& options, SimSummary* summary);
// Replays RUN_DIR; exit 0 when the hash equals the live run's, 1 when it
// differs, 2 when a file of the run directory is missing or malformed.
int runReplay(const std::string& runDir, bool progress, std::uint64_t* replayHash, std::uint64_t* liveHash);

}  // namespace namo::sim_host
