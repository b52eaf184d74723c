#include "core/planner/check_geometry.hpp"

#include <cmath>

#include "core/geometry/hull.hpp"
#include "core/geometry/polygon.hpp"

namespace namo::planner::detail {

using geometry::Vec2;

namespace {

double orient(const Vec2& o, const Vec2& a, const Vec2& b) { return geometry::cross(a - o, b - o); }

}  // namespace

common::Status convexHull(const Vec2* points, std::size_t count, PointsBase& hull) {
  return geometry::convexHull(points, count, hull);
}

double signedArea(const PointsBase& polygon) { return geometry::signedArea(polygon); }

Vec2 centroid(const PointsBase& polygon) { return geometry::centroid(polygon); }

bool containsPoint(const PointsBase& convexCcw, Vec2 p) { return geometry::containsPoint(convexCcw, p); }

double distanceToSegment(Vec2 a, Vec2 b, Vec2 p) { return geometry::distancePointSegment(p, a, b); }

double distanceToOutline(const PointsBase& convexCcw, Vec2 p) {
  return std::fabs(geometry::signedDistance(convexCcw, p));
}

double distanceToConvex(const PointsBase& convexCcw, Vec2 p) {
  const double d = geometry::signedDistance(convexCcw, p);
  return d > 0.0 ? d : 0.0;
}

common::Status convexIntersectionArea(const PointsBase& a, const PointsBase& b, PointsBase& scratchA,
                                      PointsBase& scratchB, double* area) {
  *area = 0.0;
  if (a.size() < 3 || b.size() < 3) return common::Status::kOk;
  NAMO_TRY(scratchA.assign(a.data(), a.size()));
  PointsBase* in = &scratchA;
  PointsBase* out = &scratchB;
  const std::size_t m = b.size();
  for (std::size_t e = 0; e < m && !in->empty(); ++e) {
    const Vec2 p0 = b[e];
    const Vec2 p1 = b[(e + 1) % m];
    out->clear();
    const std::size_t n = in->size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 s = (*in)[i];
      const Vec2 t = (*in)[(i + 1) % n];
      const double ds = orient(p0, p1, s);
      const double dt = orient(p0, p1, t);
      if (ds >= 0.0) NAMO_TRY(out->pushBack(s));
      if ((ds >= 0.0) != (dt >= 0.0)) {
        const double u = ds / (ds - dt);
        NAMO_TRY(out->pushBack(s + (t - s) * u));
      }
    }
    PointsBase* tmp = in;
    in = out;
    out = tmp;
  }
  const double s = geometry::signedArea(*in);
  *area = s > 0.0 ? s : 0.0;
  return common::Status::kOk;
}

}  // namespace namo::planner::detail
