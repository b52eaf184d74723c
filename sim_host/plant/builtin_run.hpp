// The built-in run every firmware image performs after its self test: the
// paper's Figure 1 scene (compiled in, firmware/generated/figure1_scene.hpp)
// planned and executed end to end through the firmware loop (MainLoop) with
// the kinematic plant and the simulated tracker (sim_host/plant), seed
// kBuiltinRunSeed, drift and noise on as `namo sim` runs by default.
// Portable: no heap, no I/O (the log goes to the caller's LogSink), every
// big object in caller-owned (static) memory. Only the images that run the
// built-in scene link it (the plant is not firmware).
//
// The run's hash covers what the run decided and did: every plan the
// executive made (steps, contacts, poses), the true torso every
// kBuiltinTorsoSampleTicks ticks, the executive's own hash (its events and
// every tick's command), the final object motions, collisions and the
// result. x86-64, aarch64 and Cortex-M7 must all give kBuiltinRunHash.
//
// Regenerating kBuiltinRunHash after an intended change of behaviour (core
// planner, locomotion, executive, simulated plant): run the host test
// (ctest -R builtin, or build/<dir>/bin/namo_firmware), which prints
// the actual hash on mismatch, paste it below, and check that aarch64
// (ctest under qemu-aarch64) and the Cortex-M7 image agree.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/exec/executive.hpp"
#include "core/exec/planning_memory.hpp"
#include "core/locomotion/nav_lattice.hpp"
#include "core/planner/namo_planner.hpp"
#include "core/planner/scene.hpp"
#include "firmware/main_loop.hpp"
#include "port/log_sink.hpp"
#include "sim_host/plant/kinematic_plant.hpp"
#include "sim_host/plant/sim_tracker.hpp"

namespace namo::sim_host {

// The hash every target must produce for the built-in run.
inline constexpr std::uint64_t kBuiltinRunHash = 0x376d73fdad3fca02ULL;

inline constexpr std::uint64_t kBuiltinRunSeed = 1;            // `namo sim`'s default seed
inline constexpr std::int64_t kBuiltinMaxTicks = 200 * 300;     // 300 s at 200 Hz, then "timeout"
inline constexpr std::int64_t kBuiltinTorsoSampleTicks = 20;    // true torso hashed every 0.1 s
// Where the run's settings differ from `namo sim`'s (5 cm for both): the
// lattice's heuristic grid at 10 cm, a quarter of the cells (the lattice's
// search memory is the larger of the two workspaces, see planning_memory).
// The NAMO planner plans at 5 cm like `namo sim` (its workspace, 255 KiB, is
// smaller than the lattice's); the lattice itself keeps its 5 cm duplicate
// squares, which reaching a 5 cm goal tolerance needs.
inline constexpr double kBuiltinPlannerResolution = 0.05;  // [m]
inline constexpr double kBuiltinNavGridCell = 0.1;        // [m]

// The workspaces sized for the built-in scene (core/common/limits.hpp,
// section "embedded image", says why each capacity suffices).
// No stamps: each search clears its states (10,000 cells: cheap), 4 B a cell saved.
using EmbeddedNamoWorkspace =
    planner::NamoWorkspace<limits::kEmbeddedNamoGridCells, limits::kEmbeddedNamoHeapEntries, false>;
// The lattice replays node positions instead of keeping them (16 B a node).
using EmbeddedNavWorkspace =
    locomotion::NavWorkspaceN<limits::kEmbeddedNavNodes, limits::kEmbeddedNavHashSlots, limits::kEmbeddedNavOpen,
                              limits::kEmbeddedNavHeuristicCells, false>;

// Room for the run's MainLoop (8 KiB: a tracker frame and the commands), so
// it is static rather than on the 32 KiB stack the planner's calls need.
struct LoopStorage {
  alignas(firmware::MainLoop) unsigned char bytes[sizeof(firmware::MainLoop)];
};

// A free-running counter the image may provide (the Cortex-M7 image: its
// SysTick, which under qemu-system-arm -icount counts executed
// instructions): the run reads it around each planning call. nullptr: not
// measured.
using WorkCounter = std::uint64_t (*)();

// Caller-owned memory of the run (static storage on the firmware). The
// executive's workspace refers to the NAMO and lattice workspaces.
struct BuiltinRunMemory {
  LoopStorage& loop;
  exec::ExecWorkspace& workspace;
  exec::Executive& executive;
  KinematicPlant& plant;
  SimTracker& tracker;
  exec::TrackingTemplates& templates;
  planner::Scene& scene;
  WorkCounter counter = nullptr;
};

// Everything in one object, for images that instantiate it statically.
// Planning: an exec::PlanningMemory holding the NAMO and lattice workspaces.
template <class Planning>
struct BuiltinRunStorage {
  Planning planning;
  exec::ExecWorkspace workspace{planning};
  exec::Executive executive;
  KinematicPlant plant;
  SimTracker tracker;
  exec::TrackingTemplates templates;
  planner::Scene scene;
  LoopStorage loop;
  BuiltinRunMemory memory(WorkCounter counter = nullptr) {
    return {loop, workspace, executive, plant, tracker, templates, scene, counter};
  }
};
// The images share one storage between the two planners (the larger of the
// two, not their sum).
using EmbeddedBuiltinRunStorage =
    BuiltinRunStorage<exec::SharedPlanningMemory<EmbeddedNamoWorkspace, EmbeddedNavWorkspace>>;

struct BuiltinRunResult {
  bool goalReached = false;             // executive done and the true torso within the goal tolerance
  common::Status status = common::Status::kInternal;  // loop error, else the executive's status
  exec::Phase phase = exec::Phase::kIdle;
  std::int32_t replans = 0;
  std::int32_t plans = 0;
  std::int32_t manipulations = 0;
  std::int64_t ticks = 0;               // control ticks run
  std::int64_t execTimeUs = 0;          // simulated time from the first tick to done / failed [us]
  double trueGoalDistance = 0.0;        // [m] true torso to the goal at the end
  SimCollisions collisions;
  std::int32_t postureWarnings = 0;     // ticks whose whole-body solve missed
  std::size_t maxNavNodes = 0;          // largest lattice search (nodes created) of the run
  std::size_t maxNavOpen = 0;           // most lattice open-list entries at once
  // With BuiltinRunMemory::counter: its counts over the NAMO planning calls
  // (all, the largest) and over the lattice queries (one a walk, retries
  // with less clearance included).
  std::uint64_t planCount = 0;
  std::uint64_t planCountMax = 0;
  std::uint64_t navCount = 0;
  std::uint64_t navCountMax = 0;
  std::int32_t navQueries = 0;
  std::uint64_t execHash = 0;           // the executive's hash (events and commands)
  std::uint64_t hash = 0;               // the run's hash (see the file comment)
};

// Runs the built-in scene. kOk when the run could be set up and ran (the
// goal may still be missed: see result); a setup error otherwise. log may
// be nullptr (nothing logged).
[[nodiscard]] common::Status runBuiltinScene(const BuiltinRunMemory& memory, port::LogSink* log,
                                             BuiltinRunResult* result);

}  // namespace namo::sim_host
