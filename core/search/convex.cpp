#include "core/search/convex.hpp"

#include <cmath>

namespace namo::search {

using common::Status;

Aabb aabbOf(const ConvexRef& poly) {
  Aabb box{{1e300, 1e300}, {-1e300, -1e300}};
  for (std::size_t i = 0; i < poly.n; ++i) {
    const Vec2 p = poly.v[i] + poly.offset;
    if (p.x < box.min.x) box.min.x = p.x;
    if (p.y < box.min.y) box.min.y = p.y;
    if (p.x > box.max.x) box.max.x = p.x;
    if (p.y > box.max.y) box.max.y = p.y;
  }
  return box;
}

double distanceToSegment(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 ab = b - a;
  const Vec2 ap = p - a;
  const double len2 = dot(ab, ab);
  double t = len2 > 0.0 ? dot(ap, ab) / len2 : 0.0;
  if (t < 0.0) t = 0.0;
  if (t > 1.0) t = 1.0;
  const Vec2 q = a + ab * t;
  return norm(p - q);
}

bool containsPoint(const ConvexRef& poly, Vec2 p) {
  if (poly.n < 3) return false;
  for (std::size_t i = 0; i < poly.n; ++i) {
    const Vec2 a = poly.v[i] + poly.offset;
    const Vec2 b = poly.v[(i + 1) % poly.n] + poly.offset;
    if (cross(b - a, p - a) < 0.0) return false;
  }
  return true;
}

double distanceToConvex(const ConvexRef& poly, Vec2 p) {
  if (containsPoint(poly, p)) return 0.0;
  double best = 1e300;
  for (std::size_t i = 0; i < poly.n; ++i) {
    const Vec2 a = poly.v[i] + poly.offset;
    const Vec2 b = poly.v[(i + 1) % poly.n] + poly.offset;
    const double d = distanceToSegment(a, b, p);
    if (d < best) best = d;
  }
  return best;
}

namespace {

int sign(double v) { return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0); }

bool segmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int o1 = sign(cross(b - a, c - a));
  const int o2 = sign(cross(b - a, d - a));
  const int o3 = sign(cross(d - c, a - c));
  const int o4 = sign(cross(d - c, b - c));
  if (o1 != o2 && o3 != o4) return true;
  auto onSeg = [](Vec2 p, Vec2 q, Vec2 r) {  // r on pq, given collinear
    return r.x <= (p.x > q.x ? p.x : q.x) && r.x >= (p.x < q.x ? p.x : q.x) &&
           r.y <= (p.y > q.y ? p.y : q.y) && r.y >= (p.y < q.y ? p.y : q.y);
  };
  if (o1 == 0 && onSeg(a, b, c)) return true;
  if (o2 == 0 && onSeg(a, b, d)) return true;
  if (o3 == 0 && onSeg(c, d, a)) return true;
  if (o4 == 0 && onSeg(c, d, b)) return true;
  return false;
}

}  // namespace

double segmentDistanceToConvex(const ConvexRef& poly, Vec2 a, Vec2 b) {
  if (containsPoint(poly, a) || containsPoint(poly, b)) return 0.0;
  double best = 1e300;
  for (std::size_t i = 0; i < poly.n; ++i) {
    const Vec2 c = poly.v[i] + poly.offset;
    const Vec2 d = poly.v[(i + 1) % poly.n] + poly.offset;
    if (segmentsIntersect(a, b, c, d)) return 0.0;
    double t = distanceToSegment(c, d, a);
    if (t < best) best = t;
    t = distanceToSegment(c, d, b);
    if (t < best) best = t;
    t = distanceToSegment(a, b, c);
    if (t < best) best = t;
  }
  return best;
}

namespace {

// Largest gap along a's outward edge normals.
double gapAlongEdges(const ConvexRef& a, const ConvexRef& b) {
  double best = -1e300;
  for (std::size_t i = 0; i < a.n; ++i) {
    const Vec2 p = a.v[i] + a.offset;
    const Vec2 q = a.v[(i + 1) % a.n] + a.offset;
    const Vec2 e = q - p;
    const double len = norm(e);
    if (!(len > 0.0)) continue;
    const Vec2 nrm{e.y / len, -e.x / len};  // outward for CCW
    const double edge = dot(nrm, p);
    double minB = 1e300;
    for (std::size_t j = 0; j < b.n; ++j) {
      const double s = dot(nrm, b.v[j] + b.offset);
      if (s < minB) minB = s;
    }
    const double gap = minB - edge;
    if (gap > best) best = gap;
  }
  return best;
}

bool lessXY(Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

}  // namespace

double convexGap(const ConvexRef& a, const ConvexRef& b) {
  const double g1 = gapAlongEdges(a, b);
  const double g2 = gapAlongEdges(b, a);
  return g1 > g2 ? g1 : g2;
}

Status convexHull(const Vec2* points, std::size_t count, common::VectorBase<Vec2>& hull) {
  hull.clear();
  if (count > kMaxHullPoints) return Status::kCapacityExceeded;
  Vec2 sorted[kMaxHullPoints];
  for (std::size_t i = 0; i < count; ++i) {
    if (!isFinite(points[i])) return Status::kInvalidArgument;
    // Insertion sort: small inputs, deterministic for equal keys.
    std::size_t j = i;
    const Vec2 p = points[i];
    while (j > 0 && lessXY(p, sorted[j - 1])) {
      sorted[j] = sorted[j - 1];
      --j;
    }
    sorted[j] = p;
  }
  std::size_t m = 0;  // unique points, in place
  for (std::size_t i = 0; i < count; ++i) {
    if (m > 0 && sorted[i] == sorted[m - 1]) continue;
    sorted[m++] = sorted[i];
  }
  if (m < 3) return Status::kDegenerate;
  Vec2 chain[2 * kMaxHullPoints + 1];
  std::size_t k = 0;
  for (std::size_t i = 0; i < m; ++i) {
    while (k >= 2 && cross(chain[k - 1] - chain[k - 2], sorted[i] - chain[k - 2]) <= 0.0) --k;
    chain[k++] = sorted[i];
  }
  const std::size_t lower = k + 1;
  for (std::size_t ii = m - 1; ii-- > 0;) {
    while (k >= lower && cross(chain[k - 1] - chain[k - 2], sorted[ii] - chain[k - 2]) <= 0.0) --k;
    chain[k++] = sorted[ii];
  }
  if (k > 0) --k;  // last equals first
  if (k < 3) return Status::kDegenerate;
  if (polygonArea(chain, k) <= 1e-12) return Status::kDegenerate;
  for (std::size_t i = 0; i < k; ++i) {
    const Status s = hull.pushBack(chain[i]);
    if (s != Status::kOk) {
      hull.clear();
      return s;
    }
  }
  return Status::kOk;
}

Status sweptHull(const ConvexRef& poly, Vec2 deltaA, Vec2 deltaB, common::VectorBase<Vec2>& hull) {
  Vec2 pts[kMaxHullPoints];
  if (2 * poly.n > kMaxHullPoints) return Status::kCapacityExceeded;
  for (std::size_t i = 0; i < poly.n; ++i) {
    pts[2 * i] = poly.v[i] + poly.offset + deltaA;
    pts[2 * i + 1] = poly.v[i] + poly.offset + deltaB;
  }
  return convexHull(pts, 2 * poly.n, hull);
}

double polygonArea(const Vec2* v, std::size_t n) {
  double a = 0.0;
  for (std::size_t i = 0; i < n; ++i) a += cross(v[i], v[(i + 1) % n]);
  return 0.5 * a;
}

Vec2 polygonCentroid(const Vec2* v, std::size_t n) {
  // Relative to v[0] for accuracy far from the origin.
  double a = 0.0;
  Vec2 c{0.0, 0.0};
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 p = v[i] - v[0];
    const Vec2 q = v[i + 1] - v[0];
    const double w = cross(p, q);
    a += w;
    c = c + (p + q) * w;
  }
  if (!(a != 0.0)) return v[0];
  return v[0] + c * (1.0 / (3.0 * a));
}

}  // namespace namo::search
