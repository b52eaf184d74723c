// core/planner/plan_check: each of the spec's six rules, broken on purpose,
// is reported with the rule, the step and the place; a valid plan passes;
// checking allocates nothing and gives the same answers on every target.
#include "core/planner/plan_check.hpp"

#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <memory>

#include "core/common/hash.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::planner {
namespace {

using geometry::Pose2;
constexpr double kHalfPi = 1.5707963267948966;

void name(Name& n, const char* s) {
  n = Name{};
  std::strncpy(n.text, s, sizeof n.text - 1);
}

void addBox(Scene& s, const char* id, bool movable, ObjectClass cls, double x0, double y0, double x1, double y1) {
  SceneObject o;
  name(o.id, id);
  o.movable = movable;
  o.objectClass = cls;
  ASSERT_EQ(o.footprint.pushBack({x0, y0}), common::Status::kOk);
  ASSERT_EQ(o.footprint.pushBack({x1, y0}), common::Status::kOk);
  ASSERT_EQ(o.footprint.pushBack({x1, y1}), common::Status::kOk);
  ASSERT_EQ(o.footprint.pushBack({x0, y1}), common::Status::kOk);
  ASSERT_EQ(s.objects.pushBack(o), common::Status::kOk);
}

// data/scenes/figure1_chair in code: a room whose doorway a chair blocks,
// plus a large table.
std::unique_ptr<Scene> figure1() {
  auto s = std::make_unique<Scene>();
  name(s->name, "figure1_chair");
  s->bounds = {{0.0, 0.0}, {5.0, 5.0}};
  s->robot.start = {0.8, 2.5, 0.0};
  s->goal = {4.2, 2.5};
  addBox(*s, "wall_door_s", false, ObjectClass::kSmall, 2.5, 0.0, 2.6, 2.0);
  addBox(*s, "wall_door_n", false, ObjectClass::kSmall, 2.5, 3.0, 2.6, 5.0);
  addBox(*s, "chair", true, ObjectClass::kSmall, 2.3, 2.25, 2.8, 2.75);  // index 2
  addBox(*s, "bed", false, ObjectClass::kSmall, 0.1, 3.6, 1.5, 4.9);
  addBox(*s, "table", true, ObjectClass::kLarge, 3.4, 3.6, 4.6, 4.4);  // index 4
  return s;
}

class PlanBuilder {
 public:
  explicit PlanBuilder(Plan& p) : m_plan(p) {
    m_plan = Plan{};
  }
  PlanBuilder& nav(std::initializer_list<Pose2> path) { return step(StepType::kNavigate, -1, {}, path); }
  PlanBuilder& man(std::int32_t object, std::initializer_list<Contact> contacts, std::initializer_list<Pose2> path) {
    return step(StepType::kManipulate, object, contacts, path);
  }

 private:
  PlanBuilder& step(StepType type, std::int32_t object, std::initializer_list<Contact> contacts,
                    std::initializer_list<Pose2> path) {
    PlanStep s;
    s.type = type;
    s.object = object;
    for (const Contact& c : contacts) s.contacts[s.contactCount++] = c;
    s.firstPose = static_cast<std::uint32_t>(m_plan.poses.size());
    for (const Pose2& p : path) EXPECT_EQ(m_plan.poses.pushBack(p), common::Status::kOk);
    s.poseCount = static_cast<std::uint32_t>(path.size());
    EXPECT_EQ(m_plan.steps.pushBack(s), common::Status::kOk);
    return *this;
  }
  Plan& m_plan;
};

// tests/planner_io/plans/figure1_valid.plan.json: pull the chair back, push
// it north out of the doorway, walk to the goal.
void validPlan(Plan& p, double pullTo = 1.2, double pushTo = 2.4) {
  PlanBuilder(p)
      .nav({{0.8, 2.5, 0.0}, {1.7, 2.5, 0.0}})
      .man(2, {{2.3, 2.5, 0.7}}, {{1.7, 2.5, 0.0}, {pullTo, 2.5, 0.0}})
      .nav({{pullTo, 2.5, 0.0}, {1.2, 1.6, 0.0}, {2.05, 1.6, kHalfPi}})
      .man(2, {{2.05, 2.25, 0.7}}, {{2.05, 1.6, kHalfPi}, {2.05, pushTo, kHalfPi}})
      .nav({{2.05, pushTo, kHalfPi}, {2.55, 2.5, 0.0}, {4.2, 2.5, 0.0}});
}

struct PlanCheck : ::testing::Test {
  std::unique_ptr<Scene> scene = figure1();
  std::unique_ptr<Plan> plan = std::make_unique<Plan>();
  std::unique_ptr<PlanCheckWorkspace> ws = std::make_unique<PlanCheckWorkspace>();
  PlanCheckResult check() { return checkPlan(*scene, *plan, *ws); }
};

TEST_F(PlanCheck, ValidPlanPasses) {
  validPlan(*plan);
  const PlanCheckResult r = check();
  EXPECT_TRUE(r.valid()) << toString(r.violation) << " step " << r.step;
  EXPECT_EQ(r.steps, 5);
  EXPECT_EQ(r.moved, 2);
}

TEST_F(PlanCheck, CheckingAllocatesNothing) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  validPlan(*plan);
  test::AllocationCounter counter;
  const PlanCheckResult r = check();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(r.valid());
}

TEST_F(PlanCheck, APlanWithoutStepsSolvesNothing) {
  EXPECT_EQ(check().violation, PlanViolation::kNoSteps);
  EXPECT_EQ(check().rule(), PlanRule::kFormat);
}

TEST_F(PlanCheck, Rule1StartAndContinuity) {
  PlanBuilder(*plan).nav({{0.9, 2.5, 0.0}, {1.7, 2.5, 0.0}});
  PlanCheckResult r = check();
  EXPECT_EQ(r.rule(), PlanRule::kContinuity);
  EXPECT_EQ(r.step, 0);
  EXPECT_NEAR(r.value, 0.1, 1e-12);

  validPlan(*plan);
  plan->poses[plan->steps[2].firstPose].x = 1.25;  // 5 cm jump before step 2
  r = check();
  EXPECT_EQ(r.violation, PlanViolation::kDiscontinuous);
  EXPECT_EQ(r.step, 2);

  validPlan(*plan);
  plan->poses[plan->steps[2].firstPose].x = 1.2009;  // 0.9 mm is within tolerance
  EXPECT_TRUE(check().valid());
}

TEST_F(PlanCheck, Rule2ClearanceFromObjectsAndBounds) {
  PlanBuilder(*plan).nav({{0.8, 2.5, 0.0}, {4.2, 2.5, 0.0}});  // through the chair
  PlanCheckResult r = check();
  EXPECT_EQ(r.violation, PlanViolation::kTooCloseToObject);
  EXPECT_EQ(r.object, 2);
  EXPECT_NEAR(r.where.x, 2.016, 1e-3);  // the first 1 cm sample within 0.29 m
  EXPECT_LT(r.value, 0.29);

  PlanBuilder(*plan).nav({{0.8, 2.5, 0.0}, {0.2, 2.5, 0.0}});
  r = check();
  EXPECT_EQ(r.violation, PlanViolation::kTooCloseToBounds);
  EXPECT_TRUE(r.boundsHit);
  EXPECT_EQ(r.rule(), PlanRule::kClearance);
}

TEST_F(PlanCheck, Rule3ContactOnOutlineAndWithinReach) {
  validPlan(*plan);
  plan->steps[1].contacts[0].x = 2.2;  // 10 cm inside the chair
  PlanCheckResult r = check();
  EXPECT_EQ(r.violation, PlanViolation::kContactOffOutline);
  EXPECT_EQ(r.step, 1);
  EXPECT_NEAR(r.value, 0.1, 1e-9);

  validPlan(*plan);
  plan->steps[1].contacts[0].x = 2.32;  // 2 cm: within tolerance
  EXPECT_TRUE(check().valid());

  PlanBuilder(*plan)
      .nav({{0.8, 2.5, 0.0}, {1.4, 2.5, 0.0}})
      .man(2, {{2.3, 2.5, 0.7}}, {{1.4, 2.5, 0.0}, {0.9, 2.5, 0.0}});
  r = check();
  EXPECT_EQ(r.violation, PlanViolation::kContactOutOfReach);
  EXPECT_NEAR(r.value, 0.9, 1e-9);
}

TEST_F(PlanCheck, Rule4StaticObjectsBoundsAndCollisions) {
  validPlan(*plan);
  plan->steps[1].object = 3;  // the bed
  EXPECT_EQ(check().violation, PlanViolation::kStaticObject);

  // Push the chair east through the door until it crosses the bounds.
  PlanBuilder(*plan)
      .nav({{0.8, 2.5, 0.0}, {1.7, 2.5, 0.0}})
      .man(2, {{2.3, 2.5, 0.7}}, {{1.7, 2.5, 0.0}, {4.5, 2.5, 0.0}});
  PlanCheckResult r = check();
  EXPECT_EQ(r.violation, PlanViolation::kObjectLeavesBounds);
  EXPECT_EQ(r.rule(), PlanRule::kHeldObject);
  EXPECT_NEAR(r.where.x, 3.9, 0.011);  // the chair's east edge reaches x = 5

  // Pull the chair far west (x 1.4..1.9), then push it north into the bed
  // (x 0.1..1.5, y from 3.6).
  PlanBuilder(*plan)
      .nav({{0.8, 2.5, 0.0}, {1.7, 2.5, 0.0}})
      .man(2, {{2.3, 2.5, 0.7}}, {{1.7, 2.5, 0.0}, {0.8, 2.5, 0.0}})
      .nav({{0.8, 2.5, 0.0}, {0.8, 1.6, 0.0}, {1.65, 1.6, kHalfPi}})
      .man(2, {{1.65, 2.25, 0.7}}, {{1.65, 1.6, kHalfPi}, {1.65, 2.6, kHalfPi}});
  r = check();
  EXPECT_EQ(r.violation, PlanViolation::kObjectCollides);
  EXPECT_EQ(r.object, 2);
  EXPECT_EQ(r.other, 3);
}

TEST_F(PlanCheck, Rule5SmallObjectActionSpace) {
  validPlan(*plan);
  plan->poses[plan->steps[1].firstPose + 1] = {1.2, 2.5, 0.3};
  EXPECT_EQ(check().violation, PlanViolation::kYawChanges);

  PlanBuilder(*plan)
      .nav({{0.8, 2.5, 0.0}, {1.7, 2.5, 0.0}})
      .man(2, {{2.3, 2.5, 0.7}}, {{1.7, 2.5, 0.0}, {1.7, 2.0, 0.0}});  // sideways
  EXPECT_EQ(check().violation, PlanViolation::kSmallNotAlongHeading);

  PlanBuilder(*plan)
      .nav({{0.8, 2.5, 0.0}, {1.7, 2.5, 0.0}})
      .man(2, {{2.3, 2.5, 0.7}}, {{1.7, 2.5, 0.0}, {1.45, 2.6, 0.0}, {1.2, 2.5, 0.0}});
  EXPECT_EQ(check().violation, PlanViolation::kNotStraight);

  PlanBuilder(*plan)
      .nav({{0.8, 2.5, 0.0}, {1.7, 2.5, 0.0}})
      .man(2, {{2.3, 2.5, 0.7}}, {{1.7, 2.5, 0.0}, {1.7, 2.5, 0.0}});
  EXPECT_EQ(check().violation, PlanViolation::kNoMotion);

  PlanBuilder(*plan)
      .nav({{0.8, 2.5, 0.0}, {1.7, 2.5, 0.0}})
      .man(2, {{2.3, 2.4, 0.7}, {2.3, 2.6, 0.7}}, {{1.7, 2.5, 0.0}, {1.2, 2.5, 0.0}});
  EXPECT_EQ(check().violation, PlanViolation::kWrongContactCount);

  // Heading 0.3 rad: along the heading but not one of the 8 directions.
  PlanBuilder(*plan)
      .nav({{0.8, 2.5, 0.0}, {1.7, 2.5, 0.3}})
      .man(2, {{2.3, 2.5, 0.7}}, {{1.7, 2.5, 0.3}, {1.7 - 0.5 * 0.955336489125606, 2.5 - 0.5 * 0.29552020666134,
                                                    0.3}});
  const PlanCheckResult r = check();
  EXPECT_EQ(r.violation, PlanViolation::kSmallHeadingNotOf8);
  EXPECT_EQ(r.rule(), PlanRule::kActionSpace);
}

TEST_F(PlanCheck, Rule5LargeObjectActionSpace) {
  // Clear the doorway as in the valid plan, then push the table (3.4..4.6 x
  // 3.6..4.4) east from its west side.
  const auto pull = [&](std::initializer_list<Contact> contacts, double y) {
    PlanBuilder(*plan)
        .nav({{0.8, 2.5, 0.0}, {1.7, 2.5, 0.0}})
        .man(2, {{2.3, 2.5, 0.7}}, {{1.7, 2.5, 0.0}, {1.2, 2.5, 0.0}})
        .nav({{1.2, 2.5, 0.0}, {1.2, 1.6, 0.0}, {2.05, 1.6, kHalfPi}})
        .man(2, {{2.05, 2.25, 0.7}}, {{2.05, 1.6, kHalfPi}, {2.05, 2.4, kHalfPi}})
        .nav({{2.05, 2.4, kHalfPi}, {2.55, 2.5, 0.0}, {2.9, 2.5, 0.0}, {2.9, y, 0.0}})
        .man(4, contacts, {{2.9, y, 0.0}, {3.1, y, 0.0}});
  };
  pull({{3.4, 3.8, 0.7}, {3.4, 4.2, 0.7}}, 4.0);
  EXPECT_EQ(check().violation, PlanViolation::kGoalMissed) << toString(check().violation);  // legal move
  pull({{3.4, 4.0, 0.7}}, 4.0);
  EXPECT_EQ(check().violation, PlanViolation::kWrongContactCount);
  pull({{3.4, 3.8, 0.7}, {3.5, 3.6, 0.7}}, 4.0);
  EXPECT_EQ(check().violation, PlanViolation::kLargeNotPerpendicular);
  pull({{3.4, 3.65, 0.7}, {3.4, 3.85, 0.7}}, 3.75);  // line of action 25 cm off the centroid
  const PlanCheckResult r = check();
  EXPECT_EQ(r.violation, PlanViolation::kLargeCentroidOffLine);
  EXPECT_NEAR(r.value, 0.25, 1e-9);
}

TEST_F(PlanCheck, Rule6GoalTolerance) {
  validPlan(*plan);
  plan->poses.back().x = 3.9;
  PlanCheckResult r = check();
  EXPECT_EQ(r.violation, PlanViolation::kGoalMissed);
  EXPECT_NEAR(r.value, 0.3, 1e-12);
  validPlan(*plan);
  plan->poses.back().x = 4.12;  // 8 cm: within 0.1
  EXPECT_TRUE(check().valid());
}

TEST_F(PlanCheck, FormatProblemsAreReportedNotCrashed) {
  validPlan(*plan);
  plan->steps[1].object = 99;
  EXPECT_EQ(check().violation, PlanViolation::kUnknownObject);
  validPlan(*plan);
  plan->steps[3].poseCount = 0;
  EXPECT_EQ(check().violation, PlanViolation::kEmptyPath);
  validPlan(*plan);
  plan->steps[4].poseCount = 5000;
  EXPECT_EQ(check().violation, PlanViolation::kBadPoseRange);
}

// Same verdicts (and measured values) on every target: hash them over a
// family of plans that break rules at different places.
TEST_F(PlanCheck, VerdictsAreBitIdenticalAcrossTargets) {
  common::Hash64 h;
  for (int i = 0; i < 24; ++i) {
    const double pullTo = 0.5 + 0.05 * i;   // too far west breaks rule 2 at the bounds
    const double pushTo = 1.9 + 0.08 * i;   // too far north runs into the wall / bed
    validPlan(*plan, pullTo, pushTo);
    const PlanCheckResult r = check();
    h.add(static_cast<std::int64_t>(r.violation));
    h.add(static_cast<std::int64_t>(r.step));
    h.add(r.where.x);
    h.add(r.where.y);
    h.add(r.value);
  }
  std::printf("plan_check hash=0x%016" PRIx64 "\n", h.value());
  EXPECT_EQ(h.value(), 0x69151d773a3f6b6aULL);
}

}  // namespace
}  // namespace namo::planner
