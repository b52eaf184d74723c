#include "tests/support/alloc_counter.hpp"

#include <cstdlib>
#include <new>

namespace {
thread_local std::size_t t_allocations = 0;
thread_local int t_active = 0;
}  // namespace

#if defined(NAMO_SANITIZED) || defined(__SANITIZE_ADDRESS__)

namespace namo::test {
bool allocationCountingAvailable() { return false; }
AllocationCounter::AllocationCounter() : m_start(0) {}
AllocationCounter::~AllocationCounter() = default;
std::size_t AllocationCounter::count() const { return 0; }
}  // namespace namo::test

#else

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  if (t_active > 0) ++t_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  if (t_active > 0) ++t_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  if (t_active > 0) ++t_allocations;
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}

// operator new goes through malloc in libstdc++, but a test binary may be
// linked against one that does not: count here too, once.
void* operator new(std::size_t size) {
  void* p = __libc_malloc(size == 0 ? 1 : size);
  if (t_active > 0) ++t_allocations;
  if (p == nullptr) std::abort();
  return p;
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }

namespace namo::test {
bool allocationCountingAvailable() { return true; }
AllocationCounter::AllocationCounter() : m_start(t_allocations) { ++t_active; }
AllocationCounter::~AllocationCounter() { --t_active; }
std::size_t AllocationCounter::count() const { return t_allocations - m_start; }
}  // namespace namo::test

#endif
