// Exact geometric predicates on doubles. The orientation of three points is
// computed with a floating-point filter and, when the filter cannot decide,
// exactly with error-free transformations (Dekker products, Knuth sums), so
// hulls and separating-axis tests never misjudge nearly collinear points and
// give the same answer on every target (no FMA, -ffp-contract=off).
#pragma once

#include "core/geometry/vec2.hpp"

namespace namo::geometry {

// Sign of cross(b - a, c - a): +1 when a, b, c turn counter-clockwise, -1
// clockwise, 0 exactly collinear. Inputs must be finite; the result is exact
// for all finite inputs whose products do not overflow (|coordinates| < 1e150).
[[nodiscard]] int orient2d(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace namo::geometry
