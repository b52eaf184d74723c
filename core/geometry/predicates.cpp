#include "core/geometry/predicates.hpp"

#include <cmath>

namespace namo::geometry {
namespace {

// Error-free transformations (Knuth, Dekker; as in Shewchuk's predicates).
// Plain IEEE double arithmetic: exact because -ffp-contract=off forbids fusing.
constexpr double kEpsilon = 1.1102230246251565e-16;  // 2^-53
constexpr double kSplitter = 134217729.0;            // 2^27 + 1
// Shewchuk's ccwerrboundA: |det - exact| <= bound * (|l| + |r|).
constexpr double kCcwErrBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;

inline void twoSum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  const double av = s - bv;
  e = (a - av) + (b - bv);
}

inline void split(double a, double& hi, double& lo) {
  const double c = kSplitter * a;
  const double big = c - a;
  hi = c - big;
  lo = a - hi;
}

inline void twoProduct(double a, double b, double& p, double& e) {
  p = a * b;
  double ah = 0.0;
  double al = 0.0;
  double bh = 0.0;
  double bl = 0.0;
  split(a, ah, al);
  split(b, bh, bl);
  e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}

// Adds b to the nonoverlapping expansion e[0..n) (increasing magnitude),
// dropping zeros; returns the new length (at most n + 1).
inline int growExpansion(double* e, int n, double b) {
  double q = b;
  int out = 0;
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    double h = 0.0;
    twoSum(q, e[i], s, h);
    q = s;
    if (h != 0.0) e[out++] = h;
  }
  if (q != 0.0 || out == 0) e[out++] = q;
  return out;
}

int orientExact(const Vec2& a, const Vec2& b, const Vec2& c) {
  // det = ax*by - ax*cy - cx*by - ay*bx + ay*cx + cy*bx, every product exact
  // as two doubles, summed into one exact expansion.
  const double f[6][2] = {{a.x, b.y}, {-a.x, c.y}, {-c.x, b.y},
                          {-a.y, b.x}, {a.y, c.x}, {c.y, b.x}};
  double e[13] = {};
  int n = 0;
  for (const auto& term : f) {
    double p = 0.0;
    double err = 0.0;
    twoProduct(term[0], term[1], p, err);
    n = growExpansion(e, n, err);
    n = growExpansion(e, n, p);
  }
  // Nonoverlapping expansion: its sign is that of its largest component.
  const double top = e[n - 1];
  return top > 0.0 ? 1 : (top < 0.0 ? -1 : 0);
}

}  // namespace

int orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double left = (a.x - c.x) * (b.y - c.y);
  const double right = (a.y - c.y) * (b.x - c.x);
  const double det = left - right;
  double sum = 0.0;
  if (left > 0.0) {
    if (right <= 0.0) return det > 0.0 ? 1 : (det < 0.0 ? -1 : 0);
    sum = left + right;
  } else if (left < 0.0) {
    if (right >= 0.0) return det > 0.0 ? 1 : (det < 0.0 ? -1 : 0);
    sum = -left - right;
  } else {
    return det > 0.0 ? 1 : (det < 0.0 ? -1 : 0);
  }
  const double bound = kCcwErrBound * sum;
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return orientExact(a, b, c);
}

}  // namespace namo::geometry
