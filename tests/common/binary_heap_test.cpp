#include "core/common/binary_heap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace namo::common {
namespace {

struct Node {
  int cost = 0;
  int id = 0;
};
struct ByCost {
  bool operator()(const Node& a, const Node& b) const { return a.cost < b.cost; }
};

TEST(BinaryHeap, EqualCostsPopInInsertionOrder) {
  BinaryHeap<Node, 16, ByCost> heap;
  for (int i = 0; i < 10; ++i) ASSERT_EQ(heap.push({i % 2, i}), Status::kOk);
  std::vector<int> ids;
  Node n;
  while (heap.pop(&n) == Status::kOk) ids.push_back(n.id);
  EXPECT_EQ(ids, (std::vector<int>{0, 2, 4, 6, 8, 1, 3, 5, 7, 9}));
}

TEST(BinaryHeap, FullHeapRefusesAndEmptyPopSaysNotFound) {
  BinaryHeap<Node, 2, ByCost> heap;
  EXPECT_EQ(heap.push({1, 1}), Status::kOk);
  EXPECT_EQ(heap.push({0, 2}), Status::kOk);
  EXPECT_EQ(heap.push({-1, 3}), Status::kCapacityExceeded);
  EXPECT_EQ(heap.top().id, 2);
  Node n;
  EXPECT_EQ(heap.pop(&n), Status::kOk);
  EXPECT_EQ(heap.pop(&n), Status::kOk);
  EXPECT_EQ(heap.pop(&n), Status::kNotFound);
}

// Seeded property test: the pop order equals a stable sort by cost.
TEST(BinaryHeap, MatchesStableSortOnRandomInput) {
  const unsigned seed = 20261213;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 200; ++trial) {
    BinaryHeap<Node, 256, ByCost> heap;
    std::vector<Node> input;
    const int n = static_cast<int>(rng() % 256);
    for (int i = 0; i < n; ++i) {
      input.push_back({static_cast<int>(rng() % 8), i});
      ASSERT_EQ(heap.push(input.back()), Status::kOk);
    }
    std::stable_sort(input.begin(), input.end(), ByCost{});
    for (const Node& expected : input) {
      Node got;
      ASSERT_EQ(heap.pop(&got), Status::kOk);
      ASSERT_EQ(got.id, expected.id) << "seed " << seed << " trial " << trial;
    }
    EXPECT_TRUE(heap.empty());
  }
}

}  // namespace
}  // namespace namo::common
