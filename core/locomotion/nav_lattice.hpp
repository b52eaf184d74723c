// Lattice navigation planner over torso poses T_world_torso = (x, y, yaw),
// paper section 6.1: best-first search with 41 actions.
//
// Discretisation. Yaw lives on a lattice of 1.5 deg bins (240 per turn)
// anchored at the start yaw: every yaw the search reaches is
// start.yaw + k * 1.5 deg exactly, so every action lands on a lattice state.
// Positions are continuous (each action moves the centre by an exact step);
// two states are the same search node when they share a yaw bin and a
// `cellSize` square (5 cm default) measured from the start position.
//
// The 41 actions (turn k in units of 1.5 deg, + is counter-clockwise):
//   index 0       backward 0.1 m along -heading, no turn;
//   index 1..20   rotate in place by k in {-10..-1, 1..10} (-15..+15 deg,
//                 a 30 deg range; k = 0 would be no motion);
//   index 21..40  forward 0.2 m along the heading, then turn by k in
//                 {-10..9} (-15..+13.5 deg: twenty 1.5 deg bins that include
//                 walking straight; 20 symmetric values cannot include 0).
// A translation moves the torso centre along the straight segment between
// the two states, which is how the plan's polyline is walked and checked.
//
// Collision: every translated segment keeps at least
// robotRadius - 0.01 m + clearanceMargin from every obstacle and from the
// bounds (exactly, not at samples). Rotations in place do not move the
// centre. Costs are integers (1 unit = 1 mm of forward walking):
//   forward 200 + turnCost*|k|, rotate rotateCost + turnCost*|k|, backward 300.
// Heuristic (admissible, then multiplied by heuristicWeight >= 1: weighted
// A*). It is the larger of two lower bounds on the cost still to pay, both
// costed in actions rather than metres:
//  - free space (navFreeSpaceBound, nav_lattice.cpp): with D = |goal - p| -
//    tolerance, at least ceil(D / 0.2) forward steps, one of them taken
//    within acos(D / 0.2 n) of the bearing to the goal, so the heading must
//    turn to that arc first and on to the goal yaw after (turnCost a bin,
//    and a rotation in place for every 10 bins the steps cannot carry); back
//    steps are enumerated against it.
//  - the grid: hGrid (below) walked in steps with the turn to the goal yaw,
//    without aim, since the path it measures bends.
// The steps are costed between their whole cost and the length's share of
// it, so the bound still falls inside a step. Both are admissible
// (tests/locomotion: random action sequences never cost less than the bound
// from any of their poses); the heuristic is not consistent, and closed
// states are not reopened, so with weight 1 the cost is near the lattice
// optimum rather than proven equal to it (the cell merging already makes
// it so). hGrid comes from a free-space grid over the bounds (cells of gridCellSize h, marked free when their
// centre has clearance - h/sqrt(2), i.e. whenever any point in them could be
// clear) by breadth-first search from the goal cells with king moves:
// a path of length L visits cells at most ceil(L / h) king moves apart, so
// L >= (kingDistance - 1) * h = hGrid. A state whose cell has no king path
// to the goal cannot reach it and is not generated; a start without one
// ends at once with kNoSolution. The grid is what makes detours around walls
// cheap to find (the Euclidean term alone floods the space behind a wall).
// Ties: lower f, then higher g (deeper), then insertion order.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/binary_heap.hpp"
#include "core/common/dmath.hpp"
#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"
#include "core/locomotion/clearance.hpp"

namespace namo::locomotion {

inline constexpr int kYawBins = 240;                          // per full turn
inline constexpr double kYawBinRad = 1.5 * common::kPi / 180.0;  // [rad]
inline constexpr std::size_t kNavActionCount = 41;
inline constexpr double kForwardStep = 0.2;   // [m]
inline constexpr double kBackwardStep = 0.1;  // [m]

enum class NavActionKind : std::uint8_t { kBackward = 0, kRotate = 1, kForward = 2 };

struct NavAction {
  NavActionKind kind = NavActionKind::kBackward;
  int turnBins = 0;  // yaw change in 1.5 deg bins
};

// The action with index 0..40 (see above).
[[nodiscard]] NavAction navAction(std::size_t index);

// The pose reached from `from` by `action` (yaw wrapped to [-pi, pi)).
[[nodiscard]] geometry::Pose2 applyNavAction(const geometry::Pose2& from, const NavAction& action);

struct NavSettings {
  double cellSize = 0.05;           // [m] duplicate-detection square
  double clearanceMargin = 0.002;   // [m] kept beyond rule 2's radius - 1 cm
  double heuristicWeight = 1.5;     // >= 1; 1 is plain A* (optimal)
  std::size_t expansionBudget = 20000;  // expansions before kBudgetExhausted
  std::int32_t turnCost = 4;        // per 1.5 deg bin
  std::int32_t rotateCost = 60;     // fixed part of a rotation in place
  std::int32_t forwardCost = 200;   // 0.2 m forward
  std::int32_t backwardCost = 300;  // 0.1 m backward
  bool gridHeuristic = true;        // needs bounds; false: Euclidean only
  double gridCellSize = 0.05;       // [m]; grown when the bounds need more than kNavHeuristicCells
};

// One query, world frame.
struct NavQuery {
  geometry::Pose2 start_world;   // T_world_torso at the start
  geometry::Vec2 goal_world;     // torso centre target [m]
  double goalTolerance = 0.1;    // [m]
  bool goalHasYaw = false;
  double goalYaw = 0.0;          // [rad]
  double yawTolerance = 0.035;   // [rad]; must exceed half a bin (0.013) to be reachable
  double robotRadius = 0.3;      // [m]
  // Opt-in (0: off): every segment keeps up to this much more clearance [m],
  // tapering to the room the start and the goal have beyond the disc:
  // required extra = min(taperedExtra_m, startRoom + taperSlope * (distance
  // from the start), goalRoom + taperSlope * (distance from the goal)), the
  // distances to the segment's nearest point. A walk can then begin and end
  // beside an object yet pass walls with room for the sway in between
  // (clearance is 1-Lipschitz, so a slope up to 1 never walls in a start).
  double taperedExtra_m = 0.0;
  double taperSlope = 0.5;       // [m per m], (0, 1]
  // Opt-in (0: off): a rotation in place anywhere but at the start needs
  // this much more clearance [m] than the disc: a humanoid turns by stepping
  // around, and its COM sways some 5 cm while it does (physics).
  double rotateExtra_m = 0.0;
};

// What planNavigation plans around and for: the obstacles (caller-owned,
// 2.1 MiB on the host: never copied) and the query.
struct NavInput {
  const NavObstacles& obstacles;
  NavQuery query;
};

struct NavPath {
  common::FixedVector<geometry::Pose2, limits::kMaxNavPathPoses> poses_world;  // T_world_torso
  // actions[i] is the index (0..40) that leads from poses[i] to poses[i+1].
  common::FixedVector<std::uint8_t, limits::kMaxNavPathPoses> actions;
};

struct NavResult {
  std::size_t expansions = 0;
  std::size_t nodes = 0;    // search nodes created
  std::size_t openPeak = 0; // most open-list entries at once (sizes kOpen)
  std::int64_t cost = 0;    // path cost [units above]
  NavPath path;
};

// Caller-owned search memory, static on firmware. Like VectorBase /
// FixedVector: planNavigation takes the capacity-free NavWorkspaceBase, and
// NavWorkspaceN<Nodes, Slots, Open, Cells> owns the arrays. NavWorkspace is
// the host's default (about 5 MiB); images with less RAM pick their own
// capacities. Results do not depend on the capacities as long as they
// suffice (nodes, slots and open entries overflow as kCapacityExceeded),
// except the heuristic grid: bounds needing more than gridCapacity() cells
// at gridCellSize are planned on a coarser grid (admissible either way).
class NavWorkspaceBase {
 public:
  // 24 bytes. The node's position is in positions() when the workspace
  // keeps them, else replayed from the start along the parent chain (a
  // parent is closed before its children are made, so chains never change).
  struct Node {
    std::uint64_t key = 0;    // cell and yaw bin
    std::int32_t g = 0;
    std::int32_t parent = -1;
    std::int16_t yawBin = 0;  // relative to the start yaw, 0..239
    std::uint16_t depth = 0;  // actions from the start, < kMaxNavPathPoses
    std::uint8_t action = 0;
    std::uint8_t closed = 0;
  };
  static_assert(limits::kMaxNavPathPoses <= 0xFFFF, "Node::depth is 16-bit");
  struct OpenEntry {
    std::int32_t f = 0;
    std::int32_t g = 0;
    std::int32_t node = 0;
  };
  struct OpenLess {
    bool operator()(const OpenEntry& a, const OpenEntry& b) const {
      if (a.f != b.f) return a.f < b.f;
      return a.g > b.g;
    }
  };
  using OpenList = common::BinaryHeapBase<OpenEntry, OpenLess>;

  NavWorkspaceBase(const NavWorkspaceBase&) = delete;
  NavWorkspaceBase& operator=(const NavWorkspaceBase&) = delete;

  [[nodiscard]] std::size_t nodeCapacity() const { return m_nodeCapacity; }
  [[nodiscard]] std::size_t slotCapacity() const { return m_slotCapacity; }  // a power of two
  [[nodiscard]] std::size_t openCapacity() const { return m_open.capacity(); }
  [[nodiscard]] std::size_t gridCapacity() const { return m_gridCapacity; }

  [[nodiscard]] Node* nodes() { return m_nodes; }
  // Node positions [m] (world), or nullptr: positions are replayed, which
  // saves 16 B a node and costs a walk up the chain per expansion.
  [[nodiscard]] geometry::Vec2* positions() { return m_positions; }
  [[nodiscard]] std::int32_t* slots() { return m_slots; }
  [[nodiscard]] OpenList& open() { return m_open; }
  [[nodiscard]] double* sinTable() { return m_sinTable; }
  [[nodiscard]] double* cosTable() { return m_cosTable; }
  // Free-space king-move distance to the goal cells (-1: blocked or cut off).
  [[nodiscard]] std::int32_t* gridDistance() { return m_gridDistance; }
  [[nodiscard]] std::int32_t* gridQueue() { return m_gridQueue; }

 protected:
  NavWorkspaceBase(Node* nodes, geometry::Vec2* positions, std::size_t nodeCapacity, std::int32_t* slots,
                   std::size_t slotCapacity, OpenList& open, std::int32_t* gridDistance, std::int32_t* gridQueue,
                   std::size_t gridCapacity)
      : m_nodes(nodes),
        m_positions(positions),
        m_nodeCapacity(nodeCapacity),
        m_slots(slots),
        m_slotCapacity(slotCapacity),
        m_open(open),
        m_gridDistance(gridDistance),
        m_gridQueue(gridQueue),
        m_gridCapacity(gridCapacity) {}
  ~NavWorkspaceBase() = default;

 private:
  Node* m_nodes;
  geometry::Vec2* m_positions;
  std::size_t m_nodeCapacity;
  std::int32_t* m_slots;
  std::size_t m_slotCapacity;
  OpenList& m_open;
  std::int32_t* m_gridDistance;
  std::int32_t* m_gridQueue;
  std::size_t m_gridCapacity;
  double m_sinTable[kYawBins] = {};
  double m_cosTable[kYawBins] = {};
};

// kNodes search nodes (24 B each, 40 B with kKeepPositions), kSlots hash
// slots (4 B, a power of two, about twice kNodes keeps probing short), kOpen
// open-list entries (16 B), kCells heuristic-grid cells (8 B). Results are
// the same bits with or without kKeepPositions; without, a query takes 10 to
// 60 % longer (a walk up the parent chain per expansion; locomotion_bench
// BM_NavFigure1Replayed).
template <std::size_t kNodes, std::size_t kSlots, std::size_t kOpen, std::size_t kCells, bool kKeepPositions = true>
class NavWorkspaceN : public NavWorkspaceBase {
  static_assert(kNodes > 0 && kOpen > 0 && kCells > 0, "NavWorkspaceN needs positive capacities");
  static_assert(kSlots >= 2 && (kSlots & (kSlots - 1)) == 0, "hash slots: a power of two");
  static_assert(kNodes <= 0x7FFFFFFF && kSlots <= (std::size_t{1} << 30) && kCells <= 0x7FFFFFFF,
                "node, slot and cell indices are 32-bit");

 public:
  static constexpr std::size_t kNodeCapacity = kNodes;
  static constexpr std::size_t kSlotCapacity = kSlots;
  static constexpr std::size_t kOpenCapacity = kOpen;
  static constexpr std::size_t kGridCapacity = kCells;
  NavWorkspaceN()
      : NavWorkspaceBase(m_nodeStorage, kKeepPositions ? m_positionStorage : nullptr, kNodes, m_slotStorage, kSlots,
                         m_openStorage, m_gridDistanceStorage, m_gridQueueStorage, kCells) {}

 private:
  Node m_nodeStorage[kNodes];
  geometry::Vec2 m_positionStorage[kKeepPositions ? kNodes : 1];
  std::int32_t m_slotStorage[kSlots] = {};
  common::BinaryHeap<OpenEntry, kOpen, OpenLess> m_openStorage;
  std::int32_t m_gridDistanceStorage[kCells] = {};
  std::int32_t m_gridQueueStorage[kCells] = {};
};

// The host's capacities (core/common/limits.hpp, section locomotion).
using NavWorkspace = NavWorkspaceN<limits::kMaxNavNodes, limits::kNavHashSlots, limits::kMaxNavOpen,
                                   limits::kNavHeuristicCells>;

// The heuristic's free-space part before weighting [cost units]: a lower
// bound on the cost of every action sequence that takes the torso from
// from_world to the query's goal (obstacles ignored; see the file comment).
[[nodiscard]] std::int32_t navFreeSpaceBound(const geometry::Pose2& from_world, const NavQuery& query,
                                             const NavSettings& settings);

// Plans from input.query.start_world to the goal region: kOk (result.path
// filled), kNoSolution (the lattice reachable within the obstacles holds no
// goal state), kBudgetExhausted, kCapacityExceeded (the workspace's nodes,
// hash slots or open list, or path poses), kCollision (start not clear),
// kInvalidArgument (non-finite input, bad settings). The counts in result
// are filled whatever the status.
[[nodiscard]] common::Status planNavigation(const NavInput& input, const NavSettings& settings,
                                            NavWorkspaceBase& workspace, NavResult& result);

}  // namespace namo::locomotion
