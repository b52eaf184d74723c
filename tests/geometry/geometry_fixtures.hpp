// Shared fixtures of the geometry tests: random convex polygons from the
// seeded portable generator.
#pragma once

#include <cstddef>

#include "core/geometry/hull.hpp"
#include "core/geometry/polygon.hpp"
#include "tests/geometry/test_random.hpp"

namespace namo::geometry::test {

// Hull of n (3..64) uniform points in [-spread, spread]^2 around centre.
inline Polygon randomConvexPolygon(Rng& rng, std::size_t n, double spread, Vec2 centre = {}) {
  Vec2 pts[64];
  Polygon hull;
  for (;;) {
    for (std::size_t i = 0; i < n; ++i) pts[i] = centre + rng.inBox(-spread, spread);
    if (convexHull(pts, n, hull) == common::Status::kOk) return hull;
  }
}

}  // namespace namo::geometry::test
