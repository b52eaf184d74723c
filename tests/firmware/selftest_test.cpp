#include "firmware/selftest.hpp"

#include <gtest/gtest.h>

#include "firmware/main_loop.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::firmware {
namespace {

// The shared hash: the Cortex-M7 image checks the same constant under qemu.
TEST(SelfTest, EigenCcdAndTrigHashIsTheSharedConstant) {
  EXPECT_EQ(selfTestHash(), kSelfTestHash) << std::hex << selfTestHash();
}

TEST(SelfTest, AllocatesNothing) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  test::AllocationCounter counter;
  (void)selfTestHash();
  EXPECT_EQ(counter.count(), 0u);
}

// A tracker that delivers one frame per poll until its script ends.
class ScriptedTracker final : public port::TrackerSource {
 public:
  common::Status poll(std::int64_t nowUs, perception::MarkerFrame* frame) override {
    if (m_nextUs > nowUs || m_delivered >= 10) return common::Status::kNotFound;
    frame->frameNumber = m_delivered++;
    m_nextUs += 33333;
    return common::Status::kOk;
  }
  bool finished() const override { return m_delivered >= 10; }

 private:
  std::int64_t m_nextUs = 0;
  int m_delivered = 0;
};

class NullLog final : public port::LogSink {
 public:
  void write(port::LogLevel, std::int64_t, const char*) override { ++lines; }
  int lines = 0;
};

TEST(MainLoop, RunsAtControlRateAndPollsPerceptionAt30Hz) {
  port::VirtualClock clock;
  ScriptedTracker tracker;
  port::EchoRobotIo robot;
  NullLog log;
  LoopSettings settings;
  settings.maxTicks = 200;  // 1 s
  MainLoop loop(settings, {clock, tracker, robot, log});
  ASSERT_EQ(loop.run(), common::Status::kOk);
  EXPECT_EQ(loop.stats().ticks, 200);
  EXPECT_EQ(clock.nowUs(), 199 * 5000);
  EXPECT_EQ(loop.stats().perceptionUpdates, 30);
  EXPECT_EQ(loop.stats().framesReceived, 10);
  EXPECT_EQ(loop.stats().overruns, 0);
}

}  // namespace
}  // namespace namo::firmware
