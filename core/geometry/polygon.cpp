#include "core/geometry/polygon.hpp"

#include <cmath>
#include <limits>

#include "core/geometry/intersect.hpp"
#include "core/geometry/predicates.hpp"

namespace namo::geometry {

Box2 boundingBox(const ConvexView& polygon) {
  Box2 b{{1e300, 1e300}, {-1e300, -1e300}};
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 p = polygon[i];
    if (p.x < b.min.x) b.min.x = p.x;
    if (p.y < b.min.y) b.min.y = p.y;
    if (p.x > b.max.x) b.max.x = p.x;
    if (p.y > b.max.y) b.max.y = p.y;
  }
  return b;
}

common::Status boundingBox(const Vec2* points, std::size_t count, Box2& box) {
  box = {};
  if (points == nullptr || count == 0) return common::Status::kInvalidArgument;
  Box2 b{points[0], points[0]};
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2& p = points[i];
    if (!isFinite(p)) return common::Status::kInvalidArgument;
    if (p.x < b.min.x) b.min.x = p.x;
    if (p.y < b.min.y) b.min.y = p.y;
    if (p.x > b.max.x) b.max.x = p.x;
    if (p.y > b.max.y) b.max.y = p.y;
  }
  box = b;
  return common::Status::kOk;
}

double signedArea(const PolygonBase& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return 0.0;
  // Relative to the first vertex: smaller products, less cancellation.
  const Vec2 o = polygon[0];
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) twice += cross(polygon[i] - o, polygon[i + 1] - o);
  return 0.5 * twice;
}

Vec2 centroid(const PolygonBase& polygon) {
  const std::size_t n = polygon.size();
  if (n == 0) return {};
  const Vec2 o = polygon[0];
  double twiceArea = 0.0;
  Vec2 acc{};
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 a = polygon[i] - o;
    const Vec2 b = polygon[i + 1] - o;
    const double w = cross(a, b);
    twiceArea += w;
    acc = acc + (a + b) * w;
  }
  if (twiceArea == 0.0 || !std::isfinite(twiceArea)) {
    Vec2 mean{};
    for (std::size_t i = 0; i < n; ++i) mean = mean + (polygon[i] - o);
    return o + mean * (1.0 / static_cast<double>(n));
  }
  return o + acc * (1.0 / (3.0 * twiceArea));
}

bool isConvexCcw(const PolygonBase& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!isFinite(polygon[i])) return false;
  }
  // Every turn strictly left...
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    const Vec2& c = polygon[(i + 2) % n];
    if (orient2d(a, b, c) <= 0) return false;
  }
  // ...and wind exactly once. With every turn left and below 180 deg the
  // edge direction rotates monotonically, so the winding number is the
  // number of steps from the lower half-plane of directions [pi, 2 pi) to
  // the upper [0, pi). The half depends only on signs of differences: exact.
  auto half = [](const Vec2& d) { return (d.y > 0.0 || (d.y == 0.0 && d.x > 0.0)) ? 0 : 1; };
  std::size_t wraps = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 d1 = polygon[(i + 1) % n] - polygon[i];
    const Vec2 d2 = polygon[(i + 2) % n] - polygon[(i + 1) % n];
    if (half(d1) == 1 && half(d2) == 0) ++wraps;
  }
  return wraps == 1;
}

common::Status transformPolygon(const Pose2& T_A_B, const PolygonBase& in_B, PolygonBase& out_A) {
  const std::size_t n = in_B.size();
  if (n > out_A.capacity()) return common::Status::kCapacityExceeded;
  double s = 0.0;
  double c = 0.0;
  common::dsincos(T_A_B.yaw, &s, &c);
  if (&in_B != &out_A) {
    NAMO_TRY(out_A.resize(n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = in_B[i];
    out_A[i] = {c * p.x - s * p.y + T_A_B.x, s * p.x + c * p.y + T_A_B.y};
  }
  return common::Status::kOk;
}

double distancePointSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const Vec2 ap = p - a;
  const double len2 = dot(ab, ab);
  if (len2 <= 0.0) return norm(ap);
  double t = dot(ap, ab) / len2;
  if (t < 0.0) t = 0.0;
  if (t > 1.0) t = 1.0;
  // From the foot point a + ab t (not ap - ab t): the rounding the planner's
  // and the lattice's clearance checks have always had.
  return norm(p - (a + ab * t));
}

bool containsPoint(const ConvexView& convexCcw, const Vec2& p) {
  const std::size_t n = convexCcw.size();
  if (n < 3) return false;
  const ConvexView& v = convexCcw;
  const Vec2 v0 = v[0];
  // Wedge search around v[0]: O(log n) exact orientation tests.
  if (orient2d(v0, v[1], p) < 0) return false;
  if (orient2d(v0, v[n - 1], p) > 0) return false;
  std::size_t lo = 1;
  std::size_t hi = n - 1;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (orient2d(v0, v[mid], p) >= 0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return orient2d(v[lo], v[lo + 1], p) >= 0;
}

namespace {

// Least distance [m] from p to the polygon's edges (its vertex for one).
double boundaryDistance(const ConvexView& v, const Vec2& p) {
  const std::size_t n = v.size();
  if (n == 1) return norm(p - v[0]);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = distancePointSegment(p, v[i], v[(i + 1) % n]);
    if (d < best) best = d;
  }
  return best;
}

inline bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  // p collinear with ab (checked by the caller) and within its box.
  return (a.x <= b.x ? (a.x <= p.x && p.x <= b.x) : (b.x <= p.x && p.x <= a.x)) &&
         (a.y <= b.y ? (a.y <= p.y && p.y <= b.y) : (b.y <= p.y && p.y <= a.y));
}

}  // namespace

double signedDistance(const ConvexView& convexCcw, const Vec2& p) {
  if (convexCcw.size() == 0) return std::numeric_limits<double>::infinity();
  const double best = boundaryDistance(convexCcw, p);
  if (convexCcw.size() >= 3 && containsPoint(convexCcw, p)) return -best;
  return best;
}

double regionDistance(const ConvexView& convexCcw, const Vec2& p) {
  if (convexCcw.size() == 0) return std::numeric_limits<double>::infinity();
  if (convexCcw.size() >= 3 && containsPoint(convexCcw, p)) return 0.0;
  return boundaryDistance(convexCcw, p);
}

bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orient2d(a, b, c);
  const int o2 = orient2d(a, b, d);
  const int o3 = orient2d(c, d, a);
  const int o4 = orient2d(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && onSegment(a, b, c)) return true;
  if (o2 == 0 && onSegment(a, b, d)) return true;
  if (o3 == 0 && onSegment(c, d, a)) return true;
  if (o4 == 0 && onSegment(c, d, b)) return true;
  return false;
}

double segmentRegionDistance(const ConvexView& convexCcw, const Vec2& a, const Vec2& b) {
  const std::size_t n = convexCcw.size();
  if (n == 0) return std::numeric_limits<double>::infinity();
  if (n >= 3 && (containsPoint(convexCcw, a) || containsPoint(convexCcw, b))) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  const std::size_t edges = n >= 3 ? n : n - 1;
  for (std::size_t i = 0; i < edges; ++i) {
    const Vec2 c = convexCcw[i];
    const Vec2 d = convexCcw[(i + 1) % n];
    if (segmentsIntersect(a, b, c, d)) return 0.0;
    best = std::fmin(best, distancePointSegment(a, c, d));
    best = std::fmin(best, distancePointSegment(b, c, d));
  }
  for (std::size_t i = 0; i < n; ++i) best = std::fmin(best, distancePointSegment(convexCcw[i], a, b));
  return best;
}

double convexDistance(const PolygonBase& a, const PolygonBase& b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  if (intersectSat(a, b)) return 0.0;
  // Disjoint convex sets: the closest pair has a vertex of one on the other.
  double best = std::numeric_limits<double>::infinity();
  const std::size_t na = a.size();
  const std::size_t nb = b.size();
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      const double d1 = distancePointSegment(a[i], b[j], b[(j + 1) % nb]);
      const double d2 = distancePointSegment(b[j], a[i], a[(i + 1) % na]);
      if (d1 < best) best = d1;
      if (d2 < best) best = d2;
    }
  }
  return best;
}

}  // namespace namo::geometry
