#include "port/log_sink.hpp"

#include <cstdio>

namespace namo::port {

const char* toString(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "debug";
    case LogLevel::kInfo: return "info";
    case LogLevel::kWarning: return "warning";
    case LogLevel::kError: return "error";
  }
  return "unknown";
}

void logf(LogSink& sink, LogLevel level, std::int64_t timeUs, const char* format, ...) {
  char line[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  sink.write(level, timeUs, line);
}

}  // namespace namo::port
