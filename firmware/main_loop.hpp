// The onboard program's fixed-rate loop. It owns no memory of its own: the
// workspaces are static instances in the target's main file, and the port
// implementations are chosen at link time (firmware/host, firmware/cortex_m7).
//
// Each tick: read the robot's sensors; at the perception rate hand every
// tracker frame that has arrived to the executive; run one executive tick
// (core/exec) and write its joint targets and grips to the robot. Everything
// the robot is told goes through port::RobotCommand.
#pragma once

#include <cstdint>

#include "core/common/status.hpp"
#include "core/exec/event.hpp"
#include "core/exec/executive.hpp"
#include "core/perception/marker_frame.hpp"
#include "port/clock.hpp"
#include "port/log_sink.hpp"
#include "port/robot_io.hpp"
#include "port/tracker_source.hpp"

namespace namo::firmware {

struct LoopSettings {
  std::int64_t controlPeriodUs = 5000;      // 200 Hz control tick
  std::int64_t perceptionPeriodUs = 33333;  // 30 Hz tracker update
  std::int64_t maxTicks = 0;                // 0: run until stopped (or the executive finishes)
  std::int64_t ticksAfterFinish = 20;       // keep commanding a standstill this long after
};

struct LoopPorts {
  port::Clock& clock;
  port::TrackerSource& tracker;
  port::RobotIo& robot;
  port::LogSink& log;
  exec::Executive* executive = nullptr;   // nullptr: hold the joints (smoke runs)
};

struct LoopStats {
  std::int64_t ticks = 0;
  std::int64_t perceptionUpdates = 0;
  std::int64_t framesReceived = 0;
  std::int64_t overruns = 0;  // ticks that started after their deadline
};

// Executive events as log lines ("event step=.. obj=.. status=.. ..."),
// then to `next` when given.
class LogEventSink final : public exec::EventSink {
 public:
  explicit LogEventSink(port::LogSink& log, exec::EventSink* next = nullptr) : m_log(log), m_next(next) {}
  void onEvent(const exec::Event& event) override;

 private:
  port::LogSink& m_log;
  exec::EventSink* m_next;
};

// Port sensors to the executive's, field by field (same joints, frames and sides).
void toExecSensors(const port::RobotSensors& sensors, exec::ExecSensors* out);
// The executive's command to the port's.
void toRobotCommand(const exec::ExecCommand& command, port::RobotCommand* out);

class MainLoop {
 public:
  MainLoop(const LoopSettings& settings, const LoopPorts& ports) : m_settings(settings), m_ports(ports) {}

  // One control tick at its deadline; perception when its period has passed.
  [[nodiscard]] common::Status tick();
  // Ticks until maxTicks, the executive's end (plus ticksAfterFinish) or an error.
  [[nodiscard]] common::Status run();
  [[nodiscard]] const LoopStats& stats() const { return m_stats; }
  [[nodiscard]] const exec::ExecCommand& lastCommand() const { return m_execCommand; }
  [[nodiscard]] const port::RobotSensors& lastSensors() const { return m_sensors; }

 private:
  LoopSettings m_settings;
  LoopPorts m_ports;
  LoopStats m_stats{};
  std::int64_t m_nextTickUs = 0;
  std::int64_t m_nextPerceptionUs = 0;
  std::int64_t m_finishedTicks = 0;
  port::RobotSensors m_sensors{};
  port::RobotCommand m_command{};
  perception::MarkerFrame m_frame{};
  exec::ExecSensors m_execSensors{};
  exec::ExecCommand m_execCommand{};
};

}  // namespace namo::firmware
