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
// NamoWorkspaceBase). Result: the Plan (status solved / no_plan, or error
// with kBudgetExhausted, kCapacityExceeded, kInvalidArgument, kDegenerate).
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

template <std::size_t kCells>
class NamoWorkspace : public NamoWorkspaceBase {
 public:
  static constexpr std::size_t kCellCapacity = kCells;
  NamoWorkspace() : NamoWorkspaceBase(m_grid, makeBuffers()) {}

 private:
  CellBuffers makeBuffers() {
    CellBuffers b;
    b.labels = m_labels;
    b.queue = m_queue;
    b.path = m_path;
    b.firstObject = m_first;
    b.marks = m_marks;
    b.cells = kCells;
    b.states.g = m_g;
    b.states.f = m_f;
    b.states.parent = m_parent;
    b.states.heap = m_heap;
    b.states.pos = m_pos;
    b.states.capacity = 2 * kCells;
    return b;
  }
  search::OccupancyGrid<kCells> m_grid;
  std::uint16_t m_labels[kCells] = {};
  std::int32_t m_queue[kCells] = {};
  std::int32_t m_path[kCells] = {};
  std::uint8_t m_first[kCells] = {};
  std::uint8_t m_marks[kCells] = {};
  std::int32_t m_g[2 * kCells] = {};
  std::int32_t m_f[2 * kCells] = {};
  std::int32_t m_parent[2 * kCells] = {};
  std::int32_t m_heap[2 * kCells] = {};
  std::int32_t m_pos[2 * kCells] = {};
};

// 25 m^2 and 100 m^2 at 5 cm (limits::kGridCells25, kGridCells100).
using NamoWorkspace25 = NamoWorkspace<limits::kGridCells25>;
using NamoWorkspace100 = NamoWorkspace<limits::kGridCells100>;

// Sets up the planner's world for scene in workspace (hulls, grid, free
// components) without planning: what planNamo does first, exposed for the
// tests and tools that exercise P or MANIP-SEARCH on their own. ctx points
// into workspace and scene, which must outlive it.
[[nodiscard]] common::Status prepareWorld(const Scene& scene, const NamoSettings& settings,
                                          NamoWorkspaceBase& workspace, PlannerContext* ctx);

// The smallest resolution [m], from `resolution` up in 5 mm steps (at most
// 1 m), whose grid over bounds fits `cells`: how hosts plan scenes larger
// than their workspace preset instead of refusing them.
[[nodiscard]] double resolutionToFit(const geometry::Box2& bounds, double resolution, std::size_t cells);

// Plans for scene into plan (cleared first). The return value is kOk when
// plan holds an answer (solved or no_plan); otherwise it is the error that
// plan.error also holds (plan.status == kError). plan.stats.expansions is
// filled; plan.stats.planTimeUs is left to the caller, who owns the clock.
[[nodiscard]] common::Status planNamo(const Scene& scene, const NamoSettings& settings,
                                      NamoWorkspaceBase& workspace, Plan& plan);

}  // namespace namo::planner
