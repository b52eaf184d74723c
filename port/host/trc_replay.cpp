#include "port/host/trc_replay.hpp"

#include <cmath>

namespace namo::port::host {

using common::Status;

Status TrcReplaySource::open(const std::string& path, const TrcReplaySettings& settings) {
  if (!(settings.speed > 0.0) || !std::isfinite(settings.speed)) return Status::kInvalidArgument;
  return start(m_reader.open(path), settings);
}

Status TrcReplaySource::open(std::istream& stream, const std::string& name, const TrcReplaySettings& settings) {
  if (!(settings.speed > 0.0) || !std::isfinite(settings.speed)) return Status::kInvalidArgument;
  return start(m_reader.open(stream, name), settings);
}

Status TrcReplaySource::start(Status opened, const TrcReplaySettings& settings) {
  m_settings = settings;
  m_havePending = false;
  m_failed = false;
  if (opened != Status::kOk) {
    m_failed = true;
    if (m_settings.log != nullptr) {
      logf(*m_settings.log, LogLevel::kError, settings.startUs, "%s", m_reader.error().format().c_str());
    }
    return opened;
  }
  advance();
  if (m_havePending) m_firstTime = m_pending.time;
  m_pendingDueUs = settings.startUs;
  return m_failed ? Status::kParseError : Status::kOk;
}

void TrcReplaySource::advance() {
  const Status s = m_reader.next(&m_pending);
  m_havePending = s == Status::kOk;
  if (s == Status::kParseError) {
    m_failed = true;
    if (m_settings.log != nullptr) {
      logf(*m_settings.log, LogLevel::kError, m_pendingDueUs, "%s", m_reader.error().format().c_str());
    }
    return;
  }
  if (!m_havePending) return;
  // Recorded time relative to the first frame, scaled; never earlier than
  // the frame before (a file whose times go backwards still plays in order).
  double dueUs = (m_pending.time - m_firstTime) * 1e6 / m_settings.speed;
  if (!(dueUs < 4e18)) dueUs = 4e18;  // absurd timestamps: clamp, keep order
  if (!(dueUs > -4e18)) dueUs = -4e18;
  const std::int64_t due = m_settings.startUs + static_cast<std::int64_t>(std::llround(dueUs));
  if (m_reader.framesRead() == 1 || due > m_pendingDueUs) m_pendingDueUs = due;
}

Status TrcReplaySource::poll(std::int64_t nowUs, perception::MarkerFrame* frame) {
  if (frame == nullptr) return Status::kInvalidArgument;
  if (!m_havePending) return m_failed ? Status::kParseError : Status::kNotFound;
  if (nowUs < m_pendingDueUs) return Status::kNotFound;
  *frame = m_pending;
  advance();  // a parse error in the next row surfaces on the next poll
  return Status::kOk;
}

}  // namespace namo::port::host
