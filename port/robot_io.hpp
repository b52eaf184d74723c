// Port: the robot's sensors and actuators, as a robot driver implements them
// (the simulated plants on the host, the onboard driver on the robot).
//
// Joints are the robot model's joints (control::RobotModel: the moving URDF
// joints in URDF order); a driver finds its own joints by name through the
// model (RobotModel::findJoint), never by a hard-coded index. Hands, feet
// and their sensors are indexed by common::Side (left 0, right 1).
//
// Frames of the sensors (as the URDF names them):
//   foot force/torque  lfsensor / rfsensor: the ankle link's frame (origin at
//                      the ankle joint, x forward, z up when the foot is flat);
//                      the wrench the floor exerts on the foot, about that origin;
//   wrist force/torque lhsensor / rhsensor: the wrist link's frame (L/R_WRIST_Y_S);
//                      the wrench the environment exerts on the hand, about that origin;
//   IMU                gyrometer / gsensor: the pelvis frame (PELVIS_S); angular
//                      velocity, and specific force (acceleration minus gravity:
//                      +9.81 m/s^2 along z when standing still).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/limits.hpp"
#include "core/common/side.hpp"
#include "core/common/status.hpp"

namespace namo::port {

inline constexpr std::size_t kMaxJoints = limits::kMaxModelDof;
inline constexpr std::size_t kSides = common::kSideCount;

// Force and torque of a 6-axis sensor, in its frame (above).
struct Wrench {
  double force_N[3] = {};
  double torque_Nm[3] = {};
};

struct Imu {
  double gyro_rad_s[3] = {};     // angular velocity
  double accel_m_s2[3] = {};     // specific force
};

// Sensor readings at one control tick.
struct RobotSensors {
  std::int64_t timeUs = 0;                    // [us] when sampled
  std::size_t jointCount = 0;                 // the model's dof()
  double jointAngle_rad[kMaxJoints] = {};     // model joint order
  double jointVelocity_rad_s[kMaxJoints] = {};
  Wrench foot[kSides];                        // ankle frame
  Wrench wrist[kSides];                       // wrist frame
  Imu imu;                                    // pelvis frame
  double gripForce_N[kSides] = {};            // force of the closing fingers on what they hold
};

// Commands for one control tick.
struct RobotCommand {
  std::int64_t timeUs = 0;
  std::size_t jointCount = 0;                 // the model's dof()
  double jointTarget_rad[kMaxJoints] = {};    // position target per model joint
  double grip[kSides] = {};                   // hand closure: 0 open .. 1 closed
};

class RobotIo {
 public:
  [[nodiscard]] virtual common::Status read(RobotSensors* sensors) = 0;
  [[nodiscard]] virtual common::Status write(const RobotCommand& command) = 0;

 protected:
  ~RobotIo() = default;
};

// A plant that holds the commanded joints exactly and feels nothing (host
// tests, the firmware's smoke run).
class EchoRobotIo final : public RobotIo {
 public:
  [[nodiscard]] common::Status read(RobotSensors* sensors) override {
    *sensors = m_sensors;
    return common::Status::kOk;
  }
  [[nodiscard]] common::Status write(const RobotCommand& command) override {
    if (command.jointCount > kMaxJoints) return common::Status::kCapacityExceeded;
    m_sensors.timeUs = command.timeUs;
    m_sensors.jointCount = command.jointCount;
    for (std::size_t i = 0; i < command.jointCount; ++i) m_sensors.jointAngle_rad[i] = command.jointTarget_rad[i];
    return common::Status::kOk;
  }

 private:
  RobotSensors m_sensors{};
};

}  // namespace namo::port
