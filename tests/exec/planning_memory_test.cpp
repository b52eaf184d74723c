#include "core/exec/planning_memory.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "core/common/limits.hpp"
#include "core/geometry/polygon.hpp"
#include "firmware/generated/figure1_scene.hpp"

namespace namo::exec {
namespace {

using common::Status;

// The Figure 1 room (5 m x 5 m) at 10 cm fits 50 x 50 cells; the lattice
// capacities are the host's, so nothing here depends on the embedded sizes.
using NamoWs = planner::NamoWorkspace<50 * 50>;
using NavWs = locomotion::NavWorkspace;

// Static: the workspaces are large.
SharedPlanningMemory<NamoWs, NavWs> g_shared;
SeparatePlanningMemory<NamoWs, NavWs> g_separate;
planner::Scene g_scene;
planner::Plan g_planShared;
planner::Plan g_planSeparate;
locomotion::NavObstacles g_obstacles;
locomotion::NavResult g_navShared;
locomotion::NavResult g_navSeparate;

planner::NamoSettings namoSettings() {
  planner::NamoSettings s;
  s.resolution = 0.1;
  return s;
}

// The scene's footprints (all convex boxes) and bounds, as the executive
// builds its lattice obstacles.
void buildObstacles() {
  g_obstacles = locomotion::NavObstacles{};
  g_obstacles.hasBounds = true;
  g_obstacles.bounds_world = g_scene.bounds;
  for (const planner::SceneObject& o : g_scene.objects) {
    geometry::Polygon hull;
    for (const geometry::Vec2& v : o.footprint) ASSERT_EQ(hull.pushBack(v), Status::kOk);
    ASSERT_EQ(locomotion::addConvexObstacle(&g_obstacles, hull), Status::kOk);
  }
}

// From the robot's start to a corner of its room (the chair blocks the door).
locomotion::NavQuery roomQuery() {
  locomotion::NavQuery q;
  q.start_world = g_scene.robot.start;
  q.goal_world = {1.6, 1.0};
  q.robotRadius = g_scene.robot.radius;
  return q;
}

void expectSamePlan(const planner::Plan& a, const planner::Plan& b) {
  ASSERT_EQ(a.steps.size(), b.steps.size());
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].type, b.steps[i].type);
    EXPECT_EQ(a.steps[i].object, b.steps[i].object);
  }
  // Bit for bit, not within a tolerance.
  EXPECT_EQ(std::memcmp(a.poses.data(), b.poses.data(), a.poses.size() * sizeof(geometry::Pose2)), 0);
}

void expectSamePath(const locomotion::NavResult& a, const locomotion::NavResult& b) {
  EXPECT_EQ(a.expansions, b.expansions);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.cost, b.cost);
  ASSERT_EQ(a.path.poses_world.size(), b.path.poses_world.size());
  EXPECT_EQ(std::memcmp(a.path.poses_world.data(), b.path.poses_world.data(),
                        a.path.poses_world.size() * sizeof(geometry::Pose2)),
            0);
}

bool inside(const void* p, const void* object, std::size_t size) {
  const char* c = static_cast<const char*>(p);
  const char* o = static_cast<const char*>(object);
  return c >= o && c < o + size;
}

TEST(PlanningMemory, SharedStorageIsTheLargerWorkspaceNotTheSum) {
  EXPECT_LT(sizeof(g_shared), sizeof(NamoWs) + sizeof(NavWs));
  EXPECT_GE(sizeof(g_shared), sizeof(NavWs));
  EXPECT_GE(sizeof(g_shared), sizeof(NamoWs));
  EXPECT_EQ(g_shared.namoCellCapacity(), 50u * 50u);
  // Both workspaces live inside the one object.
  EXPECT_TRUE(inside(&g_shared.namo(), &g_shared, sizeof(g_shared)));
  EXPECT_TRUE(inside(&g_shared.nav(), &g_shared, sizeof(g_shared)));
  EXPECT_EQ(g_shared.namo().cellCapacity(), 50u * 50u);
  EXPECT_EQ(g_shared.nav().nodeCapacity(), limits::kMaxNavNodes);
}

// Each planner, run in storage the other has just filled, gives what it
// gives in a workspace of its own: nothing of the previous user survives.
TEST(PlanningMemory, EachPlannerGivesTheSameBitsAfterTheOtherUsedTheStorage) {
  ASSERT_EQ(firmware::generated::figure1Scene(&g_scene), Status::kOk);
  buildObstacles();
  const locomotion::NavSettings navSettings;

  ASSERT_EQ(planner::planNamo(g_scene, namoSettings(), g_separate.namo(), g_planSeparate), Status::kOk);
  ASSERT_GE(g_planSeparate.steps.size(), 3u);  // walk, move the chair, walk
  ASSERT_EQ(locomotion::planNavigation({g_obstacles, roomQuery()}, navSettings, g_separate.nav(), g_navSeparate),
            Status::kOk);

  for (int round = 0; round < 2; ++round) {
    SCOPED_TRACE(round);
    ASSERT_EQ(locomotion::planNavigation({g_obstacles, roomQuery()}, navSettings, g_shared.nav(), g_navShared),
              Status::kOk);
    expectSamePath(g_navShared, g_navSeparate);
    g_planShared = planner::Plan{};
    ASSERT_EQ(planner::planNamo(g_scene, namoSettings(), g_shared.namo(), g_planShared), Status::kOk);
    expectSamePlan(g_planShared, g_planSeparate);
  }
}

}  // namespace
}  // namespace namo::exec
