// C-space obstacle of a convex object for a disc robot: the Minkowski sum of
// the object's convex hull and a disc, as a convex polygon that CONTAINS the
// exact sum. Edges are offset outward by the radius; each vertex's arc (the
// exterior angle between its two edge normals) is replaced by m tangent
// segments of a circumscribed polygon, whose vertices lie at radius
// r / cos(theta / (2 m)) from the object vertex. World frame [m].
#pragma once

#include <cstddef>

#include "core/common/status.hpp"
#include "core/geometry/polygon.hpp"

namespace namo::geometry {

struct MinkowskiSettings {
  double robotRadius = 0.3;        // [m], the torso cylinder of scene.robot.radius
  std::size_t segmentsPerArc = 4;  // m in [1, 64]; output has m * n vertices at most
  // [rad] When > 0, each arc gets ceil(theta / maxSegmentAngle) segments
  // (at least 1, at most 64) instead of segmentsPerArc: smooth hulls with
  // many small exterior angles then cost about n + 2 pi / maxSegmentAngle
  // vertices instead of m n. pi / 8 bounds the over-approximation by
  // r (1 / cos(pi / 16) - 1) = 1.9 % of r.
  double maxSegmentAngle = 0.0;
};

struct MinkowskiResult {
  // Largest distance [m] from the result's boundary to the exact sum:
  // max over arcs of r (1 / cos(theta_i / (2 m)) - 1) (plus rounding margin).
  // 0.3 m and m = 4: at most 2.5 cm (theta <= 180 deg); typical box corners
  // (90 deg): 5.8 mm.
  double maxOverApproximation = 0.0;
};

// Exact sum  convexCcw (+) disc(robotRadius)  is contained in cspace.
//   kInvalidArgument  convexCcw not isConvexCcw (use convexHull first), radius
//                     negative / not finite, segmentsPerArc 0 or > 64,
//                     maxSegmentAngle negative / not finite
//   kCapacityExceeded cspace too small (cspace left empty)
// Radius 0 copies the polygon. Deterministic (dmath sin/cos).
// For an approximate (BFP) hull with bound b, pass robotRadius + b to get a
// polygon that contains the exact hull's C-space obstacle.
[[nodiscard]] common::Status minkowskiDisc(const PolygonBase& convexCcw,
                                           const MinkowskiSettings& settings,
                                           PolygonBase& cspace, MinkowskiResult& result);

}  // namespace namo::geometry
