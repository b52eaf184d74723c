#include "core/locomotion/clearance.hpp"

#include <cmath>
#include <initializer_list>

namespace namo::locomotion {

using common::Status;
using geometry::Vec2;

Status addConvexObstacle(NavObstacles* set, const geometry::PolygonBase& hull_world) {
  if (set == nullptr) return Status::kInvalidArgument;
  const std::size_t n = hull_world.size();
  if (n < 3) return Status::kDegenerate;
  for (std::size_t i = 0; i < n; ++i) {
    if (!geometry::isFinite(hull_world[i])) return Status::kInvalidArgument;
  }
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = hull_world[i];
    const Vec2& b = hull_world[(i + 1) % n];
    const Vec2& c = hull_world[(i + 2) % n];
    if (geometry::cross(b - a, c - b) < 0.0) return Status::kDegenerate;  // not convex CCW
    area2 += geometry::cross(a, b);
  }
  if (!(area2 > 0.0)) return Status::kDegenerate;
  if (set->obstacles.full()) return Status::kCapacityExceeded;
  ConvexObstacle o;
  if (o.hull_world.assign(hull_world.data(), n) != Status::kOk) return Status::kCapacityExceeded;
  o.box_world = geometry::boundingBox(geometry::ConvexView(hull_world));
  return set->obstacles.pushBack(o);
}

double pointClearance(const NavObstacles& set, const Vec2& p) {
  double best = 1e9;
  if (set.hasBounds) best = geometry::insideDistance(set.bounds_world, p);
  for (const ConvexObstacle& o : set.obstacles) best = std::fmin(best, geometry::regionDistance(o.hull_world, p));
  return best;
}

namespace {

// Whether segment ab keeps discOf(i) from obstacle i and boundsDisc inside
// the bounds; maxDisc bounds every discOf(i) for the box test.
template <class DiscOf>
bool segmentClearBy(const NavObstacles& set, const Vec2& a, const Vec2& b, double boundsDisc, double maxDisc,
                    DiscOf discOf) {
  if (set.hasBounds) {
    // Distance to a side is linear along the segment: the endpoints decide.
    if (geometry::insideDistance(set.bounds_world, a) < boundsDisc) return false;
    if (geometry::insideDistance(set.bounds_world, b) < boundsDisc) return false;
  }
  const double minX = std::fmin(a.x, b.x) - maxDisc;
  const double maxX = std::fmax(a.x, b.x) + maxDisc;
  const double minY = std::fmin(a.y, b.y) - maxDisc;
  const double maxY = std::fmax(a.y, b.y) + maxDisc;
  for (std::size_t i = 0; i < set.obstacles.size(); ++i) {
    const ConvexObstacle& o = set.obstacles[i];
    if (o.box_world.min.x > maxX || o.box_world.max.x < minX || o.box_world.min.y > maxY ||
        o.box_world.max.y < minY) {
      continue;
    }
    if (geometry::segmentRegionDistance(o.hull_world, a, b) < discOf(i)) return false;
  }
  return true;
}

}  // namespace

bool segmentClear(const NavObstacles& set, const Vec2& a, const Vec2& b, double clearance) {
  return segmentClearBy(set, a, b, clearance, clearance, [clearance](std::size_t) { return clearance; });
}

bool segmentClearEach(const NavObstacles& set, const Vec2& a, const Vec2& b, const double* clearance_m,
                      double boundsClearance_m) {
  double maxDisc = 0.0;
  for (std::size_t i = 0; i < set.obstacles.size(); ++i) maxDisc = std::fmax(maxDisc, clearance_m[i]);
  return segmentClearBy(set, a, b, boundsClearance_m, maxDisc, [clearance_m](std::size_t i) { return clearance_m[i]; });
}

}  // namespace namo::locomotion
