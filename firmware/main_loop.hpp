// The onboard program's fixed-rate loop. It owns no memory of its own: the
// workspaces are static instances in the target's main file, and the port
// implementations are chosen at link time (firmware/host, firmware/cortex_m7).
//
// Each tick: read the robot's sensors; at the perception rate hand every
// tracker frame that has arrived to the executive; run one executive tick
// (core/exec) and write its joint and hand commands to the robot. Plants
// that follow torso and foot set-points kinematically (the simulators) get
// the whole command through a SetpointSink.
//
// Joint layout of port::RobotCommand / RobotSensors used by this firmware
// (the port has no named fields for these yet):
//   jointTarget[0..9]   WAIST_Y, WAIST_P, WAIST_R, right arm (7), chain order
//   jointTarget[10..16] left arm (7)
//   jointAngle[kGripForceSlot + 0 / + 1] measured grip force [N] of the
//   right / left hand (port::RobotSensors has no finger force field).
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

inline constexpr std::size_t kRightChainSlot = 0;   // 10 joints
inline constexpr std::size_t kLeftArmSlot = 10;     // 7 joints
inline constexpr std::size_t kCommandJoints = 17;
inline constexpr std::size_t kGripForceSlot = 17;   // sensors: right, left grip force [N]

struct LoopSettings {
  std::int64_t controlPeriodUs = 5000;      // 200 Hz control tick
  std::int64_t perceptionPeriodUs = 33333;  // 30 Hz tracker update
  std::int64_t maxTicks = 0;                // 0: run until stopped (or the executive finishes)
  std::int64_t ticksAfterFinish = 20;       // keep commanding a standstill this long after
};

// Receives the executive's whole command each tick (simulated plants).
class SetpointSink {
 public:
  virtual void onCommand(const exec::ExecCommand& command) = 0;

 protected:
  ~SetpointSink() = default;
};

struct LoopPorts {
  port::Clock& clock;
  port::TrackerSource& tracker;
  port::RobotIo& robot;
  port::LogSink& log;
  exec::Executive* executive = nullptr;   // nullptr: hold the joints (smoke runs)
  SetpointSink* setpoints = nullptr;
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

// Port sensors to the executive's (ZMP of both feet from their force
// sensors and the commanded foot poses, hand indices swapped to right/left).
void toExecSensors(const port::RobotSensors& sensors, const exec::ExecCommand& lastCommand,
                   exec::ExecSensors* out);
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
