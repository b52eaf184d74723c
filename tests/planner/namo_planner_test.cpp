// NAMO-PLAN end to end on scenes built in code: solved plans obey the
// spec's six rules (core checker), unsolvable scenes answer no_plan, the
// budget is its own status, planning allocates nothing, and plans hash to
// golden constants on every target.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <memory>

#include "core/common/hash.hpp"
#include "core/planner/namo_planner.hpp"
#include "core/planner/plan_check.hpp"
#include "core/planner/scene_check.hpp"
#include "tests/planner/test_scenes.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::planner {
namespace {

using common::Status;

struct Fixture {
  std::unique_ptr<NamoWorkspace25> ws = std::make_unique<NamoWorkspace25>();
  std::unique_ptr<PlanCheckWorkspace> check = std::make_unique<PlanCheckWorkspace>();
  std::unique_ptr<Plan> plan = std::make_unique<Plan>();
  std::unique_ptr<Scene> scene = std::make_unique<Scene>();
};

// outcome: planNamo's Status, hashed as plan files record it (solved 0,
// no_plan 1, error 2, then the error's code).
std::uint64_t hashPlan(const Plan& p, Status outcome) {
  common::Hash64 h;
  const bool error = outcome != Status::kOk && outcome != Status::kNoSolution;
  h.addU64(outcome == Status::kOk ? 0U : (error ? 2U : 1U));
  h.addU64(error ? static_cast<std::uint64_t>(outcome) : 0U);
  h.addU64(p.steps.size());
  for (const PlanStep& s : p.steps) {
    h.addU64(static_cast<std::uint64_t>(s.type));
    h.add(static_cast<std::int64_t>(s.object));
    h.addU64(s.contactCount);
    for (std::uint8_t c = 0; c < s.contactCount; ++c) {
      h.add(s.contacts[c].x);
      h.add(s.contacts[c].y);
      h.add(s.contacts[c].z);
    }
    h.addU64(s.firstPose);
    h.addU64(s.poseCount);
  }
  for (const geometry::Pose2& q : p.poses) {
    h.add(q.x);
    h.add(q.y);
    h.add(q.yaw);
  }
  h.add(p.stats.expansions);
  return h.value();
}

int manipulations(const Plan& p) {
  int n = 0;
  for (const PlanStep& s : p.steps) n += s.type == StepType::kManipulate ? 1 : 0;
  return n;
}

void expectValid(Fixture& f) {
  const PlanCheckResult r = checkPlan(*f.scene, *f.plan, *f.check);
  EXPECT_TRUE(r.valid()) << "violation " << toString(r.violation) << " at step " << r.step << " ("
                         << r.where.x << ", " << r.where.y << ") value " << r.value << " limit "
                         << r.limit;
}

// A push moves the object away from the torso: along torso -> contact.
bool isPush(const Plan& p, const PlanStep& s) {
  const geometry::Vec2 from = p.poses[s.firstPose].position();
  const geometry::Vec2 to = p.poses[s.firstPose + s.poseCount - 1].position();
  const geometry::Vec2 contact{s.contacts[0].x, s.contacts[0].y};
  return geometry::dot(to - from, contact - from) > 0.0;
}

TEST(NamoPlanner, Figure1PushesTheChairOutOfTheDoorway) {
  Fixture f;
  test::figure1(*f.scene);
  ASSERT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), Status::kOk);
  EXPECT_EQ(manipulations(*f.plan), 1);
  EXPECT_EQ(f.plan->steps.size(), 3U);
  EXPECT_EQ(f.plan->steps[1].object, 2);
  EXPECT_TRUE(isPush(*f.plan, f.plan->steps[1]));
  EXPECT_GT(f.plan->stats.expansions, 0);
  expectValid(f);
}

// The executive replans from estimated poses that can sit a few mm inside
// the clearance the planner keeps (radius - pathSlack) but inside what the
// scene checker accepts (radius - kClearanceSlack_m). The start is moved
// out first; before, 0.295 m from the chair answered no_plan.
TEST(NamoPlanner, StartJustInsideTheRadiusIsMovedOutAndSolves) {
  for (const double gap : {0.2901, 0.295, 0.2959}) {
    SCOPED_TRACE(gap);
    Fixture f;
    test::figure1(*f.scene);
    f.scene->robot.start = {2.25 - gap, 2.5, 0.0};  // the chair's west side is x = 2.25
    auto sc = std::make_unique<SceneCheckWorkspace>();
    ASSERT_EQ(checkScene(*f.scene, *sc).status, Status::kOk);
    ASSERT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), Status::kOk);
    EXPECT_EQ(manipulations(*f.plan), 1);
    // The plan starts at the start, then stands clear: straight out west.
    ASSERT_GE(f.plan->poses.size(), 2U);
    EXPECT_EQ(f.plan->poses[0].x, f.scene->robot.start.x);
    EXPECT_EQ(f.plan->poses[0].y, f.scene->robot.start.y);
    const geometry::Pose2 out = f.plan->poses[1];
    EXPECT_NEAR(out.y, 2.5, 1e-9);
    EXPECT_GE(2.25 - out.x, 0.3 - NamoSettings{}.pathSlack);
    EXPECT_LT(2.25 - out.x, 0.3);
    expectValid(f);
  }
  // Clear at 0.30 m: planned from the start itself, no moved-out pose (one
  // would sit inside 0.30 m of the chair; the least-work grasp is 1.5 cm
  // behind the start, clear).
  Fixture f;
  test::figure1(*f.scene);
  f.scene->robot.start = {1.95, 2.5, 0.0};
  ASSERT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), Status::kOk);
  const geometry::Pose2 next = f.plan->poses[1];
  EXPECT_GE(2.25 - next.x, 0.3);
}

// Equally close to two footprints on opposite sides: no way out along the
// gradient. The answer names the start (kCollision), never no_plan.
TEST(NamoPlanner, StartWedgedInsideTheRadiusIsACollisionNotNoPlan) {
  Fixture f;
  test::figure1(*f.scene);
  f.scene->robot.start = {1.0, 2.5, 0.0};
  test::addBox(*f.scene, "shelf_n", 0.5, 2.795, 1.5, 3.2, false);
  test::addBox(*f.scene, "shelf_s", 0.5, 1.8, 1.5, 2.205, false);
  auto sc = std::make_unique<SceneCheckWorkspace>();
  ASSERT_EQ(checkScene(*f.scene, *sc).status, Status::kOk);
  EXPECT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), Status::kCollision);
  EXPECT_TRUE(f.plan->steps.empty());
}

// The paper pulls the table and pushes the chair; here both are pulled
// (the chair 0.2 m at -135 degrees, the least displacement that opens the
// second doorway), so the test claims neither way for the chair.
TEST(NamoPlanner, Figure4MovesTableWithTwoHandsThenChair) {
  Fixture f;
  test::figure4(*f.scene);
  ASSERT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), Status::kOk);
  bool movedTable = false;
  bool movedChair = false;
  for (const PlanStep& s : f.plan->steps) {
    if (s.type != StepType::kManipulate) continue;
    if (s.object == 2) {
      movedTable = true;
      EXPECT_EQ(s.contactCount, 2);
    }
    if (s.object == 5) {
      movedChair = true;
      EXPECT_EQ(s.contactCount, 1);
    }
  }
  EXPECT_TRUE(movedTable);
  EXPECT_TRUE(movedChair);
  expectValid(f);
}

TEST(NamoPlanner, FreeGoalNeedsNoManipulation) {
  Fixture f;
  test::figure1(*f.scene);
  f.scene->goal = {1.5, 4.0};
  ASSERT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), Status::kOk);
  EXPECT_EQ(f.plan->steps.size(), 1U);
  expectValid(f);
}

TEST(NamoPlanner, StaticChairMeansNoPlan) {
  Fixture f;
  test::sealedRoom(*f.scene);
  ASSERT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), Status::kNoSolution);
  EXPECT_TRUE(f.plan->steps.empty());
}

TEST(NamoPlanner, GoalInsideStaticPillarMeansNoPlan) {
  Fixture f;
  test::goalInPillar(*f.scene);
  ASSERT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), Status::kNoSolution);
}

TEST(NamoPlanner, DepthZeroCannotMoveAnything) {
  Fixture f;
  test::figure1(*f.scene);
  NamoSettings s;
  s.maxDepth = 0;
  ASSERT_EQ(planNamo(*f.scene, s, *f.ws, *f.plan), Status::kNoSolution);
}

TEST(NamoPlanner, BudgetExhaustionIsItsOwnStatus) {
  Fixture f;
  test::figure1(*f.scene);
  NamoSettings s;
  s.maxExpansions = 50;
  EXPECT_EQ(planNamo(*f.scene, s, *f.ws, *f.plan), Status::kBudgetExhausted);
  EXPECT_TRUE(f.plan->steps.empty());
  EXPECT_GT(f.plan->stats.expansions, 50);
}

TEST(NamoPlanner, BadInputIsRefused) {
  Fixture f;
  test::figure1(*f.scene);
  f.scene->robot.radius = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), Status::kInvalidArgument);
  EXPECT_TRUE(f.plan->steps.empty());
  test::figure1(*f.scene);
  f.scene->objects[2].footprint.clear();
  (void)f.scene->objects[2].footprint.pushBack({2.3, 2.3});
  (void)f.scene->objects[2].footprint.pushBack({2.5, 2.5});
  (void)f.scene->objects[2].footprint.pushBack({2.7, 2.7});
  EXPECT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), Status::kDegenerate);
}

TEST(NamoPlanner, GridTooLargeForWorkspaceIsCapacityExceeded) {
  Fixture f;
  test::figure1(*f.scene);
  f.scene->bounds.max = {12.0, 12.0};
  EXPECT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), Status::kCapacityExceeded);
}

TEST(NamoPlanner, PlanningAllocatesNothing) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  Fixture f;
  test::figure4(*f.scene);
  std::size_t count = 0;
  {
    test::AllocationCounter counter;
    const Status s = planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan);
    count = counter.count();
    EXPECT_EQ(s, Status::kOk);
  }
  EXPECT_EQ(count, 0U);
}

TEST(NamoPlanner, SameSceneSamePlan) {
  Fixture a;
  Fixture b;
  test::figure4(*a.scene);
  test::figure4(*b.scene);
  ASSERT_EQ(planNamo(*a.scene, NamoSettings{}, *a.ws, *a.plan), Status::kOk);
  ASSERT_EQ(planNamo(*b.scene, NamoSettings{}, *b.ws, *b.plan), Status::kOk);
  // A reused workspace gives the same plan as a fresh one.
  ASSERT_EQ(planNamo(*a.scene, NamoSettings{}, *a.ws, *a.plan), Status::kOk);
  EXPECT_EQ(hashPlan(*a.plan, Status::kOk), hashPlan(*b.plan, Status::kOk));
}

// Golden hashes: the same bits on x86-64, aarch64 and Cortex-M7.
TEST(NamoPlanner, PlansHashToGoldenConstants) {
  struct Case {
    const char* name;
    void (*build)(Scene&);
    Status outcome;
    std::uint64_t golden;
  };
  const Case cases[] = {
      {"figure1", test::figure1, Status::kOk, 0x6f6d8a206237c87bULL},
      {"figure4", test::figure4, Status::kOk, 0x5bf901358341b2e5ULL},
      {"sealed", test::sealedRoom, Status::kNoSolution, 0x0f0897ee5b002018ULL},
  };
  for (const Case& c : cases) {
    Fixture f;
    c.build(*f.scene);
    ASSERT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), c.outcome) << c.name;
    const std::uint64_t h = hashPlan(*f.plan, c.outcome);
    std::printf("%s plan hash 0x%016" PRIx64 "\n", c.name, h);
    EXPECT_EQ(h, c.golden) << c.name;
  }
  Fixture f;
  test::clutterScene(*f.scene, 10, 5.0, 7);
  ASSERT_EQ(planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan), Status::kOk);
  const std::uint64_t h = hashPlan(*f.plan, Status::kOk);
  std::printf("clutter10 seed 7 plan hash 0x%016" PRIx64 "\n", h);
  EXPECT_EQ(h, 0x4f9e3016df3432d8ULL);
}

// Seeded property test: whatever the clutter, a solved plan is valid and
// the answer is never an error.
TEST(NamoPlanner, RandomClutterPlansAreValid) {
  const std::uint64_t seed = 20261213;
  std::printf("seed %" PRIu64 "\n", seed);
  int solved = 0;
  for (int i = 0; i < 12; ++i) {
    Fixture f;
    test::clutterScene(*f.scene, 2 + i % 10, 5.0, seed + i);
    const Status s = planNamo(*f.scene, NamoSettings{}, *f.ws, *f.plan);
    ASSERT_TRUE(s == Status::kOk || s == Status::kNoSolution) << "scene " << i << ": " << common::toString(s);
    if (s == Status::kOk) {
      ++solved;
      expectValid(f);
    }
  }
  std::printf("solved %d of 12\n", solved);
  EXPECT_GT(solved, 8);
}

}  // namespace
}  // namespace namo::planner
