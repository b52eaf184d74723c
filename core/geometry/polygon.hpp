// Fixed-capacity planar polygons. Convex polygons are stored counter-clockwise
// without repeating the first vertex, in the world frame [m] unless a name
// says otherwise. The utilities below allocate nothing and take the
// capacity-free PolygonBase, so any FixedVector<Vec2, N> works.
#pragma once

#include <cstddef>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::geometry {

using PolygonBase = common::VectorBase<Vec2>;  // capacity-free, for algorithms
using Polygon = common::FixedVector<Vec2, limits::kMaxHullVertices>;
// C-space obstacle: a hull grown by the robot disc (minkowski.hpp).
using CSpacePolygon = common::FixedVector<Vec2, limits::kMaxCSpaceVertices>;

// Axis-aligned box [m].
struct Box2 {
  Vec2 min;
  Vec2 max;
};

// --- boxes -----------------------------------------------------------------
// Bounding box of count points. kInvalidArgument when count is 0 or a
// coordinate is not finite (box left as {}).
[[nodiscard]] common::Status boundingBox(const Vec2* points, std::size_t count, Box2& box);
[[nodiscard]] inline common::Status boundingBox(const PolygonBase& polygon, Box2& box) {
  return boundingBox(polygon.data(), polygon.size(), box);
}
// True when the closed boxes share a point.
[[nodiscard]] constexpr bool overlaps(const Box2& a, const Box2& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}

// --- measures --------------------------------------------------------------
// Shoelace area [m^2], > 0 for counter-clockwise vertex order. 0 for fewer
// than 3 vertices. Any simple polygon.
[[nodiscard]] double signedArea(const PolygonBase& polygon);
// Area centroid [m] of a simple polygon. For zero area (segments, points) it
// falls back to the mean of the vertices; {} for an empty polygon.
[[nodiscard]] Vec2 centroid(const PolygonBase& polygon);

// --- validity --------------------------------------------------------------
// True when the polygon has at least 3 finite vertices, is strictly convex
// and counter-clockwise (every consecutive triple turns left, exactly) and
// winds once. The form every other convex routine here expects.
[[nodiscard]] bool isConvexCcw(const PolygonBase& polygon);

// --- transforms ------------------------------------------------------------
// out[i] = T_A_B.apply(in_B[i]): rigid motion keeps convexity and CCW order.
// kCapacityExceeded when out is too small (out unchanged). in and out may be
// the same vector.
[[nodiscard]] common::Status transformPolygon(const Pose2& T_A_B, const PolygonBase& in_B,
                                              PolygonBase& out_A);

// --- distances and containment ---------------------------------------------
// Distance [m] from p to the closed segment ab (a == b allowed).
[[nodiscard]] double distancePointSegment(const Vec2& p, const Vec2& a, const Vec2& b);

// True when p lies inside or on the boundary of a convex CCW polygon
// (isConvexCcw). Exact (orient2d), O(log n). False for fewer than 3 vertices.
[[nodiscard]] bool containsPoint(const PolygonBase& convexCcw, const Vec2& p);

// Signed distance [m] from p to the boundary of a convex CCW polygon:
// negative inside, 0 on the boundary, positive outside. O(n). For fewer than
// 3 vertices: distance to the point/segment (never negative); +inf if empty.
[[nodiscard]] double signedDistance(const PolygonBase& convexCcw, const Vec2& p);

// Euclidean distance [m] between two convex CCW polygons as regions: 0 when
// they intersect or touch, else the minimum vertex-to-edge distance.
// O(n m), exact decision of "intersecting" (separating axes, intersect.hpp).
[[nodiscard]] double convexDistance(const PolygonBase& a, const PolygonBase& b);

}  // namespace namo::geometry
