// The walking body on its own (core/exec/body.hpp): footsteps from the
// planted feet, feet planted in the odometry frame and swung to the walk's
// footsteps in the world estimate, the walk's COM starting at rest where
// it is, standing over the middle of the feet, and the balancer's share.
#include <cstdio>
#include <algorithm>
#include "core/exec/body.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/dmath.hpp"
#include "core/exec/leg_odometry.hpp"

namespace namo::exec {
namespace {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

// Static: the walk plan is large (as on the firmware).
locomotion::WalkPlan g_walk;
locomotion::PreviewGains g_gains;
Body g_body;
common::FixedVector<Pose2, 16> g_path;

locomotion::FootstepSettings footsteps() {
  locomotion::FootstepSettings s;
  s.zmpInward = 0.02;  // the executive's
  return s;
}

void configure() {
  static const bool gains = locomotion::computePreviewGains(locomotion::PreviewSettings{}, &g_gains) == Status::kOk;
  ASSERT_TRUE(gains);
  ASSERT_EQ(g_body.configure(footsteps(), locomotion::BalancerSettings{}, &g_gains, &g_walk), Status::kOk);
}

void expectPose(const Pose2& got, const Pose2& want, double tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(common::wrapAngle(got.yaw - want.yaw), 0.0, tol);
}

// Straight ahead from `start` (world) in `steps` 0.2 m poses.
void straightPath(const Pose2& start, int steps) {
  g_path.clear();
  for (int i = 0; i <= steps; ++i) ASSERT_EQ(g_path.pushBack(start.compose({0.2 * i, 0.0, 0.0})), Status::kOk);
}

// Where the odometry frame is in the world, and the planted feet in it.
const Pose2 kWorldFromOdom{1.0, 2.0, 0.5};
const Pose2 kFeetOdom[2] = {{0.01, 0.1, 0.05}, {-0.02, -0.08, -0.03}};

TEST(Body, FirstFootstepsAreThePlantedFeetInTheWorldEstimate) {
  configure();
  g_body.placeFeet(kFeetOdom);
  straightPath(kWorldFromOdom, 3);
  ASSERT_EQ(g_body.startWalk(g_path, kWorldFromOdom, g_path[0].position()), Status::kOk);
  const locomotion::WalkPlan& w = g_body.walk();
  ASSERT_GE(w.footsteps.size(), 5u);
  EXPECT_EQ(w.footsteps[0].foot, locomotion::Foot::kLeft);
  expectPose(w.footsteps[0].T_world_foot, kWorldFromOdom.compose(kFeetOdom[0]), 1e-12);
  expectPose(w.footsteps[1].T_world_foot, kWorldFromOdom.compose(kFeetOdom[1]), 1e-12);
  // The later ones are beside the path, not beside where the feet stood.
  const Vec2 local = g_path[1].inverse().apply(w.footsteps[2].T_world_foot.position());
  EXPECT_NEAR(local.x, 0.0, 1e-12);
  EXPECT_NEAR(std::fabs(local.y), footsteps().footOffset, 1e-12);
}

TEST(Body, FeetPlacedBesideATorsoPose) {
  configure();
  const Pose2 torso{0.5, -1.0, 0.25 * common::kPi};
  g_body.placeFeetBeside(torso);
  expectPose(g_body.planted(0), torso.compose({0.0, 0.09, 0.0}), 1e-15);
  expectPose(g_body.planted(1), torso.compose({0.0, -0.09, 0.0}), 1e-15);
}

TEST(Body, StandingPutsTheComOverTheMiddleOfThePlantedFeet) {
  configure();
  g_body.placeFeet(kFeetOdom);
  BodySample s;
  g_body.stand(0.7, kWorldFromOdom, &s);
  const Pose2 left = kWorldFromOdom.compose(kFeetOdom[0]);
  const Pose2 right = kWorldFromOdom.compose(kFeetOdom[1]);
  expectPose(s.feet[0].T_world_foot, left, 1e-15);
  expectPose(s.feet[1].T_world_foot, right, 1e-15);
  EXPECT_EQ(s.feet[0].lift_m, 0.0);
  EXPECT_EQ(s.feet[1].lift_m, 0.0);
  const Vec2 mid = (left.position() + right.position()) * 0.5;
  EXPECT_FALSE(s.walking);
  EXPECT_NEAR(s.com_world.x, mid.x, 1e-15);
  EXPECT_NEAR(s.com_world.y, mid.y, 1e-15);
  EXPECT_NEAR(s.zmpReference_world.x, mid.x, 1e-15);
  EXPECT_NEAR(s.zmpReference_world.y, mid.y, 1e-15);
  EXPECT_EQ(s.balancerOffset_world.x, 0.0);
  EXPECT_EQ(s.torsoYaw, 0.7);
}

TEST(Body, WalksComStartsAtRestAtTheGivenPoint) {
  configure();
  g_body.placeFeet(kFeetOdom);
  straightPath(kWorldFromOdom, 2);
  // The COM 3 cm ahead of the feet's middle, as the arms put it.
  const Vec2 comNow = kWorldFromOdom.apply({0.03, 0.01});
  ASSERT_EQ(g_body.startWalk(g_path, kWorldFromOdom, comNow), Status::kOk);
  BodySample s;
  ASSERT_TRUE(g_body.tickWalk(false, {}, {}, kWorldFromOdom, &s));
  EXPECT_TRUE(s.walking);
  EXPECT_NEAR(s.comPattern_world.x, comNow.x, 1e-12);
  EXPECT_NEAR(s.comPattern_world.y, comNow.y, 1e-12);
  EXPECT_NEAR(s.zmpReference_world.x, comNow.x, 1e-12);
  Vec2 previous = s.comPattern_world;
  // At rest: it starts to move only slowly (under 0.1 mm a tick for 0.1 s).
  for (int k = 1; k < 20; ++k) {
    ASSERT_TRUE(g_body.tickWalk(false, {}, {}, kWorldFromOdom, &s));
    EXPECT_LT(geometry::norm(s.comPattern_world - previous), 1e-4) << "tick " << k;
    previous = s.comPattern_world;
  }
}

// Runs the walk to its end; at `shiftAt_s` the world estimate jumps by
// `shift` (a tracker correction). Checks every tick: a foot on the floor
// does not move in the odometry frame, and a foot landing is on its
// footstep in the world estimate of the moment.
void walkWithEstimateJump(double shiftAt_s, const Pose2& shift) {
  configure();
  g_body.placeFeet(kFeetOdom);
  straightPath(kWorldFromOdom, 4);
  ASSERT_EQ(g_body.startWalk(g_path, kWorldFromOdom, kWorldFromOdom.position()), Status::kOk);
  const locomotion::WalkPlan& w = g_body.walk();
  const locomotion::FootstepSettings fs = footsteps();
  Pose2 T_world_odom = kWorldFromOdom;
  BodySample s;
  int ticks = 0;
  int landings = 0;
  bool shifted = false;
  std::size_t on[2] = {0, 1};
  Pose2 planted[2] = {g_body.planted(0), g_body.planted(1)};
  while (g_body.tickWalk(false, {}, {}, T_world_odom, &s)) {
    const double t = 0.005 * ticks;
    ++ticks;
    locomotion::FootPhase ph[2];
    locomotion::footPhasesAt(w, t, fs, ph);
    for (std::size_t side = 0; side < 2; ++side) {
      if (ph[side].on != on[side]) {
        on[side] = ph[side].on;
        expectPose(s.feet[side].T_world_foot, w.footsteps[on[side]].T_world_foot, 1e-12);
        ++landings;
      } else {
        expectPose(g_body.planted(side), planted[side], 0.0);  // only a landing plants a foot
      }
      planted[side] = g_body.planted(side);
      if (!ph[side].swinging) {
        EXPECT_EQ(s.feet[side].lift_m, 0.0);
        expectPose(T_world_odom.inverse().compose(s.feet[side].T_world_foot), g_body.planted(side), 1e-12);
      }
    }
    if (!shifted && t >= shiftAt_s) {
      shifted = true;
      T_world_odom = shift.compose(T_world_odom);
    }
  }
  EXPECT_EQ(ticks, static_cast<int>(std::ceil(w.duration / 0.005)) + 1);
  EXPECT_EQ(landings, static_cast<int>(w.footsteps.size()) - 2);
  // The feet end planted on the last two footsteps (both landed after the
  // jump), and once the walk is over tickWalk writes nothing.
  const std::size_t n = w.footsteps.size();
  for (std::size_t k = n - 2; k < n; ++k) {
    const std::size_t side = w.footsteps[k].foot == locomotion::Foot::kLeft ? 0 : 1;
    expectPose(T_world_odom.compose(g_body.planted(side)), w.footsteps[k].T_world_foot, 1e-12);
  }
  BodySample untouched;
  untouched.com_world = {7.0, 7.0};
  EXPECT_FALSE(g_body.tickWalk(false, {}, {}, T_world_odom, &untouched));
  EXPECT_EQ(untouched.com_world.x, 7.0);
}

TEST(Body, LandedFootStaysPutInTheOdometryFrameWhenTheEstimateJumps) {
  // The jump halfway through the first swing (left foot in the air, right
  // planted): the right foot keeps its odometry pose, so in the world it
  // moves with the estimate; the left still lands on its footstep.
  walkWithEstimateJump(2.0, {0.03, -0.02, 0.01});
}

TEST(Body, WalkWithoutEstimateChangeEndsOnItsFootsteps) {
  walkWithEstimateJump(1e9, {});
}

TEST(Body, SwingingFootCorrectsTheDriftOnLanding) {
  configure();
  g_body.placeFeet(kFeetOdom);
  straightPath(kWorldFromOdom, 2);
  ASSERT_EQ(g_body.startWalk(g_path, kWorldFromOdom, kWorldFromOdom.position()), Status::kOk);
  const locomotion::Footstep first = g_body.walk().footsteps[2];
  const std::size_t side = first.foot == locomotion::Foot::kLeft ? 0 : 1;
  const Pose2 before = g_body.planted(side);
  // From the start of the first swing on, the estimate is 5 cm further along.
  const Pose2 shifted = Pose2{0.05, 0.0, 0.0}.compose(kWorldFromOdom);
  BodySample s;
  int k = 0;
  for (; k < 2000; ++k) {
    const bool swinging = 0.005 * k > first.tLand - footsteps().singleSupport;
    ASSERT_TRUE(g_body.tickWalk(false, {}, {}, swinging ? shifted : kWorldFromOdom, &s));
    if (g_body.planted(side).x != before.x) break;  // it landed
  }
  EXPECT_NEAR(0.005 * k, first.tLand, 0.0051);  // the first tick at or after it
  expectPose(s.feet[side].T_world_foot, first.T_world_foot, 1e-12);
  // Planted in the odometry frame where the new estimate puts that
  // footstep: 5 cm short of where the old one would.
  expectPose(g_body.planted(side), shifted.inverse().compose(first.T_world_foot), 1e-12);
  const Pose2 oldOdom = kWorldFromOdom.inverse().compose(first.T_world_foot);
  EXPECT_NEAR(geometry::norm(g_body.planted(side).position() - oldOdom.position()), 0.05, 1e-12);
}

// The first footstep of a two-pose walk, its side, and where it was asked
// in the odometry frame.
struct FirstStep {
  std::size_t side = 0;
  Pose2 asked_odom;
};

FirstStep startShortWalk() {
  configure();
  g_body.placeFeet(kFeetOdom);
  straightPath(kWorldFromOdom, 2);
  EXPECT_EQ(g_body.startWalk(g_path, kWorldFromOdom, kWorldFromOdom.position()), Status::kOk);
  const locomotion::Footstep first = g_body.walk().footsteps[2];
  return {first.foot == locomotion::Foot::kLeft ? 0u : 1u, kWorldFromOdom.inverse().compose(first.T_world_foot)};
}

// Ticks until the first footstep's foot has landed (its planted pose changed); the ticks taken.
int tickUntilLanded(const FirstStep& f, const MeasuredPlanting* m, BodySample* s) {
  int k = 0;
  for (; k < 2000 && g_body.planted(f.side).x == kFeetOdom[f.side].x; ++k) {
    if (!g_body.tickWalk(false, {}, {}, kWorldFromOdom, s, m)) return 2000;
  }
  return k;
}

// In physics a landing foot falls short of the asked yaw; planted as asked,
// the miss carried into every later step and the torso (0.10 rad on
// gen_012_m06). With leg odometry's soles given, the landed foot is planted
// at the asked position, turned the given share towards the measured yaw.
TEST(Body, LandedFootIsPlantedTowardsTheMeasuredYaw) {
  for (const double share : {0.0, 0.5, 1.0}) {
    const FirstStep f = startShortWalk();
    const Pose2 short_odom{f.asked_odom.x + 0.004, f.asked_odom.y - 0.003, f.asked_odom.yaw - 0.04};
    control::Pose3 soles[2] = {flatPose(kFeetOdom[0]), flatPose(kFeetOdom[1])};
    soles[f.side] = flatPose(short_odom);
    MeasuredPlanting m;
    m.T_odom_sole = soles;
    m.settings.yawShare = share;
    BodySample s;
    ASSERT_LT(tickUntilLanded(f, &m, &s), 2000) << "the foot never landed";
    const Pose2 want{f.asked_odom.x, f.asked_odom.y, f.asked_odom.yaw - share * 0.04};
    expectPose(g_body.planted(f.side), want, 1e-12);
    // The next tick commands that foot where it was planted.
    ASSERT_TRUE(g_body.tickWalk(false, {}, {}, kWorldFromOdom, &s, &m));
    expectPose(s.feet[f.side].T_world_foot, kWorldFromOdom.compose(want), 1e-12);
  }
}

// The complete, gentle correction: the position miss too, only the part of
// each miss beyond its dead band, eased in linearly over easeTime_s after
// touch-down rather than in the landing tick.
TEST(Body, LandedFootEasesTowardsTheMeasuredSoleBeyondTheDeadBand) {
  const FirstStep f = startShortWalk();
  const Pose2 short_odom{f.asked_odom.x - 0.04, f.asked_odom.y + 0.03, f.asked_odom.yaw - 0.05};  // 5 cm, 0.05 rad
  control::Pose3 soles[2] = {flatPose(kFeetOdom[0]), flatPose(kFeetOdom[1])};
  soles[f.side] = flatPose(short_odom);
  MeasuredPlanting m{.T_odom_sole = soles,
                     .settings = {.yawShare = 1.0, .positionShare = 0.5, .deadBand_rad = 0.01, .deadBand_m = 0.01,
                                  .easeTime_s = 0.4}};
  BodySample s;
  ASSERT_LT(tickUntilLanded(f, &m, &s), 2000) << "the foot never landed";
  // The whole correction: yaw 0.05 - 0.01 rad, position half of 5 - 1 cm along the miss.
  const Pose2 full{f.asked_odom.x - 0.016, f.asked_odom.y + 0.012, f.asked_odom.yaw - 0.04};
  const Pose2 landed = g_body.planted(f.side);
  const double first = (f.asked_odom.yaw - landed.yaw) / 0.04;
  EXPECT_GT(first, 0.0);
  EXPECT_LT(first, 0.1) << "eased, not at once";
  const int easeTicks = static_cast<int>(0.4 / g_gains.dt + 0.5);
  for (int k = 1; k < easeTicks / 2; ++k) ASSERT_TRUE(g_body.tickWalk(false, {}, {}, kWorldFromOdom, &s, &m));
  const double half = (f.asked_odom.yaw - g_body.planted(f.side).yaw) / 0.04;
  EXPECT_NEAR(half, 0.5, 0.06) << "linear";
  for (int k = easeTicks / 2; k < easeTicks + 2; ++k) ASSERT_TRUE(g_body.tickWalk(false, {}, {}, kWorldFromOdom, &s, &m));
  expectPose(g_body.planted(f.side), full, 1e-12);
  expectPose(s.feet[f.side].T_world_foot, kWorldFromOdom.compose(full), 1e-12);
}

// Inside the dead bands nothing moves.
TEST(Body, LandedFootMissInsideTheDeadBandIsLeftAsAsked) {
  const FirstStep f = startShortWalk();
  control::Pose3 soles[2] = {flatPose(kFeetOdom[0]), flatPose(kFeetOdom[1])};
  soles[f.side] = flatPose({f.asked_odom.x + 0.006, f.asked_odom.y, f.asked_odom.yaw + 0.008});
  MeasuredPlanting m{.T_odom_sole = soles,
                     .settings = {.yawShare = 1.0, .positionShare = 1.0, .deadBand_rad = 0.01, .deadBand_m = 0.01}};
  BodySample s;
  ASSERT_LT(tickUntilLanded(f, &m, &s), 2000) << "the foot never landed";
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(g_body.tickWalk(false, {}, {}, kWorldFromOdom, &s, &m));
  expectPose(g_body.planted(f.side), f.asked_odom, 1e-15);
}

TEST(Body, BalancerOffsetMovesTheComAgainstTheZmpError) {
  configure();
  g_body.placeFeet(kFeetOdom);
  straightPath(kWorldFromOdom, 2);
  ASSERT_EQ(g_body.startWalk(g_path, kWorldFromOdom, kWorldFromOdom.position()), Status::kOk);
  BodySample s;
  // No valid measurement: no correction.
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(g_body.tickWalk(false, {9.0, 9.0}, {9.0, 9.0}, kWorldFromOdom, &s));
  EXPECT_EQ(s.balancerOffset_world.x, 0.0);
  EXPECT_EQ(s.balancerOffset_world.y, 0.0);
  EXPECT_EQ(s.com_world.x, s.comPattern_world.x);
  // The measured ZMP 2 cm ahead (+x world) of the model's (last tick's: the
  // y error is its motion in a tick, under 1e-5 m): the COM moves back.
  for (int k = 0; k < 100; ++k) {
    ASSERT_TRUE(g_body.tickWalk(true, s.zmpModel_world + Vec2{0.02, 0.0}, s.comPattern_world, kWorldFromOdom, &s));
  }
  EXPECT_LT(s.balancerOffset_world.x, -1e-3);
  EXPECT_NEAR(s.balancerOffset_world.y, 0.0, 1e-5);
  EXPECT_NEAR(s.com_world.x, s.comPattern_world.x + s.balancerOffset_world.x, 1e-15);
  EXPECT_NEAR(s.com_world.y, s.comPattern_world.y + s.balancerOffset_world.y, 1e-15);
  // Invalid again: the offset holds.
  const Vec2 held = s.balancerOffset_world;
  ASSERT_TRUE(g_body.tickWalk(false, {}, {}, kWorldFromOdom, &s));
  EXPECT_EQ(s.balancerOffset_world.x, held.x);
}

// A walk ends with the COM off the stand point (the balancer's offset, the
// pattern's last millimetres). Standing then must not jump to the stand
// point in one tick (5 mm a tick is metres of ZMP on the robot): the COM
// glides there with no step in position or rate.
TEST(Body, StandingAfterAWalkGlidesToTheStandPointWithoutAJump) {
  configure();
  g_body.placeFeet(kFeetOdom);
  straightPath(kWorldFromOdom, 2);
  ASSERT_EQ(g_body.startWalk(g_path, kWorldFromOdom, kWorldFromOdom.position()), Status::kOk);
  BodySample s;
  // The measured ZMP 2 cm ahead all the way: the balancer leans the COM back.
  while (g_body.tickWalk(true, s.zmpModel_world + Vec2{0.02, 0.0}, s.comPattern_world, kWorldFromOdom, &s)) {
  }
  const Vec2 walkEnd = s.com_world;
  Vec2 rate = Vec2{};
  Vec2 last = walkEnd;
  double worstStep = 0.0;
  double worstAccel = 0.0;
  const double dt = g_gains.dt;
  BodySample standing;
  for (int k = 0; k < 1000; ++k) {  // 5 s
    g_body.stand(0.0, kWorldFromOdom, &standing);
    const Vec2 r = (standing.com_world - last) * (1.0 / dt);
    worstStep = std::max(worstStep, geometry::norm(standing.com_world - last));
    worstAccel = std::max(worstAccel, geometry::norm(r - rate) / dt);
    rate = r;
    last = standing.com_world;
  }
  const Pose2 left = kWorldFromOdom.compose(g_body.planted(0));
  const Pose2 right = kWorldFromOdom.compose(g_body.planted(1));
  const Vec2 mid = (left.position() + right.position()) * 0.5;
  std::printf("[body] walk ended %.4f m off the stand point; standing: at most %.2e m a tick, %.3f m/s^2\n",
              geometry::norm(walkEnd - mid), worstStep, worstAccel);
  EXPECT_GT(geometry::norm(walkEnd - mid), 1e-3);  // there was a gap to close
  EXPECT_LT(worstStep, 1e-3);  // the snap moved it the whole gap at once
  EXPECT_LT(worstAccel, 1.0);
  EXPECT_NEAR(standing.com_world.x, mid.x, 1e-5);
  EXPECT_NEAR(standing.com_world.y, mid.y, 1e-5);
  EXPECT_EQ(standing.balancerOffset_world.x, 0.0);
}

// A walk stopped in its second swing (a slip, an object on the path):
// the swinging foot lands, no other foot leaves the floor, the COM comes to
// rest over the middle of the last two feet without a jump, and the walk is
// over seconds before the whole one would have been.
TEST(Body, StoppedWalkEndsAtItsNextFootstepWithTheComAtRest) {
  configure();
  g_body.placeFeet(kFeetOdom);
  straightPath(kWorldFromOdom, 8);
  ASSERT_EQ(g_body.startWalk(g_path, kWorldFromOdom, kWorldFromOdom.position()), Status::kOk);
  const double fullDuration = g_body.walk().duration;
  const double stopAt = g_body.walk().footsteps[3].tLand - 0.3;  // footstep 3 in the air
  BodySample s;
  Vec2 previous;
  double t = 0.0;
  bool stopped = false;
  int ticks = 0;
  double maxStep = 0.0;
  while (g_body.tickWalk(false, {}, {}, kWorldFromOdom, &s)) {
    if (ticks > 0) maxStep = std::fmax(maxStep, geometry::norm(s.comPattern_world - previous));
    previous = s.comPattern_world;
    t = 0.005 * ticks++;
    EXPECT_EQ(g_body.nextPathPose(), t < g_body.walk().footsteps[2].tLand ? 1u : (t < g_body.walk().footsteps[3].tLand ? 2u : 3u)) << t;
    if (!stopped && t >= stopAt) {
      ASSERT_EQ(g_body.stopWalk(false), Status::kOk);
      stopped = true;
    }
  }
  const locomotion::WalkPlan& w = g_body.walk();
  ASSERT_EQ(w.footsteps.size(), 4u);
  EXPECT_LT(t, fullDuration - 3.0);
  // At most walking speed (0.2 m steps: about 2 mm a tick), no jump at the stop.
  EXPECT_LT(maxStep, 0.003) << "m per 5 ms tick";
  const Vec2 mid = (w.footsteps[3].T_world_foot.position() + w.footsteps[2].T_world_foot.position()) * 0.5;
  EXPECT_LT(geometry::norm(s.comPattern_world - mid), 0.01);
  for (std::size_t k = 2; k < 4; ++k) {
    const std::size_t side = w.footsteps[k].foot == locomotion::Foot::kLeft ? 0 : 1;
    expectPose(kWorldFromOdom.compose(g_body.planted(side)), w.footsteps[k].T_world_foot, 1e-12);
  }
}

TEST(Body, RefusesMissingMemory) {
  Body b;
  EXPECT_EQ(b.configure(footsteps(), locomotion::BalancerSettings{}, nullptr, &g_walk), Status::kInvalidArgument);
  EXPECT_EQ(b.configure(footsteps(), locomotion::BalancerSettings{}, &g_gains, nullptr), Status::kInvalidArgument);
  locomotion::BalancerSettings unstable;
  unstable.gain = 10.0;  // beyond filterTime g / zc
  EXPECT_EQ(b.configure(footsteps(), unstable, &g_gains, &g_walk), Status::kInvalidArgument);
  // A path the footstep planner refuses.
  configure();
  g_path.clear();
  EXPECT_EQ(g_body.startWalk(g_path, kWorldFromOdom, {}), Status::kInvalidArgument);
}

TEST(Body, RefusesANonFiniteStart) {
  configure();
  g_body.placeFeet(kFeetOdom);
  straightPath(kWorldFromOdom, 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(g_body.startWalk(g_path, kWorldFromOdom, {nan, 0.0}), Status::kInvalidArgument);
  EXPECT_EQ(g_body.startWalk(g_path, {0.0, nan, 0.0}, {0.0, 0.0}), Status::kInvalidArgument);
  BodySample s;
  EXPECT_FALSE(g_body.tickWalk(false, {}, {}, kWorldFromOdom, &s)) << "no walk was started";
}

// A walk re-aimed 2 s in ends with its feet planted the offset away from
// the unshifted walk's, and the commanded COM never jumps (the preview turns
// towards the new footsteps: its largest tick step within 10 % of the
// unshifted walk's, 2.1 mm).
TEST(Body, ShiftedWalkEndsOffsetWithoutAJumpInTheCom) {
  const Vec2 offset{0.0, 0.03};
  Pose2 endFeet[2][2];
  double worstStep[2] = {};
  for (int run = 0; run < 2; ++run) {
    configure();
    g_body.placeFeet(kFeetOdom);
    straightPath(kWorldFromOdom, 6);
    ASSERT_EQ(g_body.startWalk(g_path, kWorldFromOdom, kWorldFromOdom.position()), Status::kOk);
    BodySample s;
    Vec2 last;
    int ticks = 0;
    while (g_body.tickWalk(false, {}, {}, kWorldFromOdom, &s)) {
      if (ticks > 0) worstStep[run] = std::max(worstStep[run], geometry::norm(s.com_world - last));
      last = s.com_world;
      if (run == 1 && ticks == 400) {
        ASSERT_EQ(g_body.shiftWalk(offset), Status::kOk);
      }
      ++ticks;
    }
    for (std::size_t side = 0; side < 2; ++side) endFeet[run][side] = kWorldFromOdom.compose(g_body.planted(side));
  }
  EXPECT_LT(worstStep[1], 1.1 * worstStep[0]);
  for (std::size_t side = 0; side < 2; ++side) {
    EXPECT_NEAR(endFeet[1][side].x - endFeet[0][side].x, offset.x, 1e-9);
    EXPECT_NEAR(endFeet[1][side].y - endFeet[0][side].y, offset.y, 1e-9);
  }
}

}  // namespace
}  // namespace namo::exec
