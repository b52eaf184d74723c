// The files of a `namo sim` run directory that `namo replay` reads, and
// their strict readers: run.txt (seed, noise, fault), hash.txt (the live
// hash), sensors.log (the robot's sensors per tick, hex floats), plus the
// scene (scene.json) and the tracker recording (run.trc) through their own
// readers. A malformed file is bad input named with its line, never a
// replay that "differs". The sensor line writer lives here too, so the
// format has one definition.
#pragma once

#include <cstdint>
#include <istream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/status.hpp"
#include "core/planner/scene.hpp"
#include "port/host/scene_io.hpp"
#include "port/robot_io.hpp"

namespace namo::sim_host {

// run.txt: "seed N" (decimal, required), "noise 0|1", "fault NAME",
// "balancer 0|1" (the executive's ZMP balancer; 1 when absent), "plant
// mujoco|kinematic" (what moved the world; the replay needs no plant).
struct RunInfo {
  std::uint64_t seed = 0;
  bool noise = true;
  std::string fault = "none";
  bool balancer = true;
  std::string plant = "kinematic";
};
[[nodiscard]] bool parseRunInfo(std::string_view text, RunInfo* info, std::string* error);
[[nodiscard]] std::string formatRunInfo(const RunInfo& info);

// hash.txt: "0x" and 16 hex digits, one line.
[[nodiscard]] bool parseRunHash(std::string_view text, std::uint64_t* hash, std::string* error);
[[nodiscard]] std::string formatRunHash(std::uint64_t hash);

// sensors.log: one line per tick, "TIME_US JOINTS" then every value in %a:
// the joint angles and velocities, the foot and then the wrist wrenches
// (left, right; force then torque), the IMU's gyro and accelerometer, the
// grip forces (left, right).
[[nodiscard]] std::string formatSensorLine(const port::RobotSensors& s);
// kParseError when the line is not exactly one such record.
[[nodiscard]] common::Status parseSensorLine(std::string_view line, port::RobotSensors* s);

// What a run directory holds, read and checked whole before a replay.
struct RunDirectory {
  std::unique_ptr<planner::Scene> scene = std::make_unique<planner::Scene>();
  std::vector<port::host::ObjectExtras> extras;  // one per object: meshes (scene.json's meshes/ copies)
  RunInfo info;
  std::uint64_t liveHash = 0;
  std::size_t sensorLines = 0;
  std::size_t trcFrames = 0;
};

// The files' contents (the fuzz harness passes them in memory). `dir`
// prefixes messages: "RUN/run.txt:2: seed: expected a decimal number, got 'banana'".
struct RunFiles {
  std::string_view scene;
  std::string_view runText;
  std::string_view hashText;
  std::istream* sensors = nullptr;
  std::istream* trc = nullptr;
};
[[nodiscard]] bool checkRunFiles(const RunFiles& files, const std::string& dir, RunDirectory* out,
                                 std::string* error);
// RUN_DIR/scene.json for the scene as loaded with its extras: every mesh
// copied byte for byte into RUN_DIR/meshes/ (one file per distinct source,
// named as it was, an object index in front when two sources share a name)
// and referred to there, so the run directory plans and replays as the
// input did wherever it is moved. dir ends in '/'.
[[nodiscard]] bool writeRunScene(const std::string& dir, const planner::Scene& scene,
                                 const std::vector<port::host::ObjectExtras>& extras, std::string* error);
// Reads RUN_DIR's files and checks them with checkRunFiles.
[[nodiscard]] bool loadRunDirectory(const std::string& dir, RunDirectory* out, std::string* error);

}  // namespace namo::sim_host
