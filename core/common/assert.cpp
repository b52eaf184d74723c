#include "core/common/assert.hpp"

namespace namo::common {
namespace {

void defaultHandler(const char*, const char*, int) { __builtin_trap(); }

AssertHandler g_handler = &defaultHandler;

}  // namespace

AssertHandler setAssertHandler(AssertHandler handler) {
  AssertHandler previous = g_handler;
  g_handler = handler != nullptr ? handler : &defaultHandler;
  return previous;
}

void assertFailed(const char* expression, const char* file, int line) {
  g_handler(expression, file, line);
}

}  // namespace namo::common
