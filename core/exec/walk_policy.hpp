// How the robot walks (shared by the executive and `namo walk`): the
// obstacles of a world state, the path of a navigate step, and the straight
// constant-yaw path of a manipulate step. Pure functions over caller-owned
// memory; no heap.
//
// A navigate step's path (solveWalk):
//   1. optionally (just after a release) straight back steps of 0.1 m, up to
//      retreat_m, each only while it gains clearance and stays clear of the
//      obstacles by the escape disc (the torso stands at the grasp standoff,
//      and turning away there would let the walking sway brush the object);
//   2. the 41-action lattice from there, first with up to
//      preferredExtraClearance_m more clearance than nav.clearanceMargin
//      (limited by what the start and the goal have, so a walk never comes
//      closer to obstacles than where it starts, where the space allows;
//      with taperExtraClearance limited so only near them), then half of
//      that, then the plain margin;
//   3. if the start lies inside the margin (kCollision: an estimate after a
//      release, say), the shortest straight walk out of it (0.1 m steps at
//      the start's heading, 16 directions, at most 0.3 m, each clear by the
//      disc escapeShrink_m smaller and never nearer anything than the start)
//      and step 2 from there; where no such walk exists or the lattice then
//      finds no path, the lattice with the smaller disc from the start;
//   4. with exactTarget, a last small shuffle onto the target pose when the
//      lattice stopped within its tolerance.
// With goalRoomShift_m, a walk to a goal with little room aims at a roomier
// point a few cm away (goalRoomShift_m below).
// With straightWhenClear, a target straight ahead on a clear segment skips
// steps 2 and 3 (no back steps taken first).
#pragma once

#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"
#include "core/locomotion/clearance.hpp"
#include "core/locomotion/nav_lattice.hpp"
#include "core/planner/scene.hpp"

namespace namo::exec {

using WalkPath = common::FixedVector<geometry::Pose2, limits::kMaxNavPathPoses>;

// The convex hull of a footprint placed at T_world_object (errors as
// geometry::convexHull).
[[nodiscard]] common::Status footprintHull(const common::VectorBase<geometry::Vec2>& footprint_object,
                                           const geometry::Pose2& T_world_object, geometry::Polygon& hull_world);

// The obstacles of a world state: every scene object except `skip` (-1:
// none), movable ones moved by motion[i] (nullptr: as in the scene), and the
// bounds. Objects whose hull cannot be made are left out; the first such
// failure is returned (kOk when every object went in).
[[nodiscard]] common::Status buildNavObstacles(const planner::Scene& scene, const geometry::Pose2* motion,
                                               std::int32_t skip, locomotion::NavObstacles& out);

// Straight walking poses from `from` by `displacement` at from.yaw: steps of
// at most 0.2 m when walking forward (within 8 deg of the heading), 0.1 m
// otherwise, at least one. kCapacityExceeded when out cannot hold them,
// kInvalidArgument for non-finite input.
[[nodiscard]] common::Status straightWalk(const geometry::Pose2& from, const geometry::Vec2& displacement,
                                          common::VectorBase<geometry::Pose2>& out);

struct WalkSettings {
  locomotion::NavSettings nav;              // the lattice (clearanceMargin: the plain margin)
  double retreat_m = 0.2;                   // back steps after a release, [0, 1]
  double preferredExtraClearance_m = 0.05;  // [0, 0.5]; 0 plans with the plain margin only
  double escapeShrink_m = 0.03;             // [0, radius); 0: no escape query
  // A walk whose target lies ahead along the start heading (within 8 deg),
  // at the start's yaw (within the yaw tolerance), on a segment clear of the
  // plain disc, is walked straight (straightWalk) instead of by the lattice,
  // whose 0.2 m steps reach such a target only by zigzags and turns.
  bool straightWhenClear = false;
  // [m] 0: off. An exactTarget walk (to a grasp) has no room at its target
  // for the preferred extra clearance (the object is 0.3 m ahead), so the
  // whole walk would hug every obstacle at the plain margin. > 0: the
  // lattice first walks with the extra to the roomiest point this far or
  // twice as far from the target (8 directions), then with the plain margin
  // onto the target; without a path that way, the walk as without it.
  double approachBackoff_m = 0.0;
  // Opt-in: the extra clearance is not cut to the start's and the goal's
  // room for the whole walk but tapers to it near them only
  // (NavQuery::taperedExtra_m): a goal beside an object no longer brings a
  // walk along a wall to the plain margin (physics: a shoulder touched it).
  bool taperExtraClearance = false;
  // Opt-in, with taperExtraClearance: walks turn in place only where the
  // extra fits, or at their start (NavQuery::rotateExtra_m): turning beside
  // the next object to grasp, the swaying hips touched it (physics).
  bool turnWhereExtraFits = false;
  // [m] [0, 0.1], 0: off. A walk that may end anywhere within its tolerance
  // (not exactTarget: the goal) whose target has less room than the
  // preferred extra clearance aims at the roomiest point this far or half as
  // far from it (8 directions) instead, within the same tolerance (no
  // shuffle onto it: a side step towards the object swayed the torso 6 cm
  // past it). Physics: JVRC-1's free hand hangs 0.22-0.24 m beside the
  // torso, and a goal 0.32 m from a placed chair let it brush the chair on
  // the final steps.
  double goalRoomShift_m = 0.0;
};

struct WalkInput {
  const locomotion::NavObstacles* obstacles = nullptr;
  geometry::Pose2 start_world;
  geometry::Pose2 target_world;
  double robotRadius_m = 0.3;
  double goalTolerance_m = 0.05;
  bool goalHasYaw = true;
  double yawTolerance_rad = 0.05;
  bool retreatFirst = false;   // just released: back steps first
  bool exactTarget = true;     // end exactly on target_world (shuffle)
};

// The lattice's memory and where its last query's answer goes.
struct WalkWorkspace {
  locomotion::NavWorkspaceBase& nav;
  locomotion::NavResult& navResult;
};

struct WalkResult {
  WalkPath path_world;        // start, back steps, lattice path, shuffle
  double margin_m = 0.0;      // clearance used beyond radius - slack (the last query's)
  std::int32_t queries = 0;   // lattice queries made
  std::int64_t expansions = 0;  // over all queries
};

// Step 1 alone (the start and its back steps, as retreatFirst), also from a
// start deeper inside the margin than the escape disc: then each back step
// only has to keep the clearance it gains. A carry that ended early (the
// object slipped, the grip gave way) leaves the torso inside the margin of
// the object just released, where NAMO cannot start (kWedged). kOk with a
// path of the start alone when no back step gains room; kInvalidArgument as
// solveWalk.
[[nodiscard]] common::Status retreatWalk(const WalkInput& in, const WalkSettings& settings, WalkResult& result);

// kOk with the path; else the last lattice query's status (kNoSolution,
// kBudgetExhausted, kCapacityExceeded, kCollision) or kInvalidArgument for
// bad input or settings. The last query stays in workspace.navResult.
[[nodiscard]] common::Status solveWalk(const WalkInput& input, const WalkSettings& settings,
                                       WalkWorkspace& workspace, WalkResult& result);

}  // namespace namo::exec
