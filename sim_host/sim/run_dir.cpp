#include "sim_host/sim/run_dir.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/perception/marker_frame.hpp"
#include "port/host/atomic_file.hpp"
#include "port/host/scene_io.hpp"
#include "port/host/text.hpp"
#include "port/host/trc_reader.hpp"

namespace namo::sim_host {

namespace {

using port::host::inQuotes;

// Splits off the next space-separated token of `rest`.
std::string_view nextToken(std::string_view* rest) {
  const auto space = [&](std::size_t k) {
    const char c = (*rest)[k];
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
  };
  std::size_t i = 0;
  while (i < rest->size() && space(i)) ++i;
  std::size_t j = i;
  while (j < rest->size() && !space(j)) ++j;
  const std::string_view t = rest->substr(i, j - i);
  *rest = rest->substr(j);
  return t;
}

bool parseUnsigned(std::string_view t, int base, std::uint64_t* out) {
  if (t.empty() || t.size() > 20) return false;
  std::uint64_t v = 0;
  for (const char c : t) {
    int d = -1;
    if (c >= '0' && c <= '9') d = c - '0';
    if (base == 16 && c >= 'a' && c <= 'f') d = c - 'a' + 10;
    if (base == 16 && c >= 'A' && c <= 'F') d = c - 'A' + 10;
    if (d < 0) return false;
    const auto b = static_cast<std::uint64_t>(base);
    const auto dd = static_cast<std::uint64_t>(d);
    if (v > (UINT64_MAX - dd) / b) return false;  // overflow
    v = v * b + dd;
  }
  *out = v;
  return true;
}

bool parseDouble(std::string_view t, double* out) {
  if (t.empty() || t.size() > 64) return false;
  const std::string s(t);
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

bool readWhole(const std::string& path, std::string* text, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  *text = ss.str();
  return true;
}

}  // namespace

bool parseRunInfo(std::string_view text, RunInfo* info, std::string* error) {
  *info = RunInfo{};
  bool haveSeed = false;
  std::size_t lineNo = 0;
  while (!text.empty()) {
    ++lineNo;
    const std::size_t nl = text.find('\n');
    std::string_view rest = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    const std::string_view key = nextToken(&rest);
    const std::string_view value = nextToken(&rest);
    const std::string where = std::to_string(lineNo) + ": ";
    if (key.empty()) continue;
    if (!nextToken(&rest).empty()) {
      *error = where + "expected KEY VALUE, got more after " + inQuotes(value);
      return false;
    }
    if (key == "seed") {
      if (!parseUnsigned(value, 10, &info->seed)) {
        *error = where + "seed: expected a decimal number below 2^64, got " + inQuotes(value);
        return false;
      }
      haveSeed = true;
    } else if (key == "noise") {
      if (value != "0" && value != "1") {
        *error = where + "noise: expected 0 or 1, got " + inQuotes(value);
        return false;
      }
      info->noise = value == "1";
    } else if (key == "fault") {
      bool word = !value.empty() && value.size() <= 32;
      for (const char c : value) word = word && ((c >= 'a' && c <= 'z') || c == '_' || c == '-');
      if (!word) {
        *error = where + "fault: expected a fault name, got " + inQuotes(value);
        return false;
      }
      info->fault = std::string(value);
    } else if (key == "balancer") {
      if (value != "0" && value != "1") {
        *error = where + "balancer: expected 0 or 1, got " + inQuotes(value);
        return false;
      }
      info->balancer = value == "1";
    } else if (key == "plant") {
      if (value != "mujoco" && value != "kinematic") {
        *error = where + "plant: expected mujoco or kinematic, got " + inQuotes(value);
        return false;
      }
      info->plant = std::string(value);
    } else {
      *error = where + "unknown key " + inQuotes(key) + " (expected seed, noise, fault, balancer, plant)";
      return false;
    }
  }
  if (!haveSeed) {
    *error = "no seed line";
    return false;
  }
  return true;
}

std::string formatRunInfo(const RunInfo& info) {
  return "seed " + std::to_string(info.seed) + "\nnoise " + (info.noise ? "1" : "0") + "\nfault " + info.fault +
         "\nbalancer " + (info.balancer ? "1" : "0") + "\nplant " + info.plant + "\n";
}

bool parseRunHash(std::string_view text, std::uint64_t* hash, std::string* error) {
  std::string_view rest = text;
  const std::string_view t = nextToken(&rest);
  if (t.size() != 18 || t.substr(0, 2) != "0x" || !parseUnsigned(t.substr(2), 16, hash) || !nextToken(&rest).empty()) {
    *error = "1: expected 0x and 16 hex digits, got " + inQuotes(text.substr(0, text.find('\n')));
    return false;
  }
  return true;
}

std::string formatRunHash(std::uint64_t hash) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%016" PRIx64 "\n", hash);
  return buf;
}

namespace {

// Every value of a sensor record after the time and joint count, in file
// order: angles, velocities, foot wrenches, wrist wrenches, IMU, grips.
template <class Sensors, class Visit>
void forEachValue(Sensors& s, Visit&& visit) {
  for (std::size_t i = 0; i < s.jointCount; ++i) visit(s.jointAngle_rad[i]);
  for (std::size_t i = 0; i < s.jointCount; ++i) visit(s.jointVelocity_rad_s[i]);
  for (auto* wrenches : {&s.foot, &s.wrist}) {
    for (auto& w : *wrenches) {
      for (int k = 0; k < 3; ++k) visit(w.force_N[k]);
      for (int k = 0; k < 3; ++k) visit(w.torque_Nm[k]);
    }
  }
  for (int k = 0; k < 3; ++k) visit(s.imu.gyro_rad_s[k]);
  for (int k = 0; k < 3; ++k) visit(s.imu.accel_m_s2[k]);
  for (auto& g : s.gripForce_N) visit(g);
}

}  // namespace

std::string formatSensorLine(const port::RobotSensors& s) {
  std::string out = std::to_string(s.timeUs) + " " + std::to_string(s.jointCount);
  char buf[40];
  port::RobotSensors copy = s;
  if (copy.jointCount > port::kMaxJoints) copy.jointCount = port::kMaxJoints;
  forEachValue(copy, [&](double v) {
    std::snprintf(buf, sizeof buf, " %a", v);
    out += buf;
  });
  out += "\n";
  return out;
}

common::Status parseSensorLine(std::string_view line, port::RobotSensors* s) {
  *s = port::RobotSensors{};
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  std::string_view rest = line;
  std::string_view t = nextToken(&rest);
  const bool negative = !t.empty() && t.front() == '-';
  std::uint64_t u = 0;
  if (!parseUnsigned(negative ? t.substr(1) : t, 10, &u) || u > static_cast<std::uint64_t>(INT64_MAX)) {
    return common::Status::kParseError;
  }
  s->timeUs = negative ? -static_cast<std::int64_t>(u) : static_cast<std::int64_t>(u);
  if (!parseUnsigned(nextToken(&rest), 10, &u) || u > port::kMaxJoints) return common::Status::kParseError;
  s->jointCount = static_cast<std::size_t>(u);
  bool ok = true;
  forEachValue(*s, [&](double& v) { ok = ok && parseDouble(nextToken(&rest), &v); });
  if (!ok || !nextToken(&rest).empty()) return common::Status::kParseError;
  return common::Status::kOk;
}

bool checkRunFiles(const RunFiles& files, const std::string& dir, RunDirectory* out, std::string* error) {
  const std::string d = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  if (!port::host::parseScene(files.scene, *out->scene, *error, {}, d + "scene.json", &out->extras)) return false;
  std::string why;
  if (!parseRunInfo(files.runText, &out->info, &why)) {
    *error = d + "run.txt:" + why;
    return false;
  }
  if (!parseRunHash(files.hashText, &out->liveHash, &why)) {
    *error = d + "hash.txt:" + why;
    return false;
  }
  out->sensorLines = 0;
  if (files.sensors != nullptr) {
    std::string line;
    port::RobotSensors s;
    while (std::getline(*files.sensors, line)) {
      ++out->sensorLines;
      if (parseSensorLine(line, &s) != common::Status::kOk) {
        *error = d + "sensors.log:" + std::to_string(out->sensorLines) + ": not a sensor record (" +
                 port::host::printable(line) + ")";
        return false;
      }
    }
  }
  if (out->sensorLines == 0) {
    *error = d + "sensors.log: no sensor records";
    return false;
  }
  out->trcFrames = 0;
  if (files.trc != nullptr) {
    port::host::TrcReader reader;
    auto frame = std::make_unique<perception::MarkerFrame>();
    common::Status s = reader.open(*files.trc, d + "run.trc");
    while (s == common::Status::kOk && (s = reader.next(frame.get())) == common::Status::kOk) ++out->trcFrames;
    if (s != common::Status::kNotFound) {
      const port::host::TrcError& e = reader.error();
      *error = e.line == 0 ? d + "run.trc: " + e.message : e.format();
      return false;
    }
  }
  return true;
}

bool writeRunScene(const std::string& dir, const planner::Scene& scene,
                   const std::vector<port::host::ObjectExtras>& extras, std::string* error) {
  std::vector<port::host::ObjectExtras> written = extras;
  std::map<std::string, std::string> copyOf;  // source path -> name in meshes/
  std::set<std::string> names;
  for (std::size_t i = 0; i < written.size(); ++i) {
    port::host::ObjectExtras& x = written[i];
    if (x.mesh.empty()) continue;
    auto it = copyOf.find(x.meshPath);
    if (it == copyOf.end()) {
      std::string name = std::filesystem::path(x.meshPath).filename().string();
      while (!names.insert(name).second) name = std::to_string(i) + "_" + name;
      std::string bytes;
      if (!readWhole(x.meshPath, &bytes, error)) return false;
      std::error_code ec;
      std::filesystem::create_directories(dir + "meshes", ec);
      if (!port::host::writeFileAtomically(dir + "meshes/" + name, bytes, *error)) return false;
      it = copyOf.emplace(x.meshPath, name).first;
    }
    x.mesh = "meshes/" + it->second;
  }
  return port::host::writeFileAtomically(dir + "scene.json", port::host::sceneToJson(scene, written), *error);
}

bool loadRunDirectory(const std::string& dir, RunDirectory* out, std::string* error) {
  const std::string d = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  std::string scene;
  std::string runText;
  std::string hashText;
  if (!readWhole(d + "scene.json", &scene, error) || !readWhole(d + "run.txt", &runText, error) ||
      !readWhole(d + "hash.txt", &hashText, error)) {
    return false;
  }
  std::ifstream sensors(d + "sensors.log", std::ios::binary);
  std::ifstream trc(d + "run.trc", std::ios::binary);
  if (!sensors || !trc) {
    *error = d + (!sensors ? "sensors.log" : "run.trc") + ": cannot open";
    return false;
  }
  RunFiles files{scene, runText, hashText, &sensors, &trc};
  return checkRunFiles(files, dir, out, error);
}

}  // namespace namo::sim_host
