// Heuristic planner P of NAMO-PLAN (Stilman et al. 2007, section 5.1): a
// grid search from the robot to the goal in which movable obstacles are
// soft: cost = path length + obstacleWeight x (movable C-space regions
// entered); static obstacles and the bounds are hard. From the cheapest
// path it reads the first obstacle O_i the path enters after leaving Acc(r)
// and the free component C_j it reaches just past it (or the goal, when the
// goal lies inside the obstacle region). Pairs in the AvoidList are never
// returned: the search has two layers, stage 0 (still in Acc(r) or crossing
// the first obstacle region) and stage 1 (past C_j), and a transition into a
// component C with first obstacle O is dropped when (O, C) is avoided.
// Stage-0 obstacle cells carry the first obstacle of their best path, so a
// cell reached more cheaply through another first obstacle hides that one
// (a documented approximation of the exact pair-constrained search).
//
// Regions entered: a step into a cell covered by k movable regions from a
// cell covered by j counts max(k - j, 0), or 1 when k == j and the covering
// sets differ (the grid keeps counts and an XOR of indices, not the sets):
// exact whenever one set contains the other or at most one region covers
// each cell, a lower bound otherwise. The estimate is the static distance
// field to the goal (CellBuffers::goalDistance: every path costs at least
// its length, and static cells are never entered), computed once per plan,
// plus obstacleWeight times the fewest regions a path from the cell must
// still enter (CellBuffers::crossings, recomputed when the world changed):
// in a building the octile distance ignores the walls, and the length alone
// leaves every blocked doorway ahead as slack in which the search floods the
// floor; with both the search follows the cheapest path closely. Both parts
// are consistent, so is their sum.
#pragma once

#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/planner/namo_settings.hpp"
#include "core/planner/planner_context.hpp"

namespace namo::planner {

inline constexpr std::int32_t kGoalComponent = -1;

// An avoided pair (O, C). C is named by one of its cells, not its label:
// labels are renumbered as objects move, cells stay put.
struct AvoidEntry {
  std::int32_t object = -1;
  std::int32_t cell = -1;  // a cell of C, or -1 for kGoalComponent
};
using AvoidList = common::FixedVector<AvoidEntry, limits::kMaxAvoidEntries>;

struct HeuristicQuery {
  std::int32_t startCell = -1;    // the robot's free cell
  std::int32_t goalCell = -1;     // the cell goalDistance was computed for
  std::uint16_t accLabel = 0;     // label of startCell
  const AvoidList* avoid = nullptr;
};

struct HeuristicResult {
  bool direct = false;       // the path crosses no obstacle (goal in Acc(r))
  std::int32_t object = -1;  // O_i
  std::int32_t component = kGoalComponent;  // C_j's label, or kGoalComponent
  std::int32_t entryCell = -1;  // first cell of C_j (the goal cell for kGoalComponent)
  std::int32_t exitCell = -1;   // last Acc(r) cell before O_i
  std::int32_t cost = 0;        // cost units (search::kStraightCost per cell)
  // Obstacle cells of the path between exitCell and entryCell (truncated).
  common::FixedVector<std::int32_t, limits::kMaxCrossingCells> crossing;
};

// kOk with result filled; kNoSolution when no path outside the AvoidList
// reaches the goal; kBudgetExhausted / kCapacityExceeded as the grid
// searches; kInvalidArgument for cells outside the grid. The context's
// labels must be current.
[[nodiscard]] common::Status findFirstObstacle(const HeuristicQuery& query, const NamoSettings& settings,
                                               PlannerContext& context, HeuristicResult& result);

}  // namespace namo::planner
