// NAMO-PLAN (Stilman, Nishiwaki, Kagami, Kuffner 2007, section 5, Figure 3):
// a depth-first search over manipulations. At each level the robot's free
// component Acc(r) is labelled on the occupancy grid; when the goal is in it
// the plan ends with a navigation. Otherwise the heuristic planner P names
// the first obstacle O_i on the cheapest soft-collision path and the free
// component C_j beyond it; MANIP-SEARCH moves O_i so that C_j joins the
// robot's free space, and the search recurses in the changed world. A pair
// (O_i, C_j) whose MANIP-SEARCH or recursion fails goes on the level's
// AvoidList (local backtracking); before that, up to placementsPerPair
// placements of O_i in other directions are tried in turn, since the
// least-work one may lead into a dead end (pushing a crate down a corridor
// instead of aside). When P finds no path outside the AvoidList the level
// fails and its parent tries its next option (global backtracking).
//
// Settings: NamoSettings. Workspace: NamoWorkspace<kCells> (the grid
// capacity is a template parameter; the algorithm runs on the capacity-free
// NamoWorkspaceBase). Result: the Plan; the returned Status says what it
// holds (kOk solved, kNoSolution no plan, or an error).
// Never allocates; every loop is bounded by the grid, the capacities, the
// depth limit and the expansion budget.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/planner/heuristic.hpp"
#include "core/planner/manip_search.hpp"
#include "core/planner/namo_settings.hpp"
#include "core/planner/plan.hpp"
#include "core/planner/planner_context.hpp"
#include "core/planner/scene.hpp"
#include "core/search/grid.hpp"

namespace namo::planner {

// Everything that does not scale with the grid.
struct NamoFixedState {
  WorldObject objects[limits::kMaxObjects];
  Vec2 offset[limits::kMaxObjects];
  AvoidList avoid[limits::kMaxPlanDepth + 1];
  HeuristicResult heuristic[limits::kMaxPlanDepth + 1];  // P's answer per level
  // Objects the heuristic path crosses together with O_i (MANIP-SEARCH's
  // alsoIgnore), rebuilt for each try.
  common::FixedVector<std::int32_t, limits::kMaxObjects> crossedWith;
  ManipWorkspace manip;
};

class NamoWorkspaceBase {
 public:
  NamoWorkspaceBase(const NamoWorkspaceBase&) = delete;
  NamoWorkspaceBase& operator=(const NamoWorkspaceBase&) = delete;

  [[nodiscard]] std::size_t cellCapacity() const { return m_buffers.cells; }
  search::OccupancyGridBase& grid() { return m_grid; }
  CellBuffers& buffers() { return m_buffers; }
  NamoFixedState& fixed() { return m_fixed; }

 protected:
  NamoWorkspaceBase(search::OccupancyGridBase& grid, const CellBuffers& buffers)
      : m_grid(grid), m_buffers(buffers) {}
  ~NamoWorkspaceBase() = default;

 private:
  search::OccupancyGridBase& m_grid;
  CellBuffers m_buffers;
  NamoFixedState m_fixed;
};

// kCells grid cells; per cell 4 B of grid, 2 B each of component label and
// first obstacle, 4 B of goal distance, 1 B of crossings, and two search
// states of 4 B (plus a 2 B stamp each when kStamps: searches then never
// clear their states, which the host's large grids need; small grids clear
// instead and save 4 B a cell): 21 B a cell, 25 with stamps. kHeapEntries
// open-list entries of 12 B (their storage also holds the last grid path,
// 4 B a cell of it). Results do not depend on kStamps, nor on kHeapEntries
// while it suffices (kCapacityExceeded otherwise).
template <std::size_t kCells, std::size_t kHeapEntries = kCells, bool kStamps = true>
class NamoWorkspace : public NamoWorkspaceBase {
  static_assert(kCells > 0 && kCells <= 0x3FFFFFFF, "cells are 31-bit state ids / 2");
  static_assert(kHeapEntries > 0, "an open list needs room");

 public:
  static constexpr std::size_t kCellCapacity = kCells;
  static constexpr std::size_t kHeapCapacity = kHeapEntries;
  NamoWorkspace() : NamoWorkspaceBase(m_grid, makeBuffers()) {}

 private:
  CellBuffers makeBuffers() {
    CellBuffers b;
    b.labels = m_labels;
    b.firstObject = m_first;
    b.goalDistance = m_goalDistance;
    b.crossings = m_crossings;
    b.cells = kCells;
    b.memory.words = m_words;
    b.memory.stamps = kStamps ? m_stamps : nullptr;
    b.memory.stateCapacity = 2 * kCells;
    b.memory.heap = m_heap;
    b.memory.heapCapacity = kHeapEntries;
    return b;
  }
  search::OccupancyGrid<kCells> m_grid;
  std::uint16_t m_labels[kCells] = {};
  std::uint16_t m_first[kCells] = {};
  std::int32_t m_goalDistance[kCells] = {};
  std::uint8_t m_crossings[kCells] = {};
  std::uint32_t m_words[2 * kCells] = {};
  std::uint16_t m_stamps[kStamps ? 2 * kCells : 1] = {};
  std::int32_t m_heap[3 * kHeapEntries] = {};
};

// 25 m^2, 100 m^2 and 400 m^2 at 5 cm (limits::kGridCells25, 100, 400).
using NamoWorkspace25 = NamoWorkspace<limits::kGridCells25>;
using NamoWorkspace100 = NamoWorkspace<limits::kGridCells100>;
using NamoWorkspace400 = NamoWorkspace<limits::kGridCells400>;

// Sets up the planner's world for scene in workspace (hulls, grid, free
// components) without planning: what planNamo does first, exposed for the
// tests and tools that exercise P or MANIP-SEARCH on their own. ctx points
// into workspace and scene, which must outlive it. goalDistance and
// crossings are left unset (planNamo computes them for its goal cell).
[[nodiscard]] common::Status prepareWorld(const Scene& scene, const NamoSettings& settings,
                                          NamoWorkspaceBase& workspace, PlannerContext* ctx);

// The smallest resolution [m], from `resolution` up in 5 mm steps (at most
// 1 m), whose grid over bounds fits `cells`: how hosts plan scenes larger
// than their workspace preset instead of refusing them.
[[nodiscard]] double resolutionToFit(const geometry::Box2& bounds, double resolution, std::size_t cells);

// Plans for scene into plan (cleared first): kOk with the plan's steps,
// kNoSolution when the search finished without a plan (no steps), or the
// error (kBudgetExhausted, kCapacityExceeded, kInvalidArgument, kDegenerate;
// no steps). A start closer than radius - pathSlack to a footprint or the
// bounds is first moved out along the clearance gradient (the plan's first
// navigate goes from the start to that point: at most 2 kClearanceSlack_m,
// clear by the checker's rule 2); kCollision when it cannot be (wedged). plan.stats.expansions is filled either way;
// plan.stats.planTimeUs is left to the caller, who owns the clock.
[[nodiscard]] common::Status planNamo(const Scene& scene, const NamoSettings& settings,
                                      NamoWorkspaceBase& workspace, Plan& plan);

}  // namespace namo::planner
