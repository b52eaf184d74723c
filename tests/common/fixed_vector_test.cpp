#include "core/common/fixed_vector.hpp"

#include <gtest/gtest.h>

namespace namo::common {
namespace {

// An algorithm written against the capacity-free base.
int sum(const VectorBase<int>& v) {
  int s = 0;
  for (int x : v) s += x;
  return s;
}

TEST(FixedVector, PushUntilFullThenRefusesWithoutChange) {
  FixedVector<int, 3> v;
  EXPECT_EQ(v.pushBack(1), Status::kOk);
  EXPECT_EQ(v.pushBack(2), Status::kOk);
  EXPECT_EQ(v.pushBack(3), Status::kOk);
  EXPECT_TRUE(v.full());
  EXPECT_EQ(v.pushBack(4), Status::kCapacityExceeded);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[2], 3);
}

TEST(FixedVector, AlgorithmsTakeAnyCapacity) {
  FixedVector<int, 2> small;
  FixedVector<int, 100> big;
  ASSERT_EQ(small.pushBack(5), Status::kOk);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(big.pushBack(i), Status::kOk);
  EXPECT_EQ(sum(small), 5);
  EXPECT_EQ(sum(big), 4950);
}

TEST(FixedVector, CopyKeepsOwnStorage) {
  FixedVector<int, 4> a;
  ASSERT_EQ(a.pushBack(7), Status::kOk);
  FixedVector<int, 4> b(a);
  b[0] = 9;
  EXPECT_EQ(a[0], 7);
  EXPECT_EQ(b[0], 9);
  EXPECT_NE(a.data(), b.data());
  a = b;
  EXPECT_EQ(a[0], 9);
  EXPECT_NE(a.data(), b.data());
}

TEST(FixedVector, InsertEraseKeepOrder) {
  FixedVector<int, 5> v;
  for (int i : {1, 2, 4}) ASSERT_EQ(v.pushBack(i), Status::kOk);
  EXPECT_EQ(v.insert(2, 3), Status::kOk);
  EXPECT_EQ(v.insert(9, 0), Status::kOutOfRange);
  ASSERT_EQ(v.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(v[i], i + 1);
  EXPECT_EQ(v.erase(0), Status::kOk);
  EXPECT_EQ(v.erase(5), Status::kOutOfRange);
  EXPECT_EQ(v[0], 2);
  EXPECT_EQ(v.size(), 3u);
}

TEST(FixedVector, ResizeAndAssignRespectCapacity) {
  FixedVector<double, 4> v;
  EXPECT_EQ(v.resize(5), Status::kCapacityExceeded);
  EXPECT_EQ(v.size(), 0u);
  EXPECT_EQ(v.resize(3), Status::kOk);
  EXPECT_EQ(v[2], 0.0);
  const double values[6] = {1, 2, 3, 4, 5, 6};
  EXPECT_EQ(v.assign(values, 6), Status::kCapacityExceeded);
  EXPECT_EQ(v.size(), 3u);
  EXPECT_EQ(v.assign(values, 4), Status::kOk);
  EXPECT_EQ(v.back(), 4.0);
}

void indexPastSizeWithDefaultHandler() {
  setAssertHandler(nullptr);
  FixedVector<int, 2> v;
  (void)v[1];
}

TEST(FixedVectorDeathTest, OutOfRangeIndexTrapsWithDefaultHandler) {
  EXPECT_DEATH(indexPastSizeWithDefaultHandler(), "");
}

}  // namespace
}  // namespace namo::common
