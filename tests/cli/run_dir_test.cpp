// sim_host/sim/run_dir: the readers of a run directory accept exactly what
// their writers write, and refuse anything else naming the file and line.
#include "sim_host/sim/run_dir.hpp"

#include "sim_host/sim/run.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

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

// Every fault `namo sim` writes into run.txt reads back, so every faulty run
// can be replayed (grip-slip's hyphen was once refused: "expected a fault
// name").
TEST(RunDir, EveryFaultNameOfNamoSimReadsBackFromRunTxt) {
  for (int f = 0; f <= static_cast<int>(SimFault::kRegrip); ++f) {
    const SimFault fault = static_cast<SimFault>(f);
    RunInfo back;
    std::string error;
    ASSERT_TRUE(parseRunInfo(formatRunInfo(RunInfo{7, true, toString(fault)}), &back, &error)) << error;
    EXPECT_EQ(back.fault, toString(fault));
    if (fault != SimFault::kNone) {
      EXPECT_EQ(parseFaultName(back.fault), fault);
    }
  }
}

// The run directory's scene.json keeps the input's meshes (copied into
// meshes/), poses, friction and the stool the loader left fixed: read back
// from the directory, it is the scene the run loaded.
TEST(RunDir, SceneWithMeshesLoadsFromTheRunDirectoryAsItsInputDid) {
  const std::string input = "data/scenes/two_doors_stool_chair_mesh.scene.json";
  auto scene = std::make_unique<planner::Scene>();
  std::vector<port::host::ObjectExtras> extras;
  std::string error;
  ASSERT_TRUE(port::host::loadSceneFile(input, *scene, error, {}, &extras)) << error;
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("namo_run_dir_test_" + std::to_string(static_cast<long>(::getpid())) + "/"))
                              .string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(writeRunScene(dir, *scene, extras, &error)) << error;
  auto back = std::make_unique<planner::Scene>();
  std::vector<port::host::ObjectExtras> backExtras;
  ASSERT_TRUE(port::host::loadSceneFile(dir + "scene.json", *back, error, {}, &backExtras)) << error;
  EXPECT_EQ(port::host::sceneToJson(*back), port::host::sceneToJson(*scene));
  ASSERT_EQ(backExtras.size(), extras.size());
  int meshes = 0;
  for (std::size_t i = 0; i < extras.size(); ++i) {
    SCOPED_TRACE(scene->objects[i].id.text);
    EXPECT_EQ(backExtras[i].mesh.empty(), extras[i].mesh.empty());
    EXPECT_EQ(backExtras[i].leftFixed, extras[i].leftFixed);
    EXPECT_EQ(backExtras[i].friction, extras[i].friction);
    EXPECT_EQ(backExtras[i].T_world_model.x, extras[i].T_world_model.x);
    EXPECT_EQ(backExtras[i].T_world_model.yaw, extras[i].T_world_model.yaw);
    ASSERT_EQ(backExtras[i].vertices_model.size(), extras[i].vertices_model.size());
    if (extras[i].mesh.empty()) continue;
    ++meshes;
    EXPECT_EQ(backExtras[i].meshPath.rfind(dir + "meshes/", 0), 0u) << backExtras[i].meshPath;
  }
  EXPECT_GE(meshes, 2);  // the chair and the stool
  std::filesystem::remove_all(dir);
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
