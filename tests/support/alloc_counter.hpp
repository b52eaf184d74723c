// Counts heap allocations made on this thread while a scope is open, so
// tests can assert that planning, perception or control allocates nothing.
// Works by interposing malloc/calloc/realloc and operator new in the test
// binary (libccd's shared library calls are counted too). Under ASan the
// sanitizer owns malloc: counting is unavailable and tests skip.
#pragma once

#include <cstddef>

namespace namo::test {

// True where counting works (not under a sanitizer).
[[nodiscard]] bool allocationCountingAvailable();

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  // Allocations since construction on this thread.
  [[nodiscard]] std::size_t count() const;

 private:
  std::size_t m_start;
};

}  // namespace namo::test

// Skips the current test when counting is unavailable.
#define NAMO_REQUIRE_ALLOCATION_COUNTING()                                   \
  do {                                                                       \
    if (!::namo::test::allocationCountingAvailable())                        \
      GTEST_SKIP() << "allocation counting unavailable under sanitizers";    \
  } while (0)
