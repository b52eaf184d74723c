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

// A convex CCW polygon seen translated by `offset` [m]: vertex i is
// vertices[i] + offset. Moved objects (the planner translates hulls) need
// no copy; a PolygonBase converts to a view with no offset. The distance
// and containment routines below take views.
struct ConvexView {
  const Vec2* vertices = nullptr;
  std::size_t count = 0;
  Vec2 offset;

  constexpr ConvexView() = default;
  constexpr ConvexView(const Vec2* v, std::size_t n, Vec2 off = {}) : vertices(v), count(n), offset(off) {}
  ConvexView(const PolygonBase& p, Vec2 off = {})  // NOLINT(google-explicit-constructor): a view of it
      : vertices(p.data()), count(p.size()), offset(off) {}
  [[nodiscard]] Vec2 operator[](std::size_t i) const { return vertices[i] + offset; }
  [[nodiscard]] std::size_t size() const { return count; }
};

// --- boxes -----------------------------------------------------------------
// Bounding box of count points. kInvalidArgument when count is 0 or a
// coordinate is not finite (box left as {}).
[[nodiscard]] common::Status boundingBox(const Vec2* points, std::size_t count, Box2& box);
[[nodiscard]] inline common::Status boundingBox(const PolygonBase& polygon, Box2& box) {
  return boundingBox(polygon.data(), polygon.size(), box);
}
// Bounding box of a view; {+1e300, -1e300} (overlapping nothing) when empty.
[[nodiscard]] Box2 boundingBox(const ConvexView& polygon);
// True when the closed boxes share a point.
[[nodiscard]] constexpr bool overlaps(const Box2& a, const Box2& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}
// True when the boxes come within margin [m] of each other (per axis).
[[nodiscard]] constexpr bool overlaps(const Box2& a, const Box2& b, double margin) {
  return a.min.x - margin <= b.max.x && b.min.x - margin <= a.max.x && a.min.y - margin <= b.max.y &&
         b.min.y - margin <= a.max.y;
}

// Distance [m] from p to the nearest side of the box: > 0 inside, 0 on a
// side, < 0 outside (NaN for a NaN point). The bounds clearance of rule 2.
[[nodiscard]] constexpr double insideDistance(const Box2& b, const Vec2& p) {
  double d = p.x - b.min.x;
  if (b.max.x - p.x < d) d = b.max.x - p.x;
  if (p.y - b.min.y < d) d = p.y - b.min.y;
  if (b.max.y - p.y < d) d = b.max.y - p.y;
  return d;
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
[[nodiscard]] bool containsPoint(const ConvexView& convexCcw, const Vec2& p);

// Signed distance [m] from p to the boundary of a convex CCW polygon:
// negative inside, 0 on the boundary, positive outside. O(n). For fewer than
// 3 vertices: distance to the point/segment (never negative); +inf if empty.
[[nodiscard]] double signedDistance(const ConvexView& convexCcw, const Vec2& p);

// Distance [m] from p to the polygon as a region: 0 inside or on it, else
// the distance to its boundary. O(n); +inf if empty.
[[nodiscard]] double regionDistance(const ConvexView& convexCcw, const Vec2& p);

// Distance [m] from the closed segment ab to the polygon as a region: 0 when
// they share a point (an endpoint inside, or crossing edges, decided
// exactly), else the least endpoint-to-edge or vertex-to-segment distance.
// O(n); +inf if empty.
[[nodiscard]] double segmentRegionDistance(const ConvexView& convexCcw, const Vec2& a, const Vec2& b);

// True when the closed segments ab and cd share a point (exact orient2d).
[[nodiscard]] bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// Euclidean distance [m] between two convex CCW polygons as regions: 0 when
// they intersect or touch, else the minimum vertex-to-edge distance.
// O(n m), exact decision of "intersecting" (separating axes, intersect.hpp).
[[nodiscard]] double convexDistance(const PolygonBase& a, const PolygonBase& b);

}  // namespace namo::geometry
