// TRC replay: frames at their recorded timestamps on a virtual clock,
// faster than real time when asked, errors surfaced.
#include "port/host/trc_replay.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "port/clock.hpp"

namespace namo::port::host {
namespace {

using common::Status;
using perception::MarkerFrame;

// Drives the source like the firmware loop: sleep until the next frame is
// due, poll, record when each frame arrived.
std::vector<std::int64_t> arrivalTimes(TrcReplaySource& source, VirtualClock& clock, std::size_t* frames) {
  std::vector<std::int64_t> arrivals;
  MarkerFrame frame;
  while (!source.finished()) {
    clock.sleepUntilUs(source.nextDueUs());
    if (source.poll(clock.nowUs(), &frame) == Status::kOk) arrivals.push_back(clock.nowUs());
  }
  *frames = arrivals.size();
  return arrivals;
}

TEST(TrcReplay, PlaysTheRecordingAtItsTimestampsOnAVirtualClock) {
  TrcReplaySource source;
  ASSERT_EQ(source.open("data/trc/markers_walk.trc", TrcReplaySettings{}), Status::kOk);
  VirtualClock clock;
  std::size_t frames = 0;
  const std::vector<std::int64_t> arrivals = arrivalTimes(source, clock, &frames);
  ASSERT_EQ(frames, 238u);
  EXPECT_EQ(arrivals.front(), 0);
  EXPECT_EQ(arrivals[1], 10000);        // 100 Hz
  EXPECT_EQ(arrivals.back(), 2370000);  // 2.37 s
  MarkerFrame frame;
  EXPECT_EQ(source.poll(clock.nowUs() + 1000000, &frame), Status::kNotFound);
}

TEST(TrcReplay, NotDueYetMeansNotFound) {
  TrcReplaySource source;
  TrcReplaySettings settings;
  settings.startUs = 5000;
  ASSERT_EQ(source.open("data/trc/markers_walk.trc", settings), Status::kOk);
  MarkerFrame frame;
  EXPECT_EQ(source.poll(4999, &frame), Status::kNotFound);
  EXPECT_EQ(source.poll(5000, &frame), Status::kOk);
  EXPECT_EQ(frame.frameNumber, 1);
  EXPECT_EQ(source.poll(14999, &frame), Status::kNotFound);
  // A caller that fell behind gets the backlog in order, one per poll.
  EXPECT_EQ(source.poll(40000, &frame), Status::kOk);
  EXPECT_EQ(frame.frameNumber, 2);
  EXPECT_EQ(source.poll(40000, &frame), Status::kOk);
  EXPECT_EQ(frame.frameNumber, 3);
}

TEST(TrcReplay, FasterThanRealTime) {
  TrcReplaySource source;
  TrcReplaySettings settings;
  settings.speed = 4.0;
  ASSERT_EQ(source.open("data/trc/markers_walk.trc", settings), Status::kOk);
  VirtualClock clock;
  std::size_t frames = 0;
  const std::vector<std::int64_t> arrivals = arrivalTimes(source, clock, &frames);
  ASSERT_EQ(frames, 238u);
  EXPECT_EQ(arrivals[1], 2500);
  EXPECT_EQ(arrivals.back(), 592500);
  EXPECT_EQ(source.open("data/trc/markers_walk.trc", TrcReplaySettings{0.0, 0, nullptr}), Status::kInvalidArgument);
}

class CollectingLog final : public LogSink {
 public:
  void write(LogLevel, std::int64_t, const char* line) override { lines.emplace_back(line); }
  std::vector<std::string> lines;
};

TEST(TrcReplay, BrokenRowEndsTheStreamWithAParseError) {
  CollectingLog log;
  TrcReplaySettings settings;
  settings.log = &log;
  TrcReplaySource source;
  ASSERT_EQ(source.open("tests/port_trc/fixtures/bad_number.trc", settings), Status::kOk);
  MarkerFrame frame;
  EXPECT_EQ(source.poll(0, &frame), Status::kOk);  // row 1 is fine
  EXPECT_EQ(source.poll(1000000, &frame), Status::kParseError);
  EXPECT_TRUE(source.finished());
  EXPECT_TRUE(source.failed());
  ASSERT_EQ(log.lines.size(), 1u);
  EXPECT_NE(log.lines[0].find("bad_number.trc:8:17:"), std::string::npos) << log.lines[0];
}

}  // namespace
}  // namespace namo::port::host
