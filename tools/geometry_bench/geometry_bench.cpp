// Geometry figures for the planner's inner loops: per object the exact hull,
// the BFP hull and the C-space obstacle (200 and 2000 projected points, a
// furniture-like cloud: uniform in a 1.6 m x 0.8 m ellipse, rotated), mesh
// projection plus contact points, and convex-convex intersection tests
// (libccd GJK / MPR against the exact SAT) on C-space-sized polygons.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/common/dmath.hpp"
#include "core/geometry/hull.hpp"
#include "core/geometry/intersect.hpp"
#include "core/geometry/mesh.hpp"
#include "core/geometry/minkowski.hpp"
#include "tests/geometry/geometry_fixtures.hpp"

namespace namo::geometry {
namespace {

HullWorkspace g_hullWs;
BfpWorkspace g_bfpWs;
MeshWorkspace g_meshWs;

std::vector<Vec2> objectCloud(std::size_t n, std::uint64_t seed) {
  test::Rng rng(seed);
  std::vector<Vec2> pts;
  const Pose2 T{2.0, 1.5, 0.4};
  while (pts.size() < n) {
    const Vec2 p = rng.inBox(-1.0, 1.0);
    if (dot(p, p) <= 1.0) pts.push_back(T.apply({0.8 * p.x, 0.4 * p.y}));
  }
  return pts;
}

void BM_ExactHull(benchmark::State& state) {
  const auto pts = objectCloud(static_cast<std::size_t>(state.range(0)), 1);
  Polygon hull;
  for (auto _ : state) {
    benchmark::DoNotOptimize(convexHull(pts.data(), pts.size(), g_hullWs, hull));
    benchmark::ClobberMemory();
  }
  state.counters["hull_vertices"] = static_cast<double>(hull.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ExactHull)->Arg(200)->Arg(2000);

void BM_BfpHull(benchmark::State& state) {
  const auto pts = objectCloud(static_cast<std::size_t>(state.range(0)), 1);
  Polygon hull;
  BfpResult res;
  for (auto _ : state) {
    benchmark::DoNotOptimize(approximateHull(pts.data(), pts.size(), BfpSettings{}, g_bfpWs, hull, res));
    benchmark::ClobberMemory();
  }
  state.counters["hull_vertices"] = static_cast<double>(hull.size());
  state.counters["strips"] = static_cast<double>(res.strips);
  state.counters["bound_mm"] = res.bound * 1e3;
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_BfpHull)->Arg(200)->Arg(2000);

void BM_Minkowski(benchmark::State& state) {
  const auto pts = objectCloud(static_cast<std::size_t>(state.range(0)), 1);
  Polygon hull;
  BfpResult res;
  if (approximateHull(pts.data(), pts.size(), BfpSettings{}, g_bfpWs, hull, res) != common::Status::kOk) {
    state.SkipWithError("bfp failed");
    return;
  }
  CSpacePolygon cspace;
  MinkowskiResult mk;
  for (auto _ : state) {
    benchmark::DoNotOptimize(minkowskiDisc(hull, MinkowskiSettings{}, cspace, mk));
    benchmark::ClobberMemory();
  }
  state.counters["in_vertices"] = static_cast<double>(hull.size());
  state.counters["out_vertices"] = static_cast<double>(cspace.size());
  state.counters["over_mm"] = mk.maxOverApproximation * 1e3;
}
BENCHMARK(BM_Minkowski)->Arg(200)->Arg(2000);

// Adaptive arcs (maxSegmentAngle = pi / 8): fewer vertices on smooth hulls.
void BM_MinkowskiAdaptive(benchmark::State& state) {
  const auto pts = objectCloud(static_cast<std::size_t>(state.range(0)), 1);
  Polygon hull;
  BfpResult res;
  if (approximateHull(pts.data(), pts.size(), BfpSettings{}, g_bfpWs, hull, res) != common::Status::kOk) {
    state.SkipWithError("bfp failed");
    return;
  }
  CSpacePolygon cspace;
  MinkowskiResult mk;
  MinkowskiSettings s;
  s.maxSegmentAngle = common::kPi / 8.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(minkowskiDisc(hull, s, cspace, mk));
    benchmark::ClobberMemory();
  }
  state.counters["in_vertices"] = static_cast<double>(hull.size());
  state.counters["out_vertices"] = static_cast<double>(cspace.size());
  state.counters["over_mm"] = mk.maxOverApproximation * 1e3;
}
BENCHMARK(BM_MinkowskiAdaptive)->Arg(200)->Arg(2000);

// The per-object pipeline of a world-model update: BFP hull, grow by its
// bound into the robot radius, C-space obstacle. Exact hull for comparison.
void BM_ObjectPipelineBfp(benchmark::State& state) {
  const auto pts = objectCloud(static_cast<std::size_t>(state.range(0)), 1);
  Polygon hull;
  BfpResult res;
  CSpacePolygon cspace;
  MinkowskiResult mk;
  for (auto _ : state) {
    benchmark::DoNotOptimize(approximateHull(pts.data(), pts.size(), BfpSettings{}, g_bfpWs, hull, res));
    MinkowskiSettings s;
    s.robotRadius = 0.3 + res.bound;
    benchmark::DoNotOptimize(minkowskiDisc(hull, s, cspace, mk));
    benchmark::ClobberMemory();
  }
  state.counters["out_vertices"] = static_cast<double>(cspace.size());
}
BENCHMARK(BM_ObjectPipelineBfp)->Arg(200)->Arg(2000);

void BM_ObjectPipelineExact(benchmark::State& state) {
  const auto pts = objectCloud(static_cast<std::size_t>(state.range(0)), 1);
  Polygon hull;
  CSpacePolygon cspace;
  MinkowskiResult mk;
  for (auto _ : state) {
    benchmark::DoNotOptimize(convexHull(pts.data(), pts.size(), g_hullWs, hull));
    benchmark::DoNotOptimize(minkowskiDisc(hull, MinkowskiSettings{}, cspace, mk));
    benchmark::ClobberMemory();
  }
  state.counters["out_vertices"] = static_cast<double>(cspace.size());
}
BENCHMARK(BM_ObjectPipelineExact)->Arg(200)->Arg(2000);

void BM_ProjectMeshAndContacts(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  test::Rng rng(9);
  std::vector<Vec3> mesh;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = rng.inBox(-1.0, 1.0);
    mesh.push_back({0.8 * p.x, 0.4 * p.y, rng.uniform(0.0, 1.2)});
  }
  const Pose3 T = Pose3::fromPose2({2.0, 1.5, 0.4}, 0.0);
  Polygon hull;
  ContactPoints contacts;
  MeshProjectionResult res;
  for (auto _ : state) {
    benchmark::DoNotOptimize(projectMeshHull(mesh.data(), n, T, MeshProjectionSettings{}, g_meshWs, hull, res));
    benchmark::DoNotOptimize(contactPoints(hull, mesh.data(), n, T, ContactSettings{}, g_meshWs, contacts));
    benchmark::ClobberMemory();
  }
  state.counters["contacts"] = static_cast<double>(contacts.size());
}
BENCHMARK(BM_ProjectMeshAndContacts)->Arg(200)->Arg(2000);

// 256 pairs of C-space-sized polygons (hull of 30 points grown by 0.3 m, 4
// segments per arc), about half intersecting.
struct Pairs {
  std::vector<CSpacePolygon> a;
  std::vector<CSpacePolygon> b;
  int intersecting = 0;
};

const Pairs& pairs() {
  static const Pairs p = [] {
    Pairs out;
    test::Rng rng(17);
    for (int i = 0; i < 256; ++i) {
      CSpacePolygon ca;
      CSpacePolygon cb;
      MinkowskiResult mk;
      const Polygon a = test::randomConvexPolygon(rng, 30, 0.5);
      const Polygon b = test::randomConvexPolygon(rng, 8, 0.4, rng.inBox(-1.6, 1.6));
      (void)minkowskiDisc(a, MinkowskiSettings{}, ca, mk);
      out.a.push_back(ca);
      cb = b;
      out.b.push_back(cb);
      out.intersecting += intersectSat(ca, out.b.back()) ? 1 : 0;
    }
    return out;
  }();
  return p;
}

template <int kMethod>
void BM_Intersect(benchmark::State& state) {
  const Pairs& p = pairs();
  std::size_t i = 0;
  int hits = 0;
  for (auto _ : state) {
    bool r = false;
    if (kMethod == 0) r = intersectCcd(p.a[i], p.b[i], {CcdMethod::kGjk, 100, 1e-9});
    if (kMethod == 1) r = intersectCcd(p.a[i], p.b[i], {CcdMethod::kMpr, 100, 1e-9});
    if (kMethod == 2) r = intersectSat(p.a[i], p.b[i]);
    hits += r ? 1 : 0;
    benchmark::DoNotOptimize(r);
    i = (i + 1) & 255;
  }
  benchmark::DoNotOptimize(hits);
  state.counters["a_vertices"] = static_cast<double>(p.a[0].size());
  state.counters["intersecting_pct"] = 100.0 * p.intersecting / 256.0;
}
BENCHMARK_TEMPLATE(BM_Intersect, 0)->Name("BM_IntersectGjk");
BENCHMARK_TEMPLATE(BM_Intersect, 1)->Name("BM_IntersectMpr");
BENCHMARK_TEMPLATE(BM_Intersect, 2)->Name("BM_IntersectSat");

void BM_ContainsPoint(benchmark::State& state) {
  const Pairs& p = pairs();
  test::Rng rng(3);
  std::vector<Vec2> q;
  for (int i = 0; i < 256; ++i) q.push_back(rng.inBox(-1.0, 1.0));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(containsPoint(p.a[i], q[i]));
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_ContainsPoint);

}  // namespace
}  // namespace namo::geometry

BENCHMARK_MAIN();
