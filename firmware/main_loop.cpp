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

void toExecSensors(const port::RobotSensors& s, const exec::ExecCommand& last, exec::ExecSensors* out) {
  out->timeUs = s.timeUs;
  out->T_odom_torso = {s.torsoPose[0], s.torsoPose[1], s.torsoPose[2]};
  // ZMP of both feet: the force-weighted mean of each foot's ZMP, placed with
  // the commanded foot poses (the feet are where they were told to step).
  double fz = 0.0;
  geometry::Vec2 sum;
  for (int f = 0; f < 2; ++f) {
    const double w = s.footForce[f][2];
    if (!(w > 0.0)) continue;
    const geometry::Vec2 p = last.T_odom_foot[f].apply({s.footZmp[f][0], s.footZmp[f][1]});
    sum = sum + p * w;
    fz += w;
  }
  out->zmpValid = fz > 50.0;  // [N] less means the robot is not standing on its feet
  out->zmp_odom = out->zmpValid ? sum * (1.0 / fz) : geometry::Vec2{};
  for (int k = 0; k < 3; ++k) {
    out->handForce_world[0][k] = s.handForce[1][k];  // port: left, right
    out->handForce_world[1][k] = s.handForce[0][k];
  }
  out->fingerForce[0] = s.jointCount > kGripForceSlot ? s.jointAngle[kGripForceSlot] : 0.0;
  out->fingerForce[1] = s.jointCount > kGripForceSlot + 1 ? s.jointAngle[kGripForceSlot + 1] : 0.0;
}

void toRobotCommand(const exec::ExecCommand& c, port::RobotCommand* out) {
  out->timeUs = c.timeUs;
  out->jointCount = kCommandJoints;
  for (std::size_t i = 0; i < 10; ++i) out->jointTarget[kRightChainSlot + i] = c.qRight(static_cast<int>(i));
  for (std::size_t i = 0; i < 7; ++i) out->jointTarget[kLeftArmSlot + i] = c.qLeft(static_cast<int>(i));
  out->handClose[0] = c.handClose[1];  // port: left, right
  out->handClose[1] = c.handClose[0];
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
    toExecSensors(m_sensors, m_execCommand, &m_execSensors);
    const Status s = m_ports.executive->tick(m_execSensors, &m_execCommand);
    toRobotCommand(m_execCommand, &m_command);
    if (m_ports.setpoints != nullptr) m_ports.setpoints->onCommand(m_execCommand);
    NAMO_TRY(m_ports.robot.write(m_command));
    ++m_stats.ticks;
    m_nextTickUs += m_settings.controlPeriodUs;
    return s;
  }
  // No executive: hold the joints.
  m_command.timeUs = nowUs;
  m_command.jointCount = m_sensors.jointCount;
  for (std::size_t i = 0; i < m_sensors.jointCount && i < port::kMaxJoints; ++i)
    m_command.jointTarget[i] = m_sensors.jointAngle[i];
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
