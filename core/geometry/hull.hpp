// Planar convex hulls: exact (Andrew's monotone chain with exact orientation)
// and the Bentley-Faust-Preparata approximation in O(n + k), plus an outward
// offset that turns an approximate hull into a safe superset of the exact one.
// All outputs are CCW, without collinear or repeated vertices, frame of the
// input points [m].
#pragma once

#include <cstddef>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/polygon.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::geometry {

// Sort buffer of the exact hull (64 KiB). Caller-owned: firmware allocates it
// statically; reuse it across calls.
struct HullWorkspace {
  Vec2 points[limits::kMaxHullInputPoints];
};

// Exact convex hull of count points: every vertex is an input point, every
// input point is inside or on the hull, strictly convex, CCW, starting at the
// lowest-x (then lowest-y) point. Duplicates and collinear points are fine.
//   kInvalidArgument  a coordinate is NaN, infinite or beyond 1e100 m (or
//                     points null with count > 0)
//   kDegenerate       fewer than 3 distinct points, or all collinear (no area)
//   kCapacityExceeded count > kMaxHullInputPoints or the hull does not fit `hull`
// On failure hull is left empty. Deterministic: the output depends only on the
// set of input values (-0.0 is read as +0.0).
[[nodiscard]] common::Status convexHull(const Vec2* points, std::size_t count,
                                        HullWorkspace& workspace, PolygonBase& hull);
// Same, for small inputs (footprints, hulls of hulls): copies the points into
// a stack buffer; kCapacityExceeded when count > kMaxSmallHullInput.
[[nodiscard]] common::Status convexHull(const Vec2* points, std::size_t count, PolygonBase& hull);
// Hull of the polygon translated by deltaA and by deltaB: the region a
// polygon sweeps translating between the two (kCapacityExceeded beyond
// kMaxSmallHullInput / 2 vertices; errors as convexHull otherwise).
[[nodiscard]] common::Status sweptHull(const ConvexView& polygon, const Vec2& deltaA, const Vec2& deltaB,
                                       PolygonBase& hull);
// Same, sorting the caller's array in place (no copy, any count; the array's
// contents are unspecified afterwards).
[[nodiscard]] common::Status convexHullInPlace(Vec2* points, std::size_t count, PolygonBase& hull);

// --- Bentley-Faust-Preparata approximate hull ------------------------------
// The x range is cut into k strips of width w = (xmax - xmin) / k; each strip
// keeps its lowest and highest point, plus the lowest and highest point on
// x = xmin and on x = xmax; the hull of those (already x-ordered, no sort) is
// the result. Its vertices are input points, so it lies inside the exact
// hull. Bound: a point p of strip i has lo_i.y <= p.y <= hi_i.y, so the
// segment lo_i hi_i (inside the approximate hull) crosses the height p.y at
// some x inside strip i: p is at most w from the approximate hull.
// Measured over 10,000 Qhull-checked sets: worst distance 0.92 - 0.98 w.
struct BfpSettings {
  // Tolerance as a fraction of the object's extent max(xmax - xmin, ymax - ymin).
  double relativeTolerance = 0.01;
  // Tolerance [m]; used instead of relativeTolerance when > 0.
  double absoluteTolerance = 0.0;
  // When the hull of the chosen strips does not fit the output polygon,
  // halve k until it does (the result states the bound reached). When false,
  // report kCapacityExceeded instead.
  bool coarsenToFit = true;
};

struct BfpResult {
  std::size_t strips = 0;  // k used
  // Every input point is within this distance [m] of the approximate hull:
  // the strip width w plus a rounding margin of a few ulps.
  double bound = 0.0;
};

// Strip extremes and chain stack, 25 KiB; caller-owned like HullWorkspace.
struct BfpWorkspace {
  Vec2 low[limits::kMaxBfpStrips + 2];
  Vec2 high[limits::kMaxBfpStrips + 2];
  bool used[limits::kMaxBfpStrips + 2];
  // Monotone-chain stack: every candidate (2 per slot) is fed to both the
  // lower and the upper chain, so the stack never exceeds 4 (k + 2).
  Vec2 chain[4 * (limits::kMaxBfpStrips + 2)];
};

// Errors as convexHull; k = ceil((xmax - xmin) / tolerance) clamped to
// [1, kMaxBfpStrips]. Result filled on success only.
[[nodiscard]] common::Status approximateHull(const Vec2* points, std::size_t count,
                                             const BfpSettings& settings, BfpWorkspace& workspace,
                                             PolygonBase& hull, BfpResult& result);

// Grows a convex CCW polygon outward by distance [m] >= 0 into a convex CCW
// polygon that contains the exact offset (polygon (+) disc(distance)): edges
// move out by distance; at each vertex, ceil(exterior angle / 90 deg) tangent
// segments close the gap, so the result exceeds the exact offset by at most
// 0.415 * distance. grow(approximateHull, bound) contains the exact hull.
//   kInvalidArgument  not isConvexCcw, or distance negative / not finite
//   kCapacityExceeded out too small (out left empty)
// in and out must be different vectors.
[[nodiscard]] common::Status growConvexPolygon(const PolygonBase& convexCcw, double distance,
                                               PolygonBase& out);

// Drops vertices within `tolerance` [m] of the segment joining the kept
// neighbours on either side (e.g. side vertices of a box mesh that rounding
// made very slightly convex after a rotation). The result is convex, CCW,
// inside the input, and every input point is within `tolerance` of it: add
// tolerance to the caller's safety margin. The first vertex is always kept.
// Greedy and deterministic, O(n^2) worst case on n <= a few hundred.
//   kInvalidArgument  not isConvexCcw, tolerance negative / not finite, or
//                     in and out the same vector
//   kCapacityExceeded out too small
[[nodiscard]] common::Status simplifyConvex(const PolygonBase& convexCcw, double tolerance,
                                            PolygonBase& out);

}  // namespace namo::geometry
