// The kinematic plant on its own (sim_host/plant/kinematic_plant.hpp),
// driven by JVRC-1 postures made by leg IK: a floating base on its stance
// sole, the stance passing when the old one lifts, the seeded slip at a
// stance change (truth moves, joints do not), the foot wrenches whose
// centre of pressure is the plant's ZMP, wrist wrenches in the wrist
// frames, gripping and carrying an object, joint limits and collisions.
#include <algorithm>
#include "sim_host/plant/kinematic_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/common/dmath.hpp"
#include "core/exec/leg_odometry.hpp"
#include "tests/control/jvrc1_robot.hpp"
#include "tests/exec/leg_poses.hpp"
#include "tests/plant/empty_room.hpp"

namespace namo::sim_host {
namespace {

using common::Side;
using common::Status;
using geometry::Pose2;
using geometry::Vec2;

const control::test::Jvrc1Robot& robot() { return control::test::jvrc1(); }

// Static: scenes and plants are large (kMaxObjects footprints).
planner::Scene g_scene;
KinematicPlant g_plant;
KinematicPlant g_other;

void emptyScene() { test::emptyRoom(&g_scene); }

void addBox(bool movable, double x0, double y0, double x1, double y1) {
  planner::SceneObject o;
  o.movable = movable;
  o.zMax = 1.5;  // the rail at any hand height
  for (const Vec2& p : {Vec2{x0, y0}, Vec2{x1, y0}, Vec2{x1, y1}, Vec2{x0, y1}}) {
    ASSERT_EQ(o.footprint.pushBack(p), Status::kOk);
  }
  ASSERT_EQ(g_scene.objects.pushBack(o), Status::kOk);
}

// A posture: the pelvis (planar, 0.72 m up) and both soles (planar, lifted
// by lift) in the frame the plant started in; arms ready.
control::ModelJointVector posture(const Pose2& pelvis, const Pose2& left, const Pose2& right, double liftLeft = 0.0,
                                  double liftRight = 0.0) {
  control::ModelJointVector q = robot().ready();
  const Pose2 soles[2] = {left, right};
  const double lift[2] = {liftLeft, liftRight};
  EXPECT_EQ(exec::test::setLegs(robot().legs, pelvis, soles, lift, q), Status::kOk);
  return q;
}

const Pose2 kLeft0{0.0, 0.09, 0.0};
const Pose2 kRight0{0.0, -0.09, 0.0};

control::ModelJointVector standing() { return posture({}, kLeft0, kRight0); }

port::RobotCommand command(const control::ModelJointVector& q, double gripLeft = 0.0, double gripRight = 0.0) {
  port::RobotCommand c;
  c.jointCount = robot().model.dof();
  for (std::size_t i = 0; i < c.jointCount; ++i) c.jointTarget_rad[i] = q(static_cast<int>(i));
  c.grip[0] = gripLeft;
  c.grip[1] = gripRight;
  return c;
}

PlantSettings quiet() {
  PlantSettings s;
  s.noise = false;
  return s;
}

void configure(KinematicPlant& plant, const PlantSettings& s = quiet()) {
  ASSERT_TRUE(robot().ok);
  ASSERT_EQ(plant.configure(g_scene, robot().model, standing(), s), Status::kOk);
}

// The true soles and wrists: the plant's pelvis and FK of the joints it reads back.
struct Truth {
  control::LinkPoses poses;
  control::Pose3 sole[2];
  control::Pose3 wrist[2];
  port::RobotSensors sensors;
};

Truth truth(KinematicPlant& plant) {
  Truth t;
  EXPECT_EQ(plant.read(&t.sensors), Status::kOk);
  control::ModelJointVector q = control::ModelJointVector::Zero();
  for (std::size_t i = 0; i < t.sensors.jointCount; ++i) q(static_cast<int>(i)) = t.sensors.jointAngle_rad[i];
  EXPECT_EQ(robot().model.forwardKinematics(q, t.poses), Status::kOk);
  for (Side side : {Side::kLeft, Side::kRight}) {
    const std::size_t i = common::index(side);
    t.sole[i] = plant.truePelvis() * robot().model.T_root_sole(t.poses, side);
    const char* wrist = side == Side::kLeft ? "l_wrist" : "r_wrist";
    t.wrist[i] = plant.truePelvis() * t.poses.T_root_link[robot().model.findLink(wrist).valueOr(0)];
  }
  return t;
}

void expectFlatAt(const control::Pose3& T, const Pose2& p, double z, double tol) {
  const Pose2 got = exec::planarPose(T);
  EXPECT_NEAR(got.x, p.x, tol);
  EXPECT_NEAR(got.y, p.y, tol);
  EXPECT_NEAR(common::wrapAngle(got.yaw - p.yaw), 0.0, tol);
  EXPECT_NEAR(T.p.z(), z, tol);
  EXPECT_NEAR(T.R(2, 2), 1.0, tol);
}

TEST(KinematicPlant, StandsOverTheStartPoseOnTheLowerSole) {
  emptyScene();
  g_scene.robot.start = {1.0, -0.5, 0.4};
  configure(g_plant);
  const Truth t = truth(g_plant);
  expectFlatAt(g_plant.truePelvis(), g_scene.robot.start, exec::test::kPelvisHeight_m, 1e-9);
  expectFlatAt(t.sole[0], g_scene.robot.start.compose(kLeft0), 0.0, 1e-9);
  expectFlatAt(t.sole[1], g_scene.robot.start.compose(kRight0), 0.0, 1e-9);
  EXPECT_EQ(g_plant.stance(), Side::kLeft);
  // The robot's reference point is the whole-body COM, under the pelvis heading.
  EXPECT_NEAR(g_plant.trueRobot().x, g_plant.trueCom().x(), 0.0);
  EXPECT_NEAR(g_plant.trueRobot().yaw, 0.4, 1e-12);
  for (std::size_t i = 0; i < robot().model.dof(); ++i) {
    EXPECT_EQ(t.sensors.jointAngle_rad[i], standing()(static_cast<int>(i)));
  }
}

TEST(KinematicPlant, StanceSolesStayPutWhileTheOtherLegMovesAndPassWhenTheyLift) {
  emptyScene();
  configure(g_plant);
  // The pelvis shifts and turns while the right foot lifts 3 cm and swings
  // 0.2 m forward: the left sole stays where it is; the pelvis is where the
  // joints put it from there.
  for (int k = 1; k <= 20; ++k) {
    const double u = k / 20.0;
    const Pose2 pelvis{0.1 * u, 0.03 * u, 0.05 * u};
    const Pose2 right{0.2 * u, -0.09, 0.0};
    ASSERT_EQ(g_plant.write(command(posture(pelvis, kLeft0, right, 0.0, 0.03 * common::dsin(common::kPi * u)))),
              Status::kOk);
    const Truth t = truth(g_plant);
    expectFlatAt(t.sole[0], kLeft0, 0.0, 1e-9);
    expectFlatAt(g_plant.truePelvis(), pelvis, exec::test::kPelvisHeight_m, 1e-9);
    EXPECT_EQ(g_plant.stance(), Side::kLeft);
  }
  // Both feet down: the left keeps the stance (neither is lower).
  const Pose2 rightLanded{0.2, -0.09, 0.0};
  const Pose2 mid{0.1, 0.0, 0.0};
  ASSERT_EQ(g_plant.write(command(posture(mid, kLeft0, rightLanded))), Status::kOk);
  EXPECT_EQ(g_plant.stance(), Side::kLeft);
  // The left lifts 0.05 mm (under contactHeight_m, 0.1 mm): still on the floor.
  ASSERT_EQ(g_plant.write(command(posture(mid, kLeft0, rightLanded, 0.5e-4))), Status::kOk);
  EXPECT_EQ(g_plant.stance(), Side::kLeft);
  // It lifts 2 mm: the right takes the stance where it is (no slip without noise).
  ASSERT_EQ(g_plant.write(command(posture(mid, kLeft0, rightLanded, 0.002))), Status::kOk);
  EXPECT_EQ(g_plant.stance(), Side::kRight);
  const Truth t = truth(g_plant);
  expectFlatAt(t.sole[1], rightLanded, 0.0, 1e-9);
  expectFlatAt(t.sole[0], kLeft0, 0.002, 1e-9);
  // Now the left swings forward and the right stays.
  for (int k = 1; k <= 10; ++k) {
    const Pose2 left{0.04 * k, 0.09, 0.0};
    ASSERT_EQ(g_plant.write(command(posture({0.1 + 0.01 * k, 0.0, 0.0}, left, rightLanded, 0.02))), Status::kOk);
    expectFlatAt(truth(g_plant).sole[1], rightLanded, 0.0, 1e-9);
  }
}

// Two steps: the right swings 0.2 m forward and lands, the left lifts.
void stepForward(KinematicPlant& plant, control::ModelJointVector* last) {
  for (int k = 1; k <= 10; ++k) {
    const double u = k / 10.0;
    *last = posture({0.1 * u, 0.0, 0.0}, kLeft0, {0.2 * u, -0.09, 0.0}, 0.0, 0.03 * common::dsin(common::kPi * u));
    ASSERT_EQ(plant.write(command(*last)), Status::kOk);
  }
  *last = posture({0.1, 0.0, 0.0}, kLeft0, {0.2, -0.09, 0.0}, 0.01, 0.0);
  ASSERT_EQ(plant.write(command(*last)), Status::kOk);
  ASSERT_EQ(plant.stance(), Side::kRight);
}

TEST(KinematicPlant, SlipAtAStanceChangeMovesTheTruthButNotTheJoints) {
  emptyScene();
  for (std::uint64_t seed : {5u, 6u}) {
    std::printf("[seed] KinematicPlant.SlipAtAStanceChange: %llu\n", static_cast<unsigned long long>(seed));
    PlantSettings noisy;
    noisy.seed = seed;
    configure(g_plant, noisy);
    configure(g_other);
    control::ModelJointVector q;
    stepForward(g_plant, &q);
    stepForward(g_other, &q);
    const Truth a = truth(g_plant);
    const Truth b = truth(g_other);
    // The joints are what was commanded, in both.
    for (std::size_t i = 0; i < robot().model.dof(); ++i) {
      ASSERT_EQ(a.sensors.jointAngle_rad[i], q(static_cast<int>(i)));
      ASSERT_EQ(b.sensors.jointAngle_rad[i], q(static_cast<int>(i)));
    }
    // The slipped plant's new stance landed elsewhere: off by the slip of
    // one step from the left sole to the right, (0.2, -0.18) m (scale 2 %,
    // 0.01 rad/m, 0.5 mm noise per axis, at most 2 sqrt(3) deviations).
    const Vec2 d = exec::planarPose(a.sole[1]).position() - exec::planarPose(b.sole[1]).position();
    const double yaw = common::wrapAngle(exec::planarPose(a.sole[1]).yaw - exec::planarPose(b.sole[1]).yaw);
    std::printf("[plant] seed %llu: slip %.3g m, %.3g rad\n", static_cast<unsigned long long>(seed), geometry::norm(d),
                yaw);
    EXPECT_GT(geometry::norm(d), 1e-5);
    EXPECT_LT(std::fabs(d.x), 0.02 * 0.2 + 3.5 * 0.0005);
    EXPECT_LT(std::fabs(d.y), 0.02 * 0.18 + 3.5 * 0.0005);
    EXPECT_LE(std::fabs(yaw), 0.01 * std::hypot(0.2, 0.18) + 1e-12);
    const Vec2 pelvisOff = g_plant.trueTorso().position() - g_other.trueTorso().position();
    EXPECT_GT(geometry::norm(pelvisOff), 1e-5);
    // And it stays where it slipped to: the next ticks keep that sole.
    const Pose2 slipped = exec::planarPose(a.sole[1]);
    ASSERT_EQ(g_plant.write(command(q)), Status::kOk);
    expectFlatAt(truth(g_plant).sole[1], slipped, 0.0, 1e-12);
  }
  // The same seed: the same truth, bit for bit.
  PlantSettings noisy;
  noisy.seed = 5;
  configure(g_plant, noisy);
  configure(g_other, noisy);
  control::ModelJointVector q;
  stepForward(g_plant, &q);
  stepForward(g_other, &q);
  EXPECT_EQ(g_plant.stateHash(), g_other.stateHash());
}

exec::Wrench toWrench(const port::Wrench& w) {
  exec::Wrench out;
  out.force_N = Eigen::Vector3d(w.force_N[0], w.force_N[1], w.force_N[2]);
  out.torque_Nm = Eigen::Vector3d(w.torque_Nm[0], w.torque_Nm[1], w.torque_Nm[2]);
  return out;
}

// The ZMP the foot wrenches tell, in the world (the true pelvis as the odometry).
Vec2 wrenchZmp(KinematicPlant& plant, double* totalFz, double fz[2]) {
  const Truth t = truth(plant);
  const exec::Wrench w[2] = {toWrench(t.sensors.foot[0]), toWrench(t.sensors.foot[1])};
  fz[0] = w[0].force_N.z();
  fz[1] = w[1].force_N.z();
  *totalFz = fz[0] + fz[1];
  Vec2 zmp{-99.0, -99.0};
  EXPECT_TRUE(exec::measuredZmp(robot().model, t.sole, w, 50.0, &zmp));
  return zmp;
}

TEST(KinematicPlant, FootWrenchesCentreOfPressureIsTheZmp) {
  emptyScene();
  configure(g_plant);
  const double weight = robot().model.totalMass_kg() * PlantSettings{}.gravity;
  // Standing still with the pelvis 4 cm over to the left: the ZMP is the
  // COM, and the left foot, nearer, carries more.
  const control::ModelJointVector q = posture({0.01, 0.04, 0.0}, kLeft0, kRight0);
  for (int k = 0; k < 4; ++k) ASSERT_EQ(g_plant.write(command(q)), Status::kOk);
  double total = 0.0;
  double fz[2] = {};
  Vec2 zmp = wrenchZmp(g_plant, &total, fz);
  EXPECT_NEAR(zmp.x, g_plant.trueCom().x(), 1e-9);
  EXPECT_NEAR(zmp.y, g_plant.trueCom().y(), 1e-9);
  EXPECT_NEAR(total, weight, 1e-9);
  EXPECT_GT(fz[0], fz[1] + 50.0);
  // On the left foot alone: all the weight on it, none on the lifted one.
  const control::ModelJointVector lifted = posture({0.01, 0.04, 0.0}, kLeft0, kRight0, 0.0, 0.02);
  for (int k = 0; k < 4; ++k) ASSERT_EQ(g_plant.write(command(lifted)), Status::kOk);
  zmp = wrenchZmp(g_plant, &total, fz);
  EXPECT_NEAR(fz[0], weight, 1e-9);
  EXPECT_EQ(fz[1], 0.0);
  EXPECT_NEAR(zmp.x, g_plant.trueCom().x(), 1e-9);
  // Accelerating: the ZMP is the cart-table ZMP of the COM, c - z c'' / g,
  // from the COM's last three positions.
  const double dt = 1e-6 * static_cast<double>(PlantSettings{}.dtUs);
  Vec2 com[3];
  for (int k = 0; k < 12; ++k) {
    const double t = (k + 1) * dt;
    ASSERT_EQ(g_plant.write(command(posture({0.01 + 2.0 * t * t, 0.04, 0.0}, kLeft0, kRight0))), Status::kOk);
    com[2] = com[1];
    com[1] = com[0];
    com[0] = {g_plant.trueCom().x(), g_plant.trueCom().y()};
  }
  const Vec2 acc = (com[0] - com[1] * 2.0 + com[2]) * (1.0 / (dt * dt));
  const Vec2 want = com[0] - acc * (g_plant.trueCom().z() / PlantSettings{}.gravity);
  zmp = wrenchZmp(g_plant, &total, fz);
  std::printf("[plant] COM acceleration %.3f m/s^2: ZMP %.4f m behind the COM\n", acc.x, com[0].x - zmp.x);
  EXPECT_GT(acc.x, 2.0);
  EXPECT_NEAR(zmp.x, want.x, 1e-9);
  EXPECT_NEAR(zmp.y, want.y, 1e-9);
  EXPECT_NEAR(total, weight, 1e-9);
}

// Walking, the stance passes to the other sole as the old one lifts. The
// body must stay where the new stance put it: re-anchored on the lifting
// sole first, the whole robot moved by that sole's motion in one tick, and
// the ZMP (a second difference of the COM) jumped by metres.
TEST(KinematicPlant, ALiftOffMovesTheZmpNoMoreThanTheLegDoes) {
  emptyScene();
  configure(g_plant);
  const double dt = 1e-6 * static_cast<double>(PlantSettings{}.dtUs);
  double total = 0.0;
  double fz[2] = {};
  const control::ModelJointVector still = posture({}, kLeft0, kRight0);
  for (int k = 0; k < 4; ++k) ASSERT_EQ(g_plant.write(command(still)), Status::kOk);
  Vec2 last = wrenchZmp(g_plant, &total, fz);
  double worstJump = 0.0;
  double worstOff = 0.0;
  // The left sole lifts and swings forward at 2 m/s^2 from rest, the pelvis still.
  for (int k = 1; k <= 20; ++k) {
    const double d = 0.5 * 2.0 * (k * dt) * (k * dt);
    ASSERT_EQ(g_plant.write(command(posture({}, {d, 0.09, 0.0}, kRight0, d, 0.0))), Status::kOk);
    const Vec2 zmp = wrenchZmp(g_plant, &total, fz);
    worstJump = std::max(worstJump, geometry::norm(zmp - last));
    worstOff = std::max(worstOff, geometry::norm(zmp - Vec2{g_plant.trueCom().x(), g_plant.trueCom().y()}));
    last = zmp;
  }
  std::printf("[plant] lift-off: ZMP moved at most %.4f m in a tick, %.4f m from the COM\n", worstJump, worstOff);
  EXPECT_EQ(g_plant.stance(), Side::kRight);
  expectFlatAt(truth(g_plant).sole[1], kRight0, 0.0, 1e-9);
  EXPECT_LT(worstJump, 0.05);
  EXPECT_LT(worstOff, 0.05);
}

TEST(KinematicPlant, NoisyZmpIsBiasedAsSet) {
  emptyScene();
  PlantSettings s;
  s.seed = 3;
  std::printf("[seed] KinematicPlant.NoisyZmpIsBiasedAsSet: 3\n");
  configure(g_plant, s);
  const control::ModelJointVector q = standing();
  Vec2 mean;
  const int n = 400;
  for (int k = 0; k < n; ++k) {
    ASSERT_EQ(g_plant.write(command(q)), Status::kOk);
    double total = 0.0;
    double fz[2] = {};
    const Vec2 zmp = wrenchZmp(g_plant, &total, fz);
    mean = mean + (zmp - Vec2{g_plant.trueCom().x(), g_plant.trueCom().y()}) * (1.0 / n);
  }
  // Bias (4 mm, -2 mm) plus 2 mm noise: the mean of 400 within 0.5 mm.
  EXPECT_NEAR(mean.x, s.zmpBias_m, 5e-4);
  EXPECT_NEAR(mean.y, -0.5 * s.zmpBias_m, 5e-4);
}

// A movable box beside the right hand: hand inside its outline by `inside`
// [m] (negative: outside), 0.4 m deep along x, the rail at `railZ`.
void boxAtRightHand(double inside) {
  emptyScene();
  configure(g_plant);
  const Eigen::Vector3d h = g_plant.hand(Side::kRight);
  emptyScene();
  addBox(true, h.x() - inside, h.y() - 0.2, h.x() - inside + 0.4, h.y() + 0.2);
}

TEST(KinematicPlant, WristForceIsReportedInTheWristFrame) {
  // The right hand 2 cm outside a box whose rail is 1 cm above it; the
  // pelvis sinks 1 mm, so the hand presses down on the rail: the rail
  // pushes up with 500 N/m x 1.1 cm.
  boxAtRightHand(-0.02);
  PlantSettings s = quiet();
  s.railHeight_m = g_plant.hand(Side::kRight).z() + 0.01;
  configure(g_plant, s);
  ASSERT_EQ(g_plant.write(command(standing())), Status::kOk);
  const double z0 = g_plant.hand(Side::kRight).z();
  control::ModelJointVector lower = robot().ready();
  const Pose2 soles[2] = {kLeft0, kRight0};
  const double flat[2] = {};
  ASSERT_EQ(exec::test::setLegs(robot().legs, Pose2{}, soles, flat, lower, exec::test::kPelvisHeight_m - 0.001),
            Status::kOk);
  ASSERT_EQ(g_plant.write(command(lower)), Status::kOk);
  const Truth t = truth(g_plant);
  ASSERT_NEAR(g_plant.hand(Side::kRight).z(), z0 - 0.001, 1e-9);
  const double push = s.railStiffness_N_m * (s.railHeight_m - g_plant.hand(Side::kRight).z());
  const port::Wrench& w = t.sensors.wrist[common::index(Side::kRight)];
  const Eigen::Vector3d reported(w.force_N[0], w.force_N[1], w.force_N[2]);
  const Eigen::Vector3d world = t.wrist[1].R * reported;
  std::printf("[plant] wrist frame reading (%.3f %.3f %.3f) N = world (%.3f %.3f %.3f) N\n", reported.x(), reported.y(),
              reported.z(), world.x(), world.y(), world.z());
  EXPECT_NEAR(push, 5.5, 1e-6);
  EXPECT_NEAR(world.x(), 0.0, 1e-9);
  EXPECT_NEAR(world.y(), 0.0, 1e-9);
  EXPECT_NEAR(world.z(), push, 1e-9);
  EXPECT_GT((reported - world).norm(), 1.0) << "the wrist frame is turned: the reading is not the world's";
  const port::Wrench& l = t.sensors.wrist[common::index(Side::kLeft)];
  EXPECT_EQ(l.force_N[0] * l.force_N[0] + l.force_N[1] * l.force_N[1] + l.force_N[2] * l.force_N[2], 0.0);
  EXPECT_EQ(t.sensors.gripForce_N[1], 0.0) << "an open hand grips nothing";
  // Resting there (no longer moving down), the wrist is not loaded further.
  ASSERT_EQ(g_plant.write(command(lower)), Status::kOk);
  EXPECT_EQ(truth(g_plant).sensors.wrist[1].force_N[2], 0.0);
}

TEST(KinematicPlant, ClosedHandOnTheRailGripsAndCarriesTheObject) {
  boxAtRightHand(-0.02);  // 2 cm outside the outline, within the grip's reach
  PlantSettings s = quiet();
  s.railHeight_m = g_plant.hand(Side::kRight).z();
  configure(g_plant, s);
  const control::ModelJointVector q = standing();
  // 30 % closed: the fingers just touch, nothing held.
  ASSERT_EQ(g_plant.write(command(q, 0.0, 0.3)), Status::kOk);
  EXPECT_EQ(g_plant.heldObject(), -1);
  // 50 % closed: grip 20 N x 0.2 / 0.7 > 3 N, the object is held.
  ASSERT_EQ(g_plant.write(command(q, 0.0, 0.5)), Status::kOk);
  port::RobotSensors sensors;
  ASSERT_EQ(g_plant.read(&sensors), Status::kOk);
  EXPECT_NEAR(sensors.gripForce_N[1], 20.0 * 0.2 / 0.7, 1e-12);
  EXPECT_EQ(g_plant.heldObject(), 0);
  // The pelvis moves 5 cm forward and 2 cm left on the stance foot: the
  // held object moves with the hand, keeping its heading (one hand).
  const Eigen::Vector3d before = g_plant.hand(Side::kRight);
  const Vec2 centroid = g_plant.objectCentroid(0);
  const control::ModelJointVector moved = posture({0.05, 0.02, 0.0}, kLeft0, kRight0);
  ASSERT_EQ(g_plant.write(command(moved, 0.0, 0.5)), Status::kOk);
  const Eigen::Vector3d after = g_plant.hand(Side::kRight);
  EXPECT_GT((after - before).norm(), 0.05);
  const Vec2 step = g_plant.objectCentroid(0) - centroid;
  EXPECT_NEAR(step.x, after.x() - before.x(), 1e-12);
  EXPECT_NEAR(step.y, after.y() - before.y(), 1e-12);
  EXPECT_EQ(g_plant.objectMotion(0).yaw, 0.0);
  ASSERT_EQ(g_plant.read(&sensors), Status::kOk);
  EXPECT_EQ(sensors.gripForce_N[1], s.heldGripForce_N);
  // Opened below the hold closure: dropped, it stays where it was left.
  ASSERT_EQ(g_plant.write(command(moved, 0.0, 0.2)), Status::kOk);
  EXPECT_EQ(g_plant.heldObject(), -1);
  const Vec2 left = g_plant.objectCentroid(0);
  ASSERT_EQ(g_plant.write(command(standing(), 0.0, 0.2)), Status::kOk);
  EXPECT_EQ(g_plant.objectCentroid(0).x, left.x);
  EXPECT_EQ(g_plant.objectCentroid(0).y, left.y);
}

TEST(KinematicPlant, JointTargetsAreClampedToTheLimitsAndBadCommandsRefused) {
  emptyScene();
  configure(g_plant);
  const control::RobotModel& model = robot().model;
  const std::size_t waist = model.findJoint("WAIST_Y").valueOr(0);
  const std::size_t knee = model.findJoint("R_KNEE").valueOr(0);
  port::RobotCommand c = command(standing());
  c.jointTarget_rad[waist] = model.upper(waist) + 1.0;
  c.jointTarget_rad[knee] = std::nan("");
  ASSERT_EQ(g_plant.write(c), Status::kOk);
  port::RobotSensors s;
  ASSERT_EQ(g_plant.read(&s), Status::kOk);
  EXPECT_EQ(s.jointAngle_rad[waist], model.upper(waist));
  EXPECT_EQ(s.jointAngle_rad[knee], standing()(static_cast<int>(knee))) << "a non-finite target keeps the joint";
  EXPECT_EQ(g_plant.jointLimitTicks(), 1);
  ASSERT_EQ(g_plant.write(command(standing())), Status::kOk);
  EXPECT_EQ(g_plant.jointLimitTicks(), 1);
  c.jointCount = model.dof() - 1;
  EXPECT_EQ(g_plant.write(c), Status::kInvalidArgument);
  PlantSettings bad = quiet();
  bad.dtUs = 0;
  EXPECT_EQ(g_plant.configure(g_scene, model, standing(), bad), Status::kInvalidArgument);
  control::ModelJointVector nanJoints = standing();
  nanJoints(0) = std::nan("");
  EXPECT_EQ(g_plant.configure(g_scene, model, nanJoints, quiet()), Status::kInvalidArgument);
}

TEST(KinematicPlant, CountsTicksWithTheRobotBodyInAnObject) {
  emptyScene();
  addBox(false, 0.15, -0.5, 0.6, 0.5);  // 10-ish cm in front of the COM: inside the body
  configure(g_plant);
  for (int k = 0; k < 3; ++k) ASSERT_EQ(g_plant.write(command(standing())), Status::kOk);
  const SimCollisions& c = g_plant.collisions();
  EXPECT_EQ(c.robotTicks, 3);
  EXPECT_EQ(c.firstObject, 0);
  EXPECT_EQ(c.firstUs, 0);
  EXPECT_LT(c.minRobotClearance, -0.05);
  EXPECT_NEAR(c.firstRobotX, g_plant.trueCom().x(), 1e-12);
  // In open space: none.
  emptyScene();
  configure(g_plant);
  ASSERT_EQ(g_plant.write(command(standing())), Status::kOk);
  EXPECT_EQ(g_plant.collisions().robotTicks, 0);
  EXPECT_EQ(g_plant.collisions().firstUs, -1);
}

// The bump fault pushes the nearest movable object away from the robot, 20
// cm, but not against what is in its way: it stops 5 cm short of a wall (a
// table bumped flush against one could not be pulled out without touching it).
TEST(KinematicPlant, ABumpStopsShortOfWhatIsInItsWay) {
  PlantSettings s = quiet();
  s.fault = PlantFault::kBump;
  s.bumpAt_s = 0.0;
  for (const bool wall : {false, true}) {
    emptyScene();
    addBox(true, 1.0, -0.2, 1.4, 0.2);
    if (wall) addBox(false, 1.5, -1.0, 1.6, 1.0);  // 10 cm behind the box
    configure(g_plant, s);
    ASSERT_EQ(g_plant.write(command(standing())), Status::kOk);
    EXPECT_EQ(g_plant.faultUs(), 0);
    const Pose2 moved = g_plant.objectMotion(0);
    EXPECT_NEAR(moved.x, wall ? 0.05 : 0.20, 0.011);
    EXPECT_NEAR(moved.y, 0.0, 1e-3);
    if (wall) {
      EXPECT_GE(1.5 - (1.4 + moved.x), 0.05 - 1e-9);
    }
  }
}

}  // namespace
}  // namespace namo::sim_host
