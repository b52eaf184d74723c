// Heuristic planner P: names the obstacle and the component beyond it, and
// honours the AvoidList.
#include <gtest/gtest.h>

#include <memory>

#include "core/planner/heuristic.hpp"
#include "core/planner/namo_planner.hpp"
#include "tests/planner/test_scenes.hpp"

namespace namo::planner {
namespace {

using common::Status;

struct World {
  std::unique_ptr<NamoWorkspace25> ws = std::make_unique<NamoWorkspace25>();
  std::unique_ptr<Scene> scene = std::make_unique<Scene>();
  std::unique_ptr<HeuristicResult> result = std::make_unique<HeuristicResult>();
  NamoSettings settings;
  PlannerContext ctx;

  // P towards `goal` (its distance field computed here, as planNamo does).
  Status find(std::int32_t start, std::int32_t goal, std::uint16_t acc, const AvoidList& avoid) {
    NAMO_TRY(search::staticDistanceField(goal, *ctx.grid, ctx.buffers.memory, ctx.budget, ctx.buffers.goalDistance));
    NAMO_TRY(search::crossingField(goal, *ctx.grid, ctx.buffers.memory, ctx.budget, ctx.buffers.crossings));
    return findFirstObstacle({start, goal, acc, &avoid}, settings, ctx, *result);
  }
};

TEST(Heuristic, Figure1PathCrossesTheChairIntoTheOtherRoom) {
  World w;
  test::figure1(*w.scene);
  ASSERT_EQ(prepareWorld(*w.scene, w.settings, *w.ws, &w.ctx), Status::kOk);
  const search::GridSpec& s = w.ctx.grid->spec();
  const std::int32_t start = s.cellOf({0.8, 2.5});
  const std::int32_t goal = s.cellOf(w.scene->goal);
  const std::uint16_t acc = w.ctx.buffers.labels[start];
  ASSERT_NE(acc, 0);
  EXPECT_NE(w.ctx.buffers.labels[goal], acc);
  AvoidList avoid;
  ASSERT_EQ(w.find(start, goal, acc, avoid), Status::kOk);
  EXPECT_FALSE(w.result->direct);
  EXPECT_EQ(w.result->object, 2);  // the chair
  EXPECT_EQ(w.result->component, w.ctx.buffers.labels[goal]);
  EXPECT_GT(s.centre(w.result->entryCell).x, 2.6);
  EXPECT_LT(s.centre(w.result->exitCell).x, 2.4);
  EXPECT_FALSE(w.result->crossing.empty());
  for (std::int32_t c : w.result->crossing) EXPECT_EQ(lowestCover(w.ctx, c), 2);
  // Cost: the straight cells plus one obstacle entered.
  const std::int32_t weight = static_cast<std::int32_t>(w.settings.obstacleWeight / s.resolution *
                                                        search::kStraightCost + 0.5);
  EXPECT_GE(w.result->cost, search::octileCost(s, start, goal) + weight);

  // With (chair, other room) avoided there is no other way.
  ASSERT_EQ(avoid.pushBack({2, w.result->entryCell}), Status::kOk);
  EXPECT_EQ(w.find(start, goal, acc, avoid), Status::kNoSolution);
}

TEST(Heuristic, SecondDoorwayIsTheAlternativeOnceTheFirstIsAvoided) {
  World w;
  test::figure1(*w.scene);
  // A second doorway at y in [0.5, 1.5] with a box in it.
  w.scene->objects[0].footprint[2] = {2.6, 0.5};
  w.scene->objects[0].footprint[3] = {2.4, 0.5};
  test::addBox(*w.scene, "wall_m", 2.4, 1.5, 2.6, 2.0, false);
  test::addBox(*w.scene, "box", 2.25, 0.75, 2.75, 1.25, true);
  ASSERT_EQ(prepareWorld(*w.scene, w.settings, *w.ws, &w.ctx), Status::kOk);
  const search::GridSpec& s = w.ctx.grid->spec();
  const std::int32_t start = s.cellOf({0.8, 2.5});
  const std::int32_t goal = s.cellOf(w.scene->goal);
  const std::uint16_t acc = w.ctx.buffers.labels[start];
  AvoidList avoid;
  ASSERT_EQ(w.find(start, goal, acc, avoid), Status::kOk);
  EXPECT_EQ(w.result->object, 2);  // the chair's doorway is on the straight line
  ASSERT_EQ(avoid.pushBack({2, w.result->entryCell}), Status::kOk);
  ASSERT_EQ(w.find(start, goal, acc, avoid), Status::kOk);
  EXPECT_EQ(w.result->object, 4);  // the box in the second doorway
}

TEST(Heuristic, GoalInsideAnObstacleRegionIsTheGoalComponent) {
  World w;
  test::figure1(*w.scene);
  w.scene->goal = {2.5, 2.5};  // in the chair's region
  ASSERT_EQ(prepareWorld(*w.scene, w.settings, *w.ws, &w.ctx), Status::kOk);
  const search::GridSpec& s = w.ctx.grid->spec();
  const std::int32_t start = s.cellOf({0.8, 2.5});
  const std::int32_t goal = s.cellOf(w.scene->goal);
  AvoidList avoid;
  ASSERT_EQ(w.find(start, goal, w.ctx.buffers.labels[start], avoid), Status::kOk);
  EXPECT_EQ(w.result->object, 2);
  EXPECT_EQ(w.result->component, kGoalComponent);
  EXPECT_EQ(w.result->entryCell, goal);
}

}  // namespace
}  // namespace namo::planner
