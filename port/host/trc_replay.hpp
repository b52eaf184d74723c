// Replays a TRC file as a port::TrackerSource at its recorded timestamps.
// Time comes from the caller (a port::VirtualClock in replay and tests),
// never from the wall clock; speed > 1 plays faster than real time.
#pragma once

#include <cstdint>
#include <string>

#include "core/perception/marker_frame.hpp"
#include "port/host/trc_reader.hpp"
#include "port/log_sink.hpp"
#include "port/tracker_source.hpp"

namespace namo::port::host {

struct TrcReplaySettings {
  double speed = 1.0;         // playback rate: 2 plays a 10 s file in 5 s of clock time
  std::int64_t startUs = 0;   // clock time [us] at which the first frame is due
  LogSink* log = nullptr;     // where parse errors go (optional)
};

class TrcReplaySource final : public TrackerSource {
 public:
  // Opens the file and reads its first frame. kNotFound / kParseError as
  // TrcReader::open; kInvalidArgument for a speed that is not positive.
  [[nodiscard]] common::Status open(const std::string& path, const TrcReplaySettings& settings);
  [[nodiscard]] common::Status open(std::istream& stream, const std::string& name, const TrcReplaySettings& settings);

  // The oldest undelivered frame once its time has come: due at
  // startUs + (time - first time) / speed. One frame per call; a caller
  // that fell behind gets the backlog in order. kNotFound before it is due
  // or after the end; kParseError when the file breaks (then finished()).
  [[nodiscard]] common::Status poll(std::int64_t nowUs, perception::MarkerFrame* frame) override;
  [[nodiscard]] bool finished() const override { return !m_havePending; }

  // Clock time [us] at which the next frame is due (for sleepUntilUs);
  // -1 when finished.
  [[nodiscard]] std::int64_t nextDueUs() const { return m_havePending ? m_pendingDueUs : -1; }
  [[nodiscard]] const TrcReader& reader() const { return m_reader; }
  [[nodiscard]] bool failed() const { return m_failed; }

 private:
  common::Status start(common::Status opened, const TrcReplaySettings& settings);
  void advance();

  TrcReader m_reader;
  TrcReplaySettings m_settings;
  perception::MarkerFrame m_pending;
  bool m_havePending = false;
  bool m_failed = false;
  double m_firstTime = 0.0;
  std::int64_t m_pendingDueUs = 0;
};

}  // namespace namo::port::host
