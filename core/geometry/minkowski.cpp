#include "core/geometry/minkowski.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/dmath.hpp"
#include "core/geometry/predicates.hpp"

namespace namo::geometry {
namespace {

using common::Status;

constexpr double kEpsilon = 1.1102230246251565e-16;  // 2^-53

inline Vec2 outwardNormal(const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len = norm(d);
  return {d.y / len, -d.x / len};
}

// Removes vertices that rounding made reflex or collinear (removing such a
// vertex only adds area, so containment of the exact sum is kept): one
// Graham pass over the cyclically ordered points, started at the (x, y)
// minimum, which is a hull vertex.
std::size_t makeStrictlyConvex(Vec2* v, std::size_t n) {
  if (n < 3) return n;
  std::size_t start = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (v[i].x < v[start].x || (v[i].x == v[start].x && v[i].y < v[start].y)) start = i;
  }
  std::rotate(v, v + start, v + n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = v[i];
    while (k >= 2 && orient2d(v[k - 2], v[k - 1], p) <= 0) --k;
    if (k == 1 && v[0] == p) continue;
    v[k++] = p;
  }
  while (k >= 3 && orient2d(v[k - 2], v[k - 1], v[0]) <= 0) --k;
  return k;
}

}  // namespace

namespace {

struct Arc {
  Vec2 n1;       // outward normal of the incoming edge
  double theta;  // exterior angle [rad], (0, pi)
};

inline Arc arcAt(const PolygonBase& poly, std::size_t i) {
  const std::size_t n = poly.size();
  const Vec2 n1 = outwardNormal(poly[(i + n - 1) % n], poly[i]);
  const Vec2 n2 = outwardNormal(poly[i], poly[(i + 1) % n]);
  return {n1, common::datan2(cross(n1, n2), dot(n1, n2))};
}

inline std::size_t segmentsFor(double theta, const MinkowskiSettings& s) {
  if (!(s.maxSegmentAngle > 0.0)) return s.segmentsPerArc;
  const double k = std::ceil(theta / s.maxSegmentAngle);
  return k < 1.0 ? 1 : (k > 64.0 ? 64 : static_cast<std::size_t>(k));
}

}  // namespace

Status minkowskiDisc(const PolygonBase& convexCcw, const MinkowskiSettings& settings,
                     PolygonBase& cspace, MinkowskiResult& result) {
  cspace.clear();
  const double r0 = settings.robotRadius;
  if (!std::isfinite(r0) || r0 < 0.0) return Status::kInvalidArgument;
  if (settings.segmentsPerArc == 0 || settings.segmentsPerArc > 64) return Status::kInvalidArgument;
  if (!std::isfinite(settings.maxSegmentAngle) || settings.maxSegmentAngle < 0.0) {
    return Status::kInvalidArgument;
  }
  if (&convexCcw == &cspace) return Status::kInvalidArgument;
  if (!isConvexCcw(convexCcw)) return Status::kInvalidArgument;
  const std::size_t n = convexCcw.size();
  if (r0 == 0.0) {
    result.maxOverApproximation = 0.0;
    return cspace.assign(convexCcw.data(), n);
  }
  std::size_t total = n * settings.segmentsPerArc;
  if (settings.maxSegmentAngle > 0.0) {
    total = 0;
    for (std::size_t i = 0; i < n; ++i) total += segmentsFor(arcAt(convexCcw, i).theta, settings);
  }
  if (total > cspace.capacity()) return Status::kCapacityExceeded;
  // Margin for rounding in normals, angles, rotations and sums: relative to
  // the radius and to the coordinates' magnitude (a few ulps each).
  double mag = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mag = std::max(mag, std::max(std::fabs(convexCcw[i].x), std::fabs(convexCcw[i].y)));
  }
  const double r = r0 * (1.0 + 256.0 * kEpsilon) + 64.0 * kEpsilon * mag;
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& v = convexCcw[i];
    const Arc arc = arcAt(convexCcw, i);
    const std::size_t m = segmentsFor(arc.theta, settings);
    const double delta = arc.theta / static_cast<double>(m);
    // Vertices of the circumscribed polyline: tangent lines at angles
    // j delta from n1 meet at (j + 1/2) delta, radius r / cos(delta / 2).
    // One sin/cos per arc: the directions are n1 rotated by delta / 2, then
    // repeatedly by delta (double-angle formulas; m <= 64 rotations add a few
    // ulps of direction error, covered by the margin in r).
    double sh = 0.0;
    double ch = 0.0;
    common::dsincos(0.5 * delta, &sh, &ch);
    const double sd = 2.0 * sh * ch;
    const double cd = ch * ch - sh * sh;
    const double radius = r / ch;
    worst = std::max(worst, radius - r0);
    Vec2 u{ch * arc.n1.x - sh * arc.n1.y, sh * arc.n1.x + ch * arc.n1.y};
    for (std::size_t j = 0; j < m; ++j) {
      NAMO_TRY(cspace.pushBack({v.x + radius * u.x, v.y + radius * u.y}));
      u = {cd * u.x - sd * u.y, sd * u.x + cd * u.y};
    }
  }
  const std::size_t kept = makeStrictlyConvex(cspace.data(), cspace.size());
  NAMO_TRY(cspace.resize(kept));
  result.maxOverApproximation = worst;
  return Status::kOk;
}

}  // namespace namo::geometry
