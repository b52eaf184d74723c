// The kinematic plant: JVRC-1 as a position-controlled robot that follows
// its joint targets exactly, in a world of objects on casters. It is what
// the firmware's robot port (port::RobotIo) drives in `namo sim --plant
// kinematic`, in the tests and in the firmware images' built-in run; written
// to core/'s rules (portable, no heap, deterministic for a seed).
//
// Robot. Every write() sets the joints to their targets (clamped to their
// limits); forward kinematics of the whole model (core/control/
// robot_model.hpp) then places the robot as a floating base on its lower
// sole (the anchor): it stays where it is on the floor, and
// T_world_pelvis = T_world_anchor * T_pelvis_anchor(q)^-1; a sole that
// becomes the lower one is where the joints put it a tick before. The
// stance passes to the other sole when the old one is higher by more than
// contactHeight_m (it lifts); the new stance slips: its step is scaled by (1 + e) and
// turned by yawPerMetre times its length, plus noise. The robot's own
// odometry (leg odometry from the joints, in core/exec) knows no slip, so
// odometry and truth part slowly, as on a real robot.
// Objects. A grasped object moves with the hand(s) as a planar rigid body on
// casters (one hand: translation; two hands: the pose of the hand pair).
// Grasping: each movable object has a rail at railHeight_m around its
// outline (an object with a mesh, Scene::meshes: at the highest mesh vertex
// 0.5 to 1.0 m high within railReach_m of the hand, the paper's contact
// band, and none where there is no such vertex; the top of the chair's back
// a plan grasps); a hand pressing down on it or into the outline feels
// railStiffness_N_m; a closing hand on the rail grips (grip force grows with
// closure) and holds the object while the grip lasts.
// Sensors. Joint angles and velocities as commanded; the ZMP is the
// cart-table ZMP of the whole-body COM (second difference) shifted by the
// moments of the hand forces, plus a bias and noise, shared by the soles on
// the floor (nearer sole more) and reported as each foot's ankle wrench;
// wrist wrenches in the wrist frames; an IMU; grip forces.
// Faults (PlantFault): the held object slips, objects heavier than the
// scene says, a grip that gives way, an object bumped while the robot is
// elsewhere.
// Collisions of the true robot disc (around the whole-body COM, the point
// plans are about) and of objects are counted.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/side.hpp"
#include "core/common/status.hpp"
#include "core/control/robot_model.hpp"
#include "core/geometry/polygon.hpp"
#include "core/planner/scene.hpp"
#include "port/robot_io.hpp"
#include "sim_host/plant/sim_plant.hpp"
#include "sim_host/plant/sim_random.hpp"
#include "sim_host/plant/sim_tracker.hpp"

namespace namo::sim_host {

// Faults the plant injects (the tracker injects its own, sim_tracker.hpp).
enum class PlantFault : std::uint8_t {
  kNone = 0,
  kSlip = 1,      // the held object slips slipDistance_m along the carry, once, late in the first one
  kHeavy = 2,     // every object is heavyFactor times as heavy as the scene says
  kGripSlip = 3,  // the grip gives way late in the first carry: the hands lose the object
  kBump = 4,      // at bumpAt_s a movable object not held is pushed up to bumpDistance_m away from the robot
};

struct PlantSettings {
  std::uint64_t seed = 1;
  bool noise = true;                  // false: no slip, no sensor noise
  std::int64_t dtUs = 5000;           // one write() per control tick
  double gravity = 9.81;              // [m/s^2]
  // Foot slip at each change of stance (the odometry drift).
  double stepScaleError = 0.02;       // |scale error| bound of a step [-]
  double yawPerMetre = 0.01;          // |yaw drift| bound [rad/m]
  double stepSlipNoise_m = 0.0005;    // random slip per step and axis
  double contactHeight_m = 1e-4;      // a sole this close to the lower one is on the floor
  double zmpBias_m = 0.004;           // measured ZMP bias (x; -half of it in y)
  double zmpNoise_m = 0.002;
  // The grasp rail around each movable object.
  double railHeight_m = 0.7;          // (the planner's contact height)
  double railReach_m = 0.08;          // a hand farther from the outline feels nothing
  double railPressReach_m = 0.07;     // pressing down counts this close
  double railStiffness_N_m = 500.0;
  double gripReach_m = 0.04;          // a closing hand this close to the outline ...
  double gripHeightRange_m = 0.06;    // ... and to the rail height grips
  double gripStartClosure = 0.3;      // closure at which the fingers touch
  double maxGripForce_N = 20.0;       // at full closure
  double attachGripForce_N = 3.0;     // an object is held once the grip exceeds this
  double holdClosure = 0.35;          // and kept while every holding hand stays this closed
  double heldGripForce_N = 10.0;      // grip force reported while holding
  // Objects on casters.
  double casterFriction = 0.1;        // rolling friction coefficient
  double defaultObjectMass_kg = 5.0;  // for objects whose scene mass is 0
  // The robot's body for collisions: the scene's safety cylinder covers the
  // torso plus its walking sway and tracking error; the body is this much narrower.
  double bodyMargin_m = 0.05;
  PlantFault fault = PlantFault::kNone;
  double slipDistance_m = 0.10;       // slip fault: how far the held object slips ...
  double slipAfterTravel_m = 0.15;    // ... once it has travelled this far (also when a slipping grip gives way)
  // grip-slip fault: false (namo sim's): the fingers slide off that object
  // for the rest of the run; true: only until both hands have opened (a
  // slip that a fresh grasp recovers).
  bool gripSlipOnce = false;
  double heavyFactor = 1.5;           // heavy fault: true mass / the scene's
  double bumpAt_s = 10.0;             // bump fault: when ...
  double bumpDistance_m = 0.20;       // ... and how far, at most: a bump (a person walking by)
  // stops this short of what is in its way (another object, the bounds) and
  // never enters the robot's cylinder (scene radius); it is not aimed at the robot.
  double bumpStandoff_m = 0.05;
};

class KinematicPlant final : public SimPlant {
 public:
  // The scene and model must outlive the plant. initialJoints: the posture
  // the robot stands in before the first command (the executive's first
  // command, so the first tick does not jump); the pelvis stands over the
  // scene's start pose with the lower sole on the floor.
  [[nodiscard]] common::Status configure(const planner::Scene& scene, const control::RobotModel& model,
                                         const control::ModelJointVector& initialJoints,
                                         const PlantSettings& settings);

  // port::RobotIo
  [[nodiscard]] common::Status read(port::RobotSensors* sensors) override;
  // The world moves by one tick.
  [[nodiscard]] common::Status write(const port::RobotCommand& command) override;

  // SimTruth
  [[nodiscard]] geometry::Pose2 trueTorso() const override { return m_torso; }
  [[nodiscard]] geometry::Pose2 objectMotion(std::size_t i) const override { return m_motion[i]; }
  [[nodiscard]] geometry::Vec2 objectCentroid(std::size_t i) const override;

  // SimPlant
  [[nodiscard]] geometry::Pose2 trueRobot() const override { return {m_com_world.x(), m_com_world.y(), m_torso.yaw}; }
  [[nodiscard]] Eigen::Vector3d trueCom() const override { return m_com_world; }
  [[nodiscard]] Eigen::Vector3d hand(common::Side side) const override { return m_hand[common::index(side)].p_world; }
  [[nodiscard]] std::int32_t heldObject() const override { return m_held; }
  [[nodiscard]] const SimCollisions& collisions() const override { return m_collisions; }
  [[nodiscard]] std::int64_t faultUs() const override { return m_faultUs; }
  [[nodiscard]] const SimFall& fall() const override { return m_fall; }  // a kinematic robot never falls
  [[nodiscard]] double pelvisHeight() const override { return m_T_world_pelvis.p.z(); }
  [[nodiscard]] double pelvisTilt() const override;

  [[nodiscard]] const control::Pose3& truePelvis() const { return m_T_world_pelvis; }
  [[nodiscard]] common::Side stance() const { return m_stance; }
  [[nodiscard]] std::int64_t jointLimitTicks() const { return m_jointLimitTicks; }
  [[nodiscard]] std::uint64_t stateHash() const;
  // Moves an object in the true world (tests: the world drifts from the plan).
  void displaceObject(std::size_t i, const geometry::Vec2& delta_world);

 private:
  struct HandState {
    Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_prev = Eigen::Vector3d::Zero();
    Eigen::Matrix3d R_world = Eigen::Matrix3d::Identity();
    Eigen::Vector3d force_world = Eigen::Vector3d::Zero();  // what the environment exerts
    double grip_N = 0.0;
    double closure = 0.0;
  };

  void setJoints(const port::RobotCommand& command);
  void placeRobot();
  [[nodiscard]] double soleHeight(common::Side side) const;
  void reanchor(common::Side next);
  void carryComHistory(const control::Pose3& T_after_before);
  void slipStance();
  void updateHands();
  [[nodiscard]] double railForce(int hand, double* grip) const;
  [[nodiscard]] double railHeight(std::size_t object, const geometry::Vec2& p_world) const;
  [[nodiscard]] geometry::Pose2 handsFrame(int mask) const;
  void attach();
  void updateHeld();
  void bump();
  [[nodiscard]] bool bumpLeavesRoom(std::size_t object, const geometry::Vec2& displacement_world) const;
  void updateZmp();
  void checkCollisions();
  void fillFoot(common::Side side, double share, port::Wrench* wrench) const;

  const planner::Scene* m_scene = nullptr;
  const control::RobotModel* m_model = nullptr;
  PlantSettings m_settings;
  SimRandom m_rng;
  std::size_t m_wristLink[2] = {};
  geometry::Polygon m_hull[limits::kMaxObjects];  // CCW hulls at the start
  geometry::Pose2 m_motion[limits::kMaxObjects];  // since the start

  // Robot.
  double m_scaleError = 0.0;
  double m_yawPerMetre = 0.0;
  control::ModelJointVector m_q = control::ModelJointVector::Zero();
  control::ModelJointVector m_qPrev = control::ModelJointVector::Zero();
  control::Pose3 m_T_pelvis_sole[2];         // by the joints
  control::Pose3 m_T_pelvis_wrist[2];
  common::Side m_stance = common::Side::kLeft;
  common::Side m_anchor = common::Side::kLeft;  // the sole the body rests on: the lower one
  control::Pose3 m_T_world_anchor;            // the anchor sole, flat on the floor
  control::Pose3 m_T_world_otherSole;         // the other sole at the last tick, where a new anchor lands
  geometry::Pose2 m_stanceLanded;             // where the stance sole landed (its step's slip drawn)
  bool m_otherOnFloor = false;                // the other sole was within contactHeight_m of the anchor's
  control::Pose3 m_T_world_pelvis;
  geometry::Pose2 m_torso;                    // planar pelvis
  geometry::Pose2 m_torsoPrev;
  Eigen::Vector3d m_com_world = Eigen::Vector3d::Zero();
  geometry::Vec2 m_comHistory[3];
  int m_comCount = 0;
  geometry::Vec2 m_zmp_world;
  std::int64_t m_nowUs = 0;
  std::int64_t m_jointLimitTicks = 0;
  HandState m_hand[2];                        // common::Side order

  // Held object.
  std::int32_t m_held = -1;
  int m_heldHands = 0;                        // bit index(Side) set: that hand holds
  geometry::Pose2 m_T_hands_object;           // object motion relative to the hand frame at attach
  std::int32_t m_manipCount = 0;
  double m_carryTravel = 0.0;
  bool m_slipped = false;
  std::int32_t m_gripGoneObject = -1;  // grip slip fault: the grip has given way on this object (-1 not yet)
  std::int64_t m_faultUs = -1;

  SimCollisions m_collisions;
  SimFall m_fall;
};

}  // namespace namo::sim_host
