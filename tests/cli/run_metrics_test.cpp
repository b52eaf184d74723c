// sim_host/sim/run_metrics: the figures result.txt reports, on trajectories
// and plans built by hand. The robot stands at (5, 2) facing +y (so that a
// frame mix-up moves the support polygon off the ZMP), soles 0.1 m either
// side of the pelvis.
#include "sim_host/sim/run_metrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/common/dmath.hpp"
#include "core/control/generated/jvrc1_model.hpp"

namespace namo::sim_host {
namespace {

using geometry::Pose2;
using geometry::Vec2;

struct RunMetricsTest : ::testing::Test {
  void SetUp() override {
    ASSERT_EQ(control::RobotModel::build(control::generated::kJvrc1Model, *model), common::Status::kOk);
    const control::SoleFrame& l = model->sole(common::Side::kLeft);
    const control::SoleFrame& r = model->sole(common::Side::kRight);
    // Both soles flat side by side: the support polygon is this box (torso
    // frame; JVRC-1's two soles differ by 1e-7 m).
    lo = {std::min(l.xMin_m, r.xMin_m), -0.1 + r.yMin_m};
    hi = {std::max(l.xMax_m, r.xMax_m), 0.1 + l.yMax_m};
  }
  std::unique_ptr<control::RobotModel> model = std::make_unique<control::RobotModel>();
  const Pose2 T_world_torso{5.0, 2.0, 0.5 * common::kPi};
  Vec2 lo, hi;
  [[nodiscard]] TrajRow row(int tick, Vec2 zmpMeasured_torso, Vec2 zmpReference_torso, bool zmpValid = true) const {
    TrajRow r;
    r.c.timeUs = 5000 * tick;
    r.c.T_world_torso = T_world_torso;
    r.c.T_odom_torso = {1.0, -3.0, 0.25};  // odometry and world apart: the feet go through both
    const Pose2 T_world_odom = T_world_torso.compose(r.c.T_odom_torso.inverse());
    r.c.T_odom_foot[0] = T_world_odom.inverse().compose(T_world_torso.compose({0.0, 0.1, 0.0}));
    r.c.T_odom_foot[1] = T_world_odom.inverse().compose(T_world_torso.compose({0.0, -0.1, 0.0}));
    r.c.zmpMeasured_world = zmpValid ? T_world_torso.apply(zmpMeasured_torso) : Vec2{0.0, 0.0};
    r.c.zmpReference_world = T_world_torso.apply(zmpReference_torso);
    r.c.zmpValid = zmpValid;
    return r;
  }
  [[nodiscard]] Vec2 middle() const { return (lo + hi) * 0.5; }
};

TEST_F(RunMetricsTest, MarginIsTheDistanceInsideTheSupportPolygonAndNegativeOutside) {
  const Vec2 mid = middle();
  std::vector<TrajRow> rows{row(0, {}, mid, false)};  // no measurement yet: (0, 0), metres away, not counted
  rows.push_back(row(1, mid, mid));
  const RunMetrics inside = runMetrics(*model, rows);
  EXPECT_EQ(inside.zmpTicks, 1);
  EXPECT_EQ(inside.zmpOutsideTicks, 0);
  const double expected = std::min(0.5 * (hi.x - lo.x), 0.5 * (hi.y - lo.y));
  EXPECT_NEAR(inside.minZmpMargin_m, expected, 1e-6);  // the heel and toe edges join soles 1e-7 m apart in x
  EXPECT_GT(inside.minZmpMargin_m, 0.0);
  EXPECT_EQ(inside.minZmpMarginUs, 5000);

  rows.push_back(row(2, {hi.x + 0.02, mid.y}, mid));  // 2 cm past the toes
  rows.push_back(row(3, {hi.x - 0.01, mid.y}, mid));
  const RunMetrics out = runMetrics(*model, rows);
  EXPECT_EQ(out.zmpTicks, 3);
  EXPECT_EQ(out.zmpOutsideTicks, 1);
  EXPECT_NEAR(out.minZmpMargin_m, -0.02, 1e-6);  // the toe edge joins two soles 1e-7 m apart in x
  EXPECT_EQ(out.minZmpMarginUs, 10000);
  EXPECT_NEAR(out.minReferenceMargin_m, expected, 1e-6);  // the reference stayed in the middle
}

TEST_F(RunMetricsTest, ALiftedFootLeavesOnlyTheStanceSoleInTheSupportPolygon) {
  TrajRow r = row(0, {middle().x, 0.1}, {middle().x, 0.1});  // under the left sole's centre line
  const RunMetrics both = runMetrics(*model, {r});
  r.c.footLift[0] = 0.03;  // the left foot swings: the ZMP is now 0.1 m off the right sole
  const RunMetrics right = runMetrics(*model, {r});
  EXPECT_GT(both.minZmpMargin_m, 0.0);
  const control::SoleFrame& sole = model->sole(common::Side::kRight);
  EXPECT_NEAR(right.minZmpMargin_m, -(0.1 - (-0.1 + sole.yMax_m)), 1e-6);
  r.c.footLift[1] = 0.03;  // both in the air: no support, not counted
  EXPECT_EQ(runMetrics(*model, {r}).zmpTicks, 0);
}

TEST_F(RunMetricsTest, RmsErrorIsOverTheTicksWithTheFeetLoadedOnly) {
  const Vec2 mid = middle();
  std::vector<TrajRow> rows{row(0, {}, mid, false)};
  for (int k = 1; k <= 100; ++k) {
    // 3 cm ahead of the reference on odd ticks, 4 cm aside on even ones.
    rows.push_back(row(k, k % 2 != 0 ? mid + Vec2{0.03, 0.0} : mid + Vec2{0.0, 0.04}, mid));
  }
  const RunMetrics m = runMetrics(*model, rows);
  EXPECT_EQ(m.zmpTicks, 100);
  EXPECT_NEAR(m.rmsZmpError_m, std::sqrt(0.5 * (0.03 * 0.03 + 0.04 * 0.04)), 1e-12);
}

TEST_F(RunMetricsTest, LargestTiltComesFromTheLiveTicksWithItsTime) {
  std::vector<TrajRow> rows;
  for (int k = 0; k < 10; ++k) {
    rows.push_back(row(k, middle(), middle()));
    rows.back().live = k != 7;
    rows.back().trueTilt = k == 7 ? 0.9 : 0.01 * k;  // tick 7 is not live: no truth, not counted
  }
  const RunMetrics m = runMetrics(*model, rows);
  EXPECT_DOUBLE_EQ(m.maxTilt_rad, 0.09);
  EXPECT_EQ(m.maxTiltUs, 45000);
  for (TrajRow& r : rows) r.live = false;  // a replay
  EXPECT_EQ(runMetrics(*model, rows).maxTiltUs, -1);
}

TEST(RunPlacements, APlannedManipulationMovesItsObjectFromTheEstimateByTheRobotsMotion) {
  planner::Plan plan;
  ASSERT_EQ(plan.poses.pushBack({0.0, 0.0, 0.0}), common::Status::kOk);   // navigate
  ASSERT_EQ(plan.poses.pushBack({1.0, 0.0, 0.0}), common::Status::kOk);
  ASSERT_EQ(plan.poses.pushBack({1.0, 0.0, 0.0}), common::Status::kOk);   // pull object 1 by (0, 0.5)
  ASSERT_EQ(plan.poses.pushBack({1.0, 0.5, 0.0}), common::Status::kOk);
  ASSERT_EQ(plan.poses.pushBack({1.0, 0.5, 0.0}), common::Status::kOk);   // and again by (-0.25, 0)
  ASSERT_EQ(plan.poses.pushBack({0.75, 0.5, 0.0}), common::Status::kOk);
  planner::PlanStep nav;
  nav.firstPose = 0;
  nav.poseCount = 2;
  planner::PlanStep pull;
  pull.type = planner::StepType::kManipulate;
  pull.object = 1;
  pull.firstPose = 2;
  pull.poseCount = 2;
  planner::PlanStep again = pull;
  again.firstPose = 4;
  ASSERT_EQ(plan.steps.pushBack(nav), common::Status::kOk);
  ASSERT_EQ(plan.steps.pushBack(pull), common::Status::kOk);
  ASSERT_EQ(plan.steps.pushBack(again), common::Status::kOk);
  // The plan was made with object 1 estimated 3 cm from its start.
  const std::vector<PlannedPlacement> p = planPlacements(plan, {Pose2{}, Pose2{0.03, 0.0, 0.0}});
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].object, -1);
  EXPECT_EQ(p[1].object, 1);
  EXPECT_NEAR(p[1].motion_world.x, 0.03, 1e-12);
  EXPECT_NEAR(p[1].motion_world.y, 0.5, 1e-12);
  EXPECT_NEAR(p[2].motion_world.x, 0.03 - 0.25, 1e-12);
  EXPECT_NEAR(p[2].motion_world.y, 0.5, 1e-12);

  planner::SceneObject chair;  // a 0.4 m square with its centroid at (2.2, 1.2)
  for (const Vec2 v : {Vec2{2.0, 1.0}, Vec2{2.4, 1.0}, Vec2{2.4, 1.4}, Vec2{2.0, 1.4}}) {
    ASSERT_EQ(chair.footprint.pushBack(v), common::Status::kOk);
  }
  // It ended 1 cm short in x, 2 cm off in y, turned 0.05 rad about the start's origin.
  const Pose2 truth = Pose2{-0.23, 0.52, 0.0}.compose(Pose2{0.0, 0.0, 0.05});
  const PlacementError e = placementError(chair, p[2], truth);
  const Vec2 c = truth.apply({2.2, 1.2});
  EXPECT_NEAR(e.truth.x, c.x, 1e-12);
  EXPECT_NEAR(e.truth.y, c.y, 1e-12);
  EXPECT_NEAR(e.truth.yaw, 0.05, 1e-12);
  EXPECT_NEAR(e.planned.x, 2.2 - 0.22, 1e-12);
  EXPECT_NEAR(e.planned.y, 1.7, 1e-12);
  EXPECT_NEAR(e.distance_m, geometry::norm(c - Vec2{1.98, 1.7}), 1e-12);
  EXPECT_NEAR(e.yaw_rad, 0.05, 1e-12);
  EXPECT_GT(e.distance_m, 0.02);
}

}  // namespace
}  // namespace namo::sim_host
