// libFuzzer target for the run-directory readers `namo replay` checks a run
// with before replaying it (sim_host/sim/run_dir): scene.json, run.txt,
// hash.txt, sensors.log and run.trc. The input is the directory as one
// text, each file after a line "@@@ NAME" (files missing from it are
// empty). Any bytes must give a checked run or a message naming the file,
// never a crash or a hang; accepted run.txt, hash.txt and sensor lines must
// write back to what they read.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "sim_host/sim/run_dir.hpp"

namespace {

// The text after "@@@ NAME\n" up to the next "\n@@@ " (or the end).
std::string_view section(std::string_view all, std::string_view name) {
  const std::string header = "@@@ " + std::string(name) + "\n";
  std::size_t at = 0;
  if (all.substr(0, header.size()) == header) {
    at = header.size();
  } else {
    at = all.find("\n" + header);
    if (at == std::string_view::npos) return {};
    at += 1 + header.size();
  }
  const std::size_t end = all.find("\n@@@ ", at);
  return all.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace namo::sim_host;
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  std::istringstream sensors{std::string(section(all, "sensors.log"))};
  std::istringstream trc{std::string(section(all, "run.trc"))};
  RunFiles files{section(all, "scene.json"), section(all, "run.txt"), section(all, "hash.txt"), &sensors, &trc};
  RunDirectory run;
  std::string error;
  if (!checkRunFiles(files, "fuzz", &run, &error)) {
    if (error.rfind("fuzz/", 0) != 0) __builtin_trap();  // every refusal names its file
    return 0;
  }
  RunInfo info;
  std::string why;
  if (!parseRunInfo(formatRunInfo(run.info), &info, &why) || info.seed != run.info.seed ||
      info.noise != run.info.noise || info.fault != run.info.fault) {
    __builtin_trap();
  }
  std::uint64_t hash = 0;
  if (!parseRunHash(formatRunHash(run.liveHash), &hash, &why) || hash != run.liveHash) __builtin_trap();
  std::istringstream lines{std::string(section(all, "sensors.log"))};
  std::string line;
  namo::port::RobotSensors s;
  namo::port::RobotSensors t;
  while (std::getline(lines, line)) {
    if (parseSensorLine(line, &s) != namo::common::Status::kOk) __builtin_trap();
    if (parseSensorLine(formatSensorLine(s), &t) != namo::common::Status::kOk) __builtin_trap();
    if (formatSensorLine(t) != formatSensorLine(s)) __builtin_trap();
  }
  return 0;
}
