// MANIP-SEARCH: the chair is pushed through the doorway and the table
// pulled, with grasps and motions inside the action space.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/planner/manip_search.hpp"
#include "core/planner/namo_planner.hpp"
#include "tests/planner/test_scenes.hpp"

namespace namo::planner {
namespace {

using common::Status;

struct World {
  std::unique_ptr<NamoWorkspace25> ws = std::make_unique<NamoWorkspace25>();
  std::unique_ptr<Scene> scene = std::make_unique<Scene>();
  std::unique_ptr<HeuristicResult> h = std::make_unique<HeuristicResult>();
  NamoSettings settings;
  PlannerContext ctx;
  std::int32_t start = -1;

  Status heuristic() {
    NAMO_TRY(prepareWorld(*scene, settings, *ws, &ctx));
    const search::GridSpec& s = ctx.grid->spec();
    start = s.cellOf(scene->robot.start.position());
    const std::int32_t goal = s.cellOf(scene->goal);
    NAMO_TRY(search::staticDistanceField(goal, *ctx.grid, ctx.buffers.memory, ctx.budget, ctx.buffers.goalDistance));
    NAMO_TRY(search::crossingField(goal, *ctx.grid, ctx.buffers.memory, ctx.budget, ctx.buffers.crossings));
    AvoidList avoid;
    return findFirstObstacle({start, goal, ctx.buffers.labels[start], &avoid}, settings, ctx, *h);
  }
  ManipTarget target() const {
    ManipTarget t;
    t.robotCell = start;
    t.object = h->object;
    t.targetCell = h->entryCell;
    t.targetLabel = static_cast<std::uint16_t>(h->component);
    t.crossing = h->crossing.data();
    t.crossingCount = h->crossing.size();
    return t;
  }
};

// With the chair moved by `offset` (grid and labels rebuilt for it): can
// the torso, where the push leaves it, walk on to the goal?
bool goalReachableAfter(World& w, const Manipulation& m, Vec2 offset) {
  removeFromGrid(w.ctx, 2);
  w.ctx.offset[2] = offset;
  addToGrid(w.ctx, 2);
  EXPECT_EQ(relabelAll(w.ctx), Status::kOk);
  const std::int32_t goal = w.ctx.grid->spec().cellOf(w.scene->goal);
  const std::int32_t end = attachPoint(w.ctx, m.grasp.torso + offset, 0);
  const std::uint16_t* labels = w.ctx.buffers.labels;
  return end >= 0 && labels[end] == labels[goal];
}

TEST(ManipSearch, ChairIsPushedThroughTheDoorway) {
  World w;
  test::figure1(*w.scene);
  ASSERT_EQ(w.heuristic(), Status::kOk);
  ASSERT_EQ(w.h->object, 2);
  Manipulation m;
  ASSERT_EQ(manipSearch(w.target(), w.settings, w.ctx, m), Status::kOk);
  EXPECT_EQ(m.object, 2);
  EXPECT_EQ(m.grasp.contactCount, 1);
  // Small object: heading a multiple of 45 degrees, motion along it.
  const double k = m.grasp.yaw / (common::kPi / 4);
  EXPECT_NEAR(k, std::round(k), 1e-12);
  const double along = cross(m.grasp.heading, m.delta);
  EXPECT_NEAR(along, 0.0, 1e-12);
  // Through the doorway, east, by about a metre (1.1 m at 10 cm steps).
  const double d = norm(m.delta);
  EXPECT_GT(m.delta.x, 0.0);
  EXPECT_GE(d, 0.9);
  EXPECT_LE(d, 1.5);
  // The torso at the grasp is clear of the chair and within reach of the contact.
  const Vec2 c{m.grasp.contacts[0].x, m.grasp.contacts[0].y};
  EXPECT_LE(norm(c - m.grasp.torso), w.scene->robot.reach);
  EXPECT_GE(geometry::regionDistance(w.ctx.ref(2), m.grasp.torso), w.scene->robot.radius);
  EXPECT_LT(geometry::regionDistance(w.ctx.ref(2), c), 1e-9);
  // A push: the chair moves away from the torso, towards the contact.
  EXPECT_GT(dot(m.delta, c - m.grasp.torso), 0.0);
  // After the push the robot walks on to the goal. Not the least move: one
  // manipStep less (1.0 m) opens the way too, but its C-space region still
  // covers the heuristic's crossing, so the second pass would reach it only
  // after every other placement (least work is issue 16, item 4).
  EXPECT_TRUE(goalReachableAfter(w, m, m.delta));
  EXPECT_TRUE(goalReachableAfter(w, m, m.delta - m.delta * (w.settings.manipStep / d)));
  EXPECT_GT(m.placementsTried, 0);
}

TEST(ManipSearch, TableIsPulledWithTwoHandsOnItsCentroidLine) {
  World w;
  test::figure4(*w.scene);
  ASSERT_EQ(w.heuristic(), Status::kOk);
  ASSERT_EQ(w.h->object, 2);
  Manipulation m;
  ASSERT_EQ(manipSearch(w.target(), w.settings, w.ctx, m), Status::kOk);
  ASSERT_EQ(m.grasp.contactCount, 2);
  const Vec2 c1{m.grasp.contacts[0].x, m.grasp.contacts[0].y};
  const Vec2 c2{m.grasp.contacts[1].x, m.grasp.contacts[1].y};
  // Motion perpendicular to the contact line, centroid on the line of action.
  EXPECT_NEAR(dot(c2 - c1, m.delta), 0.0, 1e-9);
  const Vec2 centroid = w.ctx.objects[2].centroid;
  const Vec2 dir = m.delta * (1.0 / norm(m.delta));
  EXPECT_LT(std::fabs(cross(dir, centroid - m.grasp.torso)), 0.05);
  EXPECT_LE(norm(c1 - m.grasp.torso), w.scene->robot.reach);
  EXPECT_LE(norm(c2 - m.grasp.torso), w.scene->robot.reach);
}

TEST(ManipSearch, StaticOrBoxedInObjectsGiveNothing) {
  World w;
  test::sealedRoom(*w.scene);
  w.scene->objects[2].movable = true;
  // Boxed in: walls right against the chair on both sides of the doorway.
  test::addBox(*w.scene, "block_w", 1.6, 2.0, 2.2, 3.0, false);
  test::addBox(*w.scene, "block_e", 2.8, 2.0, 3.4, 3.0, false);
  ASSERT_EQ(w.heuristic(), Status::kNoSolution);
  // The chair cannot move at all, and the walls behind it are static: P
  // has no path, and MANIP-SEARCH on the chair finds nothing.
  ManipTarget t;
  t.robotCell = w.start;
  t.object = 2;
  t.targetCell = w.ctx.grid->spec().cellOf(w.scene->goal);
  Manipulation m;
  EXPECT_EQ(manipSearch(t, w.settings, w.ctx, m), Status::kNoSolution);
  t.object = 0;  // a static wall
  EXPECT_EQ(manipSearch(t, w.settings, w.ctx, m), Status::kNoSolution);
}

}  // namespace
}  // namespace namo::planner
