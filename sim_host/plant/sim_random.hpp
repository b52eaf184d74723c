// The simulated plants' random source: xorshift64* with uniform and
// approximately normal draws (Irwin-Hall of 4: no libm, the same bits on
// every target). Draws are sequenced one per statement by the callers: the
// operands of + and function arguments are evaluated in different orders on
// x86-64 and aarch64.
#pragma once

#include <cstdint>

namespace namo::sim_host {

class SimRandom {
 public:
  explicit SimRandom(std::uint64_t seed = 1) : m_state(seed == 0 ? 0x9E3779B97F4A7C15ull : seed) {}
  std::uint64_t next() {
    m_state ^= m_state >> 12;
    m_state ^= m_state << 25;
    m_state ^= m_state >> 27;
    return m_state * 0x2545F4914F6CDD1Dull;
  }
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
  double normal() {  // mean 0, sd 1 (approximately)
    double sum = uniform();
    sum += uniform();
    sum += uniform();
    sum += uniform();
    return (sum - 2.0) * 1.7320508075688772;
  }

 private:
  std::uint64_t m_state;
};

}  // namespace namo::sim_host
