// TRC writer: what it writes, the reader reads back (positions to the
// written precision, missing markers as missing).
#include "port/host/trc_writer.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "port/host/trc_reader.hpp"

namespace namo::port::host {
namespace {

using common::Status;
using perception::MarkerFrame;

TEST(TrcWriter, RoundTripsThroughTheReader) {
  for (const char* units : {"mm", "m"}) {
    std::stringstream out;
    TrcWriteSettings settings;
    settings.fileName = "round.trc";
    settings.dataRate = 30.0;
    settings.units = units;
    settings.numFrames = 20;
    settings.decimals = 9;
    settings.markerNames = {"head", "l.hand", "r.hand", "torso"};
    TrcWriter writer;
    ASSERT_EQ(writer.begin(out, settings), Status::kOk);
    MarkerFrame frame;
    frame.count = 4;
    for (int f = 0; f < 20; ++f) {
      frame.frameNumber = f + 1;
      frame.time = f / 30.0;
      for (std::size_t i = 0; i < 4; ++i) {
        frame.markers[i] = perception::Marker{0.1 * f + 0.01 * static_cast<double>(i), -1.25 + 0.001 * f, 0.5};
        frame.valid[i] = (f + static_cast<int>(i)) % 7 != 0;
      }
      ASSERT_EQ(writer.write(frame), Status::kOk);
    }
    TrcReader reader;
    ASSERT_EQ(reader.open(out, "round.trc"), Status::kOk) << reader.error().format();
    EXPECT_EQ(reader.header().markerNames, settings.markerNames);
    EXPECT_EQ(reader.header().units, units);
    EXPECT_EQ(reader.header().numFrames, 20);
    MarkerFrame back;
    for (int f = 0; f < 20; ++f) {
      ASSERT_EQ(reader.next(&back), Status::kOk) << reader.error().format();
      EXPECT_EQ(back.frameNumber, f + 1);
      EXPECT_NEAR(back.time, f / 30.0, 1e-6);
      for (std::size_t i = 0; i < 4; ++i) {
        const bool valid = (f + static_cast<int>(i)) % 7 != 0;
        ASSERT_EQ(back.valid[i], valid);
        if (!valid) continue;
        EXPECT_NEAR(back.markers[i].x, 0.1 * f + 0.01 * static_cast<double>(i), 1e-9);
        EXPECT_NEAR(back.markers[i].y, -1.25 + 0.001 * f, 1e-9);
      }
    }
    EXPECT_EQ(reader.next(&back), Status::kNotFound);
  }
}

TEST(TrcWriter, RefusesWhatTheFormatCannotHold) {
  std::stringstream out;
  TrcWriteSettings settings;
  settings.markerNames = {"a", "b"};
  TrcWriter writer;
  settings.units = "ft";
  EXPECT_EQ(writer.begin(out, settings), Status::kInvalidArgument);
  settings.units = "mm";
  settings.markerNames = {"a", "with space"};
  EXPECT_EQ(writer.begin(out, settings), Status::kInvalidArgument);
  settings.markerNames = {"a", "b"};
  ASSERT_EQ(writer.begin(out, settings), Status::kOk);
  MarkerFrame frame;
  frame.count = 3;  // not the header's 2 markers
  EXPECT_EQ(writer.write(frame), Status::kInvalidArgument);
}

}  // namespace
}  // namespace namo::port::host
