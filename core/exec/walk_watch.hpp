// Watches a walk under way for what would make finishing it unsafe (issue
// 14, faults): during a carry, the held object leaving the grasp; during any
// walk, an object whose obstacle now meets the rest of the path. The
// executive stops such a walk at its next footstep (Body::stopWalk) and
// replans. Pure checks on what the caller passes: no state, no heap.
// World frame (the executive's estimate), [m].
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/locomotion/clearance.hpp"
#include "core/locomotion/footsteps.hpp"
#include "core/geometry/polygon.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::exec {

enum class HeldVerdict : std::uint8_t {
  kHeld = 0,     // where the grasp carries it
  kSlipped = 1,  // farther than the limit: stop at the next footstep
  kInside = 2,   // slipped, and already inside the robot's margin: stop before another swing
};

struct HeldWatchInput {
  geometry::Pose2 T_world_object;   // tracked now
  // Where the grasp carries it now: its tracked pose when the carry began,
  // moved as far along the carry as the hands are.
  geometry::Pose2 T_world_carried;
  geometry::Vec2 reference_object;  // the point whose offset counts (the footprint's vertex mean)
  geometry::ConvexView hull_world;  // its footprint hull where it is tracked now
  geometry::Vec2 torso_world;       // the robot's reference point
};

struct HeldWatchSettings {
  // [m] A held object this far from where the grasp carries it has slipped.
  // Fault-free carries reach 5.0 cm (tracker lag, the hands' compliance, a
  // two-hand carry turning the object a little: trap_avoidlist seed 1, the
  // most over tools/fault_table.sh's seven scenes, seeds 1-3); 7 cm keeps
  // 2 cm above that and stays well under the 10 cm slip fault.
  double slipDistance_m = 0.07;
  double disc_m = 0.0;              // [m] the robot's margin: what the lattice keeps the torso from obstacles
};

// *slip_world: the reference point's offset from where it is carried.
[[nodiscard]] HeldVerdict checkHeld(const HeldWatchInput& in, const HeldWatchSettings& settings,
                                    geometry::Vec2* slip_world);

// True when an obstacle (an object's footprint hull where it is now) comes
// within clearance_m of the torso path still ahead: from from_world to
// path_world[first], then along the path to its end.
[[nodiscard]] bool pathBlocked(const geometry::ConvexView& hull_world, const geometry::Vec2& from_world,
                               const common::VectorBase<geometry::Pose2>& path_world, std::size_t first,
                               double clearance_m);

// The foot to swing first when a walk (a retreat) starts near obstacles: the
// one nearer to them (sole centres, [0] left), so the first single support
// shifts the COM onto the other foot, away from them; ties: the left.
[[nodiscard]] locomotion::Foot firstSwingTowards(const locomotion::NavObstacles& obstacles,
                                                 const geometry::Vec2 (&sole_world)[2]);

}  // namespace namo::exec
