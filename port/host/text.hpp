// Text for messages and JSON output, safe for any bytes: user input echoed
// in an error (an id, a flag value, a token) is cut to a readable length and
// its control and non-UTF-8 bytes are shown as \xNN; strings written into
// JSON never make the writer throw.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace namo::port::host {

// Longest echo of a user value in a message, in bytes before escaping.
inline constexpr std::size_t kMaxEchoBytes = 40;

// `text` for a message: printable ASCII and valid UTF-8 kept, every other
// byte as \xNN, cut after `maxBytes` input bytes with "... (N bytes)".
[[nodiscard]] std::string printable(std::string_view text, std::size_t maxBytes = kMaxEchoBytes);

// printable() in single quotes: 'chair', 'a\x01b', 'aaaa... (1048576 bytes)'.
[[nodiscard]] std::string inQuotes(std::string_view text, std::size_t maxBytes = kMaxEchoBytes);

// True when `text` is well-formed UTF-8 (no overlong forms, no surrogates).
[[nodiscard]] bool isValidUtf8(std::string_view text);

// A JSON string literal with quotes and escapes; bytes that are not valid
// UTF-8 become U+FFFD (the writer never throws).
[[nodiscard]] std::string jsonString(std::string_view text);

}  // namespace namo::port::host
