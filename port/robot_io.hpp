// Port: the robot's sensors and actuators (simulated plant on the host, the
// onboard driver on the robot).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/status.hpp"

namespace namo::port {

// JVRC-1 has 44 joints in its URDF; 48 leaves room for hands.
inline constexpr std::size_t kMaxJoints = 48;

// Sensor readings at one control tick.
struct RobotSensors {
  std::int64_t timeUs = 0;             // [us] when sampled
  std::size_t jointCount = 0;
  double jointAngle[kMaxJoints] = {};  // [rad], URDF joint order
  double footForce[2][3] = {};         // [N] left, right, in the foot frame
  double footZmp[2][2] = {};           // [m] measured ZMP per foot, foot frame
  double handForce[2][3] = {};         // [N] left, right wrist force, world frame
  double torsoPose[3] = {};            // odometry [m, m, rad] in the world frame
};

// Commands for one control tick.
struct RobotCommand {
  std::int64_t timeUs = 0;
  std::size_t jointCount = 0;
  double jointTarget[kMaxJoints] = {};  // [rad], URDF joint order
  double handClose[2] = {};             // 0 open .. 1 closed, left, right
};

class RobotIo {
 public:
  [[nodiscard]] virtual common::Status read(RobotSensors* sensors) = 0;
  [[nodiscard]] virtual common::Status write(const RobotCommand& command) = 0;

 protected:
  ~RobotIo() = default;
};

// A plant that holds the commanded joints exactly (host tests, firmware smoke run).
class EchoRobotIo final : public RobotIo {
 public:
  [[nodiscard]] common::Status read(RobotSensors* sensors) override {
    *sensors = m_sensors;
    return common::Status::kOk;
  }
  [[nodiscard]] common::Status write(const RobotCommand& command) override {
    m_sensors.timeUs = command.timeUs;
    m_sensors.jointCount = command.jointCount;
    for (std::size_t i = 0; i < command.jointCount && i < kMaxJoints; ++i)
      m_sensors.jointAngle[i] = command.jointTarget[i];
    return common::Status::kOk;
  }

 private:
  RobotSensors m_sensors{};
};

}  // namespace namo::port
