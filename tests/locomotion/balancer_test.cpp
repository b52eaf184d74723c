#include "core/locomotion/balancer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/locomotion/walk_generator.hpp"
#include "tests/locomotion/walk_test_paths.hpp"

namespace namo::locomotion {
namespace {

using common::Status;

// A plant whose real COM sits `bias` away from the model's and whose COM
// height differs: the measured ZMP is the cart-table ZMP of the real motion
// (planned COM + balancer offset + bias), the offset's acceleration included.
struct Outcome {
  double meanErrorLate = 0.0;  // mean |p_measured - p_model| over the last half [m]
  geometry::Vec2 finalOffset;
};

// A 10-step straight walk's pattern (its memory static: the plan is large).
const PreviewGains& startTenStepWalk(WalkGenerator* gen) {
  static PreviewGains gains;
  EXPECT_EQ(computePreviewGains(PreviewSettings{}, &gains), Status::kOk);
  static WalkPlan plan;
  EXPECT_EQ(planFootsteps(test_paths::forwardPath({0.0, 0.0, 0.0}, 10, 0), FootstepSettings{}, &plan),
            Status::kOk);
  EXPECT_EQ(gen->start(&plan, &gains), Status::kOk);
  return gains;
}

Outcome simulate(bool balance, geometry::Vec2 bias, double realComHeight) {
  WalkGenerator gen;
  const PreviewGains& gains = startTenStepWalk(&gen);
  ZmpBalancer bal;
  EXPECT_EQ(bal.configure(BalancerSettings{}), Status::kOk);
  const double dt = gains.dt;
  geometry::Vec2 d0, d1, d2;  // offsets at k, k-1, k-2
  double sum = 0.0;
  int count = 0;
  const std::int64_t ticks = gen.tickCount();
  WalkSample s;
  while (!gen.done()) {
    EXPECT_EQ(gen.tick(&s), Status::kOk);
    const geometry::Vec2 dAcc = (d0 - d1 * 2.0 + d2) * (1.0 / (dt * dt));
    const geometry::Vec2 com = s.com_world + d0 + bias;
    const geometry::Vec2 acc = s.comAcceleration_world + dAcc;
    const geometry::Vec2 measured = com - acc * (realComHeight / 9.8);
    if (s.tick > ticks / 2) {
      sum += geometry::norm(measured - s.zmpModel_world);
      ++count;
    }
    const geometry::Vec2 next = balance ? bal.update(measured, s.zmpModel_world) : geometry::Vec2{};
    d2 = d1;
    d1 = d0;
    d0 = next;
  }
  return {sum / count, d0};
}

TEST(ZmpBalancer, CancelsACentreOfMassBias) {
  const geometry::Vec2 bias{0.015, -0.02};
  const Outcome off = simulate(false, bias, 0.814);
  const Outcome on = simulate(true, bias, 0.814);
  std::printf("COM bias 2.5 cm: mean late ZMP error %.4f m without, %.4f m with balancer\n",
              off.meanErrorLate, on.meanErrorLate);
  EXPECT_NEAR(off.meanErrorLate, geometry::norm(bias), 1e-9);
  EXPECT_LT(on.meanErrorLate, 0.2 * off.meanErrorLate);
  EXPECT_NEAR(on.finalOffset.x, -bias.x, 0.003);
  EXPECT_NEAR(on.finalOffset.y, -bias.y, 0.003);
}

TEST(ZmpBalancer, StaysStableAndHelpsWithAHeightError) {
  const Outcome off = simulate(false, {0.0, 0.01}, 0.9);
  const Outcome on = simulate(true, {0.0, 0.01}, 0.9);
  std::printf("height 0.9 m + 1 cm bias: mean late ZMP error %.4f m without, %.4f m with\n",
              off.meanErrorLate, on.meanErrorLate);
  EXPECT_LT(on.meanErrorLate, off.meanErrorLate);
  EXPECT_LT(std::fabs(on.finalOffset.y), 0.05);
}

TEST(ZmpBalancer, RefusesGainsBeyondTheStabilityLimit) {
  ZmpBalancer bal;
  BalancerSettings s;
  s.gain = 3.0;  // limit 0.2 * 9.8 / 0.814 = 2.41
  EXPECT_EQ(bal.configure(s), Status::kInvalidArgument);
  s = BalancerSettings{};
  s.filterTime = NAN;
  EXPECT_EQ(bal.configure(s), Status::kInvalidArgument);
  EXPECT_EQ(bal.update({1.0, 1.0}, {0.0, 0.0}).x, 0.0);  // unconfigured: no correction
}

TEST(ZmpBalancer, OffsetIsClampedAndHoldsOnNonFiniteInput) {
  ZmpBalancer bal;
  ASSERT_EQ(bal.configure(BalancerSettings{}), Status::kOk);
  geometry::Vec2 d;
  for (int k = 0; k < 10000; ++k) d = bal.update({1.0, -1.0}, {0.0, 0.0});
  EXPECT_DOUBLE_EQ(d.x, -0.05);
  EXPECT_DOUBLE_EQ(d.y, 0.05);
  const geometry::Vec2 held = bal.update({NAN, 0.0}, {0.0, 0.0});
  EXPECT_DOUBLE_EQ(held.x, d.x);
}

// The COM-ZMP law against a position-controlled body that gives under load:
// the real COM follows the command (pattern + offset) through a first-order
// servo lag and sits `sag` off it (joint compliance); the measured ZMP is the
// cart-table ZMP of the real COM.
struct ComOutcome {
  double meanComErrorLate = 0.0;  // mean |c - c_pattern| over the last half [m]
  double maxOffset = 0.0;         // largest |d| component [m]
};

ComOutcome simulateCom(bool balance, geometry::Vec2 sag, double lagTime) {
  WalkGenerator gen;
  const PreviewGains& gains = startTenStepWalk(&gen);
  BalancerSettings settings;
  settings.comGain = 4.0;
  settings.zmpGain = 1.5;
  ZmpBalancer bal;
  EXPECT_EQ(bal.configure(settings), Status::kOk);
  const double dt = gains.dt;
  geometry::Vec2 d;
  WalkSample s;
  EXPECT_EQ(gen.tick(&s), Status::kOk);
  geometry::Vec2 c = s.com_world + sag;  // real COM, its velocity
  geometry::Vec2 v;
  ComOutcome out;
  double sum = 0.0;
  int count = 0;
  const std::int64_t ticks = gen.tickCount();
  while (!gen.done()) {
    EXPECT_EQ(gen.tick(&s), Status::kOk);
    const geometry::Vec2 target = s.com_world + d + sag;
    const geometry::Vec2 vNext = (target - c) * (1.0 / lagTime);
    const geometry::Vec2 acc = (vNext - v) * (1.0 / dt);
    v = vNext;
    c = c + v * dt;
    const geometry::Vec2 measured = c - acc * (0.814 / 9.8);
    if (s.tick > ticks / 2) {
      sum += geometry::norm(c - s.com_world);
      ++count;
    }
    if (balance) d = bal.updateWithCom(measured, s.zmpModel_world, c, s.com_world);
    out.maxOffset = std::fmax(out.maxOffset, std::fmax(std::fabs(d.x), std::fabs(d.y)));
  }
  out.meanComErrorLate = sum / count;
  return out;
}

TEST(ZmpBalancer, ComLawBringsAGivingBodyOntoThePattern) {
  const geometry::Vec2 sag{-0.015, 0.01};
  const ComOutcome off = simulateCom(false, sag, 0.02);
  const ComOutcome on = simulateCom(true, sag, 0.02);
  std::printf("body 1.8 cm off its commands, 20 ms servo lag: mean late COM error %.4f m without, %.4f m with\n",
              off.meanComErrorLate, on.meanComErrorLate);
  EXPECT_GT(off.meanComErrorLate, 0.015);
  EXPECT_LT(on.meanComErrorLate, 0.2 * off.meanComErrorLate);
  EXPECT_LT(on.maxOffset, 0.03);  // it settles near -sag, never runs to the clamp
}

TEST(ZmpBalancer, ComLawStaysStableWithASlowServo) {
  const ComOutcome on = simulateCom(true, {0.0, 0.02}, 0.06);
  EXPECT_LT(on.meanComErrorLate, 0.01);
  EXPECT_LT(on.maxOffset, 0.04);
}

TEST(ZmpBalancer, ComLawRefusesGainsOutsideItsStableRange) {
  ZmpBalancer bal;
  BalancerSettings s;
  s.comGain = 1.0;
  s.zmpGain = 1.5;  // comGain must exceed zmpGain
  EXPECT_EQ(bal.configure(s), Status::kInvalidArgument);
  s.zmpGain = 0.0;  // and zmpGain must be > 0 with the law on
  EXPECT_EQ(bal.configure(s), Status::kInvalidArgument);
  s.comGain = NAN;
  s.zmpGain = 1.0;
  EXPECT_EQ(bal.configure(s), Status::kInvalidArgument);
  s.comGain = 4.0;
  s.zmpGain = 1.5;
  ASSERT_EQ(bal.configure(s), Status::kOk);
  EXPECT_TRUE(bal.holdsAcrossPhases());
  const geometry::Vec2 d = bal.updateWithCom({0.0, 0.0}, {0.0, 0.0}, {0.01, 0.0}, {0.0, 0.0});
  EXPECT_LT(d.x, 0.0);  // the COM ahead of the pattern: the command goes back
  const geometry::Vec2 held = bal.updateWithCom({0.0, 0.0}, {0.0, 0.0}, {NAN, 0.0}, {0.0, 0.0});
  EXPECT_DOUBLE_EQ(held.x, d.x);
  ZmpBalancer plain;
  ASSERT_EQ(plain.configure(BalancerSettings{}), Status::kOk);
  EXPECT_FALSE(plain.holdsAcrossPhases());
}

}  // namespace
}  // namespace namo::locomotion
