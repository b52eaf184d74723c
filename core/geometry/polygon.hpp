// Fixed-capacity planar polygons. Convex polygons are stored counter-clockwise
// without repeating the first vertex, in the world frame [m] unless a name
// says otherwise.
#pragma once

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::geometry {

using PolygonBase = common::VectorBase<Vec2>;  // capacity-free, for algorithms
using Polygon = common::FixedVector<Vec2, limits::kMaxHullVertices>;

// Axis-aligned box [m].
struct Box2 {
  Vec2 min;
  Vec2 max;
};

}  // namespace namo::geometry
