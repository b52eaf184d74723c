#include "core/geometry/intersect.hpp"

#include <limits>

#include <ccd/ccd.h>

#include "core/geometry/predicates.hpp"

namespace namo::geometry {

using common::Status;

namespace {

// --- libccd: polygons as prisms P x [-1, 1] --------------------------------

struct Prism {
  const Vec2* v;
  std::size_t n;
};

void prismSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const Prism& p = *static_cast<const Prism*>(obj);
  const double dx = dir->v[0];
  const double dy = dir->v[1];
  std::size_t best = 0;
  double bestDot = p.v[0].x * dx + p.v[0].y * dy;
  for (std::size_t i = 1; i < p.n; ++i) {
    const double d = p.v[i].x * dx + p.v[i].y * dy;
    if (d > bestDot) {  // ties keep the lowest index: deterministic
      bestDot = d;
      best = i;
    }
  }
  out->v[0] = p.v[best].x;
  out->v[1] = p.v[best].y;
  out->v[2] = dir->v[2] >= 0.0 ? 1.0 : -1.0;
}

void prismCenter(const void* obj, ccd_vec3_t* center) {
  const Prism& p = *static_cast<const Prism*>(obj);
  double sx = 0.0;
  double sy = 0.0;
  for (std::size_t i = 0; i < p.n; ++i) {
    sx += p.v[i].x;
    sy += p.v[i].y;
  }
  const double inv = 1.0 / static_cast<double>(p.n);
  center->v[0] = sx * inv;
  center->v[1] = sy * inv;
  center->v[2] = 0.0;
}

// --- exact helpers ----------------------------------------------------------

inline bool boxesDisjoint(const PolygonBase& a, const PolygonBase& b) {
  Box2 ba{a[0], a[0]};
  for (const Vec2& p : a) {
    ba.min.x = p.x < ba.min.x ? p.x : ba.min.x;
    ba.min.y = p.y < ba.min.y ? p.y : ba.min.y;
    ba.max.x = p.x > ba.max.x ? p.x : ba.max.x;
    ba.max.y = p.y > ba.max.y ? p.y : ba.max.y;
  }
  Box2 bb{b[0], b[0]};
  for (const Vec2& p : b) {
    bb.min.x = p.x < bb.min.x ? p.x : bb.min.x;
    bb.min.y = p.y < bb.min.y ? p.y : bb.min.y;
    bb.max.x = p.x > bb.max.x ? p.x : bb.max.x;
    bb.max.y = p.y > bb.max.y ? p.y : bb.max.y;
  }
  return !overlaps(ba, bb);
}

// True when some edge of `a` has every vertex of `b` strictly outside.
bool separatedByEdgeOf(const PolygonBase& a, const PolygonBase& b) {
  const std::size_t na = a.size();
  for (std::size_t i = 0; i < na; ++i) {
    const Vec2& p = a[i];
    const Vec2& q = a[(i + 1) % na];
    if (p == q) continue;
    bool allOutside = true;
    for (const Vec2& v : b) {
      if (orient2d(p, q, v) >= 0) {
        allOutside = false;
        break;
      }
    }
    if (allOutside) return true;
  }
  return false;
}

// Point in the convex hull of `s` (a point, a segment or a convex polygon).
bool pointInSet(const PolygonBase& s, const Vec2& p) {
  if (s.size() == 1) return s[0] == p;
  if (s.size() == 2) return segmentsIntersect(s[0], s[1], p, p);
  return containsPoint(s, p);
}

// Exact test for sets of any size >= 1: a vertex inside the other set or
// two crossing edges.
bool intersectGeneral(const PolygonBase& a, const PolygonBase& b) {
  for (const Vec2& p : a) {
    if (pointInSet(b, p)) return true;
  }
  for (const Vec2& p : b) {
    if (pointInSet(a, p)) return true;
  }
  const std::size_t na = a.size() >= 3 ? a.size() : a.size() - 1;
  const std::size_t nb = b.size() >= 3 ? b.size() : b.size() - 1;
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      if (segmentsIntersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
    }
  }
  return false;
}

}  // namespace

bool intersectCcd(const PolygonBase& a, const PolygonBase& b, const CcdSettings& settings) {
  if (a.empty() || b.empty()) return false;
  const Prism pa{a.data(), a.size()};
  const Prism pb{b.data(), b.size()};
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = prismSupport;
  ccd.support2 = prismSupport;
  ccd.center1 = prismCenter;
  ccd.center2 = prismCenter;
  ccd.max_iterations = settings.maxIterations;
  ccd.mpr_tolerance = settings.mprTolerance;
  if (settings.method == CcdMethod::kMpr) return ccdMPRIntersect(&pa, &pb, &ccd) != 0;
  return ccdGJKIntersect(&pa, &pb, &ccd) != 0;
}

bool intersectSat(const PolygonBase& a, const PolygonBase& b) {
  if (a.empty() || b.empty()) return false;
  if (boxesDisjoint(a, b)) return false;
  if (a.size() < 3 || b.size() < 3) return intersectGeneral(a, b);
  // Convex polygons are disjoint iff an edge of one separates them.
  return !separatedByEdgeOf(a, b) && !separatedByEdgeOf(b, a);
}

namespace {

void project(const ConvexView& p, const Vec2& axis, double* lo, double* hi) {
  *lo = 1e300;
  *hi = -1e300;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double v = dot(p[k], axis);
    *lo = v < *lo ? v : *lo;
    *hi = v > *hi ? v : *hi;
  }
}

// The least overlap along the edge normals of `edges`.
double leastOverlap(const ConvexView& edges, const ConvexView& a, const ConvexView& b) {
  double least = 1e300;
  const std::size_t n = edges.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = edges[(i + 1) % n] - edges[i];
    const double len = norm(e);
    if (!(len > 0.0)) continue;
    const Vec2 axis{-e.y / len, e.x / len};
    double alo = 0.0, ahi = 0.0, blo = 0.0, bhi = 0.0;
    project(a, axis, &alo, &ahi);
    project(b, axis, &blo, &bhi);
    const double overlap = (ahi < bhi ? ahi : bhi) - (alo > blo ? alo : blo);
    if (overlap < least) least = overlap;
  }
  return least;
}

}  // namespace

double penetrationDepth(const ConvexView& a, const ConvexView& b) {
  if (a.size() < 3 || b.size() < 3) return -std::numeric_limits<double>::infinity();
  const double da = leastOverlap(a, a, b);
  const double db = leastOverlap(b, a, b);
  return da < db ? da : db;
}

Status convexIntersectionArea(const PolygonBase& a, const PolygonBase& b, PolygonBase& scratchA,
                              PolygonBase& scratchB, double* area) {
  *area = 0.0;
  if (a.size() < 3 || b.size() < 3) return Status::kOk;
  NAMO_TRY(scratchA.assign(a.data(), a.size()));
  PolygonBase* in = &scratchA;
  PolygonBase* out = &scratchB;
  const std::size_t m = b.size();
  // Sutherland-Hodgman: a clipped by the half-plane left of each edge of b.
  for (std::size_t e = 0; e < m && !in->empty(); ++e) {
    const Vec2 p0 = b[e];
    const Vec2 p1 = b[(e + 1) % m];
    out->clear();
    const std::size_t n = in->size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 s = (*in)[i];
      const Vec2 t = (*in)[(i + 1) % n];
      const double ds = cross(p1 - p0, s - p0);
      const double dt = cross(p1 - p0, t - p0);
      if (ds >= 0.0) NAMO_TRY(out->pushBack(s));
      if ((ds >= 0.0) != (dt >= 0.0)) {
        const double u = ds / (ds - dt);
        NAMO_TRY(out->pushBack(s + (t - s) * u));
      }
    }
    PolygonBase* tmp = in;
    in = out;
    out = tmp;
  }
  const double s = signedArea(*in);
  *area = s > 0.0 ? s : 0.0;
  return Status::kOk;
}

}  // namespace namo::geometry
