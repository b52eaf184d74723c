#include "port/host/json_util.hpp"

#include "port/host/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace namo::port::host::json_util {

void fail(const std::string& message) { throw Failure(message); }

std::string typeName(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

namespace {

void lineColumn(std::string_view text, std::size_t byte, std::size_t* line, std::size_t* column) {
  // nlohmann reports the 1-based position of the last byte read.
  std::size_t l = 1;
  std::size_t c = 1;
  const std::size_t end = byte == 0 ? 0 : (byte - 1 < text.size() ? byte - 1 : text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++l;
      c = 1;
    } else {
      ++c;
    }
  }
  *line = l;
  *column = c;
}

}  // namespace

bool parseText(std::string_view text, nlohmann::json& out, std::string& message) {
  try {
    out = nlohmann::json::parse(text.begin(), text.end());
    return true;
  } catch (const nlohmann::json::parse_error& e) {
    std::size_t line = 0;
    std::size_t column = 0;
    lineColumn(text, e.byte, &line, &column);
    // e.what() is "[json.exception.parse_error.101] parse error at line ..., column ...: <why>".
    std::string why = e.what();
    const auto colon = why.find(": ");
    if (colon != std::string::npos) why = why.substr(colon + 2);
    message = "line " + std::to_string(line) + ", column " + std::to_string(column) + ": malformed JSON (" + why + ")";
    return false;
  } catch (const nlohmann::json::exception& e) {
    // Number overflow (1e400) and similar.
    std::string why = e.what();
    const auto bracket = why.find("] ");
    if (bracket != std::string::npos) why = why.substr(bracket + 2);
    message = "malformed JSON: " + why;
    return false;
  }
}

bool readFile(const std::string& path, std::string& text, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open (" + std::strerror(errno) + ")";
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  text = ss.str();
  return true;
}

bool writeFile(const std::string& path, const std::string& text, std::string& error) {
  return writeFileAtomically(path, text, error);
}

}  // namespace namo::port::host::json_util
