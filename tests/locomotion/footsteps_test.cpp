#include "core/locomotion/footsteps.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/dmath.hpp"
#include "tests/locomotion/walk_test_paths.hpp"

namespace namo::locomotion {
namespace {

using common::Status;

TEST(Footsteps, AlternateBesideEachTorsoPose) {
  const auto path = test_paths::forwardPath({0.0, 0.0, 0.0}, 10, 0);
  WalkPlan plan;
  FootstepSettings s;
  ASSERT_EQ(planFootsteps(path, s, &plan), Status::kOk);
  // 2 initial feet, 10 path steps, 1 closing step.
  ASSERT_EQ(plan.footsteps.size(), 13u);
  EXPECT_EQ(plan.footsteps[0].foot, Foot::kLeft);
  EXPECT_NEAR(plan.footsteps[0].T_world_foot.y, 0.09, 1e-12);
  EXPECT_NEAR(plan.footsteps[1].T_world_foot.y, -0.09, 1e-12);
  for (std::size_t i = 2; i < plan.footsteps.size(); ++i) {
    const Footstep& f = plan.footsteps[i];
    EXPECT_NE(f.foot, plan.footsteps[i - 1].foot) << "feet alternate";
    const std::size_t poseIndex = i - 1 < path.size() ? i - 1 : path.size() - 1;
    const geometry::Pose2& torso = path[poseIndex];
    // Lateral offset orthogonal to the heading, 0.09 m, on the foot's side.
    const geometry::Vec2 local = torso.inverse().apply(f.T_world_foot.position());
    EXPECT_NEAR(local.x, 0.0, 1e-12);
    EXPECT_NEAR(local.y, f.foot == Foot::kLeft ? 0.09 : -0.09, 1e-12);
    EXPECT_NEAR(f.tLand, s.initialHold + static_cast<double>(i - 1) * (s.singleSupport + s.doubleSupport), 1e-9);
  }
  const double expected = s.initialHold + 11 * (s.singleSupport + s.doubleSupport) + s.doubleSupport + s.finalHold;
  EXPECT_NEAR(plan.duration, expected, 1e-9);
}

TEST(Footsteps, ZmpHoldsOnStanceFootAndMovesLinearlyInDoubleSupport) {
  const auto path = test_paths::forwardPath({1.0, 2.0, 0.5}, 4, 3);
  WalkPlan plan;
  FootstepSettings s;
  ASSERT_EQ(planFootsteps(path, s, &plan), Status::kOk);
  // First swing phase: ZMP on the first stance foot (right: the turn is CCW
  // so the left foot leads).
  const ZmpPhase& ph = plan.phases[1];
  const geometry::Vec2 right = plan.footsteps[1].T_world_foot.position();
  EXPECT_EQ(plan.footsteps[2].foot, Foot::kLeft);
  const geometry::Vec2 mid = zmpReferenceAt(plan, 0.5 * (ph.tHoldStart + ph.tHoldEnd));
  EXPECT_NEAR(mid.x, right.x, 1e-12);
  EXPECT_NEAR(mid.y, right.y, 1e-12);
  // Halfway through the following transition: the midpoint of the two feet.
  const double tMidDs = ph.tHoldEnd + 0.5 * s.doubleSupport;
  const geometry::Vec2 z = zmpReferenceAt(plan, tMidDs);
  const geometry::Vec2 landed = plan.footsteps[2].T_world_foot.position();
  EXPECT_NEAR(z.x, 0.5 * (right.x + landed.x), 1e-9);
  EXPECT_NEAR(z.y, 0.5 * (right.y + landed.y), 1e-9);
  // Continuity: no jumps between 1 ms samples.
  geometry::Vec2 prev = zmpReferenceAt(plan, 0.0);
  for (double t = 0.001; t < plan.duration + 0.1; t += 0.001) {
    const geometry::Vec2 cur = zmpReferenceAt(plan, t);
    EXPECT_LT(geometry::norm(cur - prev), 0.01) << "t=" << t;
    prev = cur;
  }
  // Torso yaw ends at the last pose's yaw.
  EXPECT_NEAR(common::wrapAngle(torsoYawAt(plan, plan.duration) - path.back().yaw), 0.0, 1e-12);
}

TEST(Footsteps, ClockwiseTurnLeadsWithTheRightFoot) {
  const auto path = test_paths::forwardPath({0.0, 0.0, 0.0}, 3, -4);
  WalkPlan plan;
  ASSERT_EQ(planFootsteps(path, FootstepSettings{}, &plan), Status::kOk);
  EXPECT_EQ(plan.footsteps[2].foot, Foot::kRight);
}

TEST(Footsteps, RefusesBadInput) {
  WalkPlan plan;
  test_paths::Path empty;
  EXPECT_EQ(planFootsteps(empty, FootstepSettings{}, &plan), Status::kInvalidArgument);
  auto path = test_paths::forwardPath({0.0, 0.0, 0.0}, 3, 0);
  path[1].x = NAN;
  EXPECT_EQ(planFootsteps(path, FootstepSettings{}, &plan), Status::kInvalidArgument);
  FootstepSettings s;
  s.singleSupport = 0.0;
  EXPECT_EQ(planFootsteps(test_paths::forwardPath({0, 0, 0}, 2, 0), s, &plan), Status::kInvalidArgument);
}

TEST(Footsteps, SingleSupportZmpSitsInwardOfTheStanceSoleCentre) {
  const auto path = test_paths::forwardPath({1.0, 2.0, 0.5}, 5, 3);
  for (double inward : {0.0, 0.02}) {
    FootstepSettings s;
    s.zmpInward = inward;
    s.zmpForward = inward > 0.0 ? 0.03 : 0.0;  // and ahead of it by zmpForward
    WalkPlan plan;
    ASSERT_EQ(planFootsteps(path, s, &plan), Status::kOk);
    // Phases 1 .. n-2 are the single supports; the stance is the foot that
    // does not swing then.
    for (std::size_t i = 1; i + 1 < plan.phases.size(); ++i) {
      const ZmpPhase& ph = plan.phases[i];
      FootPhase feet[2];
      footPhasesAt(plan, 0.5 * (ph.tHoldStart + ph.tHoldEnd), s, feet);
      ASSERT_NE(feet[0].swinging, feet[1].swinging) << "phase " << i << ": exactly one foot swings";
      const int stance = feet[0].swinging ? 1 : 0;
      const Footstep& on = plan.footsteps[feet[stance].on];
      const geometry::Vec2 local = on.T_world_foot.inverse().apply(ph.zmp_world);
      EXPECT_NEAR(local.x, s.zmpForward, 1e-12);
      // Towards the other foot: -y of a left sole, +y of a right one.
      EXPECT_NEAR(local.y, stance == 0 ? -inward : inward, 1e-12) << "phase " << i;
      const geometry::Vec2 mid = zmpReferenceAt(plan, 0.5 * (ph.tHoldStart + ph.tHoldEnd));
      EXPECT_NEAR(mid.x, ph.zmp_world.x, 1e-12);
      EXPECT_NEAR(mid.y, ph.zmp_world.y, 1e-12);
    }
  }
  FootstepSettings s;
  WalkPlan plan;
  s.zmpInward = -0.01;
  EXPECT_EQ(planFootsteps(path, s, &plan), Status::kInvalidArgument);
  s.zmpInward = 0.0;
  s.zmpForward = NAN;
  EXPECT_EQ(planFootsteps(path, s, &plan), Status::kInvalidArgument);
  s.zmpForward = 0.0;
  s.zmpInward = s.footOffset;  // at the torso path: no longer inside the stance side
  EXPECT_EQ(planFootsteps(path, s, &plan), Status::kInvalidArgument);
}

TEST(Footsteps, StandingZmpIsZmpForwardAheadOfTheSolesMidpoint) {
  const auto path = test_paths::forwardPath({1.0, 2.0, 0.5}, 4, 0);
  FootstepSettings s;
  s.zmpForward = 0.03;
  WalkPlan plan;
  ASSERT_EQ(planFootsteps(path, s, &plan), Status::kOk);
  const std::size_t m = plan.footsteps.size();
  const geometry::Pose2 firsts[2] = {plan.footsteps[0].T_world_foot, plan.footsteps[1].T_world_foot};
  const geometry::Pose2 lasts[2] = {plan.footsteps[m - 2].T_world_foot, plan.footsteps[m - 1].T_world_foot};
  for (const auto* feet : {firsts, lasts}) {
    const ZmpPhase& ph = feet == firsts ? plan.phases[0] : plan.phases[plan.phases.size() - 1];
    // Both soles head the same way when standing: ahead along that heading.
    const geometry::Vec2 mid = (feet[0].position() + feet[1].position()) * 0.5;
    const geometry::Vec2 local = geometry::Pose2{mid.x, mid.y, feet[0].yaw}.inverse().apply(ph.zmp_world);
    EXPECT_NEAR(local.x, 0.03, 1e-9);
    EXPECT_NEAR(local.y, 0.0, 1e-9);
  }
}

TEST(Footsteps, FeetAtMovesEachFootAsFootPhasesAtSays) {
  const auto path = test_paths::forwardPath({0.0, 0.0, 0.0}, 4, -2);
  FootstepSettings s;
  s.zmpInward = 0.02;
  WalkPlan plan;
  ASSERT_EQ(planFootsteps(path, s, &plan), Status::kOk);
  const geometry::Pose2 unset{9.0, 9.0, 0.0};
  FootState feet[2] = {{unset, 0.5}, {unset, 0.5}};
  double previousS[2] = {0.0, 0.0};
  std::size_t previousTo[2] = {0, 0};
  double maxLift = 0.0;
  int swings = 0;
  for (int k = -20; k * 0.005 <= plan.duration + 0.1; ++k) {
    const double t = k * 0.005;
    FootPhase ph[2];
    footPhasesAt(plan, t, s, ph);
    feetAt(plan, t, s, feet);
    EXPECT_FALSE(ph[0].swinging && ph[1].swinging) << "t " << t;
    for (int side = 0; side < 2; ++side) {
      if (!ph[side].landed) {
        // Before the walk starts nothing has landed: the feet keep what they had.
        EXPECT_LT(t, 0.0);
        EXPECT_EQ(feet[side].T_world_foot.x, unset.x);
        EXPECT_EQ(feet[side].lift_m, 0.5);
        continue;
      }
      const Footstep& on = plan.footsteps[ph[side].on];
      EXPECT_EQ(static_cast<int>(on.foot), side);
      EXPECT_LE(on.tLand, t);
      if (!ph[side].swinging) {
        EXPECT_EQ(feet[side].T_world_foot.x, on.T_world_foot.x);
        EXPECT_EQ(feet[side].T_world_foot.y, on.T_world_foot.y);
        EXPECT_EQ(feet[side].lift_m, 0.0);
        continue;
      }
      const Footstep& to = plan.footsteps[ph[side].to];
      EXPECT_EQ(static_cast<int>(to.foot), side);
      EXPECT_GT(to.tLand, t);
      EXPECT_GT(t, to.tLand - s.singleSupport) << "swings only in the single support before it lands";
      const geometry::Pose2 want = geometry::lerp(on.T_world_foot, to.T_world_foot, ph[side].s);
      EXPECT_NEAR(feet[side].T_world_foot.x, want.x, 1e-15);
      EXPECT_NEAR(feet[side].T_world_foot.y, want.y, 1e-15);
      EXPECT_NEAR(feet[side].T_world_foot.yaw, want.yaw, 1e-15);
      EXPECT_NEAR(feet[side].lift_m, s.swingHeight * std::sin(common::kPi * ph[side].s), 1e-12);
      EXPECT_NEAR(ph[side].s, (t - (to.tLand - s.singleSupport)) / s.singleSupport, 1e-12);
      if (ph[side].to != previousTo[side]) {
        ++swings;
        previousTo[side] = ph[side].to;
      } else {
        EXPECT_GT(ph[side].s, previousS[side]);
      }
      previousS[side] = ph[side].s;
      maxLift = std::fmax(maxLift, feet[side].lift_m);
    }
  }
  EXPECT_EQ(swings, static_cast<int>(plan.footsteps.size()) - 2) << "every footstep after the initial two is swung to";
  EXPECT_NEAR(maxLift, s.swingHeight, 1e-4);
  // After the walk: both feet on the last two footsteps.
  feetAt(plan, plan.duration, s, feet);
  const std::size_t n = plan.footsteps.size();
  for (std::size_t k = n - 2; k < n; ++k) {
    const int side = static_cast<int>(plan.footsteps[k].foot);
    EXPECT_EQ(feet[side].T_world_foot.x, plan.footsteps[k].T_world_foot.x);
    EXPECT_EQ(feet[side].T_world_foot.y, plan.footsteps[k].T_world_foot.y);
  }
}

TEST(Footsteps, AGivenFirstSwingFootLeadsAndTheCOMShiftsOntoTheOther) {
  const auto path = test_paths::forwardPath({0.0, 0.0, 0.0}, 3, 0);
  const geometry::Pose2 start[2] = {{0.0, 0.09, 0.0}, {0.0, -0.09, 0.0}};
  WalkPlan plan;
  // A straight walk leads with the left foot unless told otherwise.
  ASSERT_EQ(planFootsteps(path, start, FootstepSettings{}, &plan), Status::kOk);
  EXPECT_EQ(plan.footsteps[2].foot, Foot::kLeft);
  EXPECT_LT(plan.phases[1].zmp_world.y, 0.0);
  ASSERT_EQ(planFootsteps(path, start, Foot::kRight, FootstepSettings{}, &plan), Status::kOk);
  EXPECT_EQ(plan.footsteps[2].foot, Foot::kRight);
  EXPECT_EQ(plan.footsteps[3].foot, Foot::kLeft);
  EXPECT_GT(plan.phases[1].zmp_world.y, 0.0);  // the first single support stands on the left foot
  EXPECT_EQ(planFootsteps(path, start, static_cast<Foot>(7), FootstepSettings{}, &plan), Status::kInvalidArgument);
}

TEST(Footsteps, WalkStartsFromTheGivenFeet) {
  const auto path = test_paths::forwardPath({0.0, 0.0, 0.0}, 3, 0);
  FootstepSettings s;
  s.zmpInward = 0.02;
  const geometry::Pose2 start[2] = {{0.05, 0.12, 0.1}, {-0.03, -0.07, -0.05}};
  WalkPlan fromFeet;
  WalkPlan beside;
  ASSERT_EQ(planFootsteps(path, start, s, &fromFeet), Status::kOk);
  ASSERT_EQ(planFootsteps(path, s, &beside), Status::kOk);
  ASSERT_EQ(fromFeet.footsteps.size(), beside.footsteps.size());
  for (int side = 0; side < 2; ++side) {
    EXPECT_EQ(fromFeet.footsteps[side].T_world_foot.x, start[side].x);
    EXPECT_EQ(fromFeet.footsteps[side].T_world_foot.y, start[side].y);
    EXPECT_EQ(fromFeet.footsteps[side].T_world_foot.yaw, start[side].yaw);
    EXPECT_EQ(static_cast<int>(fromFeet.footsteps[side].foot), side);
    EXPECT_EQ(fromFeet.footsteps[side].tLand, 0.0);
  }
  // The walk holds the ZMP between the given feet first, then the first
  // single support stands on the given right foot (the left one leads).
  EXPECT_NEAR(fromFeet.phases[0].zmp_world.x, 0.01, 1e-15);
  EXPECT_NEAR(fromFeet.phases[0].zmp_world.y, 0.025, 1e-15);
  const geometry::Vec2 firstStance = start[1].apply({0.0, 0.02});
  EXPECT_NEAR(fromFeet.phases[1].zmp_world.x, firstStance.x, 1e-15);
  EXPECT_NEAR(fromFeet.phases[1].zmp_world.y, firstStance.y, 1e-15);
  // The footsteps after them are the path's, at the same times.
  for (std::size_t k = 2; k < beside.footsteps.size(); ++k) {
    EXPECT_EQ(fromFeet.footsteps[k].T_world_foot.x, beside.footsteps[k].T_world_foot.x);
    EXPECT_EQ(fromFeet.footsteps[k].T_world_foot.y, beside.footsteps[k].T_world_foot.y);
    EXPECT_EQ(fromFeet.footsteps[k].tLand, beside.footsteps[k].tLand);
  }
  EXPECT_EQ(fromFeet.duration, beside.duration);
  geometry::Pose2 bad[2] = {start[0], start[1]};
  bad[1].yaw = NAN;
  EXPECT_EQ(planFootsteps(path, bad, s, &fromFeet), Status::kInvalidArgument);
}

}  // namespace
}  // namespace namo::locomotion

namespace namo::locomotion {
namespace {

// A straight walk of `steps` poses from the origin.
WalkPlan straightWalk(int steps, const FootstepSettings& s) {
  WalkPlan plan;
  EXPECT_EQ(planFootsteps(test_paths::forwardPath({0.0, 0.0, 0.0}, steps, 0), s, &plan), Status::kOk);
  return plan;
}

// A walk stopped while its third footstep swings ends with that footstep:
// nothing before its landing changes, then the ZMP goes to the midpoint of
// the last two feet and holds there for finalHold.
TEST(Footsteps, StopWalkEndsWithTheSwingingFootstep) {
  FootstepSettings s;
  s.zmpInward = 0.02;
  const WalkPlan full = straightWalk(8, s);
  WalkPlan stopped = full;
  const double t = full.footsteps[4].tLand - 0.3;  // footstep 4 is in the air
  ASSERT_EQ(stopWalk(t, false, s, &stopped), Status::kOk);
  ASSERT_EQ(stopped.footsteps.size(), 5u);
  ASSERT_EQ(stopped.phases.size(), 5u);
  for (double u = 0.0; u <= full.footsteps[4].tLand; u += 0.01) {
    EXPECT_EQ(zmpReferenceAt(stopped, u).x, zmpReferenceAt(full, u).x) << u;
    EXPECT_EQ(zmpReferenceAt(stopped, u).y, zmpReferenceAt(full, u).y) << u;
  }
  const geometry::Vec2 mid =
      (stopped.footsteps[4].T_world_foot.position() + stopped.footsteps[3].T_world_foot.position()) * 0.5;
  const ZmpPhase& end = stopped.phases[4];
  EXPECT_NEAR(end.zmp_world.x, mid.x, 1e-12);
  EXPECT_NEAR(end.zmp_world.y, mid.y, 1e-12);
  EXPECT_NEAR(end.tHoldStart, full.footsteps[4].tLand + s.doubleSupport, 1e-12);
  EXPECT_NEAR(stopped.duration, end.tHoldStart + s.finalHold, 1e-12);
  EXPECT_LT(stopped.duration, full.duration - 3.0);
  // No foot swings after footstep 4 has landed.
  FootPhase ph[2];
  footPhasesAt(stopped, full.footsteps[4].tLand + 0.5, s, ph);
  EXPECT_FALSE(ph[0].swinging || ph[1].swinging);
}

TEST(Footsteps, StopWalkInDoubleSupportTakesTheNextStepUnlessNoNewSwing) {
  const FootstepSettings s;
  const WalkPlan full = straightWalk(8, s);
  // In the initial hold: no foot has left the floor.
  WalkPlan next = full;
  ASSERT_EQ(stopWalk(0.5, false, s, &next), Status::kOk);
  EXPECT_EQ(next.footsteps.size(), 3u);
  WalkPlan none = full;
  ASSERT_EQ(stopWalk(0.5, true, s, &none), Status::kOk);
  ASSERT_EQ(none.footsteps.size(), 2u);
  EXPECT_EQ(none.phases[1].zmp_world.x, full.phases[0].zmp_world.x);  // where it stands
  EXPECT_EQ(none.phases[1].zmp_world.y, full.phases[0].zmp_world.y);
  EXPECT_NEAR(none.duration, s.initialHold + s.doubleSupport + s.finalHold, 1e-12);
}

TEST(Footsteps, StopWalkLeavesAWalkThatEndsAnywayAndRefusesNoPlan) {
  const FootstepSettings s;
  const WalkPlan full = straightWalk(3, s);
  WalkPlan late = full;
  const std::size_t n = full.footsteps.size();
  ASSERT_EQ(stopWalk(full.footsteps[n - 1].tLand - 0.1, false, s, &late), Status::kOk);  // the closing step
  EXPECT_EQ(late.footsteps.size(), n);
  EXPECT_EQ(late.duration, full.duration);
  WalkPlan empty;
  EXPECT_EQ(stopWalk(0.0, false, s, &empty), Status::kInvalidArgument);
  EXPECT_EQ(stopWalk(0.0, false, s, nullptr), Status::kInvalidArgument);
}

// A walk re-aimed while its footstep 4 swings: footstep 4 lands where it
// was going and the reference up to its landing is unchanged (the preview
// sees only the future change); every later footstep and the reference held
// over them move by the offset, so the walk ends offset too.
TEST(Footsteps, ShiftWalkMovesOnlyTheFootstepsNotYetSwinging) {
  FootstepSettings s;
  s.zmpForward = 0.03;
  const WalkPlan full = straightWalk(8, s);
  WalkPlan shifted = full;
  const geometry::Vec2 offset{-0.02, 0.015};
  const double t = full.footsteps[4].tLand - 0.3;
  ASSERT_EQ(shiftWalk(t, offset, s, &shifted), Status::kOk);
  ASSERT_EQ(shifted.footsteps.size(), full.footsteps.size());
  for (std::size_t i = 0; i < full.footsteps.size(); ++i) {
    const geometry::Vec2 moved =
        shifted.footsteps[i].T_world_foot.position() - full.footsteps[i].T_world_foot.position();
    const geometry::Vec2 want = i <= 4 ? geometry::Vec2{} : offset;
    EXPECT_NEAR(moved.x, want.x, 1e-12) << i;
    EXPECT_NEAR(moved.y, want.y, 1e-12) << i;
    EXPECT_EQ(shifted.footsteps[i].tLand, full.footsteps[i].tLand);
  }
  for (double u = 0.0; u <= full.footsteps[4].tLand; u += 0.01) {
    EXPECT_EQ(zmpReferenceAt(shifted, u).x, zmpReferenceAt(full, u).x) << u;
    EXPECT_EQ(zmpReferenceAt(shifted, u).y, zmpReferenceAt(full, u).y) << u;
  }
  const geometry::Vec2 endMoved = zmpReferenceAt(shifted, full.duration) - zmpReferenceAt(full, full.duration);
  EXPECT_NEAR(endMoved.x, offset.x, 1e-12);
  EXPECT_NEAR(endMoved.y, offset.y, 1e-12);
  EXPECT_EQ(shifted.duration, full.duration);
}

TEST(Footsteps, ShiftWalkLeavesAWalkWithNoStepToComeAndRefusesBadInput) {
  const FootstepSettings s;
  const WalkPlan full = straightWalk(3, s);
  const std::size_t n = full.footsteps.size();
  WalkPlan late = full;
  // The closing step in the air: nothing left to move.
  ASSERT_EQ(shiftWalk(full.footsteps[n - 1].tLand - 0.1, {0.05, 0.0}, s, &late), Status::kOk);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(late.footsteps[i].T_world_foot.x, full.footsteps[i].T_world_foot.x);
  EXPECT_EQ(zmpReferenceAt(late, full.duration).x, zmpReferenceAt(full, full.duration).x);
  WalkPlan bad = full;
  EXPECT_EQ(shiftWalk(0.0, {std::nan(""), 0.0}, s, &bad), Status::kInvalidArgument);
  WalkPlan empty;
  EXPECT_EQ(shiftWalk(0.0, {0.01, 0.0}, s, &empty), Status::kInvalidArgument);
  EXPECT_EQ(shiftWalk(0.0, {0.01, 0.0}, s, nullptr), Status::kInvalidArgument);
}

}  // namespace
}  // namespace namo::locomotion
