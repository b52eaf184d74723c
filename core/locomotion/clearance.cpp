#include "core/locomotion/clearance.hpp"

#include <cmath>
#include <initializer_list>

namespace namo::locomotion {

using common::Status;
using geometry::Vec2;

namespace {

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = geometry::dot(ab, ab);
  double t = len2 > 0.0 ? geometry::dot(p - a, ab) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return geometry::norm(p - (a + ab * t));
}

// Proper or touching intersection of segments ab and cd.
bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = geometry::cross(b - a, c - a);
  const double d2 = geometry::cross(b - a, d - a);
  const double d3 = geometry::cross(d - c, a - c);
  const double d4 = geometry::cross(d - c, b - c);
  if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
      ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))) {
    return true;
  }
  return false;  // touching cases give distance 0 through the endpoint distances
}

bool insideConvex(const Vec2& p, const geometry::PolygonBase& hull) {
  const std::size_t n = hull.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % n];
    if (geometry::cross(b - a, p - a) < 0.0) return false;
  }
  return true;
}

}  // namespace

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
  o.box_world.min = hull_world[0];
  o.box_world.max = hull_world[0];
  for (std::size_t i = 1; i < n; ++i) {
    o.box_world.min.x = std::fmin(o.box_world.min.x, hull_world[i].x);
    o.box_world.min.y = std::fmin(o.box_world.min.y, hull_world[i].y);
    o.box_world.max.x = std::fmax(o.box_world.max.x, hull_world[i].x);
    o.box_world.max.y = std::fmax(o.box_world.max.y, hull_world[i].y);
  }
  return set->obstacles.pushBack(o);
}

double pointPolygonDistance(const Vec2& p, const geometry::PolygonBase& hull) {
  const std::size_t n = hull.size();
  if (n == 0) return INFINITY;
  if (n >= 3 && insideConvex(p, hull)) return 0.0;
  double best = INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    best = std::fmin(best, pointSegmentDistance(p, hull[i], hull[(i + 1) % n]));
  }
  return best;
}

double segmentPolygonDistance(const Vec2& a, const Vec2& b, const geometry::PolygonBase& hull) {
  const std::size_t n = hull.size();
  if (n == 0) return INFINITY;
  if (n >= 3 && (insideConvex(a, hull) || insideConvex(b, hull))) return 0.0;
  double best = INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& c = hull[i];
    const Vec2& d = hull[(i + 1) % n];
    if (segmentsIntersect(a, b, c, d)) return 0.0;
    best = std::fmin(best, pointSegmentDistance(a, c, d));
    best = std::fmin(best, pointSegmentDistance(b, c, d));
    best = std::fmin(best, pointSegmentDistance(c, a, b));
  }
  return best;
}

double pointClearance(const NavObstacles& set, const Vec2& p) {
  double best = 1e9;
  if (set.hasBounds) {
    const geometry::Box2& bb = set.bounds_world;
    best = std::fmin(std::fmin(p.x - bb.min.x, bb.max.x - p.x), std::fmin(p.y - bb.min.y, bb.max.y - p.y));
  }
  for (const ConvexObstacle& o : set.obstacles) best = std::fmin(best, pointPolygonDistance(p, o.hull_world));
  return best;
}

bool segmentClear(const NavObstacles& set, const Vec2& a, const Vec2& b, double clearance) {
  if (set.hasBounds) {
    // Distance to a side is linear along the segment: the endpoints decide.
    const geometry::Box2& bb = set.bounds_world;
    for (const Vec2* p : {&a, &b}) {
      if (p->x - bb.min.x < clearance || bb.max.x - p->x < clearance ||
          p->y - bb.min.y < clearance || bb.max.y - p->y < clearance) {
        return false;
      }
    }
  }
  const double minX = std::fmin(a.x, b.x) - clearance;
  const double maxX = std::fmax(a.x, b.x) + clearance;
  const double minY = std::fmin(a.y, b.y) - clearance;
  const double maxY = std::fmax(a.y, b.y) + clearance;
  for (const ConvexObstacle& o : set.obstacles) {
    if (o.box_world.min.x > maxX || o.box_world.max.x < minX || o.box_world.min.y > maxY ||
        o.box_world.max.y < minY) {
      continue;
    }
    if (segmentPolygonDistance(a, b, o.hull_world) < clearance) return false;
  }
  return true;
}

}  // namespace namo::locomotion
