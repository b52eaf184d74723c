// Convex-convex intersection tests. Two independent methods that must agree:
// libccd (GJK or MPR; each polygon a vertical prism, support over vertices)
// for the planner's general collision path, and an exact 2D separating-axis
// test (orient2d) that serves as reference and fast path for small polygons.
// Touching polygons count as intersecting. World frame [m].
#pragma once

#include <cstddef>

#include "core/common/status.hpp"
#include "core/geometry/polygon.hpp"

namespace namo::geometry {

enum class CcdMethod : unsigned char { kGjk, kMpr };

struct CcdSettings {
  CcdMethod method = CcdMethod::kGjk;
  unsigned long maxIterations = 100;  // per query; planar prisms need < 20
  double mprTolerance = 1e-9;         // [m], MPR portal tolerance
};

// libccd intersection of the prisms a x [-1, 1] and b x [-1, 1]. Polygons
// must be convex (any order); empty polygons never intersect. Allocation-free
// (only ccdGJKIntersect / ccdMPRIntersect are used). Near-touching pairs
// (gap below ~1e-9 m) may be reported either way.
[[nodiscard]] bool intersectCcd(const PolygonBase& a, const PolygonBase& b,
                                const CcdSettings& settings = {});

// Exact separating-axis test of two convex CCW polygons (isConvexCcw):
// true when the closed regions share a point. O(n m). Polygons with fewer
// than 3 vertices are treated as point/segment sets (still exact).
[[nodiscard]] bool intersectSat(const PolygonBase& a, const PolygonBase& b);

// Penetration depth [m] of two convex polygons by separating axes: the least
// overlap of their projections on the edge normals of both (> 0: they
// overlap that deep along every such axis; <= 0: apart or touching, and
// -penetrationDepth is a lower bound of their distance, the largest gap
// along those axes). O(n m). Zero-length edges are skipped; -inf when
// either has fewer than 3 vertices.
[[nodiscard]] double penetrationDepth(const ConvexView& a, const ConvexView& b);

// Area [m^2] of the intersection of two convex CCW polygons (a clipped by
// each edge of b). scratchA and scratchB must hold a.size() + b.size()
// points; kCapacityExceeded otherwise (area 0).
[[nodiscard]] common::Status convexIntersectionArea(const PolygonBase& a, const PolygonBase& b,
                                                    PolygonBase& scratchA, PolygonBase& scratchB, double* area);

}  // namespace namo::geometry
