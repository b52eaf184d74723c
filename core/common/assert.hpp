// Invariant checks for core/. A failed NAMO_ASSERT calls the installed hook:
// firmware installs one that logs and halts, tests install one that turns the
// failure into a test failure (tests/support). Checks stay on in release:
// they guard against programming errors, never against bad input, which is
// reported through Status instead.
#pragma once

namespace namo::common {

// Called with the failed expression and its location. If it returns, the
// calling code continues on a defined fallback path where one exists.
using AssertHandler = void (*)(const char* expression, const char* file, int line);

// Installs handler (nullptr restores the default, which traps) and returns the
// previous one.
AssertHandler setAssertHandler(AssertHandler handler);

void assertFailed(const char* expression, const char* file, int line);

}  // namespace namo::common

#define NAMO_ASSERT(cond)                                            \
  do {                                                               \
    if (!(cond)) ::namo::common::assertFailed(#cond, __FILE__, __LINE__); \
  } while (0)
