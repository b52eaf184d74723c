// GoogleTest main for every project test: a failed NAMO_ASSERT inside core/
// becomes a test failure at the assert's file and line.
#include <gtest/gtest.h>

#include "core/common/assert.hpp"

namespace {
void failTest(const char* expression, const char* file, int line) {
  ADD_FAILURE_AT(file, line) << "NAMO_ASSERT(" << expression << ") failed";
}
}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  namo::common::setAssertHandler(&failTest);
  return RUN_ALL_TESTS();
}
