#include "port/host/stdio_log_sink.hpp"

#include <cinttypes>

namespace namo::port::host {

void StdioLogSink::write(LogLevel level, std::int64_t timeUs, const char* line) {
  if (static_cast<int>(level) < static_cast<int>(m_minimum)) return;
  std::fprintf(m_stream, "[%" PRId64 ".%06" PRId64 "] %s: %s\n", timeUs / 1000000,
               timeUs % 1000000, toString(level), line);
}

}  // namespace namo::port::host
