// The onboard program's fixed-rate loop. It owns no memory of its own: the
// workspaces are static instances in the target's main file, and the port
// implementations are chosen at link time (firmware/host, firmware/cortex_m7).
#pragma once

#include <cstdint>

#include "core/common/status.hpp"
#include "core/perception/marker_frame.hpp"
#include "port/clock.hpp"
#include "port/log_sink.hpp"
#include "port/robot_io.hpp"
#include "port/tracker_source.hpp"

namespace namo::firmware {

struct LoopSettings {
  std::int64_t controlPeriodUs = 5000;      // 200 Hz control tick
  std::int64_t perceptionPeriodUs = 33333;  // 30 Hz tracker update
  std::int64_t maxTicks = 0;                // 0: run until stopped
};

struct LoopPorts {
  port::Clock& clock;
  port::TrackerSource& tracker;
  port::RobotIo& robot;
  port::LogSink& log;
};

struct LoopStats {
  std::int64_t ticks = 0;
  std::int64_t perceptionUpdates = 0;
  std::int64_t framesReceived = 0;
  std::int64_t overruns = 0;  // ticks that started after their deadline
};

class MainLoop {
 public:
  MainLoop(const LoopSettings& settings, const LoopPorts& ports) : m_settings(settings), m_ports(ports) {}

  // One control tick at its deadline; perception when its period has passed.
  [[nodiscard]] common::Status tick();
  // Ticks until maxTicks or an error.
  [[nodiscard]] common::Status run();
  [[nodiscard]] const LoopStats& stats() const { return m_stats; }

 private:
  LoopSettings m_settings;
  LoopPorts m_ports;
  LoopStats m_stats{};
  std::int64_t m_nextTickUs = 0;
  std::int64_t m_nextPerceptionUs = 0;
  port::RobotSensors m_sensors{};
  port::RobotCommand m_command{};
  perception::MarkerFrame m_frame{};
};

}  // namespace namo::firmware
