// Cross-target determinism: a hash of every geometry output on fixed inputs.
// The same constant must hold on x86-64, aarch64 (qemu) and Cortex-M7. If a
// change alters outputs on purpose, update kGolden and say why in the commit.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <memory>

#include "core/common/hash.hpp"
#include "core/geometry/hull.hpp"
#include "core/geometry/intersect.hpp"
#include "core/geometry/mesh.hpp"
#include "core/geometry/minkowski.hpp"
#include "tests/geometry/geometry_fixtures.hpp"

namespace namo::geometry {
namespace {

using common::Status;

constexpr std::uint64_t kGolden = 0xcda2f6b3fc2b4dccULL;

void addPolygon(common::Hash64& h, const PolygonBase& p) {
  h.addU64(p.size());
  for (const Vec2& v : p) {
    h.add(v.x);
    h.add(v.y);
  }
}

TEST(GeometryDeterminism, GoldenHashOfOutputs) {
  common::Hash64 h;
  test::Rng rng(0x5eed);
  auto hullWs = std::make_unique<HullWorkspace>();
  auto bfpWs = std::make_unique<BfpWorkspace>();
  auto meshWs = std::make_unique<MeshWorkspace>();
  Vec2 pts[600];
  common::FixedVector<Vec2, 1024> hull;
  Polygon approx;
  CSpacePolygon cspace;
  CSpacePolygon grown;
  for (int set = 0; set < 20; ++set) {
    const std::size_t n = 50 + 25 * static_cast<std::size_t>(set);
    for (std::size_t i = 0; i < n; ++i) {
      // Rotated ellipse-ish clouds: the hull, BFP and C-space see varied angles.
      const Vec2 p = rng.inBox(-1.0, 1.0);
      pts[i] = Pose2{0.1 * set, -0.2 * set, 0.37 * set}.apply({1.5 * p.x, 0.6 * p.y});
    }
    h.addU64(static_cast<std::uint64_t>(convexHull(pts, n, *hullWs, hull)));
    addPolygon(h, hull);
    BfpResult bfp;
    h.addU64(static_cast<std::uint64_t>(approximateHull(pts, n, BfpSettings{}, *bfpWs, approx, bfp)));
    addPolygon(h, approx);
    h.add(bfp.bound);
    h.addU64(bfp.strips);
    MinkowskiResult mk;
    h.addU64(static_cast<std::uint64_t>(minkowskiDisc(approx, MinkowskiSettings{}, cspace, mk)));
    addPolygon(h, cspace);
    h.add(mk.maxOverApproximation);
    h.addU64(static_cast<std::uint64_t>(growConvexPolygon(approx, bfp.bound, grown)));
    addPolygon(h, grown);
    h.add(signedArea(hull));
    const Vec2 c = centroid(hull);
    h.add(c.x);
    h.add(c.y);
    h.add(signedDistance(cspace, {0.3, -0.2}));
  }
  // Intersections of clearly overlapping or clearly apart pairs (libccd's
  // own arithmetic is not compiled with our flags, so no near-touching pairs).
  for (int pair = 0; pair < 200; ++pair) {
    // One draw per statement: argument evaluation order is unspecified and
    // differs between GCC and Clang.
    const std::size_t na = 3 + rng.below(12);
    const Polygon a = test::randomConvexPolygon(rng, na, 0.5);
    const std::size_t nb = 3 + rng.below(12);
    const Vec2 cb = rng.inBox(-1.5, 1.5);
    const Polygon b = test::randomConvexPolygon(rng, nb, 0.5, cb);
    const double gap = convexDistance(a, b);
    h.add(gap);
    const bool sat = intersectSat(a, b);
    h.addU64(sat ? 1 : 0);
    if (gap > 1e-3 || (sat && signedDistance(b, centroid(a)) < -1e-3)) {
      h.addU64(intersectCcd(a, b, {CcdMethod::kGjk, 100, 1e-9}) ? 1 : 0);
    }
  }
  // Mesh projection and contacts of a fixed ring mesh.
  Vec3 mesh[200];
  for (int i = 0; i < 200; ++i) {
    const double a = 0.0314159 * i;
    mesh[i] = {0.6 * common::dcos(a), 0.4 * common::dsin(a), 0.1 * (i % 11)};
  }
  const Pose3 T = Pose3::fromPose2({3.0, -1.0, 0.9}, 0.05);
  MeshProjectionResult pr;
  h.addU64(static_cast<std::uint64_t>(projectMeshHull(mesh, 200, T, MeshProjectionSettings{}, *meshWs, approx, pr)));
  addPolygon(h, approx);
  h.add(pr.bound);
  ContactPoints contacts;
  h.addU64(static_cast<std::uint64_t>(contactPoints(approx, mesh, 200, T, ContactSettings{}, *meshWs, contacts)));
  h.addU64(contacts.size());
  for (const Vec3& v : contacts) {
    h.add(v.x);
    h.add(v.y);
    h.add(v.z);
  }
  std::printf("geometry determinism hash 0x%016" PRIx64 "\n", h.value());
  EXPECT_EQ(h.value(), kGolden);
}

}  // namespace
}  // namespace namo::geometry
