// Seeded, portable random numbers for geometry property tests: splitmix64,
// so the same seed gives the same points on every target and libc (std::
// distributions are not specified bit for bit).
#pragma once

#include <cstdint>

#include "core/geometry/vec2.hpp"
#include "tests/support/split_mix.hpp"

namespace namo::geometry::test {

class Rng : public namo::test::SplitMix64 {
 public:
  using SplitMix64::SplitMix64;
  std::uint64_t below(std::uint64_t n) { return next() % n; }
  // Braced initialisation evaluates left to right: x is drawn first.
  Vec2 inBox(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi)}; }
};

}  // namespace namo::geometry::test
