// sim_host/sim/run_dir: the readers of a run directory accept exactly what
// their writers write, and refuse anything else naming the file and line.
#include "sim_host/sim/run_dir.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>
#include <string>

namespace namo::sim_host {
namespace {

TEST(RunDir, RunInfoRoundTripsAndRefusesWhatItDoesNotKnow) {
  RunInfo info{18446744073709551615ull, false, "slip"};
  RunInfo back;
  std::string error;
  ASSERT_TRUE(parseRunInfo(formatRunInfo(info), &back, &error)) << error;
  EXPECT_EQ(back.seed, info.seed);
  EXPECT_FALSE(back.noise);
  EXPECT_EQ(back.fault, "slip");
  EXPECT_FALSE(parseRunInfo("seed banana\n", &back, &error));
  EXPECT_EQ(error, "1: seed: expected a decimal number below 2^64, got 'banana'");
  EXPECT_FALSE(parseRunInfo("seed 18446744073709551616\n", &back, &error));  // 2^64
  EXPECT_FALSE(parseRunInfo("seed -1\n", &back, &error));
  EXPECT_FALSE(parseRunInfo("noise 1\n", &back, &error));
  EXPECT_EQ(error, "no seed line");
  EXPECT_FALSE(parseRunInfo("seed 1\nnoise 2\n", &back, &error));
  EXPECT_EQ(error, "2: noise: expected 0 or 1, got '2'");
  EXPECT_FALSE(parseRunInfo("seed 1 2\n", &back, &error));
  EXPECT_FALSE(parseRunInfo("seed 1\ncolour red\n", &back, &error));
}

TEST(RunDir, HashIsSixteenHexDigits) {
  std::uint64_t h = 0;
  std::string error;
  ASSERT_TRUE(parseRunHash(formatRunHash(0xcbde1f70da12e283ull), &h, &error)) << error;
  EXPECT_EQ(h, 0xcbde1f70da12e283ull);
  EXPECT_FALSE(parseRunHash("0xcbde1f70da12e28\n", &h, &error));   // 15 digits
  EXPECT_FALSE(parseRunHash("cbde1f70da12e283ab\n", &h, &error));  // no 0x
  EXPECT_FALSE(parseRunHash("0xcbde1f70da12e283 extra\n", &h, &error));
  EXPECT_FALSE(parseRunHash("", &h, &error));
}

TEST(RunDir, SensorLinesRoundTripExactly) {
  port::RobotSensors s;
  s.timeUs = 123456;
  s.jointCount = 3;
  s.jointAngle_rad[0] = 0.1;
  s.jointAngle_rad[1] = -1.0 / 3.0;
  s.jointVelocity_rad_s[2] = 1e-300;
  s.foot[1].force_N[2] = 412.25;
  s.imu.gyro_rad_s[2] = 3.141592653589793;
  s.gripForce_N[0] = -0.0;
  port::RobotSensors t;
  const std::string line = formatSensorLine(s);
  ASSERT_EQ(parseSensorLine(line, &t), common::Status::kOk) << line;
  EXPECT_EQ(formatSensorLine(t), line);
  EXPECT_EQ(t.jointAngle_rad[1], s.jointAngle_rad[1]);
  EXPECT_EQ(parseSensorLine("12 x y z", &t), common::Status::kParseError);
  EXPECT_EQ(parseSensorLine(line.substr(0, line.rfind(' ')), &t), common::Status::kParseError);  // a value short
  EXPECT_EQ(parseSensorLine(line.substr(0, line.size() - 1) + " 0x1p+0", &t), common::Status::kParseError);
  EXPECT_EQ(parseSensorLine("0 99999", &t), common::Status::kParseError);  // more joints than the port has
}

TEST(RunDir, AMissingSeedInAWholeDirectoryIsNamedWithItsFile) {
  port::RobotSensors zero;
  std::istringstream sensors(formatSensorLine(zero));
  RunFiles files{R"({"namo_scene": 1, "name": "n", "bounds": [0, 0, 5, 5],
                     "robot": {"pose": [1, 1, 0]}, "goal": [4, 4], "objects": []})",
                 "noise 1\n", "0x0000000000000001\n", &sensors, nullptr};
  RunDirectory run;
  std::string error;
  EXPECT_FALSE(checkRunFiles(files, "RUN", &run, &error));
  EXPECT_EQ(error, "RUN/run.txt:no seed line");
  files.runText = "seed 7\n";
  EXPECT_TRUE(checkRunFiles(files, "RUN", &run, &error)) << error;
  EXPECT_EQ(run.info.seed, 7u);
  EXPECT_EQ(run.sensorLines, 1u);
}

}  // namespace
}  // namespace namo::sim_host
