// MANIP-SEARCH (Stilman et al. 2007, section 5.2): move one object so that
// the free component C_j (or the goal) becomes reachable from the robot.
//
// Grasps. Small objects: contacts every contactSpacing along the hull
// outline; for each, every heading that is a multiple of 45 degrees and
// faces the object (within 60 degrees of the inward edge normal); the torso
// stands behind the contact along the heading, moved back until it keeps
// radius + cellMargin from the object, at most reach from the contact.
// Large objects: for each hull edge that the centroid projects onto with
// room for both hands, two contacts handSeparation apart centred on the
// centroid's projection; the torso faces the edge on the line through the
// centroid along the inward normal (so the centroid is on the line of
// action), moved back until clear. On an object with a mesh (Scene::meshes)
// each contact is the mesh vertex 0.5 to 1.0 m high nearest its outline
// point, the torso standing back from it (paper 4.4): an object with no such
// vertex has no grasp. A grasp is kept when the torso pose is
// exactly clear of every other footprint and the bounds and joins a free
// cell of Acc(r).
//
// Actions. The torso walks forward (push) or backward (pull) along its
// heading (small) or the edge normal (large) with the object at a fixed
// offset, by k * manipStep up to maxManipDistance. Every increment is checked
// exactly: the object's swept hull keeps objectClearance from every other
// footprint and stays inside the bounds; the torso's segment keeps radius -
// pathSlack from every other footprint and the bounds.
//
// Order and goal test. Placements are taken from one priority queue in
// order of work [J] = walkWorkPerMetre x the walk to the grasp (the grid's
// shortest path through Acc(r) from the robot's cell to the grasp's attach
// cell, then the straight segment to the torso pose) + mu m g x the
// object's displacement (friction and mass from the scene, defaultMass when
// it gives none); ties by the displacement, then grasp index, then push
// before pull: a total order. A pair's placement k is queued once its step
// k - 1 is clear, so each increment is checked exactly before the next. A
// placement succeeds when, in the grid with the object at its new place and
// its C-space region grown by walkMargin more, the torso's end pose joins a
// free cell connected to a cell of C_j that stays free (or to the goal
// cell): the first such one is the least-work placement that opens the way
// with a corridor walkMargin wider than the robot. When none does (a tight
// scene), the queue runs again with no margin: the least work that opens
// the way at all. A walk is computed (A*) when its pair first reaches the
// queue's top, keyed until then by its octile lower bound, which keeps the
// order exact. Before each connectivity flood, an exact necessary test: a
// path between two components of the world before the move crosses a cell
// the move freed. Before any of that, the target must be reachable with the
// object removed altogether, or no placement can work.
#pragma once

#include <cstdint>

#include "core/common/status.hpp"
#include "core/planner/plan.hpp"
#include "core/planner/planner_context.hpp"

namespace namo::planner {

struct Grasp {
  Vec2 torso;           // T_world_torso position at grasping [m]
  double yaw = 0.0;     // torso heading [rad]
  Vec2 heading;         // unit vector of yaw (exact for the 8 directions)
  Contact contacts[2];  // world frame at grasping
  std::uint8_t contactCount = 0;
  std::int32_t attachCell = -1;  // free cell of Acc(r) the torso pose joins
};

struct ManipTarget {
  std::int32_t robotCell = -1;        // the robot's free cell (in Acc(r))
  std::int32_t object = -1;
  std::int32_t targetCell = -1;       // a cell of C_j, or the goal cell
  std::uint16_t targetLabel = 0;      // C_j's label (0 when the target is the goal)
  const std::int32_t* crossing = nullptr;  // heuristic path cells inside the obstacle
  std::size_t crossingCount = 0;
  // Other movable objects whose regions the heuristic path crosses together
  // with O_i (no free cell between them): treated as absent in the
  // connectivity tests, so that O_i is moved out of its share of the way and
  // the next level moves them (NAMO-PLAN uses this when the strict test,
  // with none, finds nothing).
  const std::int32_t* alsoIgnore = nullptr;
  std::size_t alsoIgnoreCount = 0;
  // Motion directions (unit vectors) already tried for this pair: skipped.
  const Vec2* excludedDirections = nullptr;
  std::size_t excludedCount = 0;
};

struct Manipulation {
  std::int32_t object = -1;
  Grasp grasp;
  Vec2 delta;                 // translation of object and torso [m]
  double work = 0.0;          // [J] walkWork + moveWork, the queue's key
  double walkWork = 0.0;      // [J] walking from the robot's cell to the grasp
  double moveWork = 0.0;      // [J] mu m g x |delta|
  std::int32_t placementsTried = 0;
};

// Workspace of MANIP-SEARCH (part of the planner workspace; on the M7 it
// shares the lattice's larger storage, so the 2.9 KiB of walks and queue
// cost no RAM there: the NAMO workspace is 264,912 B, the lattice's 286,104 B).
struct ManipWorkspace {
  Grasp grasps[limits::kMaxGrasps];
  std::size_t graspCount = 0;                        // of the last call
  double walkWork[limits::kMaxGrasps];               // [J] per grasp, exact (-1 until computed)
  double walkBound[limits::kMaxGrasps];              // [J] per grasp, its lower bound (octile)
  std::uint8_t walkExact[2 * limits::kMaxGrasps];    // per pair: its key uses walkWork
  std::int16_t reachedStep[2 * limits::kMaxGrasps];  // largest clear step per (grasp, direction)
  std::uint16_t queue[2 * limits::kMaxGrasps];       // binary heap of (grasp, direction) pairs by work
};

// One placement of the last manipSearch call (its grasps and walks, still in
// context.manip): grasp `grasp`, pushed (pull false) or pulled by `steps` x
// manipStep. For tests that check the order against every other placement.
struct PlacementCheck {
  bool motionClear = false;  // every increment up to steps is clear
  bool opens = false;        // motionClear and it opens the way (the search's goal test)
  double work = 0.0;         // [J] the search's key
};
[[nodiscard]] common::Status checkPlacement(const ManipTarget& target, const NamoSettings& settings,
                                            PlannerContext& context, std::size_t grasp, bool pull,
                                            std::int32_t steps, PlacementCheck& out);

// kOk with the least-work manipulation in out; kNoSolution when no
// placement works (a normal outcome, also for a static object). Errors:
// kBudgetExhausted, kCapacityExceeded (more grasps than kMaxGrasps),
// kInvalidArgument. The grid is the same before and after the call.
[[nodiscard]] common::Status manipSearch(const ManipTarget& target, const NamoSettings& settings,
                                         PlannerContext& context, Manipulation& out);

}  // namespace namo::planner
