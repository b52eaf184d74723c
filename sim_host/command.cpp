#include "sim_host/command.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "port/host/text.hpp"

namespace namo::sim_host {

namespace {
int g_exitCode = kExitOk;
}  // namespace

void setExitCode(int code) { g_exitCode = code; }
int exitCode() { return g_exitCode; }

void reportError(std::string_view subcommand, std::string_view what) {
  std::fprintf(stderr, "namo%s%.*s: error: %.*s\n", subcommand.empty() ? "" : " ",
               static_cast<int>(subcommand.size()), subcommand.data(), static_cast<int>(what.size()), what.data());
}

void fail(std::string_view subcommand, int code, std::string_view what) {
  reportError(subcommand, what);
  setExitCode(code);
}

void describeExitCodes(CLI::App* subcommand) { subcommand->footer(kExitCodeHelp); }

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::string rangeText(double lo, double hi) { return "[" + number(lo) + ", " + number(hi) + "]"; }

CLI::Validator finiteIn(double lo, double hi) {
  const std::string range = rangeText(lo, hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || v < lo || v > hi) {
          return port::host::inQuotes(text) + " is not a number in " + range;
        }
        return "";
      },
      range);
}

CLI::Validator integerIn(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || v < lo || v > hi) {
          return port::host::inQuotes(text) + " is not an integer in " + range;
        }
        return "";
      },
      range);
}

bool sameFile(const std::string& output, const std::string& input) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(output, ec) && fs::exists(input, ec)) return fs::equivalent(output, input, ec);
  const fs::path a = fs::weakly_canonical(output, ec);
  if (ec) return false;
  const fs::path b = fs::weakly_canonical(input, ec);
  return !ec && a == b;
}

}  // namespace namo::sim_host
