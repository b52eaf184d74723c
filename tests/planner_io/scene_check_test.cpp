// core/planner/scene_check: every kind of impossible scene is reported with
// the field and objects concerned, without allocating.
#include "core/planner/scene_check.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <cstring>
#include <memory>

#include "tests/support/alloc_counter.hpp"

namespace namo::planner {
namespace {

using geometry::Vec2;

void name(Name& n, const char* s) {
  n = Name{};
  std::strncpy(n.text, s, sizeof n.text - 1);
}

void addBox(Scene& s, const char* id, bool movable, double x0, double y0, double x1, double y1) {
  SceneObject o;
  name(o.id, id);
  o.movable = movable;
  ASSERT_EQ(o.footprint.pushBack({x0, y0}), common::Status::kOk);
  ASSERT_EQ(o.footprint.pushBack({x1, y0}), common::Status::kOk);
  ASSERT_EQ(o.footprint.pushBack({x1, y1}), common::Status::kOk);
  ASSERT_EQ(o.footprint.pushBack({x0, y1}), common::Status::kOk);
  ASSERT_EQ(s.objects.pushBack(o), common::Status::kOk);
}

// The spec's example: a 5 m room, chair in the doorway.
std::unique_ptr<Scene> room() {
  auto s = std::make_unique<Scene>();
  name(s->name, "room");
  s->bounds = {{0.0, 0.0}, {5.0, 5.0}};
  s->robot.start = {0.8, 2.5, 0.0};
  s->goal = {4.2, 2.5};
  addBox(*s, "chair", true, 2.3, 2.2, 2.8, 2.7);
  addBox(*s, "wall_s", false, 0.0, 0.0, 5.0, 1.9);
  return s;
}

struct SceneCheck : ::testing::Test {
  std::unique_ptr<SceneCheckWorkspace> ws = std::make_unique<SceneCheckWorkspace>();
};

TEST_F(SceneCheck, ValidSceneIsOkAndHullsAreFilled) {
  auto s = room();
  const SceneIssue r = checkScene(*s, *ws);
  EXPECT_TRUE(r.ok()) << toString(r.kind);
  EXPECT_EQ(ws->hulls[0].size(), 4u);
}

TEST_F(SceneCheck, CheckingAllocatesNothing) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  auto s = room();
  test::AllocationCounter counter;
  const SceneIssue r = checkScene(*s, *ws);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(r.ok());
}

TEST_F(SceneCheck, NanAndHugeNumbersAreRefusedNamingTheField) {
  auto s = room();
  s->robot.radius = std::nan("");
  SceneIssue r = checkScene(*s, *ws);
  EXPECT_EQ(r.kind, SceneIssueKind::kNonFinite);
  EXPECT_STREQ(r.field, "robot.radius");

  s = room();
  s->objects[0].footprint[2].y = INFINITY;
  r = checkScene(*s, *ws);
  EXPECT_EQ(r.kind, SceneIssueKind::kNonFinite);
  EXPECT_EQ(r.object, 0);
  EXPECT_EQ(r.vertex, 2);

  s = room();
  s->goal.x = 1e300;
  r = checkScene(*s, *ws);
  EXPECT_EQ(r.kind, SceneIssueKind::kOutOfRange);
  EXPECT_STREQ(r.field, "goal[0]");
  EXPECT_EQ(r.status, common::Status::kInvalidArgument);
}

TEST_F(SceneCheck, OverlappingObjectsAreReportedWithBothIndices) {
  auto s = room();
  addBox(*s, "table", true, 2.6, 2.5, 3.2, 3.0);  // shares 0.2 x 0.2 with the chair
  const SceneIssue r = checkScene(*s, *ws);
  EXPECT_EQ(r.kind, SceneIssueKind::kObjectsOverlap);
  EXPECT_EQ(r.object, 0);
  EXPECT_EQ(r.other, 2);
  EXPECT_NEAR(r.value, 0.04, 1e-9);
  EXPECT_EQ(r.status, common::Status::kCollision);
}

TEST_F(SceneCheck, TouchingObjectsAreAllowed) {
  auto s = room();
  addBox(*s, "table", true, 2.8, 2.2, 3.3, 2.7);  // shares the chair's east edge
  EXPECT_TRUE(checkScene(*s, *ws).ok());
}

TEST_F(SceneCheck, RobotInsideOrTooCloseToAnObjectIsRefused) {
  auto s = room();
  s->robot.start = {2.5, 2.45, 0.0};  // inside the chair
  SceneIssue r = checkScene(*s, *ws);
  EXPECT_EQ(r.kind, SceneIssueKind::kRobotInsideObject);
  EXPECT_EQ(r.object, 0);

  s = room();
  s->robot.start = {2.05, 2.45, 0.0};  // 0.25 m from the chair, radius 0.3
  r = checkScene(*s, *ws);
  EXPECT_EQ(r.kind, SceneIssueKind::kRobotInsideObject);
  EXPECT_NEAR(r.value, 0.25, 1e-12);

  s = room();
  s->robot.start = {2.01, 2.45, 0.0};  // 0.29 m: within the 1 cm tolerance
  EXPECT_TRUE(checkScene(*s, *ws).ok());
}

TEST_F(SceneCheck, GoalAndRobotOutsideTheBoundsAreRefused) {
  auto s = room();
  s->goal = {5.5, 2.5};
  EXPECT_EQ(checkScene(*s, *ws).kind, SceneIssueKind::kGoalOutsideBounds);
  s = room();
  s->robot.start = {0.1, 2.5, 0.0};
  EXPECT_EQ(checkScene(*s, *ws).kind, SceneIssueKind::kRobotOutsideBounds);
  s = room();
  s->bounds.max.x = -1.0;
  EXPECT_EQ(checkScene(*s, *ws).kind, SceneIssueKind::kBadBounds);
}

// Goals no torso position within goal_tolerance can reach, objects with
// nothing inside the room and a reach shorter than the radius: the scene is
// refused (bad input) instead of planned to a bare no_plan.
TEST_F(SceneCheck, UnreachableGoalsAreRefusedNamingTheObstacle) {
  auto s = room();
  s->goal = {1.0, 1.0};  // inside the static wall_s
  SceneIssue r = checkScene(*s, *ws);
  EXPECT_EQ(r.kind, SceneIssueKind::kGoalBlocked);
  EXPECT_EQ(r.object, 1);
  EXPECT_EQ(r.value, 0.0);
  s = room();
  s->goal = {1.0, 2.05};  // 0.15 m from the wall: 0.15 + 0.1 < 0.29
  r = checkScene(*s, *ws);
  EXPECT_EQ(r.kind, SceneIssueKind::kGoalBlocked);
  EXPECT_NEAR(r.value, 0.15, 1e-12);
  s = room();
  s->goal = {1.0, 2.1};  // 0.2 + 0.1 >= 0.29: a torso can stand within tolerance
  EXPECT_TRUE(checkScene(*s, *ws).ok());
  s = room();
  s->goal = {2.5, 2.45};  // inside the movable chair: moving it may free the goal
  EXPECT_TRUE(checkScene(*s, *ws).ok());
  s = room();
  s->goal = {4.95, 2.5};  // inside the bounds, 5 cm from the east side
  r = checkScene(*s, *ws);
  EXPECT_EQ(r.kind, SceneIssueKind::kGoalOutsideBounds);
  EXPECT_NEAR(r.value, 0.05, 1e-12);
}

TEST_F(SceneCheck, ObjectsWhollyOutsideTheBoundsAreRefused) {
  auto s = room();
  addBox(*s, "far_box", true, 40.0, 40.0, 40.5, 40.5);
  SceneIssue r = checkScene(*s, *ws);
  EXPECT_EQ(r.kind, SceneIssueKind::kObjectOutsideBounds);
  EXPECT_EQ(r.object, 2);
  s = room();
  addBox(*s, "outer_wall", false, -1.0, 4.9, 6.0, 6.0);  // reaches past the bounds: fine
  EXPECT_TRUE(checkScene(*s, *ws).ok());
  s = room();
  addBox(*s, "touching", false, 5.0, 1.0, 6.0, 2.0);  // only its edge on the bounds
  EXPECT_EQ(checkScene(*s, *ws).kind, SceneIssueKind::kObjectOutsideBounds);
}

TEST_F(SceneCheck, ReachBelowTheRadiusIsRefused) {
  auto s = room();
  s->robot.reach = 0.25;
  const SceneIssue r = checkScene(*s, *ws);
  EXPECT_EQ(r.kind, SceneIssueKind::kReachBelowRadius);
  EXPECT_EQ(r.value, 0.25);
  s->robot.reach = 0.3;
  EXPECT_TRUE(checkScene(*s, *ws).ok());
}

TEST_F(SceneCheck, DegenerateAndDuplicateObjectsAreRefused) {
  auto s = room();
  s->objects[0].footprint.clear();
  for (int k = 0; k < 3; ++k) ASSERT_EQ(s->objects[0].footprint.pushBack({1.0 + k, 3.0 + k}), common::Status::kOk);
  EXPECT_EQ(checkScene(*s, *ws).kind, SceneIssueKind::kDegenerateFootprint);

  s = room();
  s->objects[0].footprint.popBack();
  s->objects[0].footprint.popBack();
  EXPECT_EQ(checkScene(*s, *ws).kind, SceneIssueKind::kTooFewVertices);

  s = room();
  name(s->objects[1].id, "chair");
  const SceneIssue r = checkScene(*s, *ws);
  EXPECT_EQ(r.kind, SceneIssueKind::kDuplicateId);
  EXPECT_EQ(r.object, 1);
  EXPECT_EQ(r.other, 0);

  s = room();
  s->objects[0].id = Name{};
  EXPECT_EQ(checkScene(*s, *ws).kind, SceneIssueKind::kEmptyId);
  s = room();
  std::memset(s->objects[0].id.text, 'x', sizeof s->objects[0].id.text);  // no NUL
  EXPECT_EQ(checkScene(*s, *ws).kind, SceneIssueKind::kEmptyId);
}

TEST_F(SceneCheck, FullSceneAtCapacityIsChecked) {
  // kMaxObjects boxes on a square grid of 1 m, all inside the bounds.
  std::size_t side = 1;
  while (side * side < limits::kMaxObjects) ++side;
  auto s = std::make_unique<Scene>();
  name(s->name, "full");
  const double extent = 2.0 + static_cast<double>(side);
  s->bounds = {{0.0, 0.0}, {extent, extent}};
  s->robot.start = {0.5, 0.5, 0.0};
  s->goal = {extent - 0.5, extent - 0.5};
  for (std::size_t i = 0; i < limits::kMaxObjects; ++i) {
    char id[8];
    std::snprintf(id, sizeof id, "o%04zu", i);
    const double x = 1.0 + static_cast<double>(i % side);
    const double y = 1.0 + static_cast<double>(i / side);
    addBox(*s, id, i % 2 == 0, x, y, x + 0.5, y + 0.5);
  }
  EXPECT_TRUE(s->objects.full());
  const SceneIssue issue = checkScene(*s, *ws);
  EXPECT_TRUE(issue.ok()) << toString(issue.kind) << " object " << issue.object;
}

}  // namespace
}  // namespace namo::planner
