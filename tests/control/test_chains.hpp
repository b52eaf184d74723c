// Shared helpers for the control tests: the generated JVRC-1 chains, random
// in-limit configurations from a fixed, printed seed.
#pragma once

#include <cstdint>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "core/control/generated/jvrc1_chains.hpp"
#include "core/control/kinematics.hpp"

namespace namo::control::test {

inline Chain buildChain(const ChainSpec& spec) {
  Chain c;
  EXPECT_EQ(Chain::build(spec, c), common::Status::kOk) << spec.name;
  return c;
}

inline JointVector randomConfig(const Chain& c, std::mt19937_64& rng) {
  JointVector q = JointVector::Zero();
  for (std::size_t i = 0; i < c.dof(); ++i) {
    std::uniform_real_distribution<double> u(c.lower(i), c.upper(i));
    q(static_cast<Eigen::Index>(i)) = u(rng);
  }
  return q;
}

inline JointVector midConfig(const Chain& c) {
  JointVector q = JointVector::Zero();
  for (std::size_t i = 0; i < c.dof(); ++i) q(static_cast<Eigen::Index>(i)) = 0.5 * (c.lower(i) + c.upper(i));
  return q;
}

inline std::mt19937_64 seededRng(std::uint64_t seed, const char* what) {
  std::printf("[seed] %s: %llu\n", what, static_cast<unsigned long long>(seed));
  return std::mt19937_64(seed);
}

}  // namespace namo::control::test
