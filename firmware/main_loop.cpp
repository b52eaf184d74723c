#include "firmware/main_loop.hpp"

namespace namo::firmware {

using common::Status;

Status MainLoop::tick() {
  port::Clock& clock = m_ports.clock;
  if (clock.nowUs() > m_nextTickUs + m_settings.controlPeriodUs) ++m_stats.overruns;
  clock.sleepUntilUs(m_nextTickUs);
  const std::int64_t nowUs = clock.nowUs();

  if (nowUs >= m_nextPerceptionUs) {
    // Drain every frame that has arrived; the newest wins.
    for (;;) {
      const Status s = m_ports.tracker.poll(nowUs, &m_frame);
      if (s == Status::kNotFound) break;
      if (s != Status::kOk) {
        port::logf(m_ports.log, port::LogLevel::kError, nowUs, "tracker: %s", common::toString(s));
        return s;
      }
      ++m_stats.framesReceived;
    }
    ++m_stats.perceptionUpdates;
    m_nextPerceptionUs += m_settings.perceptionPeriodUs;
  }

  NAMO_TRY(m_ports.robot.read(&m_sensors));
  // Control is filled in by core/exec (issue 7); until then hold the joints.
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
  while (m_settings.maxTicks == 0 || m_stats.ticks < m_settings.maxTicks) NAMO_TRY(tick());
  return Status::kOk;
}

}  // namespace namo::firmware
