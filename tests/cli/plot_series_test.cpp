// sim_host/sim/plot_series: what plots.png shows and its panels' ranges.
// The measured ZMP has no value until the feet carry the robot (the t=0
// sample is (0, 0), metres from the robot): it must neither be drawn nor
// stretch the ZMP panels, which fit the support polygon and the reference.
#include "sim_host/sim/plot_series.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/common/dmath.hpp"
#include "core/control/generated/jvrc1_model.hpp"

namespace namo::sim_host {
namespace {

using geometry::Pose2;
using geometry::Vec2;

struct PlotSeries : ::testing::Test {
  void SetUp() override {
    ASSERT_EQ(control::RobotModel::build(control::generated::kJvrc1Model, *model), common::Status::kOk);
  }
  std::unique_ptr<control::RobotModel> model = std::make_unique<control::RobotModel>();
  // The robot stands at (5, 2) facing +y, both soles 0.1 m either side of
  // the pelvis; the ZMP reference 3 cm ahead of it.
  const Pose2 T_world_torso{5.0, 2.0, 0.5 * common::kPi};
  [[nodiscard]] TrajRow standing(int tick, Vec2 zmpMeasured_torso, bool zmpValid) const {
    TrajRow r;
    r.c.timeUs = 5000 * tick;
    r.c.T_world_torso = T_world_torso;
    r.c.T_odom_torso = {};
    r.c.T_odom_foot[0] = {0.0, 0.1, 0.0};
    r.c.T_odom_foot[1] = {0.0, -0.1, 0.0};
    r.c.zmpReference_world = T_world_torso.apply({0.03, 0.0});
    r.c.com_world = T_world_torso.apply({0.03, 0.0});
    r.c.zmpMeasured_world = zmpValid ? T_world_torso.apply(zmpMeasured_torso) : Vec2{0.0, 0.0};
    r.c.zmpValid = zmpValid;
    return r;
  }
  [[nodiscard]] std::vector<TrajRow> run() const {
    std::vector<TrajRow> rows{standing(0, {}, false)};  // no measurement yet: (0, 0) in the world
    for (int k = 1; k < 200; ++k) rows.push_back(standing(k, {0.03 + 0.01 * std::sin(0.1 * k), 0.02}, true));
    return rows;
  }
};

TEST_F(PlotSeries, ZmpPanelsFitTheFeetAndLeaveOutTheInvalidFirstSample) {
  const PlotData d = figure6Data(*model, run());
  ASSERT_GE(d.panels.size(), 2u);
  const control::SoleFrame& sole = model->sole(common::Side::kLeft);
  const double lo[2] = {sole.xMin_m, -0.1 + sole.yMin_m};  // the support polygon in the torso frame
  const double hi[2] = {sole.xMax_m, 0.1 + sole.yMax_m};
  for (int axis = 0; axis < 2; ++axis) {
    const PlotPanel& p = d.panels[axis];
    const PlotRange range = panelRange(p, 1e-3);
    const double span = hi[axis] - lo[axis];
    // The feet and a small margin: (0, 0) is (-2, 5) m in the torso frame.
    EXPECT_NEAR(range.lo, lo[axis] - kRangeMargin * span, 1e-6) << "axis " << axis;
    EXPECT_NEAR(range.hi, hi[axis] + kRangeMargin * span, 1e-6) << "axis " << axis;
    ASSERT_EQ(p.curves[0].name, "ZMP measured");
    EXPECT_EQ(p.curves[0].valid[0], 0) << "the t=0 sample is a gap, not a point";
    EXPECT_EQ(samplesOffRange(p.curves[0], range), 0u);
  }
}

TEST_F(PlotSeries, AMeasuredZmpFarOffTheFeetIsClippedAndCountedNotScaledTo) {
  std::vector<TrajRow> rows = run();
  rows[100] = standing(100, {3.0, -8.0}, true);  // a lift-off artefact: a centre of pressure metres off the soles
  const PlotData d = figure6Data(*model, rows);
  for (int axis = 0; axis < 2; ++axis) {
    const PlotRange range = panelRange(d.panels[axis], 1e-3);
    EXPECT_LT(range.hi - range.lo, 0.4) << "axis " << axis;
    EXPECT_EQ(samplesOffRange(d.panels[axis].curves[0], range), 1u) << "axis " << axis;
  }
}

TEST(PlotRanges, AFlatOrEmptyPanelGetsTheLeastSpanAroundItsValue) {
  PlotPanel p;
  p.curves.resize(1);
  p.curves[0].v = {2.0, 2.0, 99.0};
  p.curves[0].valid = {1, 1, 0};
  const PlotRange flat = panelRange(p, 1.0);
  EXPECT_NEAR(flat.lo, 1.5 - kRangeMargin, 1e-12);
  EXPECT_NEAR(flat.hi, 2.5 + kRangeMargin, 1e-12);
  p.curves[0].valid = {0, 0, 0};
  const PlotRange empty = panelRange(p, 1.0);
  EXPECT_LT(empty.lo, 0.0);
  EXPECT_GT(empty.hi, 0.0);
}

TEST(PlotRanges, TicksAreRoundStepsInsideTheRange) {
  EXPECT_EQ(niceTicks(-0.23, 0.41, 6), (std::vector<double>{-0.2, 0.0, 0.2, 0.4}));
  EXPECT_EQ(niceTicks(0.0, 52.0, 16), (std::vector<double>{0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50}));
  EXPECT_TRUE(niceTicks(1.0, 1.0, 6).empty());
  EXPECT_TRUE(niceTicks(0.0, std::nan(""), 6).empty());
}

}  // namespace
}  // namespace namo::sim_host
