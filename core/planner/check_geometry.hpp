// The planar geometry the scene and plan checkers need, in one place: thin
// wrappers of core/geometry (hull, distances, centroid) plus the convex
// intersection AREA (core/geometry only answers "do they intersect"; the
// spec's rule 4 tolerates touching up to 1e-6 m^2). Allocation-free, world
// frame [m].
#pragma once

#include <cstddef>

#include "core/common/fixed_vector.hpp"
#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::planner::detail {

using PointsBase = common::VectorBase<geometry::Vec2>;

// geometry::convexHull: CCW, no collinear points. kDegenerate without area,
// kCapacityExceeded when `hull` is too small, kInvalidArgument on NaN.
[[nodiscard]] common::Status convexHull(const geometry::Vec2* points, std::size_t count,
                                        PointsBase& hull);

// Signed area [m^2] (> 0 counter-clockwise) and area centroid [m].
[[nodiscard]] double signedArea(const PointsBase& polygon);
[[nodiscard]] geometry::Vec2 centroid(const PointsBase& polygon);

// True when p is inside or on the boundary of the ccw convex polygon.
[[nodiscard]] bool containsPoint(const PointsBase& convexCcw, geometry::Vec2 p);

// Distance [m] from p to the outline of a ccw convex polygon (inside too).
[[nodiscard]] double distanceToOutline(const PointsBase& convexCcw, geometry::Vec2 p);

// Distance [m] from p to the convex polygon as a region: 0 inside.
[[nodiscard]] double distanceToConvex(const PointsBase& convexCcw, geometry::Vec2 p);

// Distance [m] from p to the segment ab.
[[nodiscard]] double distanceToSegment(geometry::Vec2 a, geometry::Vec2 b, geometry::Vec2 p);

// Area [m^2] of the intersection of two ccw convex polygons (clipping
// a by each edge of b). `scratchA`, `scratchB` must hold a.size() + b.size()
// points; kCapacityExceeded otherwise.
[[nodiscard]] common::Status convexIntersectionArea(const PointsBase& a, const PointsBase& b,
                                                    PointsBase& scratchA, PointsBase& scratchB,
                                                    double* area);

}  // namespace namo::planner::detail
