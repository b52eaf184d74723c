#include "core/geometry/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "tests/support/alloc_counter.hpp"

namespace namo::geometry {
namespace {

using common::Status;

// A 1.0 x 0.5 box, 1.2 m tall, model origin at its floor corner; vertices on
// rings around its sides every 0.1 m at heights 0, 0.3, 0.6, 0.9, 1.2.
std::vector<Vec3> boxRings() {
  std::vector<Vec3> v;
  const double heights[] = {0.0, 0.3, 0.6, 0.9, 1.2};
  for (double z : heights) {
    for (int i = 0; i < 10; ++i) v.push_back({0.1 * i, 0.0, z});
    for (int i = 0; i < 5; ++i) v.push_back({1.0, 0.1 * i, z});
    for (int i = 0; i < 10; ++i) v.push_back({1.0 - 0.1 * i, 0.5, z});
    for (int i = 0; i < 5; ++i) v.push_back({0.0, 0.5 - 0.1 * i, z});
  }
  return v;
}

TEST(ProjectMeshHull, PosedBoxGivesItsRotatedFootprint) {
  const std::vector<Vec3> mesh = boxRings();
  auto ws = std::make_unique<MeshWorkspace>();
  const Pose2 T_world_model{2.0, 1.0, 0.3};
  const Vec2 corner = T_world_model.apply({1.0, 0.5});
  for (bool approximate : {false, true}) {
    for (double tol : {0.0, 1e-4}) {
      MeshProjectionSettings settings;
      settings.approximate = approximate;
      settings.simplifyTolerance = tol;
      Polygon hull;
      MeshProjectionResult res;
      ASSERT_EQ(projectMeshHull(mesh.data(), mesh.size(), T_world_model, 0.0, settings, *ws, hull, res),
                Status::kOk);
      EXPECT_NEAR(signedArea(hull), 0.5, 1e-12);
      bool found = false;
      for (const Vec2& v : hull) found = found || norm(v - corner) < 1e-12;
      EXPECT_TRUE(found);
      if (tol > 0.0) {
        // Simplified: the four corners only.
        EXPECT_EQ(hull.size(), 4u);
      } else {
        // Side vertices collinear in the model frame are not exactly
        // collinear once rotated (rounding): the exact hull keeps some.
        EXPECT_GE(hull.size(), 4u);
      }
      if (!approximate) {
        EXPECT_EQ(res.bound, tol);
      } else {
        EXPECT_GT(res.bound, tol);
      }
      for (const Vec3& v : mesh) {
        EXPECT_LE(signedDistance(hull, T_world_model.apply(v.xy())), res.bound);
      }
    }
  }
}

TEST(ProjectMeshHull, AxisAlignedBoxDropsCollinearSideVertices) {
  const std::vector<Vec3> mesh = boxRings();
  auto ws = std::make_unique<MeshWorkspace>();
  for (bool approximate : {false, true}) {
    MeshProjectionSettings settings;
    settings.approximate = approximate;
    Polygon hull;
    MeshProjectionResult res;
    ASSERT_EQ(projectMeshHull(mesh.data(), mesh.size(), Pose2{}, 0.0, settings, *ws, hull, res),
              Status::kOk);
    ASSERT_EQ(hull.size(), 4u);
    EXPECT_EQ(hull[0], (Vec2{0.0, 0.0}));
    EXPECT_EQ(hull[2], (Vec2{1.0, 0.5}));
  }
}

TEST(ProjectMeshHull, TiltedPoseUsesAllThreeAxes) {
  // Lying on its side (rotation about x by 90 deg): the 1.2 m height becomes y.
  const std::vector<Vec3> mesh = boxRings();
  auto ws = std::make_unique<MeshWorkspace>();
  Pose3 T;
  T.r[1][1] = 0.0;
  T.r[1][2] = -1.0;
  T.r[2][1] = 1.0;
  T.r[2][2] = 0.0;
  Polygon hull;
  MeshProjectionResult res;
  MeshProjectionSettings exact;
  exact.approximate = false;
  ASSERT_EQ(projectMeshHull(mesh.data(), mesh.size(), T, exact, *ws, hull, res), Status::kOk);
  EXPECT_NEAR(signedArea(hull), 1.2, 1e-12);
}

TEST(ProjectMeshHull, BadInput) {
  auto ws = std::make_unique<MeshWorkspace>();
  Polygon hull;
  MeshProjectionResult res;
  std::vector<Vec3> mesh = boxRings();
  mesh[3].z = std::nan("");
  EXPECT_EQ(projectMeshHull(mesh.data(), mesh.size(), Pose3{}, MeshProjectionSettings{}, *ws, hull, res),
            Status::kInvalidArgument);
  std::vector<Vec3> big(limits::kMaxMeshVertices + 1);
  EXPECT_EQ(projectMeshHull(big.data(), big.size(), Pose3{}, MeshProjectionSettings{}, *ws, hull, res),
            Status::kCapacityExceeded);
  const Vec3 vertical[] = {{0, 0, 0}, {0, 0, 1}, {0, 0, 2}};
  EXPECT_EQ(projectMeshHull(vertical, 3, Pose3{}, MeshProjectionSettings{}, *ws, hull, res),
            Status::kDegenerate);
}

TEST(ContactPoints, EveryTwentyCentimetresInTheHeightBand) {
  const std::vector<Vec3> mesh = boxRings();
  auto ws = std::make_unique<MeshWorkspace>();
  const Pose2 T2{2.0, 1.0, 0.3};
  const Pose3 T = Pose3::fromPose2(T2, 0.0);
  Polygon hull;
  MeshProjectionResult res;
  MeshProjectionSettings exact;
  exact.approximate = false;
  ASSERT_EQ(projectMeshHull(mesh.data(), mesh.size(), T, exact, *ws, hull, res), Status::kOk);
  ContactPoints contacts;
  ASSERT_EQ(contactPoints(hull, mesh.data(), mesh.size(), T, ContactSettings{}, *ws, contacts),
            Status::kOk);
  // Perimeter 3.0 m at 0.2 m: 15 reference points (3.0 / 0.2 may round up
  // to 16 when the perimeter is a hair above 3.0).
  ASSERT_GE(contacts.size(), 15u);
  ASSERT_LE(contacts.size(), 16u);
  for (const Vec3& c : contacts) {
    EXPECT_TRUE(c.z == 0.6 || std::fabs(c.z - 0.6) < 1e-12 || std::fabs(c.z - 0.9) < 1e-12);
    // Ring vertices every 0.1 m on the outline: the nearest is within 5 cm
    // of the reference point and on the outline.
    EXPECT_LT(std::fabs(signedDistance(hull, c.xy())), 1e-9);
  }
  // The first reference point is the start vertex: its contact sits on it.
  EXPECT_LT(norm(contacts[0].xy() - hull[0]), 1e-9);
  // Ties between the 0.6 and 0.9 rings keep the lower mesh index (0.6 ring).
  EXPECT_NEAR(contacts[0].z, 0.6, 1e-12);
  // Consecutive contacts 0.2 m apart along the outline.
  EXPECT_NEAR(norm(contacts[1].xy() - contacts[0].xy()), 0.2, 1e-9);

  ContactSettings none;
  none.minHeight = 2.0;
  none.maxHeight = 3.0;
  EXPECT_EQ(contactPoints(hull, mesh.data(), mesh.size(), T, none, *ws, contacts), Status::kNotFound);
  ContactSettings dense;
  dense.spacing = 0.01;
  EXPECT_EQ(contactPoints(hull, mesh.data(), mesh.size(), T, dense, *ws, contacts),
            Status::kCapacityExceeded);
  ContactSettings bad;
  bad.minHeight = 1.5;
  EXPECT_EQ(contactPoints(hull, mesh.data(), mesh.size(), T, bad, *ws, contacts),
            Status::kInvalidArgument);
  bad = ContactSettings{};
  bad.startVertex = 9;
  EXPECT_EQ(contactPoints(hull, mesh.data(), mesh.size(), T, bad, *ws, contacts),
            Status::kInvalidArgument);
}

TEST(ContactPoints, StartVertexShiftsTheWalk) {
  const std::vector<Vec3> mesh = boxRings();
  auto ws = std::make_unique<MeshWorkspace>();
  const Pose3 T = Pose3::fromPose2({0.0, 0.0, 0.0}, 0.0);
  Polygon hull;
  MeshProjectionResult res;
  ASSERT_EQ(projectMeshHull(mesh.data(), mesh.size(), T, MeshProjectionSettings{}, *ws, hull, res),
            Status::kOk);
  ContactSettings s;
  s.startVertex = 2;
  ContactPoints contacts;
  ASSERT_EQ(contactPoints(hull, mesh.data(), mesh.size(), T, s, *ws, contacts), Status::kOk);
  EXPECT_LT(norm(contacts[0].xy() - hull[2]), 1e-9);
}

struct UprightCase {
  Pose2 pose;
  double z;
};

// The cached path (hull and columns prepared once in the model frame, placed
// per pose) against the direct one (the whole mesh posed) for rotated and
// translated poses. z = -0.35 puts two rings (0.9 and 1.2 m) in the band, so
// a column has two in-band vertices and the lowest id must win; yaw 0 and
// pi/2 make equal distances (ties between columns).
TEST(UprightMesh, CachedHullAndContactsMatchTheDirectComputation) {
  const std::vector<Vec3> mesh = boxRings();
  auto ws = std::make_unique<MeshWorkspace>();
  common::FixedVector<std::uint16_t, 512> ids;
  common::FixedVector<MeshColumn, 128> columns;
  ASSERT_EQ(buildMeshColumns(mesh.data(), mesh.size(), ids, columns), Status::kOk);
  EXPECT_EQ(ids.size(), mesh.size());
  EXPECT_EQ(columns.size(), mesh.size() / 5);  // five rings over the same x-y
  const UprightCase cases[] = {{{2.0, 1.0, 0.3}, 0.0},    {{-3.5, 7.25, 2.9}, 0.0}, {{0.4, -1.2, -1.1}, -0.35},
                               {{1.0, 1.0, 0.0}, -0.35},  {{5.0, -2.0, common::kPi / 2.0}, 0.02}};
  for (bool approximate : {false, true}) {
    MeshProjectionSettings settings;
    settings.approximate = approximate;
    settings.simplifyTolerance = approximate ? 1e-4 : 0.0;
    UprightHull prepared;
    ASSERT_EQ(prepareUprightHull(mesh.data(), mesh.size(), settings, *ws, prepared), Status::kOk);
    EXPECT_NEAR(prepared.radiusXy, std::sqrt(1.25), 1e-12);
    EXPECT_EQ(prepared.maxAbsZ, 1.2);
    for (const UprightCase& c : cases) {
      SCOPED_TRACE(testing::Message() << "approximate " << approximate << " yaw " << c.pose.yaw << " z " << c.z);
      const Pose3 T = Pose3::fromPose2(c.pose, c.z);
      Polygon direct;
      MeshProjectionResult res;
      ASSERT_EQ(projectMeshHull(mesh.data(), mesh.size(), T, settings, *ws, direct, res), Status::kOk);
      Polygon placed;
      ASSERT_EQ(placeUprightHull(prepared.hull_model, c.pose, placed), Status::kOk);
      ASSERT_TRUE(isConvexCcw(placed));
      if (!approximate) {
        // The exact hull: the same corners, from the same (lowest-x) one. The
        // direct hull also keeps vertices that rounding nudged off the
        // rotated sides; the placed one, hulled where the sides are exact,
        // has none.
        ASSERT_LE(placed.size(), direct.size());
        EXPECT_LT(norm(placed[0] - direct[0]), 1e-12);
        for (const Vec2& p : placed) {
          double d = 1e300;
          for (const Vec2& q : direct) d = std::fmin(d, norm(p - q));
          EXPECT_LT(d, 1e-12);
        }
        for (const Vec2& q : direct) EXPECT_LT(std::fabs(signedDistance(placed, q)), 1e-12);
      }
      // Every posed vertex within the cached bound of the placed hull.
      for (const Vec3& v : mesh) EXPECT_LE(signedDistance(placed, T.apply(v).xy()), prepared.projection.bound + 1e-12);
      for (const Polygon* hull : {&placed, &direct}) {
        ContactPoints want;
        ContactPoints got;
        const Status sw = contactPoints(*hull, mesh.data(), mesh.size(), T, ContactSettings{}, *ws, want);
        const Status sg = contactPointsUpright(*hull, mesh.data(), columns.data(), columns.size(), ids.data(), c.pose,
                                               c.z, ContactSettings{}, *ws, got);
        ASSERT_EQ(sw, Status::kOk);
        ASSERT_EQ(sg, sw);
        ASSERT_EQ(got.size(), want.size());
        for (std::size_t i = 0; i < got.size(); ++i) {  // bit for bit
          EXPECT_EQ(got[i].x, want[i].x);
          EXPECT_EQ(got[i].y, want[i].y);
          EXPECT_EQ(got[i].z, want[i].z);
        }
      }
    }
  }
}

TEST(UprightMesh, EmptyHullNoBandVertexAndFullPoolsAreReported) {
  const std::vector<Vec3> mesh = boxRings();
  auto ws = std::make_unique<MeshWorkspace>();
  common::FixedVector<std::uint16_t, 512> ids;
  common::FixedVector<MeshColumn, 128> columns;
  ASSERT_EQ(buildMeshColumns(mesh.data(), mesh.size(), ids, columns), Status::kOk);
  Polygon hull;
  ASSERT_EQ(placeUprightHull(Polygon{}, Pose2{}, hull), Status::kDegenerate);
  UprightHull prepared;
  ASSERT_EQ(prepareUprightHull(mesh.data(), mesh.size(), MeshProjectionSettings{}, *ws, prepared), Status::kOk);
  ASSERT_EQ(placeUprightHull(prepared.hull_model, Pose2{}, hull), Status::kOk);
  ContactPoints contacts;
  // Lifted 2 m: no vertex 0.5 to 1.0 m high.
  EXPECT_EQ(contactPointsUpright(hull, mesh.data(), columns.data(), columns.size(), ids.data(), Pose2{}, 2.0,
                                 ContactSettings{}, *ws, contacts),
            Status::kNotFound);
  // Pools too small: both back as they were.
  common::FixedVector<std::uint16_t, 100> fewIds;
  common::FixedVector<MeshColumn, 128> moreColumns;
  EXPECT_EQ(buildMeshColumns(mesh.data(), mesh.size(), fewIds, moreColumns), Status::kCapacityExceeded);
  EXPECT_EQ(fewIds.size(), 0u);
  EXPECT_EQ(moreColumns.size(), 0u);
  common::FixedVector<MeshColumn, 10> fewColumns;
  EXPECT_EQ(buildMeshColumns(mesh.data(), mesh.size(), ids, fewColumns), Status::kCapacityExceeded);
  EXPECT_EQ(ids.size(), mesh.size());
  EXPECT_EQ(fewColumns.size(), 0u);
}

TEST(Mesh, NoHeapAllocation) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  const std::vector<Vec3> mesh = boxRings();
  auto ws = std::make_unique<MeshWorkspace>();
  const Pose3 T = Pose3::fromPose2({1.0, 2.0, 0.7}, 0.0);
  Polygon hull;
  ContactPoints contacts;
  MeshProjectionResult res;
  ::namo::test::AllocationCounter counter;
  ASSERT_EQ(projectMeshHull(mesh.data(), mesh.size(), T, MeshProjectionSettings{}, *ws, hull, res),
            Status::kOk);
  ASSERT_EQ(contactPoints(hull, mesh.data(), mesh.size(), T, ContactSettings{}, *ws, contacts),
            Status::kOk);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::geometry
