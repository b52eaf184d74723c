#include "sim_host/plant/sim_plant.hpp"

#include <cmath>

namespace namo::sim_host {

void movedHull(const geometry::PolygonBase& hull, const geometry::Pose2& T, geometry::PolygonBase* out) {
  out->clear();
  for (std::size_t i = 0; i < hull.size(); ++i) (void)out->pushBack(T.apply(hull[i]));
}

std::int32_t discHit(const planner::Scene& scene, const geometry::Polygon* hulls, const SimTruth& truth,
                     std::int32_t skip, const geometry::Vec2& t, double margin, double* minClearance) {
  const double r = scene.robot.radius;
  std::int32_t hit = -2;
  const geometry::Box2& b = scene.bounds;
  const double wall = std::fmin(std::fmin(t.x - b.min.x, b.max.x - t.x), std::fmin(t.y - b.min.y, b.max.y - t.y));
  if (wall < r - margin) hit = -1;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (static_cast<std::int32_t>(i) == skip) continue;
    geometry::Polygon hull;
    movedHull(hulls[i], truth.objectMotion(i), &hull);
    const double sd = geometry::signedDistance(hull, t);
    const double d = sd > 0.0 ? sd : 0.0;
    if (d - r < *minClearance) *minClearance = d - r;
    if (d < r - margin && hit == -2) hit = static_cast<std::int32_t>(i);
  }
  return hit;
}

double tiltFromVertical(double z) { return std::acos(z > 1.0 ? 1.0 : (z < -1.0 ? -1.0 : z)); }

}  // namespace namo::sim_host
