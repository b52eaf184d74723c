// Small exact planar operations on convex CCW polygons that the grid and the
// planner need (distances, separating-axis gap, hull of a translated copy).
// Private to core/search and core/planner until core/geometry offers the
// same (its hull and SAT test exist; distances did not when this was
// written). Polygons are given as (vertices, count) plus a translation
// offset [m], so moved objects need no copy. World frame [m].
#pragma once

#include <cstddef>

#include "core/common/fixed_vector.hpp"
#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::search {

using geometry::Vec2;

// A convex CCW polygon translated by offset: vertex i is v[i] + offset.
struct ConvexRef {
  const Vec2* v = nullptr;
  std::size_t n = 0;
  Vec2 offset;
};

struct Aabb {
  Vec2 min;
  Vec2 max;
};

[[nodiscard]] Aabb aabbOf(const ConvexRef& poly);
[[nodiscard]] inline bool aabbOverlap(const Aabb& a, const Aabb& b, double margin) {
  return a.min.x - margin <= b.max.x && b.min.x - margin <= a.max.x &&
         a.min.y - margin <= b.max.y && b.min.y - margin <= a.max.y;
}

// Distance [m] from p to segment ab.
[[nodiscard]] double distanceToSegment(Vec2 a, Vec2 b, Vec2 p);
// True when p is inside or on the polygon.
[[nodiscard]] bool containsPoint(const ConvexRef& poly, Vec2 p);
// Distance [m] from p to the polygon as a region (0 inside).
[[nodiscard]] double distanceToConvex(const ConvexRef& poly, Vec2 p);
// Distance [m] from segment ab to the polygon as a region (0 when they meet).
[[nodiscard]] double segmentDistanceToConvex(const ConvexRef& poly, Vec2 a, Vec2 b);
// Separating-axis gap [m]: the largest separation of the two polygons'
// projections over both polygons' edge normals. > 0: disjoint, and the true
// distance is at least the gap; <= 0: they touch or overlap.
[[nodiscard]] double convexGap(const ConvexRef& a, const ConvexRef& b);

// Convex hull (Andrew's monotone chain, CCW, collinear points dropped) of
// count points, at most 2 * 64. kDegenerate when it has no area,
// kCapacityExceeded when count or the hull does not fit, kInvalidArgument on
// NaN or infinity.
inline constexpr std::size_t kMaxHullPoints = 256;
[[nodiscard]] common::Status convexHull(const Vec2* points, std::size_t count,
                                        common::VectorBase<Vec2>& hull);

// Hull of poly at offset a and at offset b: the region a translating
// polygon sweeps between the two offsets.
[[nodiscard]] common::Status sweptHull(const ConvexRef& poly, Vec2 deltaA, Vec2 deltaB,
                                       common::VectorBase<Vec2>& hull);

// Signed area [m^2] and area centroid [m] of a simple polygon.
[[nodiscard]] double polygonArea(const Vec2* v, std::size_t n);
[[nodiscard]] Vec2 polygonCentroid(const Vec2* v, std::size_t n);

}  // namespace namo::search
