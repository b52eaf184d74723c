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
#pragma once

#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/planner/planner_context.hpp"

namespace namo::planner {

inline constexpr std::int32_t kGoalComponent = -1;

struct AvoidEntry {
  std::int32_t object = -1;
  std::int32_t component = kGoalComponent;  // free-space label, or kGoalComponent
};
using AvoidList = common::FixedVector<AvoidEntry, limits::kMaxAvoidEntries>;

struct HeuristicResult {
  bool found = false;        // a path to the goal exists at all
  bool direct = false;       // it crosses no obstacle (goal in Acc(r))
  std::int32_t object = -1;  // O_i
  std::int32_t component = kGoalComponent;  // C_j
  std::int32_t entryCell = -1;  // first cell of C_j (the goal cell for kGoalComponent)
  std::int32_t exitCell = -1;   // last Acc(r) cell before O_i
  std::int32_t cost = 0;        // cost units (search::kStraightCost per cell)
  // Obstacle cells of the path between exitCell and entryCell (truncated).
  common::FixedVector<std::int32_t, limits::kMaxCrossingCells> crossing;
};

// labels must be the current free-space labelling; accLabel that of the
// robot's cell. kBudgetExhausted / kCapacityExceeded as the grid searches.
[[nodiscard]] common::Status findFirstObstacle(PlannerContext& ctx, std::int32_t startCell,
                                               std::int32_t goalCell, std::uint16_t accLabel,
                                               const AvoidList& avoid, HeuristicResult* result);

}  // namespace namo::planner
