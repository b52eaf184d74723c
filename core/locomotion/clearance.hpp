// Clearance of the torso centre from obstacle footprints, for the lattice
// planner's collision check (scene-plan.md rule 2: the torso centre keeps at
// least radius - 1 cm from every footprint and from the bounds). Distances
// are exact for straight segments, so a segment that passes is clear at
// every point, not only at 1 cm samples. World frame, [m].
#pragma once

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/clearance.hpp"
#include "core/geometry/polygon.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::locomotion {

// Rule 2's slack (core/geometry/clearance.hpp).
using geometry::kClearanceSlack_m;

// A convex footprint (counter-clockwise, no repeated vertex) with its box.
struct ConvexObstacle {
  geometry::Polygon hull_world;
  geometry::Box2 box_world;
};

// What the torso centre must stay clear of.
struct NavObstacles {
  bool hasBounds = false;
  geometry::Box2 bounds_world;  // the centre stays inside, `clearance` from each side
  common::FixedVector<ConvexObstacle, limits::kMaxNavObstacles> obstacles;
};

// Adds a convex CCW polygon (3+ finite vertices, positive area). Collinear or
// clockwise input is refused with kDegenerate; callers pass hulls.
[[nodiscard]] common::Status addConvexObstacle(NavObstacles* set, const geometry::PolygonBase& hull_world);

// Distance [m] from p to the nearest obstacle or bounds side (1e9 when the
// set is empty and unbounded; 0 or less outside the bounds).
[[nodiscard]] double pointClearance(const NavObstacles& set, const geometry::Vec2& p);

// True when every point of segment ab is at least `clearance` [m] from every
// obstacle and inside the bounds by `clearance`.
[[nodiscard]] bool segmentClear(const NavObstacles& set, const geometry::Vec2& a,
                                const geometry::Vec2& b, double clearance);

// The same with a clearance per obstacle: clearance_m[i] [m] from
// set.obstacles[i] (set.obstacles.size() entries), boundsClearance_m inside
// the bounds.
[[nodiscard]] bool segmentClearEach(const NavObstacles& set, const geometry::Vec2& a, const geometry::Vec2& b,
                                    const double* clearance_m, double boundsClearance_m);

}  // namespace namo::locomotion
