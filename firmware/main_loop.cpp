#include "firmware/main_loop.hpp"

namespace namo::firmware {

using common::Status;

void LogEventSink::onEvent(const exec::Event& e) {
  port::logf(m_log, e.status == Status::kOk ? port::LogLevel::kInfo : port::LogLevel::kWarning, e.timeUs,
             "%s step=%d object=%d status=%s value=%d a=%.6f b=%.6f c=%.6f", exec::toString(e.type),
             static_cast<int>(e.step), static_cast<int>(e.object), common::toString(e.status),
             static_cast<int>(e.value), e.a, e.b, e.c);
  if (m_next != nullptr) m_next->onEvent(e);
}

void toExecSensors(const port::RobotSensors& s, exec::ExecSensors* out) {
  out->timeUs = s.timeUs;
  out->jointCount = s.jointCount;
  out->jointAngle.setZero();
  for (std::size_t i = 0; i < s.jointCount && i < port::kMaxJoints; ++i) {
    out->jointAngle(static_cast<int>(i)) = s.jointAngle_rad[i];
  }
  for (std::size_t side = 0; side < common::kSideCount; ++side) {
    for (int k = 0; k < 3; ++k) {
      out->foot[side].force_N(k) = s.foot[side].force_N[k];
      out->foot[side].torque_Nm(k) = s.foot[side].torque_Nm[k];
      out->wrist[side].force_N(k) = s.wrist[side].force_N[k];
      out->wrist[side].torque_Nm(k) = s.wrist[side].torque_Nm[k];
    }
    out->gripForce_N[side] = s.gripForce_N[side];
  }
  for (int k = 0; k < 3; ++k) {
    out->gyro_rad_s(k) = s.imu.gyro_rad_s[k];
    out->accel_m_s2(k) = s.imu.accel_m_s2[k];
  }
}

void toRobotCommand(const exec::ExecCommand& c, port::RobotCommand* out) {
  out->timeUs = c.timeUs;
  out->jointCount = c.jointCount < port::kMaxJoints ? c.jointCount : port::kMaxJoints;
  for (std::size_t i = 0; i < out->jointCount; ++i) out->jointTarget_rad[i] = c.jointTarget(static_cast<int>(i));
  for (std::size_t side = 0; side < common::kSideCount; ++side) out->grip[side] = c.grip[side];
}

Status MainLoop::tick() {
  port::Clock& clock = m_ports.clock;
  if (clock.nowUs() > m_nextTickUs + m_settings.controlPeriodUs) ++m_stats.overruns;
  clock.sleepUntilUs(m_nextTickUs);
  const std::int64_t nowUs = clock.nowUs();

  NAMO_TRY(m_ports.robot.read(&m_sensors));
  if (nowUs >= m_nextPerceptionUs) {
    // Every frame that has arrived, in order.
    for (;;) {
      const Status s = m_ports.tracker.poll(nowUs, &m_frame);
      if (s == Status::kNotFound) break;
      if (s != Status::kOk) {
        port::logf(m_ports.log, port::LogLevel::kError, nowUs, "tracker: %s", common::toString(s));
        return s;
      }
      ++m_stats.framesReceived;
      if (m_ports.executive != nullptr) NAMO_TRY(m_ports.executive->perceive(m_frame, nowUs));
    }
    ++m_stats.perceptionUpdates;
    m_nextPerceptionUs += m_settings.perceptionPeriodUs;
  }

  if (m_ports.executive != nullptr) {
    m_sensors.timeUs = nowUs;
    toExecSensors(m_sensors, &m_execSensors);
    const Status s = m_ports.executive->tick(m_execSensors, &m_execCommand);
    toRobotCommand(m_execCommand, &m_command);
    NAMO_TRY(m_ports.robot.write(m_command));
    ++m_stats.ticks;
    m_nextTickUs += m_settings.controlPeriodUs;
    return s;
  }
  // No executive: hold the joints.
  m_command.timeUs = nowUs;
  m_command.jointCount = m_sensors.jointCount;
  for (std::size_t i = 0; i < m_sensors.jointCount && i < port::kMaxJoints; ++i)
    m_command.jointTarget_rad[i] = m_sensors.jointAngle_rad[i];
  NAMO_TRY(m_ports.robot.write(m_command));

  ++m_stats.ticks;
  m_nextTickUs += m_settings.controlPeriodUs;
  return Status::kOk;
}

Status MainLoop::run() {
  while (m_settings.maxTicks == 0 || m_stats.ticks < m_settings.maxTicks) {
    NAMO_TRY(tick());
    if (m_ports.executive != nullptr && m_ports.executive->finished()) {
      if (++m_finishedTicks > m_settings.ticksAfterFinish) break;
    }
  }
  return Status::kOk;
}

}  // namespace namo::firmware
