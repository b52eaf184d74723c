// Plan files: reading the hand-written plans, writing them back, and the
// field-naming messages for broken ones.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/planner/plan.hpp"
#include "core/planner/scene.hpp"
#include "port/host/plan_io.hpp"
#include "port/host/scene_io.hpp"

namespace namo::port::host {
namespace {

using planner::Plan;
using planner::Scene;
using planner::StepType;

struct PlanIo : ::testing::Test {
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(loadSceneFile("data/scenes/figure1_chair.scene.json", *scene, error)) << error;
  }
  std::unique_ptr<Scene> scene = std::make_unique<Scene>();
  std::unique_ptr<Plan> plan = std::make_unique<Plan>();
  std::unique_ptr<Plan> again = std::make_unique<Plan>();
};

TEST_F(PlanIo, ReadsEveryFieldOfASolvedPlan) {
  std::string error;
  PlanReadInfo info;
  ASSERT_TRUE(loadPlanFile("tests/planner_io/plans/figure1_valid.plan.json", *scene, *plan, error, &info)) << error;
  EXPECT_EQ(info.sceneName, "figure1_chair");
  EXPECT_EQ(info.outcome, common::Status::kOk);
  ASSERT_EQ(plan->steps.size(), 5u);
  EXPECT_EQ(plan->steps[0].type, StepType::kNavigate);
  EXPECT_EQ(plan->steps[1].type, StepType::kManipulate);
  EXPECT_EQ(plan->steps[1].object, findObject(*scene, "chair"));
  EXPECT_EQ(plan->steps[1].contactCount, 1);
  EXPECT_DOUBLE_EQ(plan->steps[1].contacts[0].x, 2.3);
  EXPECT_DOUBLE_EQ(plan->steps[1].contacts[0].z, 0.7);
  EXPECT_EQ(plan->steps[2].poseCount, 3u);
  EXPECT_DOUBLE_EQ(plan->poses[plan->steps[2].firstPose + 2].yaw, 1.5707963267948966);
  EXPECT_EQ(plan->poses.size(), 2u + 2u + 3u + 2u + 3u);
  EXPECT_EQ(plan->stats.planTimeUs, 123);
  EXPECT_EQ(plan->stats.expansions, 45);
}

TEST_F(PlanIo, WriteThenReadGivesTheSamePlan) {
  std::string error;
  for (const char* f : {"figure1_valid", "figure1_no_plan", "figure1_error", "figure1_rule5_two_contacts_small"}) {
    SCOPED_TRACE(f);
    PlanReadInfo info;
    ASSERT_TRUE(loadPlanFile(std::string("tests/planner_io/plans/") + f + ".plan.json", *scene, *plan, error, &info))
        << error;
    const std::string text = planToJson(*scene, *plan, info.outcome);
    PlanReadInfo infoAgain;
    ASSERT_TRUE(parsePlan(text, *scene, *again, error, &infoAgain)) << error << "\n" << text;
    EXPECT_EQ(infoAgain.outcome, info.outcome);
    ASSERT_EQ(again->steps.size(), plan->steps.size());
    for (std::size_t i = 0; i < plan->steps.size(); ++i) {
      const auto& a = plan->steps[i];
      const auto& b = again->steps[i];
      EXPECT_EQ(a.type, b.type);
      EXPECT_EQ(a.object, b.object);
      EXPECT_EQ(a.contactCount, b.contactCount);
      for (int c = 0; c < a.contactCount; ++c) {
        EXPECT_EQ(a.contacts[c].x, b.contacts[c].x);
        EXPECT_EQ(a.contacts[c].y, b.contacts[c].y);
        EXPECT_EQ(a.contacts[c].z, b.contacts[c].z);
      }
      ASSERT_EQ(a.poseCount, b.poseCount);
      for (std::uint32_t k = 0; k < a.poseCount; ++k) {
        const auto& p = plan->poses[a.firstPose + k];
        const auto& q = again->poses[b.firstPose + k];
        EXPECT_EQ(p.x, q.x);
        EXPECT_EQ(p.y, q.y);
        EXPECT_EQ(p.yaw, q.yaw);
      }
    }
    EXPECT_EQ(again->stats.planTimeUs, plan->stats.planTimeUs);
    EXPECT_EQ(again->stats.expansions, plan->stats.expansions);
    EXPECT_EQ(planToJson(*scene, *again, infoAgain.outcome), text);  // stable output
  }
}

TEST_F(PlanIo, ErrorPlansCarryCodeAndMessage) {
  std::string error;
  PlanReadInfo info;
  ASSERT_TRUE(loadPlanFile("tests/planner_io/plans/figure1_error.plan.json", *scene, *plan, error, &info)) << error;
  EXPECT_EQ(info.outcome, common::Status::kBudgetExhausted);
  EXPECT_EQ(info.errorCode, "budget_exhausted");
  EXPECT_EQ(info.errorMessage, "expansion budget of 100000 used up");
  const std::string text = planToJson(*scene, *plan, info.outcome, info.errorMessage);
  EXPECT_NE(text.find("\"error\": { \"code\": \"budget_exhausted\", \"message\": \"expansion budget of 100000 used up\" }"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"steps\": []"), std::string::npos) << text;
}

TEST_F(PlanIo, BrokenPlansNameTheField) {
  struct Case {
    const char* text;
    PlanReadError kind;
    const char* expect;
  };
  const Case cases[] = {
      {R"({"namo_plan": 1, "status": "solved", "steps": [{"type": "navigate", "path": [[0, 0]]}]})",
       PlanReadError::kFormat, "steps[0].path[0]: expected [x, y, yaw] numbers"},
      {R"({"namo_plan": 1, "status": "done", "steps": []})", PlanReadError::kFormat, "status: unknown status \"done\""},
      {R"({"namo_plan": 1, "status": "solved", "steps": [{"type": "fly", "path": [[0, 0, 0]]}]})",
       PlanReadError::kFormat, "steps[0].type: unknown step type \"fly\""},
      {R"({"namo_plan": 1, "status": "error", "steps": []})", PlanReadError::kFormat, "error: a plan with status error"},
      {R"({"namo_plan": 1, "status": "solved", "steps": [{"type": "manipulate", "object": "chair",
          "contacts": [[1, 2, 3], [1, 2, 3], [1, 2, 3]], "path": [[0, 0, 0]]}]})",
       PlanReadError::kFormat, "steps[0].contacts: 3 contacts, at most 2"},
      {R"({"namo_plan": 1, "status": "solved", "steps": [)", PlanReadError::kUnreadable, "malformed JSON"},
      {R"([1, 2])", PlanReadError::kFormat, "expected a JSON object at the top level"},
      // Found by plan_fuzz: a count beyond 64 bits was cast (undefined).
      {R"({"namo_plan": 1, "status": "no_plan", "stats": {"expansions": 4.5e45}})", PlanReadError::kFormat,
       "stats.expansions: 4.5e+45 is out of range (|value| <= 9e+18)"},
      {R"({"namo_plan": 1, "status": "solved", "steps": [{"type": "navigate", "path": [[0, 2e4, 0]]}]})",
       PlanReadError::kFormat, "steps[0].path[0][1]: 20000 is out of range (|value| <= 10000)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    std::string error;
    PlanReadInfo info;
    EXPECT_FALSE(parsePlan(c.text, *scene, *plan, error, &info));
    EXPECT_EQ(info.kind, c.kind);
    EXPECT_NE(error.find(c.expect), std::string::npos) << error;
  }
}

TEST_F(PlanIo, UnknownObjectIsLeftForTheCheckerToReportInOrder) {
  std::string error;
  PlanReadInfo info;
  ASSERT_TRUE(loadPlanFile("tests/planner_io/plans/figure1_format_unknown_object.plan.json", *scene, *plan, error,
                           &info))
      << error;
  EXPECT_EQ(plan->steps[1].object, -1);
  EXPECT_EQ(info.unknownObject, "sofa");
}

TEST_F(PlanIo, TooManyPosesIsACapacityError) {
  std::string text = R"({"namo_plan": 1, "status": "solved", "steps": [{"type": "navigate", "path": [)";
  for (std::size_t i = 0; i <= limits::kMaxPlanPoses; ++i) text += i ? ", [1, 1, 0]" : "[1, 1, 0]";
  text += "]}]}";
  std::string error;
  PlanReadInfo info;
  EXPECT_FALSE(parsePlan(text, *scene, *plan, error, &info));
  EXPECT_EQ(info.kind, PlanReadError::kUnreadable);
  EXPECT_NE(error.find("limits::kMaxPlanPoses"), std::string::npos) << error;
}

}  // namespace
}  // namespace namo::port::host
