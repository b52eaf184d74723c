// Exact and BFP hulls against Debian's Qhull (libqhull_r) on 10,000+ seeded
// point sets, among them degenerate ones. HOST_ONLY: Qhull is a reference
// used by this test only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "core/geometry/hull.hpp"
#include "core/geometry/predicates.hpp"
#include "tests/geometry/test_random.hpp"

namespace namo::geometry {
namespace {

using common::Status;

// Qhull's hull vertices of pts, or false when Qhull reports an error (flat
// or too few points).
bool qhullVertices(const std::vector<Vec2>& pts, std::vector<Vec2>& out) {
  out.clear();
  std::vector<coordT> coords;
  for (const Vec2& p : pts) {
    coords.push_back(p.x);
    coords.push_back(p.y);
  }
  qhT qhData;
  qhT* qh = &qhData;
  FILE* devnull = std::fopen("/dev/null", "w");
  qh_zero(qh, devnull);
  char options[] = "qhull";
  const int exitCode = qh_new_qhull(qh, 2, static_cast<int>(pts.size()), coords.data(), False,
                                    options, nullptr, devnull);
  if (exitCode == 0) {
    vertexT* vertex = nullptr;
    FORALLvertices {
      const int id = qh_pointid(qh, vertex->point);
      out.push_back(pts[static_cast<std::size_t>(id)]);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0;
  int totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(devnull);
  return exitCode == 0;
}

enum Family { kUniform, kGaussian, kCircle, kGrid, kCollinear, kSame, kTiny, kNearLine,
              kClusters, kFar, kDuplicates, kSliver, kFamilyCount };
const char* const kFamilyNames[] = {"uniform", "gaussian", "circle", "grid", "collinear", "same",
                                    "tiny", "near_line", "clusters", "far", "duplicates", "sliver"};

std::vector<Vec2> makeSet(test::Rng& rng, int family) {
  const std::size_t n = 3 + rng.below(family == kCircle ? 120 : 500);
  std::vector<Vec2> pts(n);
  const Vec2 centre = rng.inBox(-5.0, 5.0);
  for (std::size_t i = 0; i < n; ++i) {
    Vec2& p = pts[i];
    switch (family) {
      case kUniform: p = centre + rng.inBox(-1.0, 1.0); break;
      case kGaussian: {
        double g[2];
        for (double& v : g) {  // Irwin-Hall approximation of a normal
          v = -6.0;
          for (int j = 0; j < 12; ++j) v += rng.uniform();
        }
        p = centre + Vec2{g[0], 0.3 * g[1]};
        break;
      }
      case kCircle: {
        double s = 0.0;
        double c = 0.0;
        common::dsincos(rng.uniform(0.0, common::kTwoPi), &s, &c);
        p = centre + Vec2{c, s} * 0.7;
        break;
      }
      case kGrid:
        p = {0.25 * static_cast<double>(rng.below(9)), 0.5 * static_cast<double>(rng.below(4))};
        break;
      case kCollinear: {
        const double t = static_cast<double>(rng.below(1000));
        p = {1.0 + 0.5 * t, -2.0 + 0.25 * t};
        break;
      }
      case kSame: p = {0.1, 0.2}; break;
      case kTiny: p = Vec2{1.0, 1.0} + rng.inBox(0.0, 1e-6); break;
      case kNearLine: {
        const double t = rng.uniform(0.0, 3.0);
        p = {t, 0.5 * t + rng.uniform(-1e-3, 1e-3)};
        break;
      }
      case kClusters: {
        const Vec2 c3[3] = {{0, 0}, {2, 0.5}, {1, 3}};
        p = c3[rng.below(3)] + rng.inBox(-1e-4, 1e-4);
        break;
      }
      case kFar: p = Vec2{1e5, -2e5} + rng.inBox(-3.0, 3.0); break;
      case kSliver: {  // a line with 1e-11 noise: at Qhull's roundoff scale
        const double t = rng.uniform(0.0, 2.0);
        p = {t, 1.0 - 0.7 * t + rng.uniform(-1e-11, 1e-11)};
        break;
      }
      default:  // a few distinct points, each repeated many times
        p = i < 4 ? centre + rng.inBox(-1.0, 1.0) : pts[rng.below(4)];
        break;
    }
  }
  return pts;
}

TEST(HullVsQhull, TenThousandSeededSets) {
  const std::uint64_t seed = 20071029;  // printed for reproduction
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  test::Rng rng(seed);
  auto ws = std::make_unique<HullWorkspace>();
  auto bfpWs = std::make_unique<BfpWorkspace>();
  common::FixedVector<Vec2, 1024> hull;
  common::FixedVector<Vec2, 1024> approx;
  std::vector<Vec2> qv;
  int sets[kFamilyCount] = {};
  int bothOk[kFamilyCount] = {};
  int sameVertices[kFamilyCount] = {};
  int bothDegenerate[kFamilyCount] = {};
  int mergedByQhull[kFamilyCount] = {};
  int bfpChecked = 0;
  double worstRatio = 0.0;
  const int kSets = 12000;
  for (int trial = 0; trial < kSets; ++trial) {
    const int family = trial % kFamilyCount;
    const std::vector<Vec2> pts = makeSet(rng, family);
    ++sets[family];
    const Status st = convexHull(pts.data(), pts.size(), *ws, hull);
    const bool qok = qhullVertices(pts, qv);
    SCOPED_TRACE(testing::Message() << "trial " << trial << " family " << kFamilyNames[family]);
    if (family == kCollinear || family == kSame) {
      ASSERT_EQ(st, Status::kDegenerate);
      ASSERT_FALSE(qok);  // Qhull: initial simplex is flat
      ++bothDegenerate[family];
      continue;
    }
    if (!qok) {
      // Qhull gave up (precision); ours must still be a valid hull.
      ASSERT_TRUE(st == Status::kOk || st == Status::kDegenerate);
      if (st == Status::kDegenerate) ++bothDegenerate[family];
      continue;
    }
    ASSERT_EQ(st, Status::kOk);
    ++bothOk[family];
    ASSERT_TRUE(isConvexCcw(hull));
    // Qhull's vertices are input points: each must be inside ours, exactly.
    for (const Vec2& v : qv) ASSERT_TRUE(containsPoint(hull, v));
    // Ours are input points too; Qhull may merge a nearly collinear vertex
    // away, but never by more than its roundoff.
    bool same = qv.size() == hull.size();
    common::FixedVector<Vec2, 1024> qpoly;
    ASSERT_EQ(convexHullInPlace(qv.data(), qv.size(), qpoly), Status::kOk);
    double scale = 1.0;
    for (const Vec2& v : hull) scale = std::max(scale, std::max(std::fabs(v.x), std::fabs(v.y)));
    double perimeter = 0.0;
    for (std::size_t i = 0; i < hull.size(); ++i) perimeter += norm(hull[(i + 1) % hull.size()] - hull[i]);
    for (const Vec2& v : hull) {
      bool found = false;
      for (const Vec2& q : qpoly) found = found || (q == v);
      if (!found) {
        ++mergedByQhull[family];
        ASSERT_LE(signedDistance(qpoly, v), 1e-12 * scale) << "vertex Qhull dropped is too far";
      }
      same = same && found;
    }
    if (same) ++sameVertices[family];
    const double qa = signedArea(qpoly);
    const double a = signedArea(hull);
    ASSERT_NEAR(a, qa, 1e-9 * std::fabs(a) + 1e-12 * scale * perimeter) << "area";
    // Every input point is inside our hull, exactly.
    for (const Vec2& p : pts) ASSERT_TRUE(containsPoint(hull, p));

    // BFP on the same set: within its bound of every point.
    BfpResult res;
    const Status bst = approximateHull(pts.data(), pts.size(), BfpSettings{}, *bfpWs, approx, res);
    ASSERT_TRUE(bst == Status::kOk || bst == Status::kDegenerate);
    if (bst != Status::kOk) continue;
    ++bfpChecked;
    for (const Vec2& v : approx) ASSERT_TRUE(containsPoint(hull, v));
    for (const Vec2& p : pts) {
      const double d = signedDistance(approx, p);
      ASSERT_LE(d, res.bound);
      if (res.bound > 0.0) worstRatio = std::max(worstRatio, d / res.bound);
    }
  }
  int total = 0;
  for (int f = 0; f < kFamilyCount; ++f) {
    std::printf("%-11s sets %4d  both ok %4d  same vertex set %4d  both degenerate %4d  "
                "our vertices Qhull merged away %d\n",
                kFamilyNames[f], sets[f], bothOk[f], sameVertices[f], bothDegenerate[f],
                mergedByQhull[f]);
    total += sets[f];
  }
  std::printf("BFP checked on %d sets; worst distance / bound %.3f\n", bfpChecked, worstRatio);
  EXPECT_GE(total, 10000);
  EXPECT_GT(bfpChecked, 7000);
  // Well-conditioned families must match Qhull's vertex set exactly.
  EXPECT_EQ(sameVertices[kUniform], bothOk[kUniform]);
  EXPECT_EQ(sameVertices[kGrid], bothOk[kGrid]);
  EXPECT_EQ(sameVertices[kCircle], bothOk[kCircle]);
}

}  // namespace
}  // namespace namo::geometry
