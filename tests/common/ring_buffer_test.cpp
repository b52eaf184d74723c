#include "core/common/ring_buffer.hpp"

#include <gtest/gtest.h>

namespace namo::common {
namespace {

TEST(RingBuffer, FifoAcrossWrapAround) {
  RingBuffer<int, 3> rb;
  int out = 0;
  for (int round = 0; round < 5; ++round) {
    ASSERT_EQ(rb.push(round), Status::kOk);
    ASSERT_EQ(rb.push(round + 10), Status::kOk);
    ASSERT_EQ(rb.pop(&out), Status::kOk);
    EXPECT_EQ(out, round);
    ASSERT_EQ(rb.pop(&out), Status::kOk);
    EXPECT_EQ(out, round + 10);
  }
  EXPECT_EQ(rb.pop(&out), Status::kNotFound);
}

TEST(RingBuffer, FullRefusesButOverwriteDropsOldest) {
  RingBuffer<int, 2> rb;
  ASSERT_EQ(rb.push(1), Status::kOk);
  ASSERT_EQ(rb.push(2), Status::kOk);
  EXPECT_EQ(rb.push(3), Status::kCapacityExceeded);
  EXPECT_EQ(rb[0], 1);
  rb.pushOverwrite(3);
  EXPECT_EQ(rb.size(), 2u);
  EXPECT_EQ(rb[0], 2);
  EXPECT_EQ(rb[1], 3);
}

}  // namespace
}  // namespace namo::common
