// The MuJoCo plant: JVRC-1 in a physics simulation of the scene
// (mujoco_scene.hpp), driven through the robot port like the real robot.
//
// Actuation. The MJCF's motors apply torque; the plant closes a PD servo per
// joint at every physics step (the model's 1 ms), as the position-controlled
// robot's servo amplifiers do: tau = kp (q_ref - q) + kd (qd_ref - qd). The
// port's 200 Hz targets are interpolated linearly over the control period
// (q_ref), their difference is the velocity reference (qd_ref, off by
// default: velocityFeedForward). The -kd qd
// part is MuJoCo joint damping (integrated implicitly), the rest motor torque. The gains
// are the published ones for JVRC-1 (PdGains). Model joints map to MJCF
// joints by name. The fingers other than the thumbs follow the thumbs
// through the MJCF's mimic equalities.
//
// Sensors (port/robot_io.hpp frames), all from the simulation's state:
//   joints:  MuJoCo's joint positions and velocities;
//   feet:    the MJCF's ankle force/torque sensors (lf_force, rf_force, on the
//            ankle link at the ankle origin) give the wrench the ankle link
//            takes from the shank; the plant tares it like the robot's driver
//            tares its sensors, removing the weight of the foot below the
//            sensor, so it reads the wrench the floor exerts on the foot;
//   wrists:  the same for lh_force / rh_force and the hand below them: the
//            wrench of the environment on the hand (contacts and the grasp
//            weld);
//   IMU:     the MJCF's gyro and accelerometer on the pelvis;
//   grip:    the normal force of the fingers' contacts on the objects (a
//            closing hand pressing on what it holds).
// Optional noise (seeded) on the force/torque sensors.
//
// Grasp model: when a closing hand (closure above gripClosure) presses an
// object with its palm or fingers, or has one within graspReach_m, it holds
// the object in the pose it has then relative to the wrist link: by a
// spring-damper in x, y and yaw (planarGrip; the casters keep height, roll
// and pitch) or a weld equality constraint; it lets go as soon as the hand
// opens below releaseClosure. The object
// otherwise only feels contacts: a hand pushing it, a carried one pressing
// the others.
//
// Truth: the pelvis, the whole-body COM of the robot, the objects' free
// bodies; collisions as the kinematic plant counts them (the disc around the
// COM against the true footprints) plus real contacts: a foot on an object,
// a hand on a static object or on a movable one it is not in a grasp of
// (setHandGrasp), two objects pressed together; a
// fall (pelvis below fallPelvisHeight_m, or a link other than the feet and
// hands touching the floor or an object) is reported (SimPlant::fall).
// Host only (MuJoCo). Deterministic for a seed on one machine.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/common/side.hpp"
#include "core/common/status.hpp"
#include "core/control/robot_model.hpp"
#include "core/geometry/polygon.hpp"
#include "core/planner/scene.hpp"
#include "sim_host/mujoco/mujoco_scene.hpp"
#include "sim_host/plant/sim_plant.hpp"
#include "sim_host/plant/sim_random.hpp"

namespace namo::sim_host::mujoco {

// PD gains of one group of joints, by name prefix.
struct PdGain {
  const char* prefix = "";
  double kp = 0.0;  // [N m / rad]
  double kd = 0.0;  // [N m s / rad]
};

struct MujocoPlantSettings {
  std::uint64_t seed = 1;
  bool noise = true;                 // false: exact force/torque sensors
  std::int64_t dtUs = 5000;          // one write() per control tick (an integer number of physics steps)
  SceneModelSettings scene;
  // JVRC-1's PD gains for simulation, as jvrc_mj_description's
  // pdgains/PDgains_sim.dat gives them per joint in URDF order (the file
  // mc_mujoco loads for this MJCF; checked value by value): legs stiff
  // enough to stand at 1 ms with the MJCF's armature (rotor inertia), which
  // is what keeps these gains stable at that step;
  // knees the stiffest (they carry the body bent); the waist as stiff as
  // the hips (it carries the torso, arms and what they hold); neck, arms
  // and hands soft (light links; compliance comes from the wrist sensors).
  // The first prefix that matches a joint name applies.
  PdGain gains[9] = {{"R_KNEE", 6000.0, 50.0},   {"L_KNEE", 6000.0, 50.0},    {"_ANKLE", 3000.0, 20.0},
                     {"_HIP", 5000.0, 30.0},     {"WAIST", 5000.0, 32.0},     {"NECK", 1000.0, 21.0},
                     {"_SHOULDER", 1100.0, 70.0}, {"_ELBOW", 1200.0, 80.0},   {"_WRIST", 500.0, 24.0}};
  PdGain fingerGain = {"", 501.0, 25.0};  // thumbs (the other fingers mimic them)
  // The servo's velocity reference (qd_ref, the 200 Hz target's step / dt):
  // off, tau = kp (q_ref - q) - kd qd. With it, a target step of 0.01 rad in
  // one tick is 2 rad/s x kd (140 N m at a shoulder, 11 N m from kp): any
  // IK jitter becomes force (Figure 1 seed 1's carry: 0.16 rad arm steps,
  // 200 -> 14,000 N at the wrist in 60 ms). Walking needs none of it (Figure
  // 1's 13- and 4-footstep approaches stand without it).
  bool velocityFeedForward = false;
  // Grasp model. JVRC-1's fingertips reach 13 to 16 cm ahead of the wrist
  // link the grasp places, so at the contact the fingers meet the object's
  // face rather than close around it (the scene's objects are solid
  // extrusions, with no rail or handle to curl around): the hand, palm or
  // fingers, pressing the object is what counts.
  // A light touch slides an object on casters away (Figure 1: the approach
  // met the chair's face and pushed it off before the hand closed), so the
  // hand takes what is within graspReach_m of its palm or fingers.
  double gripClosure = 0.3;          // a hand closed this far holds the object it presses hardest ...
  // ... or, touching none, the first within this distance (6 cm, not 3: on the
  // grasp rail the closing fingers curl up off it, and at 3 cm 5 of 12 Figure 1
  // grasps timed out touching nothing)
  double graspReach_m = 0.06;
  double releaseClosure = 0.35;      // a holding hand opened below this lets go
  // Grip force read while the weld holds: the fingers' contact force, or the
  // closing hand's grip, this force at full closure from 0 at gripClosure
  // (as the kinematic plant's grip grows with closure), whichever is larger.
  double heldGripForce_N = 40.0;
  // How the grasp holds: planarGrip, a spring-damper in x, y and yaw between
  // the wrist and the object (a rigid weld also fixes height, roll and pitch
  // to the wrist, which fights the casters: Figure 1 seed 1's carry read
  // 200 to 580 N at the wrist from its first 0.1 s and the robot was shoved
  // back 0.35 m and fell); false, the weld.
  bool planarGrip = true;
  double gripStiffness_N_m = 3000.0;    // the 25 kg table: 11 rad/s
  double gripDamping_Ns_m = 300.0;
  double gripMaxForce_N = 300.0;        // beyond it the grip slides
  double gripStiffness_Nm_rad = 300.0;
  double gripDamping_Nms_rad = 30.0;
  // Force/torque sensor noise (per axis, when noise is on).
  double forceNoise_N = 0.5;
  double torqueNoise_Nm = 0.05;
  // Falls.
  double fallPelvisHeight_m = 0.55;
  // Collisions as the kinematic plant counts them: the scene's safety
  // cylinder is this much wider than the body.
  double bodyMargin_m = 0.05;
  double objectContactDepth_m = 0.001;  // two objects in contact this deep collide
  // Slip fault: the held object slips this far along the carry, once, late
  // in the first manipulation (its weld is moved on the hand).
  bool slipFault = false;
  double slipDistance_m = 0.10;
  double slipAfterTravel_m = 0.15;
};

class MujocoPlant final : public SimPlant {
 public:
  MujocoPlant() = default;
  ~MujocoPlant();
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  // Builds the scene's model and stands the robot in initialJoints with the
  // pelvis over the scene's start pose and the lower sole on the floor.
  // The scene and model must outlive the plant. false with *error.
  [[nodiscard]] bool configure(const planner::Scene& scene, const control::RobotModel& model,
                               const control::ModelJointVector& initialJoints, const MujocoPlantSettings& settings,
                               std::string* error);

  // port::RobotIo
  [[nodiscard]] common::Status read(port::RobotSensors* sensors) override;
  [[nodiscard]] common::Status write(const port::RobotCommand& command) override;

  // SimTruth
  [[nodiscard]] geometry::Pose2 trueTorso() const override;
  [[nodiscard]] geometry::Pose2 objectMotion(std::size_t i) const override;
  [[nodiscard]] geometry::Vec2 objectCentroid(std::size_t i) const override;

  // SimPlant
  [[nodiscard]] geometry::Pose2 trueRobot() const override;
  [[nodiscard]] Eigen::Vector3d trueCom() const override;
  [[nodiscard]] Eigen::Vector3d hand(common::Side side) const override;
  [[nodiscard]] std::int32_t heldObject() const override;
  [[nodiscard]] const SimCollisions& collisions() const override { return m_collisions; }
  [[nodiscard]] std::int64_t faultUs() const override { return m_faultUs; }

  // Which movable object each hand is in a grasp of (-1: none), for the
  // commands written from now on: touching that object is the grasp's
  // business; touching any other, or any while free, is a collision. The
  // port does not carry it (a robot's driver needs no such thing): the
  // simulation asks the executive (Executive::handGraspObject) before each write.
  void setHandGrasp(common::Side side, std::int32_t object) { m_graspOf[common::index(side)] = object; }
  // Ticks a hand touched a movable object outside a grasp of it (counted in
  // collisions().robotTicks too), the first time and what it touched.
  struct FreeHandContacts {
    std::int64_t ticks = 0;
    std::int64_t firstUs = -1;
    std::int32_t firstObject = -1;
    std::int32_t firstHand = -1;  // common::Side index
    std::int64_t lastUs = -1;     // the latest such tick
  };
  [[nodiscard]] const FreeHandContacts& freeHandContacts() const { return m_freeHand; }
  [[nodiscard]] const SimFall& fall() const override { return m_fall; }

  // The simulation (the filmstrip renders it).
  [[nodiscard]] const mjModel* model() const { return m_m; }
  [[nodiscard]] const mjData* data() const { return m_d; }
  [[nodiscard]] double pelvisHeight() const override;
  [[nodiscard]] double pelvisTilt() const override;

 private:
  struct Joint {
    int qpos = -1;
    int dof = -1;
    int actuator = -1;   // -1: driven by an equality (mimic finger)
    double kp = 0.0;
    double kd = 0.0;
  };
  // A force/torque sensor and the rigid load below it that it tares.
  struct FtSensor {
    int forceAdr = -1;
    int torqueAdr = -1;
    int site = -1;
    int body = -1;        // the sensor's body; its subtree is the tared load
  };

  [[nodiscard]] bool mapJoints(std::string* error);
  [[nodiscard]] bool mapBodies(std::string* error);
  [[nodiscard]] bool startIsFree(std::string* error);
  void standAtStart(const control::ModelJointVector& q);
  void servo(double alpha);
  void readFt(const FtSensor& sensor, port::Wrench* out);
  [[nodiscard]] int bodySide(int body, bool hands) const;  // 0 left, 1 right, -1 neither
  [[nodiscard]] std::int32_t objectOfGeom(int geom) const;
  void updateGrasp();
  void attach(int side, std::int32_t object);
  void slip();
  void holdPlanar();
  [[nodiscard]] bool checkContacts();
  void checkDisc(bool counted);
  void setFall(const char* what);

  const planner::Scene* m_scene = nullptr;
  const control::RobotModel* m_model = nullptr;
  MujocoPlantSettings m_settings;
  SimRandom m_rng;
  mjModel* m_m = nullptr;
  mjData* m_d = nullptr;
  SceneIds m_ids;
  int m_substeps = 1;
  std::vector<Joint> m_joints;                 // model joint order
  std::vector<double> m_target;                // this period's targets [rad]
  std::vector<double> m_prevTarget;
  double m_closure[2] = {};
  FtSensor m_foot[2];
  FtSensor m_wrist[2];
  int m_gyroAdr = -1;
  int m_accelAdr = -1;
  int m_pelvisBody = -1;
  int m_wristBody[2] = {-1, -1};
  std::vector<std::int8_t> m_footBody;         // per body: 0/1 a foot's, -1 not
  std::vector<std::int8_t> m_handBody;         // per body: 0/1 a hand's (wrist and fingers), -1 not
  std::vector<std::int8_t> m_fingerBody;       // per body: 0/1 a finger's, -1 not
  std::vector<std::int32_t> m_geomObject;      // per geom: scene object, -1 none
  std::vector<geometry::Polygon> m_hull;       // CCW hulls at the start
  std::vector<geometry::Vec2> m_start;         // each movable body's start position
  double m_gripForce[2] = {};
  std::int32_t m_held[2] = {-1, -1};           // per hand: the welded object
  std::int64_t m_nowUs = 0;
  // Slip fault.
  std::int32_t m_manipCount = 0;
  double m_carryTravel = 0.0;
  geometry::Vec2 m_lastHeldPos;
  bool m_slipped = false;
  std::int64_t m_faultUs = -1;
  std::int32_t m_graspOf[2] = {-1, -1};       // per hand: the object it is in a grasp of (setHandGrasp)
  FreeHandContacts m_freeHand;
  SimCollisions m_collisions;
  SimFall m_fall;
};

}  // namespace namo::sim_host::mujoco
