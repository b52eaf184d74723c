// The generators' random numbers: the tests' SplitMix64 (the same numbers
// on every host, unlike <random>'s distributions) with an integer draw.
#pragma once

#include <cstdint>

#include "tests/support/split_mix.hpp"

namespace namo::tools {

class Rng : public test::SplitMix64 {
 public:
  using test::SplitMix64::SplitMix64;
  using test::SplitMix64::uniform;
  int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }
};

}  // namespace namo::tools
