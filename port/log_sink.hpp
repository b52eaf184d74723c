// Port: where log lines go (stdout or a file on the host, semihosting or a
// UART on the robot). Lines are plain text without the trailing newline.
#pragma once

#include <cstdarg>
#include <cstdint>

namespace namo::port {

enum class LogLevel : std::uint8_t { kDebug, kInfo, kWarning, kError };

[[nodiscard]] const char* toString(LogLevel level);

class LogSink {
 public:
  virtual void write(LogLevel level, std::int64_t timeUs, const char* line) = 0;

 protected:
  ~LogSink() = default;
};

// Discards every line (runs whose log nobody reads).
class NullLogSink final : public LogSink {
 public:
  void write(LogLevel, std::int64_t, const char*) override {}
};

// printf-style helper that formats into a fixed stack buffer (truncating) and
// writes one line; no heap.
void logf(LogSink& sink, LogLevel level, std::int64_t timeUs, const char* format, ...)
    __attribute__((format(printf, 4, 5)));

}  // namespace namo::port
