// The MuJoCo plant on its own (sim_host/mujoco/mujoco_plant.hpp), driven
// by JVRC-1 postures made by leg IK, without the executive: it stands in a
// held posture, its foot sensors carry the robot's weight with their centre
// of pressure between the soles, a posture it cannot hold ends in a fall
// that names its time and cause, and a missing MJCF folder is refused.
#include "sim_host/mujoco/mujoco_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sim_host/sim/run.hpp"
#include "tests/control/jvrc1_robot.hpp"
#include "tests/exec/leg_poses.hpp"
#include "tests/plant/empty_room.hpp"

namespace namo::sim_host::mujoco {
namespace {

using common::Status;
using geometry::Pose2;

const control::test::Jvrc1Robot& robot() { return control::test::jvrc1(); }

// Static: scenes are large (kMaxObjects footprints).
planner::Scene g_scene;

void emptyScene() { test::emptyRoom(&g_scene); }

// Standing: the pelvis 0.72 m up over the sole midpoint, soles 0.18 m apart.
control::ModelJointVector standing() {
  control::ModelJointVector q = robot().ready();
  const Pose2 soles[2] = {{0.0, 0.09, 0.0}, {0.0, -0.09, 0.0}};
  const double lift[2] = {0.0, 0.0};
  EXPECT_EQ(exec::test::setLegs(robot().legs, Pose2{}, soles, lift, q), Status::kOk);
  return q;
}

port::RobotCommand command(const control::ModelJointVector& q) {
  port::RobotCommand c;
  c.jointCount = robot().model.dof();
  for (std::size_t i = 0; i < c.jointCount; ++i) c.jointTarget_rad[i] = q(static_cast<int>(i));
  return c;
}

MujocoPlantSettings quiet() {
  MujocoPlantSettings s;
  s.noise = false;
  s.scene.robotDir = "data/robots/jvrc1_mj";  // tests run in the source tree
  return s;
}

void configure(MujocoPlant& plant, const control::ModelJointVector& q) {
  ASSERT_TRUE(robot().ok);
  std::string error;
  ASSERT_TRUE(plant.configure(g_scene, robot().model, q, quiet(), &error)) << error;
}

TEST(MujocoPlant, StandsInAHeldPostureWithItsWeightOnTheFootSensors) {
  emptyScene();
  MujocoPlant plant;
  const control::ModelJointVector q = standing();
  configure(plant, q);
  const double z0 = plant.pelvisHeight();
  const Eigen::Vector3d com0 = plant.trueCom();
  const double weight_N = plant.model()->body_subtreemass[mj_name2id(plant.model(), mjOBJ_BODY, "PELVIS_S")] * 9.81;
  port::RobotSensors s;
  for (int tick = 0; tick < 400; ++tick) {  // 2 s
    ASSERT_EQ(plant.write(command(q)), Status::kOk);
  }
  ASSERT_EQ(plant.read(&s), Status::kOk);
  EXPECT_FALSE(plant.fall().fell) << plant.fall().what;
  EXPECT_NEAR(plant.pelvisHeight(), z0, 0.01);
  EXPECT_LT(plant.pelvisTilt(), 0.03);
  // At rest the soles carry the robot (the wrists carry nothing).
  EXPECT_NEAR(s.foot[0].force_N[2] + s.foot[1].force_N[2], weight_N, 0.02 * weight_N);
  EXPECT_GT(s.foot[0].force_N[2], 0.3 * weight_N);
  EXPECT_GT(s.foot[1].force_N[2], 0.3 * weight_N);
  for (int h = 0; h < 2; ++h) {
    EXPECT_LT(std::fabs(s.wrist[h].force_N[2]), 2.0);
    EXPECT_EQ(s.gripForce_N[h], 0.0);
  }
  // The joints read back what was held (the servo's sag under load aside).
  for (std::size_t i = 0; i < s.jointCount; ++i) {
    EXPECT_NEAR(s.jointAngle_rad[i], q(static_cast<int>(i)), 0.03) << robot().model.jointName(i);
  }
  // The robot stays where it stood.
  EXPECT_LT((plant.trueCom() - com0).head<2>().norm(), 0.01);
}

TEST(MujocoPlant, AFallEndsWithItsTimeAndWhatTouched) {
  emptyScene();
  MujocoPlant plant;
  const control::ModelJointVector q = standing();
  configure(plant, q);
  // The knees fold: nothing holds the body up.
  control::ModelJointVector limp = q;
  for (common::Side side : {common::Side::kLeft, common::Side::kRight}) {
    limp(static_cast<int>(robot().legs.modelJoint(side, 3))) = 2.5;  // the knees folded
  }
  for (int tick = 0; tick < 600 && !plant.fall().fell; ++tick) ASSERT_EQ(plant.write(command(limp)), Status::kOk);
  ASSERT_TRUE(plant.fall().fell);
  EXPECT_GT(plant.fall().timeUs, 0);
  EXPECT_NE(std::string(plant.fall().what), "");
}

// A movable box (12 cm square, mass 5 kg) on the floor with its top 2 cm
// above the lowest point of the standing robot's right hand (wrist and
// fingers), under it: the fingers rest in its top from the first step.
// A second box far off. Object 0 is the one under the hand.
void boxUnderTheRightHand(const control::ModelJointVector& q) {
  emptyScene();
  MujocoPlant probe;
  configure(probe, q);
  const mjModel* m = probe.model();
  const mjData* d = probe.data();
  const int wrist = mj_name2id(m, mjOBJ_BODY, "R_WRIST_Y_S");
  double lowest = 1e9;
  double x = 0.0;
  double y = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    int b = m->geom_bodyid[g];
    while (b > 0 && b != wrist) b = m->body_parentid[b];
    if (b != wrist || m->geom_contype[g] == 0 || !(d->geom_xpos[3 * g + 2] < lowest)) continue;
    lowest = d->geom_xpos[3 * g + 2];
    x = d->geom_xpos[3 * g];
    y = d->geom_xpos[3 * g + 1];
  }
  ASSERT_LT(lowest, 1.5);
  const double half = 0.06;
  const geometry::Vec2 centres[2] = {{x, y}, {2.0, 1.0}};
  for (int i = 0; i < 2; ++i) {
    planner::SceneObject box;
    std::snprintf(box.id.text, sizeof box.id.text, "box%d", i);
    box.movable = true;
    box.mass = 5.0;
    box.zMin = 0.0;
    box.zMax = lowest + 0.02;
    const geometry::Vec2 c = centres[i];
    for (const geometry::Vec2 corner : {geometry::Vec2{-half, -half}, geometry::Vec2{half, -half},
                                        geometry::Vec2{half, half}, geometry::Vec2{-half, half}}) {
      ASSERT_EQ(box.footprint.pushBack(c + corner), Status::kOk);
    }
    ASSERT_EQ(g_scene.objects.pushBack(box), Status::kOk);
  }
}

// The hand resting on the box for 0.2 s, in a grasp of graspOf (-1 none);
// the robot's disc is bodyMargin_m narrower than the scene's 0.3 m.
struct HandOnBox {
  std::int64_t robotTicks = 0;
  std::int64_t freeHandTicks = 0;
};
HandOnBox restTheHandOnTheBox(const control::ModelJointVector& q, std::int32_t graspOf, double bodyMargin_m = 0.05) {
  MujocoPlant plant;
  MujocoPlantSettings settings = quiet();
  settings.bodyMargin_m = bodyMargin_m;
  std::string error;
  EXPECT_TRUE(plant.configure(g_scene, robot().model, q, settings, &error)) << error;
  plant.setHandGrasp(common::Side::kRight, graspOf);
  for (int tick = 0; tick < 40; ++tick) EXPECT_EQ(plant.write(command(q)), Status::kOk);
  EXPECT_FALSE(plant.fall().fell) << plant.fall().what;
  return {plant.collisions().robotTicks, plant.freeHandContacts().ticks};
}

// A hand on a movable object is a collision unless it is in a grasp of that
// object: a free hand shoving a chair was counted nowhere (Figure 1 physics
// seed 1: the chair moved 0.70 m after its release with 0 contact ticks).
TEST(MujocoPlant, AHandOnAMovableObjectCollidesUnlessInAGraspOfIt) {
  const control::ModelJointVector q = standing();
  boxUnderTheRightHand(q);
  const HandOnBox grasping = restTheHandOnTheBox(q, 0);
  const HandOnBox free = restTheHandOnTheBox(q, -1);
  const HandOnBox other = restTheHandOnTheBox(q, 1);
  // In the grasp of the box: the grasp's own contact, not counted (the
  // robot's disc may still count the box beside it: the same in every case).
  EXPECT_EQ(grasping.freeHandTicks, 0);
  // Free, or in a grasp of the other box: every tick counts, on top of the
  // disc's ticks (the physics is the same, only the count differs).
  EXPECT_GE(free.freeHandTicks, 35);
  EXPECT_EQ(free.robotTicks, grasping.robotTicks + free.freeHandTicks);
  EXPECT_EQ(other.freeHandTicks, free.freeHandTicks);
  EXPECT_EQ(other.robotTicks, free.robotTicks);
}

// A tick in which a free hand and the robot's disc both touch the box is one
// collision tick, not two: robotTicks counts ticks, as the kinematic plant's.
TEST(MujocoPlant, ATickWithAFreeHandAndTheDiscOnTheBoxCountsOnce) {
  const control::ModelJointVector q = standing();
  boxUnderTheRightHand(q);
  const double wideDisc_m = -0.3;  // a 0.6 m disc: the box is inside it
  const HandOnBox disc = restTheHandOnTheBox(q, 0, wideDisc_m);
  const HandOnBox both = restTheHandOnTheBox(q, -1, wideDisc_m);
  EXPECT_EQ(disc.robotTicks, 40);
  EXPECT_GE(both.freeHandTicks, 35);
  EXPECT_EQ(both.robotTicks, 40);
}

TEST(MujocoPlant, AFolderWithoutTheMjcfIsRefusedByName) {
  emptyScene();
  MujocoPlant plant;
  MujocoPlantSettings s = quiet();
  s.scene.robotDir = "data/robots/no_such_robot";
  std::string error;
  EXPECT_FALSE(plant.configure(g_scene, robot().model, standing(), s, &error));
  EXPECT_NE(error.find("data/robots/no_such_robot"), std::string::npos) << error;
  port::RobotSensors sensors;
  EXPECT_EQ(plant.read(&sensors), Status::kInvalidArgument);
}


// Calls f(x, y, z) for every vertex [m, world] of the collision meshes of a
// hand (the wrist link and its fingers).
template <class F>
void forEachHandVertex(const MujocoPlant& plant, const char* wristBody, F&& f) {
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  const int wrist = mj_name2id(m, mjOBJ_BODY, wristBody);
  for (int g = 0; g < m->ngeom; ++g) {
    int b = m->geom_bodyid[g];
    while (b > 0 && b != wrist) b = m->body_parentid[b];
    if (b != wrist || m->geom_type[g] != mjGEOM_MESH || m->geom_contype[g] == 0) continue;
    const float* v = m->mesh_vert + 3 * m->mesh_vertadr[m->geom_dataid[g]];
    const mjtNum* R = d->geom_xmat + 9 * g;
    const mjtNum* p = d->geom_xpos + 3 * g;
    for (int k = 0; k < m->mesh_vertnum[m->geom_dataid[g]]; ++k) {
      double w[3];
      for (int a = 0; a < 3; ++a) w[a] = p[a] + R[3 * a] * v[3 * k] + R[3 * a + 1] * v[3 * k + 1] + R[3 * a + 2] * v[3 * k + 2];
      f(w[0], w[1], w[2]);
    }
  }
}

// How far beside the COM (pelvis heading) the collision meshes of a hand
// reach [m], the largest |lateral| offset.
double handReach(const MujocoPlant& plant, const char* wristBody) {
  const Eigen::Vector3d com = plant.trueCom();
  const double yaw = plant.trueTorso().yaw;
  double reach = 0.0;
  forEachHandVertex(plant, wristBody, [&](double x, double y, double) {
    reach = std::fmax(reach, std::fabs(-std::sin(yaw) * (x - com.x()) + std::cos(yaw) * (y - com.y())));
  });
  return reach;
}

// The executive's settings for physics (sim_host/sim/run.hpp).
exec::ExecSettings physicsSettings() {
  exec::ExecSettings es;
  forPhysics(&es);
  return es;
}

// The plant in the empty room with the robot standing with these 6 arm
// joints (physics settings); q: the posture.
void standWithArms(const exec::JointValue* arms, MujocoPlant& plant, control::ModelJointVector* q) {
  emptyScene();
  ASSERT_NE(arms, nullptr);
  *q = standing();
  for (int k = 0; k < 6; ++k) robot().set(*q, arms[k].joint, arms[k].value_rad);
  configure(plant, *q);
}

// The walks are planned for the robot's 0.3 m disc about the COM; a free
// hand hanging outside it brushes what the walk passes. With the right
// shoulder rolled out 0.15 rad its meshes reached 0.36 m and pushed the
// chair after the release on Figure 1 (11 of 11 runs that got that far).
TEST(MujocoPlant, PhysicsReadyHandsHangInsideTheRobotsDisc) {
  MujocoPlant plant;
  control::ModelJointVector q;
  standWithArms(physicsSettings().armsReady, plant, &q);
  const double radius_m = 0.3;
  const double slack_m = 0.01;  // the lattice clears radius - 1 cm + its margin
  EXPECT_LT(handReach(plant, "L_WRIST_Y_S"), radius_m - slack_m);
  EXPECT_LT(handReach(plant, "R_WRIST_Y_S"), radius_m - slack_m);
}

// How low the collision meshes of a hand hang [m above the floor].
double handLowest(const MujocoPlant& plant, const char* wristBody) {
  double lowest = 1e9;
  forEachHandVertex(plant, wristBody, [&](double, double, double z) { lowest = std::fmin(lowest, z); });
  return lowest;
}

// Whether the body is in the arm below the shoulder body (or is it).
bool inArm(const mjModel* m, int body, int shoulder) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == shoulder) return true;
  }
  return false;
}

// How deep [m] an arm presses into the rest of the robot (0: clear).
double armBodyDepth(const MujocoPlant& plant) {
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  const int shoulders[2] = {mj_name2id(m, mjOBJ_BODY, "L_SHOULDER_P_S"), mj_name2id(m, mjOBJ_BODY, "R_SHOULDER_P_S")};
  const int root = m->body_rootid[mj_name2id(m, mjOBJ_BODY, "PELVIS_S")];
  double depth = 0.0;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const int b1 = m->geom_bodyid[con.geom1];
    const int b2 = m->geom_bodyid[con.geom2];
    if (b1 == 0 || b2 == 0 || m->body_rootid[b1] != root || m->body_rootid[b2] != root) continue;
    for (int s : shoulders) {
      if (inArm(m, b1, s) != inArm(m, b2, s)) depth = std::fmax(depth, -con.dist);
    }
  }
  return depth;
}

// Before one-hand grasps and after one-hand releases the physics arms hang
// tucked (shoulders rolled in 0.10 rad, elbows at 0.8): on Figure 1's walk
// out past the placed chair the free left hand at ready (its meshes 0.265 m
// beside the COM, down to 0.540 m) touched the chair's grasp rail (0.53-0.55
// m high, 6 cm out from its outline) in 10 of 12 physics runs, and with the
// elbows at 0.5 (down to 0.566 m) the right hand still passed 1.3 cm over the
// rail after Figure 4's chair release. Tucked, they reach 0.215 m and hang
// down to 0.630 m, and the arms clear the body; with the elbows at 0.3 and
// the shoulders rolled in further the thighs push them back out and the
// thumbs press into them (0.10 rad: 18 mm, reach 0.228 m; 0.12: 5 mm, 0.236 m).
TEST(MujocoPlant, PhysicsHandsAfterAOneHandReleaseHangTuckedAboveTheRail) {
  MujocoPlant plant;
  control::ModelJointVector q;
  standWithArms(physicsSettings().armsReadyAfterOneHand, plant, &q);
  for (int tick = 0; tick < 200; ++tick) ASSERT_EQ(plant.write(command(q)), Status::kOk);  // 1 s
  EXPECT_FALSE(plant.fall().fell) << plant.fall().what;
  EXPECT_LT(armBodyDepth(plant), 0.001);
  const double railTop_m = SceneModelSettings{}.railContactHeight_m - SceneModelSettings{}.railHandDepth_m;
  for (const char* wrist : {"L_WRIST_Y_S", "R_WRIST_Y_S"}) {
    EXPECT_LT(handReach(plant, wrist), 0.22) << wrist;
    EXPECT_GT(handLowest(plant, wrist), railTop_m + 0.06) << wrist;
  }
}

}  // namespace
}  // namespace namo::sim_host::mujoco
