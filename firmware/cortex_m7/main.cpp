// Firmware image for Cortex-M7: the self test and the fixed-rate loop,
// with semihosting output and exit status (0: success).
#include <cinttypes>
#include <cstdio>

#include "firmware/main_loop.hpp"
#include "firmware/selftest.hpp"
#include "port/clock.hpp"
#include "port/log_sink.hpp"

namespace {

class SemihostLog final : public namo::port::LogSink {
 public:
  void write(namo::port::LogLevel level, std::int64_t timeUs, const char* line) override {
    std::printf("[%" PRId64 " us] %s: %s\n", timeUs, namo::port::toString(level), line);
  }
};

// Static instances: the firmware owns no heap. The virtual clock stands in
// for the board timer until the executive drives a simulated plant.
SemihostLog g_log;
namo::port::VirtualClock g_clock;
namo::port::NullTrackerSource g_tracker;
namo::port::EchoRobotIo g_robot;
namo::firmware::LoopSettings g_settings;

}  // namespace

extern "C" int main() {
  const std::uint64_t hash = namo::firmware::selfTestHash();
  std::printf("selftest hash=0x%016" PRIx64 " expected=0x%016" PRIx64 "\n", hash,
              namo::firmware::kSelfTestHash);
  g_settings.maxTicks = 200;
  static namo::firmware::MainLoop loop(g_settings, {g_clock, g_tracker, g_robot, g_log});
  const namo::common::Status status = loop.run();
  std::printf("loop status=%s ticks=%" PRId64 " perception=%" PRId64 "\n",
              namo::common::toString(status), loop.stats().ticks, loop.stats().perceptionUpdates);
  return (hash == namo::firmware::kSelfTestHash && status == namo::common::Status::kOk) ? 0 : 1;
}
