#include "core/geometry/hull.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/dmath.hpp"
#include "core/geometry/predicates.hpp"

namespace namo::geometry {
namespace {

using common::Status;

constexpr double kEpsilon = 1.1102230246251565e-16;  // 2^-53
// Beyond this |coordinate| [m] products in orient2d could overflow; no real
// scene comes near it, so such input is refused instead of misjudged.
constexpr double kMaxCoordinate = 1e100;

inline bool isUsable(const Vec2& p) {
  return isFinite(p) && std::fabs(p.x) <= kMaxCoordinate && std::fabs(p.y) <= kMaxCoordinate;
}

inline bool lexLess(const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// Reads input: finite check and -0.0 -> +0.0 so that equal values have equal
// bits (the output must not depend on which of two equal points came first).
Status copyNormalised(const Vec2* points, std::size_t count, Vec2* out) {
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2 p = points[i];
    if (!isUsable(p)) return Status::kInvalidArgument;
    out[i] = {p.x + 0.0, p.y + 0.0};
  }
  return Status::kOk;
}

// Monotone chain over a sequence already in hull walk order: lower part in
// ascending (x, y) from the minimum to the maximum point, then upper part in
// descending order. The stack lives in `seq` itself (write index <= read
// index). Returns the hull size; vertices in seq[0..size).
std::size_t chainInPlace(Vec2* seq, std::size_t lowerCount, std::size_t total) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < lowerCount; ++i) {
    const Vec2 p = seq[i];
    while (k >= 2 && orient2d(seq[k - 2], seq[k - 1], p) <= 0) --k;
    seq[k++] = p;
  }
  const std::size_t keep = k;  // the maximum point stays
  for (std::size_t i = lowerCount; i < total; ++i) {
    const Vec2 p = seq[i];
    while (k > keep && orient2d(seq[k - 2], seq[k - 1], p) <= 0) --k;
    seq[k++] = p;
  }
  // Close at the minimum point (seq[0]).
  const Vec2 first = seq[0];
  while (k > keep && orient2d(seq[k - 2], seq[k - 1], first) <= 0) --k;
  return k;
}

Status emit(const Vec2* vertices, std::size_t n, PolygonBase& hull) {
  if (n < 3) return Status::kDegenerate;
  if (n > hull.capacity()) return Status::kCapacityExceeded;
  return hull.assign(vertices, n);
}


// Hull of points already checked and normalised (copyNormalised).
Status hullOfNormalised(Vec2* pts, std::size_t count, PolygonBase& hull) {
  if (count < 3) return Status::kDegenerate;
  // Extreme points in (x, y) order: always hull vertices.
  std::size_t iMin = 0;
  std::size_t iMax = 0;
  for (std::size_t i = 1; i < count; ++i) {
    if (lexLess(pts[i], pts[iMin])) iMin = i;
    if (lexLess(pts[iMax], pts[i])) iMax = i;
  }
  const Vec2 pMin = pts[iMin];
  const Vec2 pMax = pts[iMax];
  if (pMin == pMax) return Status::kDegenerate;
  // Points strictly above the line pMin -> pMax can only be on the upper
  // chain, the rest only on the lower: partition, then sort each part in its
  // walk direction. Both orders are total on values, so the result does not
  // depend on std::partition's (unstable) order.
  Vec2* mid = std::partition(pts, pts + count,
                             [&](const Vec2& p) { return orient2d(pMin, pMax, p) <= 0; });
  std::sort(pts, mid, [](const Vec2& a, const Vec2& b) { return lexLess(a, b); });
  std::sort(mid, pts + count, [](const Vec2& a, const Vec2& b) { return lexLess(b, a); });
  const std::size_t lowerCount = static_cast<std::size_t>(mid - pts);
  const std::size_t n = chainInPlace(pts, lowerCount, count);
  return emit(pts, n, hull);
}

}  // namespace

Status convexHullInPlace(Vec2* pts, std::size_t count, PolygonBase& hull) {
  hull.clear();
  if (count > 0 && pts == nullptr) return Status::kInvalidArgument;
  NAMO_TRY(copyNormalised(pts, count, pts));
  return hullOfNormalised(pts, count, hull);
}

Status convexHull(const Vec2* points, std::size_t count, HullWorkspace& workspace, PolygonBase& hull) {
  hull.clear();
  if (count > 0 && points == nullptr) return Status::kInvalidArgument;
  if (count > limits::kMaxHullInputPoints) return Status::kCapacityExceeded;
  NAMO_TRY(copyNormalised(points, count, workspace.points));
  return hullOfNormalised(workspace.points, count, hull);
}

Status convexHull(const Vec2* points, std::size_t count, PolygonBase& hull) {
  hull.clear();
  if (count > 0 && points == nullptr) return Status::kInvalidArgument;
  if (count > limits::kMaxSmallHullInput) return Status::kCapacityExceeded;
  Vec2 buffer[limits::kMaxSmallHullInput];
  NAMO_TRY(copyNormalised(points, count, buffer));
  return hullOfNormalised(buffer, count, hull);
}

Status sweptHull(const ConvexView& polygon, const Vec2& deltaA, const Vec2& deltaB, PolygonBase& hull) {
  hull.clear();
  if (2 * polygon.size() > limits::kMaxSmallHullInput) return Status::kCapacityExceeded;
  Vec2 points[limits::kMaxSmallHullInput];
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    points[2 * i] = polygon[i] + deltaA;
    points[2 * i + 1] = polygon[i] + deltaB;
  }
  return convexHull(points, 2 * polygon.size(), hull);
}

// --- BFP ---------------------------------------------------------------------

namespace {

struct Extent {
  double xMin;
  double xMax;
  double yMin;
  double yMax;
};

// One BFP pass with k strips; writes the hull into ws.chain, returns its size.
std::size_t bfpPass(const Vec2* pts, std::size_t count, const Extent& e, std::size_t k,
                    BfpWorkspace& ws) {
  // Slots 0 and k + 1: the lowest and highest point on x == xMin / x == xMax
  // (they make the extreme verticals exact); slots 1..k: the strips.
  for (std::size_t s = 0; s < k + 2; ++s) ws.used[s] = false;
  const double scale = static_cast<double>(k) / (e.xMax - e.xMin);
  auto put = [&](std::size_t s, const Vec2& p) {
    if (!ws.used[s]) {
      ws.used[s] = true;
      ws.low[s] = p;
      ws.high[s] = p;
      return;
    }
    // Ties in y keep the smaller x for low, larger x for high: the chain
    // order within a strip must stay (x, y) monotone.
    if (p.y < ws.low[s].y || (p.y == ws.low[s].y && p.x < ws.low[s].x)) ws.low[s] = p;
    if (p.y > ws.high[s].y || (p.y == ws.high[s].y && p.x > ws.high[s].x)) ws.high[s] = p;
  };
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2 p = pts[i];
    double f = std::floor((p.x - e.xMin) * scale);
    // Clamp before converting (NaN or out-of-range casts are undefined).
    if (!(f >= 0.0)) f = 0.0;
    if (f > static_cast<double>(k - 1)) f = static_cast<double>(k - 1);
    const std::size_t s = static_cast<std::size_t>(f) + 1;
    put(s, p);
    if (p.x == e.xMin) put(0, p);
    if (p.x == e.xMax) put(k + 1, p);
  }
  // Andrew's monotone chain over the candidates, fed straight from the slot
  // arrays: slots are x-ordered, and within a slot low and high go in
  // (x, y) order, so the lower feed is ascending and the upper descending.
  // The stack is ws.chain: at most one entry per point fed, 4 (k + 2).
  Vec2* st = ws.chain;
  std::size_t n = 0;
  std::size_t keep = 0;
  constexpr std::size_t kStack = sizeof(ws.chain) / sizeof(ws.chain[0]);
  auto feed = [&](const Vec2& p) {
    while (n > keep + 1 && orient2d(st[n - 2], st[n - 1], p) <= 0) --n;
    NAMO_ASSERT(n < kStack);
    if (n < kStack) st[n++] = p;
  };
  for (std::size_t s = 0; s < k + 2; ++s) {
    if (!ws.used[s]) continue;
    const bool lowFirst = lexLess(ws.low[s], ws.high[s]) || ws.low[s] == ws.high[s];
    feed(lowFirst ? ws.low[s] : ws.high[s]);
    feed(lowFirst ? ws.high[s] : ws.low[s]);
  }
  keep = n - 1;  // keep the lower chain, whose last point is the (x, y) maximum
  for (std::size_t s = k + 2; s-- > 0;) {
    if (!ws.used[s]) continue;
    const bool lowFirst = lexLess(ws.low[s], ws.high[s]) || ws.low[s] == ws.high[s];
    feed(lowFirst ? ws.high[s] : ws.low[s]);
    feed(lowFirst ? ws.low[s] : ws.high[s]);
  }
  // The upper feed ended at the (x, y) minimum, equal to st[0]: drop it.
  if (n > 1 && st[n - 1] == st[0]) --n;
  return n;
}

}  // namespace

Status approximateHull(const Vec2* points, std::size_t count, const BfpSettings& settings,
                       BfpWorkspace& workspace, PolygonBase& hull, BfpResult& result) {
  hull.clear();
  if (count > 0 && points == nullptr) return Status::kInvalidArgument;
  if (!(settings.relativeTolerance > 0.0) && !(settings.absoluteTolerance > 0.0)) {
    return Status::kInvalidArgument;
  }
  if (!std::isfinite(settings.relativeTolerance) || !std::isfinite(settings.absoluteTolerance)) {
    return Status::kInvalidArgument;
  }
  if (count > limits::kMaxHullInputPoints) return Status::kCapacityExceeded;
  if (count == 0) return Status::kDegenerate;
  Extent e{points[0].x, points[0].x, points[0].y, points[0].y};
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2 p = points[i];
    if (!isUsable(p)) return Status::kInvalidArgument;
    e.xMin = std::min(e.xMin, p.x);
    e.xMax = std::max(e.xMax, p.x);
    e.yMin = std::min(e.yMin, p.y);
    e.yMax = std::max(e.yMax, p.y);
  }
  const double dx = e.xMax - e.xMin;
  const double dy = e.yMax - e.yMin;
  if (!(dx > 0.0) || !(dy > 0.0)) return Status::kDegenerate;
  const double tolerance = settings.absoluteTolerance > 0.0
                               ? settings.absoluteTolerance
                               : settings.relativeTolerance * std::max(dx, dy);
  const double kWanted = std::ceil(dx / tolerance);
  std::size_t k = kWanted >= static_cast<double>(limits::kMaxBfpStrips)
                      ? limits::kMaxBfpStrips
                      : static_cast<std::size_t>(std::max(1.0, kWanted));
  for (;;) {
    const std::size_t n = bfpPass(points, count, e, k, workspace);
    if (n < 3) return Status::kDegenerate;  // all chosen points collinear
    if (n <= hull.capacity()) {
      NAMO_TRY(hull.assign(workspace.chain, n));
      result.strips = k;
      // Strip width, widened for the rounding of the strip index
      // (x - xMin) * scale: a few ulps of the coordinates.
      const double width = dx / static_cast<double>(k);
      const double mag = std::max(std::fabs(e.xMin), std::fabs(e.xMax));
      result.bound = width * (1.0 + 16.0 * kEpsilon) + 8.0 * kEpsilon * mag;
      return Status::kOk;
    }
    if (!settings.coarsenToFit || k == 1) return Status::kCapacityExceeded;
    k = k / 2;
  }
}

// --- growth -----------------------------------------------------------------

namespace {

inline Vec2 outwardNormal(const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len = norm(d);
  return {d.y / len, -d.x / len};
}

// Mitre point of unit normals n1, n2 (angle between them < 180 deg) at
// distance r: the intersection of the two tangent lines.
inline Vec2 mitre(const Vec2& n1, const Vec2& n2, double r) {
  const Vec2 s = n1 + n2;
  return s * (r / (1.0 + dot(n1, n2)));
}

}  // namespace

Status growConvexPolygon(const PolygonBase& convexCcw, double distance, PolygonBase& out) {
  out.clear();
  if (&convexCcw == &out) return Status::kInvalidArgument;
  if (!std::isfinite(distance) || distance < 0.0) return Status::kInvalidArgument;
  if (!isConvexCcw(convexCcw)) return Status::kInvalidArgument;
  const std::size_t n = convexCcw.size();
  if (distance == 0.0) return out.assign(convexCcw.data(), n);
  // A relative margin covers rounding of normals and sums.
  const double r = distance * (1.0 + 64.0 * kEpsilon);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& prev = convexCcw[(i + n - 1) % n];
    const Vec2& v = convexCcw[i];
    const Vec2& next = convexCcw[(i + 1) % n];
    const Vec2 n1 = outwardNormal(prev, v);
    const Vec2 n2 = outwardNormal(v, next);
    if (dot(n1, n2) >= 0.0) {
      // Exterior angle <= 90 deg: one mitre, at most r / cos 45 from v.
      if (out.pushBack(v + mitre(n1, n2, r)) != Status::kOk) {
        out.clear();
        return Status::kCapacityExceeded;
      }
    } else {
      // Up to 180 deg: split at the bisecting normal, two mitres of <= 90 deg.
      Vec2 m = n1 + n2;
      const double len = norm(m);
      m = len > 0.0 ? m * (1.0 / len) : Vec2{-n1.y, n1.x};  // 180 deg is impossible when strictly convex
      if (out.pushBack(v + mitre(n1, m, r)) != Status::kOk ||
          out.pushBack(v + mitre(m, n2, r)) != Status::kOk) {
        out.clear();
        return Status::kCapacityExceeded;
      }
    }
  }
  return Status::kOk;
}

// --- simplification ------------------------------------------------------------

Status simplifyConvex(const PolygonBase& convexCcw, double tolerance, PolygonBase& out) {
  out.clear();
  if (&convexCcw == &out) return Status::kInvalidArgument;
  if (!std::isfinite(tolerance) || tolerance < 0.0) return Status::kInvalidArgument;
  if (!isConvexCcw(convexCcw)) return Status::kInvalidArgument;
  const std::size_t n = convexCcw.size();
  // From each kept vertex a, jump to the farthest b such that every vertex
  // strictly between lies within tolerance of segment a b; vertex n is v0.
  auto runFits = [&](std::size_t a, std::size_t b) {
    const Vec2& pa = convexCcw[a % n];
    const Vec2& pb = convexCcw[b % n];
    for (std::size_t j = a + 1; j < b; ++j) {
      if (distancePointSegment(convexCcw[j % n], pa, pb) > tolerance) return false;
    }
    return true;
  };
  std::size_t a = 0;
  while (a < n) {
    if (out.pushBack(convexCcw[a]) != Status::kOk) {
      out.clear();
      return Status::kCapacityExceeded;
    }
    std::size_t b = a + 1;
    while (b + 1 <= n && runFits(a, b + 1)) ++b;
    a = b;
  }
  if (out.size() < 3) {
    // Only a sliver thinner than the tolerance is left: keep the input.
    out.clear();
    if (n > out.capacity()) return Status::kCapacityExceeded;
    return out.assign(convexCcw.data(), n);
  }
  return Status::kOk;
}

}  // namespace namo::geometry
