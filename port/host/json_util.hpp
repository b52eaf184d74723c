// Helpers shared by the host's JSON readers (scene_io, plan_io): file I/O,
// parsing with line/column messages, field-path failures.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace namo::port::host::json_util {

// Thrown inside the readers only, caught at their public entry points.
class Failure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& message);

// "a string", "an array", ... for messages.
[[nodiscard]] std::string typeName(const nlohmann::json& v);

// Parses JSON; on error `message` reads "line L, column C: malformed JSON (...)".
[[nodiscard]] bool parseText(std::string_view text, nlohmann::json& out, std::string& message);

[[nodiscard]] bool readFile(const std::string& path, std::string& text, std::string& error);
// Atomically (port/host/atomic_file.hpp).
[[nodiscard]] bool writeFile(const std::string& path, const std::string& text, std::string& error);

}  // namespace namo::port::host::json_util
