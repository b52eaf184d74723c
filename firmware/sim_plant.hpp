// A simulated plant and tracker for the firmware loop (portable, no heap):
// used by the host simulator (`namo sim`) and by the firmware images that
// execute a built-in scene. Deterministic for a seed.
//
// Robot: follows the commanded torso and feet kinematically. The command is
// in the odometry frame; the true torso integrates each tick's commanded
// motion with a seeded scale error and yaw drift per metre plus a small
// random walk, so odometry and truth part slowly (the executive corrects
// from the tracker). The hands are where forward kinematics of the commanded
// joints puts them on the true pelvis.
// Objects: a grasped object moves with the hand(s) as a planar rigid body
// on casters (one hand: translation; two hands: the pose of the hand pair).
// Grasping: each movable object has a rail at hand height around its
// outline; a hand pressing down on it or into the outline (forward) feels
// 500 N/m; a closing hand on the rail grips (grip force grows with closure)
// and the object is held while the grip lasts.
// Sensors: the foot ZMP is the cart-table ZMP of the commanded torso
// (second difference) plus a bias and noise, shared between the feet in
// contact; hand forces are caster friction while carrying, rail contact
// otherwise.
// Tracker: 30 Hz frames of every template's markers (robot on the true
// torso, objects on their true poses) with noise, dropouts, occlusion near
// the robot and spurious markers, in a fixed shuffled column order.
// Faults: slip (the held object slips 10 cm along the carry late in the
// first manipulation), occlude (the first object the robot comes near is
// lost for 2 s), swap (a marker of two bodies trade places from 5 s on).
// Collisions of the true robot disc and of objects are counted.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/status.hpp"
#include "core/control/kinematics.hpp"
#include "core/exec/executive.hpp"
#include "core/exec/world_estimate.hpp"
#include "core/geometry/polygon.hpp"
#include "core/perception/marker_frame.hpp"
#include "core/planner/scene.hpp"
#include "firmware/main_loop.hpp"
#include "port/robot_io.hpp"
#include "port/tracker_source.hpp"

namespace namo::firmware {

// xorshift64* with uniform and approximately normal draws (Irwin-Hall of 4:
// no libm, the same bits on every target).
class SimRandom {
 public:
  explicit SimRandom(std::uint64_t seed = 1) : m_state(seed == 0 ? 0x9E3779B97F4A7C15ull : seed) {}
  std::uint64_t next();
  double uniform();  // [0, 1)
  double normal();   // mean 0, sd 1 (approximately)

 private:
  std::uint64_t m_state;
};

enum class SimFault : std::uint8_t { kNone = 0, kSlip = 1, kOcclude = 2, kSwap = 3 };
[[nodiscard]] const char* toString(SimFault fault);

struct SimSettings {
  std::uint64_t seed = 1;
  bool noise = true;                 // false: perfect odometry and tracker
  double odomScaleError = 0.02;      // |scale error| bound of the drift [-]
  double odomYawPerMetre = 0.01;     // |yaw drift| bound [rad/m]
  double odomWalk = 0.0002;          // random walk per tick while moving [m]
  double markerNoise = 0.001;        // [m] per axis
  double markerDropout = 0.03;       // per marker and frame
  double occlusionNearRobot = 0.3;   // dropout of object markers within 0.5 m of the torso
  double frameDropout = 0.01;        // a whole frame without markers
  std::size_t spuriousSlots = 2;     // columns of spurious reflections
  double zmpBias = 0.004;            // [m]
  double zmpNoise = 0.002;           // [m]
  double weight = 600.0;             // [N]
  double handHeight = 0.7;           // [m] rail height (the planner's contact height)
  double pelvisHeight = 0.8;         // [m]
  double casterFriction = 0.1;       // rolling friction coefficient
  double comHeight = 0.814;          // [m]
  SimFault fault = SimFault::kNone;
  std::int64_t dtUs = 5000;
};

// Collision accounting of the true world.
struct SimCollisions {
  std::int64_t robotTicks = 0;      // ticks with the robot body (radius - 5 cm: the cylinder covers walking sway) in an object or out of bounds
  std::int64_t objectTicks = 0;     // ticks with two footprints overlapping
  double minRobotClearance = 1e9;   // [m] torso centre to the nearest footprint minus radius
  std::int64_t firstUs = -1;        // first tick with a collision [us], -1 none
  std::int32_t firstObject = -1;    // what the robot hit first: object index, -1 bounds, -2 an object-object overlap
  double firstRobotX = 0.0;         // [m] true torso at the first collision (world)
  double firstRobotY = 0.0;
};

// Receives every rendered frame before it is delivered (the host quantizes
// it to the TRC text and records it).
class FrameHook {
 public:
  // The frame time [s] as the recording will hold it.
  [[nodiscard]] virtual double quantizeTime(double timeS) = 0;
  // Positions rounded as recorded, then recorded.
  virtual void onFrame(perception::MarkerFrame* frame) = 0;

 protected:
  ~FrameHook() = default;
};

// Generates a marker template per movable object (5 markers in its model
// frame, the world at the scene start, on top of the object) and for the
// robot (5 markers on the upper torso), each unlike the others (no two
// triangles congruent within 1.5 cm). Deterministic for the seed.
[[nodiscard]] common::Status generateTemplates(const planner::Scene& scene, std::uint64_t seed,
                                               exec::TrackingTemplates* templates);

class SimPlant final : public port::RobotIo, public port::TrackerSource, public SetpointSink {
 public:
  [[nodiscard]] common::Status configure(const planner::Scene& scene, const exec::TrackingTemplates& templates,
                                         const SimSettings& settings);
  void setFrameHook(FrameHook* hook) { m_hook = hook; }
  // Replay: the robot's sensors come from a log, frames from a file.
  void setTrackerEnabled(bool enabled) { m_trackerEnabled = enabled; }

  // port::RobotIo
  [[nodiscard]] common::Status read(port::RobotSensors* sensors) override;
  [[nodiscard]] common::Status write(const port::RobotCommand& command) override;
  // port::TrackerSource: frame k is due at round(t_k 1e6) us, t_k = k / 30 s.
  [[nodiscard]] common::Status poll(std::int64_t nowUs, perception::MarkerFrame* frame) override;
  [[nodiscard]] bool finished() const override { return false; }
  // SetpointSink: the whole command; moves the world by one tick.
  void onCommand(const exec::ExecCommand& command) override;

  [[nodiscard]] const geometry::Pose2& trueTorso() const { return m_true; }
  [[nodiscard]] const geometry::Pose2& objectMotion(std::size_t i) const { return m_motion[i]; }
  [[nodiscard]] geometry::Vec2 objectCentroid(std::size_t i) const;
  [[nodiscard]] const SimCollisions& collisions() const { return m_collisions; }
  [[nodiscard]] std::int32_t heldObject() const { return m_held; }
  [[nodiscard]] const Eigen::Vector3d& hand(int h) const { return m_hand[h]; }  // [0] right
  [[nodiscard]] std::size_t markerColumns() const { return m_columns; }
  // Which body a column shows: -2 spurious, -1 robot, else the object index.
  [[nodiscard]] std::int32_t columnBody(std::size_t column) const { return m_columnBody[column]; }
  [[nodiscard]] std::int64_t faultUs() const { return m_faultUs; }
  [[nodiscard]] std::uint64_t stateHash() const;
  // Moves an object in the true world (tests: the world drifts from the plan).
  void displaceObject(std::size_t i, const geometry::Vec2& delta_world);

 private:
  void updateHands();
  void updateHeld();
  void checkCollisions();
  [[nodiscard]] double railForce(int hand, double* grip) const;

  planner::Scene m_scene;
  exec::TrackingTemplates m_templates;
  SimSettings m_settings;
  SimRandom m_robotRng;
  SimRandom m_trackerRng;
  FrameHook* m_hook = nullptr;
  bool m_trackerEnabled = true;
  geometry::Polygon m_hull[limits::kMaxObjects];  // CCW hulls at the start
  geometry::Pose2 m_motion[limits::kMaxObjects];  // since the start

  // Robot.
  double m_scaleError = 0.0;
  double m_yawPerMetre = 0.0;
  geometry::Pose2 m_true;
  geometry::Pose2 m_odom;        // what odometry reports
  geometry::Pose2 m_lastCmd;     // previous commanded torso (odometry frame)
  geometry::Vec2 m_cmdHistory[3];
  int m_cmdCount = 0;
  bool m_haveCmd = false;
  exec::ExecCommand m_cmd;
  port::RobotCommand m_joints;
  control::Chain m_pelvisToRight;
  control::Chain m_pelvisToWaist;
  control::Chain m_waistToLeft;
  Eigen::Vector3d m_hand[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d m_handPrev[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double m_grip[2] = {};
  double m_wrist[2][3] = {};
  std::int32_t m_held = -1;
  int m_heldHands = 0;             // bit 0 right, bit 1 left
  geometry::Pose2 m_T_hands_object;  // object motion relative to the hand frame at attach
  geometry::Vec2 m_zmpOdom;
  std::int64_t m_nowUs = 0;

  // Tracker.
  std::int64_t m_frameIndex = 0;
  std::size_t m_columns = 0;
  std::int32_t m_columnBody[limits::kMaxMarkersPerFrame] = {};
  std::int8_t m_columnMarker[limits::kMaxMarkersPerFrame] = {};

  // Faults.
  std::int64_t m_faultUs = -1;
  std::int32_t m_faultObject = -1;
  bool m_slipped = false;
  std::int32_t m_manipCount = 0;
  double m_carryTravel = 0.0;

  SimCollisions m_collisions;
};

}  // namespace namo::firmware
