// World model: poses, hulls, C-space polygons and contacts from tracker
// frames; unseen objects keep their pose and age; no heap.
#include "core/perception/world_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "tests/perception/test_rng.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::perception {
namespace {

using common::Status;
using synth::Rng;

WorldModelUpdater g_updater;
WorldModelWorkspace g_workspace;
WorldModel g_world;
MarkerFrame g_frame;

// A box mesh: 8 corners, half extents hx hy, height h, origin at the floor centre.
struct Box {
  geometry::Vec3 corners[8];
  explicit Box(double hx, double hy, double h) {
    int i = 0;
    for (double z : {0.0, h}) {
      for (double y : {-hy, hy}) {
        for (double x : {-hx, hx}) corners[i++] = {x, y, z};
      }
    }
  }
};

Box g_table(0.6, 0.4, 0.75);
Box g_chair(0.25, 0.25, 0.9);
Box g_wall(1.5, 0.1, 2.0);

// Marker layouts (model frame), distinct from each other.
MarkerTemplate markers(std::initializer_list<Eigen::Vector3d> ps) {
  MarkerTemplate t;
  for (const Eigen::Vector3d& p : ps) t.p_model[t.count++] = p;
  return t;
}

struct Fixture {
  ObjectModel objects[3];
  RobotModel robot;
  WorldModelSettings settings;
  RigidTransform3 T_world_object[3];
  RigidTransform3 T_world_robot;
};

Fixture makeFixture() {
  Fixture f;
  std::strcpy(f.objects[0].id, "table");
  f.objects[0].movable = true;
  f.objects[0].large = true;
  f.objects[0].markers = markers({{0.55, 0.35, 0.76}, {-0.5, 0.3, 0.76}, {0.1, -0.37, 0.76}, {-0.3, -0.2, 0.9}});
  f.objects[0].mesh = g_table.corners;
  f.objects[0].meshCount = 8;
  std::strcpy(f.objects[1].id, "chair");
  f.objects[1].movable = true;
  f.objects[1].markers = markers({{0.2, 0.2, 0.91}, {-0.21, 0.12, 0.91}, {0.0, -0.22, 0.6}, {0.13, -0.05, 0.45}});
  f.objects[1].mesh = g_chair.corners;
  f.objects[1].meshCount = 8;
  std::strcpy(f.objects[2].id, "wall");
  f.objects[2].movable = false;
  f.objects[2].markers = markers({{1.4, 0.0, 2.0}, {-1.3, 0.05, 2.0}, {0.2, -0.1, 1.5}});
  f.objects[2].mesh = g_wall.corners;
  f.objects[2].meshCount = 8;
  f.robot.markers = markers({{0.1, 0.0, 1.3}, {-0.08, 0.12, 1.35}, {-0.05, -0.11, 1.2}, {0.0, 0.0, 1.45}});
  f.robot.T_model_torso.translation = {0.0, 0.0, 1.0};
  f.settings.cspace.robotRadius = 0.3;
  // Tracker frame of a TRC file: y up. World: z up (x_w = x_t, y_w = -z_t, z_w = y_t).
  f.settings.T_world_tracker.rotation << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  f.T_world_object[0].translation = {2.0, 1.0, 0.0};
  f.T_world_object[1].translation = {4.0, 2.5, 0.0};
  f.T_world_object[2].translation = {3.0, 4.5, 0.0};
  f.T_world_robot.translation = {0.8, 2.5, 0.0};
  return f;
}

RigidTransform3 yawPose(double x, double y, double yaw) {
  RigidTransform3 T;
  double s = 0.0, c = 0.0;
  common::dsincos(yaw, &s, &c);
  T.rotation << c, -s, 0, s, c, 0, 0, 0, 1;
  T.translation = {x, y, 0.0};
  return T;
}

// Tracker-frame markers of everything, with noise; `hide` drops object k.
void makeFrame(const Fixture& f, Rng& rng, double noise, double time, int hide, MarkerFrame* frame) {
  const RigidTransform3 T_tracker_world = f.settings.T_world_tracker.inverse();
  frame->count = 0;
  frame->time = time;
  frame->frameNumber = static_cast<std::int64_t>(std::llround(time * 30.0));
  auto add = [&](const MarkerTemplate& t, const RigidTransform3& T_world_model) {
    for (std::size_t i = 0; i < t.count; ++i) {
      const Eigen::Vector3d p = T_tracker_world.apply(T_world_model.apply(t.p_model[i])) + rng.noise(noise);
      frame->markers[frame->count] = Marker{p.x(), p.y(), p.z()};
      frame->valid[frame->count] = true;
      ++frame->count;
    }
  };
  for (int k = 0; k < 3; ++k) {
    if (k != hide) add(f.objects[k].markers, f.T_world_object[k]);
  }
  add(f.robot.markers, f.T_world_robot);
}

TEST(WorldModel, PosesHullsCSpaceAndContactsFromOneFrame) {
  Fixture f = makeFixture();
  f.T_world_object[0] = yawPose(2.0, 1.0, 0.3);
  f.T_world_object[1] = yawPose(4.0, 2.5, -1.2);
  f.T_world_robot = yawPose(0.8, 2.5, 0.5);
  ASSERT_EQ(g_updater.configure(f.objects, 3, f.robot, f.settings, g_workspace), Status::kOk);
  g_updater.reset(g_world);
  Rng rng(41);
  makeFrame(f, rng, 0.0, 0.0, -1, &g_frame);
  ASSERT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kOk);
  ASSERT_EQ(g_world.objectCount, 3u);
  ASSERT_TRUE(g_world.robot.seenThisFrame);
  EXPECT_NEAR(g_world.robot.pose.x, 0.8, 1e-9);
  EXPECT_NEAR(g_world.robot.pose.yaw, 0.5, 1e-9);
  EXPECT_NEAR(g_world.robot.T_world_torso.translation.z(), 1.0, 1e-9);
  const double yaws[3] = {0.3, -1.2, 0.0};
  for (int k = 0; k < 3; ++k) {
    const WorldObject& o = g_world.objects[k];
    ASSERT_TRUE(o.seenThisFrame) << k << " " << toString(o.lastOutcome);
    EXPECT_NEAR(o.pose.x, f.T_world_object[k].translation.x(), 1e-9);
    EXPECT_NEAR(o.pose.y, f.T_world_object[k].translation.y(), 1e-9);
    EXPECT_NEAR(o.pose.yaw, yaws[k], 1e-9);
    ASSERT_EQ(o.geometryStatus, Status::kOk);
    // A box footprint: hull area = 4 hx hy (within the BFP bound), and every
    // projected corner within the bound of the hull.
    const Box& box = k == 0 ? g_table : k == 1 ? g_chair : g_wall;
    const double area = 4.0 * box.corners[7].x * box.corners[7].y;
    EXPECT_NEAR(geometry::signedArea(o.hull), area, 0.05 * area) << k;
    const geometry::Pose2 pose = o.pose;
    for (const geometry::Vec3& c : box.corners) {
      const geometry::Vec2 w = pose.apply(c.xy());
      EXPECT_LE(geometry::signedDistance(o.hull, w), o.hullBound + 1e-9) << k;
      // The C-space polygon contains the robot-radius disc around the footprint.
      for (int a = 0; a < 16; ++a) {
        double s = 0.0, cs = 0.0;
        common::dsincos(a * common::kTwoPi / 16.0, &s, &cs);
        EXPECT_TRUE(geometry::containsPoint(o.cspace, w + geometry::Vec2{cs, s} * 0.2999)) << k;
      }
    }
    if (f.objects[k].movable) {
      EXPECT_FALSE(o.contacts.empty()) << k;
      for (const geometry::Vec3& c : o.contacts) {
        EXPECT_GE(c.z, f.settings.contacts.minHeight);
        EXPECT_LE(c.z, f.settings.contacts.maxHeight);
      }
    } else {
      EXPECT_TRUE(o.contacts.empty());
    }
  }
}

// The cached path (hull and columns from configure, placed by the planar
// pose) against the direct one (uprightTolerance 0: the whole mesh posed)
// for rotated and translated objects: the same hulls (exact projection) and
// contacts. A tilted object takes the direct path.
WorldModelUpdater g_direct;
WorldModel g_directWorld;

TEST(WorldModel, UprightObjectsGetTheDirectHullsAndContactsFromTheCache) {
  Fixture f = makeFixture();
  f.settings.projection.approximate = false;
  f.settings.projection.simplifyTolerance = 0.0;
  f.T_world_object[0] = yawPose(2.0, 1.0, 0.3);
  f.T_world_object[1] = yawPose(4.0, 2.5, -1.2);
  f.T_world_object[2] = yawPose(3.0, 4.5, 2.0);
  WorldModelSettings direct = f.settings;
  direct.uprightTolerance = 0.0;
  ASSERT_EQ(g_updater.configure(f.objects, 3, f.robot, f.settings, g_workspace), Status::kOk);
  ASSERT_EQ(g_direct.configure(f.objects, 3, f.robot, direct, g_workspace), Status::kOk);
  g_updater.reset(g_world);
  g_direct.reset(g_directWorld);
  Rng rng(5);
  makeFrame(f, rng, 0.0, 0.0, -1, &g_frame);
  ASSERT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kOk);
  ASSERT_EQ(g_direct.update(g_frame, g_workspace, g_directWorld), Status::kOk);
  for (int k = 0; k < 3; ++k) {
    const WorldObject& a = g_world.objects[k];
    const WorldObject& b = g_directWorld.objects[k];
    ASSERT_EQ(a.geometryStatus, Status::kOk) << k;
    ASSERT_EQ(b.geometryStatus, Status::kOk) << k;
    EXPECT_TRUE(a.uprightGeometry) << k;
    EXPECT_FALSE(b.uprightGeometry) << k;
    EXPECT_LT(a.hullBound, 1e-12) << k;
    // The same corners from the same one; the direct hull may keep a vertex
    // the fit's rounding tilt nudged off a side, the cached one has none.
    ASSERT_LE(a.hull.size(), b.hull.size()) << k;
    EXPECT_LT(geometry::norm(a.hull[0] - b.hull[0]), 1e-12) << k;
    for (const geometry::Vec2& p : a.hull) {
      double d = 1e300;
      for (const geometry::Vec2& q : b.hull) d = std::fmin(d, geometry::norm(p - q));
      EXPECT_LT(d, 1e-12) << k;
    }
    for (const geometry::Vec2& q : b.hull) EXPECT_LT(std::fabs(geometry::signedDistance(a.hull, q)), 1e-12) << k;
    // The same mesh vertices. Reference points of a box fall on corners and
    // midpoints, where two corners are equally near and the hull's rounding
    // decides, and the table's 4 m perimeter is 20 spacings, where rounding
    // may add a 21st: so as sets here; the geometry tests compare contacts
    // on one hull bit for bit.
    EXPECT_EQ(a.contacts.empty(), !f.objects[k].movable) << k;
    auto within = [](const geometry::ContactPoints& set, const geometry::Vec3& p) {
      for (const geometry::Vec3& q : set) {
        const geometry::Vec3 d = q - p;
        if (std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z) < 1e-12) return true;
      }
      return false;
    };
    for (const geometry::Vec3& p : a.contacts) EXPECT_TRUE(within(b.contacts, p)) << k;
    for (const geometry::Vec3& p : b.contacts) EXPECT_TRUE(within(a.contacts, p)) << k;
  }
  // Tilted 0.1 rad about x (and moved, so its geometry is redone): the
  // chair's top moves 9 cm, beyond the 1 cm tolerance.
  f.T_world_object[1].translation.x() += 0.1;
  double st = 0.0, ct = 0.0;
  common::dsincos(0.1, &st, &ct);
  Eigen::Matrix3d tilt;
  tilt << 1, 0, 0, 0, ct, -st, 0, st, ct;
  f.T_world_object[1].rotation = f.T_world_object[1].rotation * tilt;
  makeFrame(f, rng, 0.0, 1.0, -1, &g_frame);
  ASSERT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kOk);
  EXPECT_FALSE(g_world.objects[1].uprightGeometry);
  EXPECT_EQ(g_world.objects[1].geometryStatus, Status::kOk);
  EXPECT_TRUE(g_world.objects[0].uprightGeometry);
}

TEST(WorldModel, UnseenObjectKeepsItsPoseAndAges) {
  Fixture f = makeFixture();
  ASSERT_EQ(g_updater.configure(f.objects, 3, f.robot, f.settings, g_workspace), Status::kOk);
  g_updater.reset(g_world);
  Rng rng(43);
  makeFrame(f, rng, 0.0005, 1.0, -1, &g_frame);
  ASSERT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kOk);
  const geometry::Pose2 before = g_world.objects[1].pose;
  ASSERT_TRUE(g_world.objects[1].seenThisFrame);
  for (int i = 1; i <= 3; ++i) {
    f.T_world_object[1].translation.x() += 1.0;  // moves while hidden: not observed
    makeFrame(f, rng, 0.0005, 1.0 + i / 30.0, 1, &g_frame);
    ASSERT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kOk);
    const WorldObject& o = g_world.objects[1];
    EXPECT_FALSE(o.seenThisFrame);
    EXPECT_TRUE(o.everSeen);
    EXPECT_EQ(o.framesSinceSeen, static_cast<std::uint32_t>(i));
    EXPECT_NEAR(o.age, i / 30.0, 1e-12);
    EXPECT_EQ(o.pose.x, before.x);
    EXPECT_EQ(o.pose.yaw, before.yaw);
    EXPECT_FALSE(o.hull.empty());
    EXPECT_TRUE(g_world.objects[0].seenThisFrame);
  }
  // Seen again: new pose, age 0.
  makeFrame(f, rng, 0.0005, 2.0, -1, &g_frame);
  ASSERT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kOk);
  EXPECT_TRUE(g_world.objects[1].seenThisFrame);
  EXPECT_NEAR(g_world.objects[1].pose.x, 7.0, 0.005);
  EXPECT_EQ(g_world.objects[1].age, 0.0);
  // Never seen: no pose, age stays 0, nothing claimed.
  g_updater.reset(g_world);
  makeFrame(f, rng, 0.0005, 3.0, 2, &g_frame);
  ASSERT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kOk);
  EXPECT_FALSE(g_world.objects[2].everSeen);
  EXPECT_TRUE(g_world.objects[2].hull.empty());
}

TEST(WorldModel, StillObjectKeepsBitIdenticalGeometryUnderNoise) {
  Fixture f = makeFixture();
  ASSERT_EQ(g_updater.configure(f.objects, 3, f.robot, f.settings, g_workspace), Status::kOk);
  g_updater.reset(g_world);
  Rng rng(47);
  makeFrame(f, rng, 0.001, 0.0, -1, &g_frame);
  ASSERT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kOk);
  static geometry::Polygon first;
  first = g_world.objects[0].hull;
  for (int i = 1; i < 30; ++i) {
    makeFrame(f, rng, 0.001, i / 30.0, -1, &g_frame);
    ASSERT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kOk);
  }
  ASSERT_EQ(g_world.objects[0].hull.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(g_world.objects[0].hull[i], first[i]);
  // Moved by 5 cm: geometry follows.
  f.T_world_object[0].translation.x() += 0.05;
  makeFrame(f, rng, 0.001, 1.0, -1, &g_frame);
  ASSERT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kOk);
  EXPECT_NEAR(geometry::centroid(g_world.objects[0].hull).x, geometry::centroid(first).x + 0.05, 0.005);
}

TEST(WorldModel, RefusesTimeGoingBackAndBadModels) {
  Fixture f = makeFixture();
  ASSERT_EQ(g_updater.configure(f.objects, 3, f.robot, f.settings, g_workspace), Status::kOk);
  g_updater.reset(g_world);
  Rng rng(53);
  makeFrame(f, rng, 0.0, 5.0, -1, &g_frame);
  ASSERT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kOk);
  makeFrame(f, rng, 0.0, 4.0, -1, &g_frame);
  EXPECT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kInvalidArgument);
  EXPECT_EQ(g_world.time, 5.0);
  g_frame.time = std::nan("");
  EXPECT_EQ(g_updater.update(g_frame, g_workspace, g_world), Status::kInvalidArgument);

  Fixture bad = makeFixture();
  bad.objects[1].mesh = nullptr;
  EXPECT_EQ(g_updater.configure(bad.objects, 3, bad.robot, bad.settings, g_workspace), Status::kInvalidArgument);
  bad = makeFixture();
  bad.settings.T_world_tracker.rotation(0, 0) = 2.0;  // not a rotation
  EXPECT_EQ(g_updater.configure(bad.objects, 3, bad.robot, bad.settings, g_workspace), Status::kInvalidArgument);
  bad = makeFixture();
  bad.objects[2].markers.count = 2;
  EXPECT_EQ(g_updater.configure(bad.objects, 3, bad.robot, bad.settings, g_workspace), Status::kInvalidArgument);
  EXPECT_EQ(g_updater.configure(bad.objects, limits::kMaxObjects + 1, bad.robot, bad.settings, g_workspace),
            Status::kCapacityExceeded);
}

TEST(WorldModel, UpdateNeverAllocates) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  Fixture f = makeFixture();
  ASSERT_EQ(g_updater.configure(f.objects, 3, f.robot, f.settings, g_workspace), Status::kOk);
  g_updater.reset(g_world);
  Rng rng(59);
  makeFrame(f, rng, 0.001, 0.0, -1, &g_frame);
  ::namo::test::AllocationCounter counter;
  const Status s = g_updater.update(g_frame, g_workspace, g_world);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(s, Status::kOk);
  EXPECT_EQ(g_world.objects[0].geometryStatus, Status::kOk);
}

}  // namespace
}  // namespace namo::perception
