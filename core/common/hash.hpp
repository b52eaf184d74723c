// FNV-1a 64-bit hash over values, for determinism checks: the same outputs on
// every target must give the same hash. Doubles hash by their bit pattern
// (with -0.0 and +0.0 distinct, which is what "same bits" means).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace namo::common {

class Hash64 {
 public:
  static constexpr std::uint64_t kOffset = 0xcbf29ce484222325ULL;
  static constexpr std::uint64_t kPrime = 0x100000001b3ULL;

  void addBytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      m_state ^= p[i];
      m_state *= kPrime;
    }
  }
  void add(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    addU64(bits);
  }
  void add(std::int64_t v) { addU64(static_cast<std::uint64_t>(v)); }
  // Fixed little-endian byte order so the hash is target-independent.
  void addU64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      const unsigned char b = static_cast<unsigned char>(v >> (8 * i));
      addBytes(&b, 1);
    }
  }
  [[nodiscard]] std::uint64_t value() const { return m_state; }

 private:
  std::uint64_t m_state = kOffset;
};

}  // namespace namo::common
