// The log sink both firmware images use: one line per message on stdout
// (semihosting on Cortex-M7, the terminal on Linux).
#pragma once

#include <cinttypes>
#include <cstdint>
#include <cstdio>

#include "port/log_sink.hpp"

namespace namo::firmware {

class StdoutLog final : public port::LogSink {
 public:
  void write(port::LogLevel level, std::int64_t timeUs, const char* line) override {
    std::printf("[%" PRId64 " us] %s: %s\n", timeUs, port::toString(level), line);
  }
};

}  // namespace namo::firmware
