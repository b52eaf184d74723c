// Host LogSink writing "[time_s] level: line" to a stdio stream.
#pragma once

#include <cstdio>

#include "port/log_sink.hpp"

namespace namo::port::host {

class StdioLogSink final : public LogSink {
 public:
  explicit StdioLogSink(std::FILE* stream, LogLevel minimum = LogLevel::kInfo)
      : m_stream(stream), m_minimum(minimum) {}
  void write(LogLevel level, std::int64_t timeUs, const char* line) override;

 private:
  std::FILE* m_stream;
  LogLevel m_minimum;
};

}  // namespace namo::port::host
