// TRC reader: the real recording, one fixture per variant seen in the wild,
// and malformed files that must fail with the right line and column.
#include "port/host/trc_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

namespace namo::port::host {
namespace {

using common::Status;
using perception::MarkerFrame;

const std::string kFixtures = "tests/port_trc/fixtures/";

struct ReadAll {
  Status openStatus = Status::kOk;
  Status endStatus = Status::kOk;
  std::size_t frames = 0;
  MarkerFrame first;
  MarkerFrame second;
  MarkerFrame third;
  MarkerFrame last;
};

ReadAll readAll(TrcReader& reader, const std::string& path) {
  ReadAll r;
  r.openStatus = reader.open(path);
  if (r.openStatus != Status::kOk) return r;
  MarkerFrame frame;
  for (;;) {
    r.endStatus = reader.next(&frame);
    if (r.endStatus != Status::kOk) break;
    if (r.frames == 0) r.first = frame;
    if (r.frames == 1) r.second = frame;
    if (r.frames == 2) r.third = frame;
    r.last = frame;
    ++r.frames;
  }
  return r;
}

TEST(TrcReader, ReadsTheOpenSimWalkingRecording) {
  TrcReader reader;
  const ReadAll r = readAll(reader, "data/trc/markers_walk.trc");
  ASSERT_EQ(r.openStatus, Status::kOk) << reader.error().format();
  EXPECT_EQ(r.endStatus, Status::kNotFound) << reader.error().format();
  const TrcHeader& h = reader.header();
  EXPECT_EQ(h.numMarkers, 41u);
  EXPECT_EQ(h.markerNames.size(), 41u);
  EXPECT_EQ(h.markerNames.front(), "R.Shoulder");
  EXPECT_EQ(h.markerNames[12], "R.ASIS");
  EXPECT_EQ(h.units, "mm");
  EXPECT_DOUBLE_EQ(h.dataRate, 100.0);
  EXPECT_EQ(h.numFrames, 238);
  EXPECT_EQ(r.frames, 238u);
  EXPECT_EQ(reader.missingSamples(), 0u);
  // Row 1, first marker: -652.630 1529.542 -94.520 mm.
  EXPECT_EQ(r.first.frameNumber, 1);
  EXPECT_DOUBLE_EQ(r.first.time, 0.0);
  EXPECT_EQ(r.first.count, 41u);
  EXPECT_NEAR(r.first.markers[0].x, -0.652630, 1e-12);
  EXPECT_NEAR(r.first.markers[0].y, 1.529542, 1e-12);
  EXPECT_NEAR(r.first.markers[0].z, -0.094520, 1e-12);
  EXPECT_EQ(r.last.frameNumber, 238);
  EXPECT_NEAR(r.last.time, 2.37, 1e-12);
  EXPECT_NEAR(r.last.markers[0].x, 2.305031, 1e-12);
}

void expectBasicFrames(const ReadAll& r, double scaleCheck = 1.0) {
  ASSERT_EQ(r.frames, 3u);
  EXPECT_EQ(r.first.frameNumber, 1);
  EXPECT_EQ(r.third.frameNumber, 3);
  EXPECT_NEAR(r.second.time, 0.03333, 1e-12);
  EXPECT_NEAR(r.first.markers[0].x, 0.1 * scaleCheck, 1e-12);
  EXPECT_NEAR(r.first.markers[1].x, -0.0105, 1e-12);
  EXPECT_NEAR(r.first.markers[1].z, 1.0, 1e-12);  // 1e3 mm
  EXPECT_NEAR(r.third.markers[2].z, -0.00575, 1e-12);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(r.first.valid[i]);
    EXPECT_TRUE(r.third.valid[i]);
  }
}

TEST(TrcReader, ReadsTabSeparatedLfFile) {
  TrcReader reader;
  const ReadAll r = readAll(reader, kFixtures + "basic_lf.trc");
  ASSERT_EQ(r.openStatus, Status::kOk) << reader.error().format();
  EXPECT_EQ(r.endStatus, Status::kNotFound);
  expectBasicFrames(r);
  EXPECT_EQ(reader.header().markerNames.size(), 3u);
  EXPECT_EQ(reader.header().markerNames[2], "C");
}

TEST(TrcReader, ReadsCrlfFile) {
  TrcReader reader;
  const ReadAll r = readAll(reader, kFixtures + "basic_crlf.trc");
  ASSERT_EQ(r.openStatus, Status::kOk) << reader.error().format();
  EXPECT_EQ(r.endStatus, Status::kNotFound) << reader.error().format();
  expectBasicFrames(r);
  EXPECT_EQ(reader.header().units, "mm");
}

TEST(TrcReader, ReadsMetres) {
  TrcReader reader;
  const ReadAll r = readAll(reader, kFixtures + "units_m.trc");
  ASSERT_EQ(r.openStatus, Status::kOk) << reader.error().format();
  EXPECT_DOUBLE_EQ(reader.header().metresPerUnit, 1.0);
  expectBasicFrames(r);
}

TEST(TrcReader, ToleratesStraySpacesDoubleTabsAndTrailingTabs) {
  TrcReader reader;
  const ReadAll r = readAll(reader, kFixtures + "stray_spaces.trc");
  ASSERT_EQ(r.openStatus, Status::kOk) << reader.error().format();
  EXPECT_EQ(r.endStatus, Status::kNotFound) << reader.error().format();
  expectBasicFrames(r);
  EXPECT_EQ(reader.header().pathFileType, "4\t(X/Y/Z) C:\\capture\\walk.trc");
  EXPECT_DOUBLE_EQ(reader.header().dataRate, 30.0);
}

TEST(TrcReader, MissingMarkersAsEmptyFields) {
  TrcReader reader;
  const ReadAll r = readAll(reader, kFixtures + "missing_empty.trc");
  ASSERT_EQ(r.openStatus, Status::kOk) << reader.error().format();
  EXPECT_EQ(r.endStatus, Status::kNotFound) << reader.error().format();
  ASSERT_EQ(r.frames, 3u);
  EXPECT_TRUE(r.first.valid[0]);
  EXPECT_FALSE(r.first.valid[1]);
  EXPECT_TRUE(r.first.valid[2]);
  EXPECT_FALSE(r.second.valid[0]);
  EXPECT_TRUE(r.second.valid[1]);
  EXPECT_FALSE(r.third.valid[2]);
  EXPECT_NEAR(r.first.markers[2].y, 0.0025, 1e-12);
  EXPECT_EQ(reader.missingSamples(), 3u);
}

TEST(TrcReader, MissingMarkersAsNanInAnyCaseAndPadded) {
  TrcReader reader;
  const ReadAll r = readAll(reader, kFixtures + "missing_nan.trc");
  ASSERT_EQ(r.openStatus, Status::kOk) << reader.error().format();
  EXPECT_EQ(r.endStatus, Status::kNotFound) << reader.error().format();
  ASSERT_EQ(r.frames, 3u);
  EXPECT_FALSE(r.first.valid[1]);
  EXPECT_FALSE(r.second.valid[0]);
  EXPECT_FALSE(r.third.valid[2]);
  EXPECT_TRUE(r.third.valid[0]);
  EXPECT_EQ(reader.missingSamples(), 3u);
  // A missing marker never carries NaN into the frame.
  EXPECT_TRUE(std::isfinite(r.first.markers[1].x));
}

TEST(TrcReader, NumFramesMayDisagreeWithTheRows) {
  for (const char* name : {"numframes_more.trc", "numframes_fewer.trc"}) {
    TrcReader reader;
    const ReadAll r = readAll(reader, kFixtures + name);
    ASSERT_EQ(r.openStatus, Status::kOk) << reader.error().format();
    EXPECT_EQ(r.endStatus, Status::kNotFound);
    EXPECT_EQ(r.frames, 3u) << name;
  }
  TrcReader reader;
  (void)readAll(reader, kFixtures + "numframes_more.trc");
  EXPECT_EQ(reader.header().numFrames, 10);
}

struct Malformed {
  const char* file;
  std::size_t line;
  std::size_t column;
  const char* messagePart;
};

TEST(TrcReader, MalformedFilesGiveLineAndColumn) {
  const Malformed cases[] = {
      {"bad_number.trc", 8, 17, "expected a number"},
      {"bad_short_row.trc", 8, 34, "expected 11"},
      {"bad_extra_field.trc", 7, 58, "unexpected field"},
      {"bad_units.trc", 3, 11, "Units"},
      {"bad_no_pathfiletype.trc", 1, 1, "PathFileType"},
      {"bad_names.trc", 4, 22, "NumMarkers is 4"},
      {"bad_time.trc", 7, 3, "Time"},
      {"bad_frame.trc", 7, 1, "Frame#"},
      {"bad_too_many_markers.trc", 3, 9, "capacity"},
  };
  for (const Malformed& c : cases) {
    TrcReader reader;
    const ReadAll r = readAll(reader, kFixtures + c.file);
    const Status failed = r.openStatus != Status::kOk ? r.openStatus : r.endStatus;
    EXPECT_EQ(failed, Status::kParseError) << c.file;
    const TrcError& e = reader.error();
    EXPECT_EQ(e.line, c.line) << c.file << ": " << e.format();
    EXPECT_EQ(e.column, c.column) << c.file << ": " << e.format();
    EXPECT_NE(e.message.find(c.messagePart), std::string::npos) << c.file << ": " << e.format();
    const std::string expectedPrefix = kFixtures + c.file + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ";
    EXPECT_EQ(e.format().rfind(expectedPrefix, 0), 0u) << e.format();
    // A failed reader stays failed.
    MarkerFrame frame;
    EXPECT_EQ(reader.next(&frame), Status::kParseError);
  }
}

TEST(TrcReader, MissingFileIsNotFound) {
  TrcReader reader;
  EXPECT_EQ(reader.open("tests/port_trc/fixtures/does_not_exist.trc"), Status::kNotFound);
}

TEST(TrcReader, StreamsWithoutLoadingTheWholeFile) {
  // A stream that is never complete: the reader returns frames as rows arrive.
  std::stringstream s;
  s << "PathFileType\t4\t(X/Y/Z)\tlive.trc\nDataRate\tNumMarkers\tUnits\n30\t1\tm\nFrame#\tTime\tA\n\t\tX1\tY1\tZ1\n";
  TrcReader reader;
  ASSERT_EQ(reader.open(s, "live.trc"), Status::kOk) << reader.error().format();
  MarkerFrame frame;
  s << "1\t0\t1\t2\t3\n";
  ASSERT_EQ(reader.next(&frame), Status::kOk) << reader.error().format();
  EXPECT_DOUBLE_EQ(frame.markers[0].z, 3.0);
  EXPECT_EQ(reader.framesRead(), 1u);
}

TEST(TrcReader, SpaceSeparatedRowsNeedNanForMissing) {
  std::istringstream s(
      "PathFileType 4 (X/Y/Z) s.trc\nDataRate NumMarkers Units\n60 2 mm\nFrame# Time A B\nX1 Y1 Z1 X2 Y2 Z2\n"
      "1 0.0 1 2 3 nan nan nan\n2 0.5 4 5 6 7 8 9\n");
  TrcReader reader;
  ASSERT_EQ(reader.open(s, "s.trc"), Status::kOk) << reader.error().format();
  MarkerFrame frame;
  ASSERT_EQ(reader.next(&frame), Status::kOk) << reader.error().format();
  EXPECT_FALSE(frame.valid[1]);
  ASSERT_EQ(reader.next(&frame), Status::kOk);
  EXPECT_NEAR(frame.markers[1].z, 0.009, 1e-15);
  EXPECT_EQ(reader.next(&frame), Status::kNotFound);
}

}  // namespace
}  // namespace namo::port::host
