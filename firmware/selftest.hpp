// Boot-time self test shared by every target: a fixed computation through
// Eigen (LDLT, SVD), libccd (GJK intersect, MPR penetration) and core's
// deterministic math, hashed. The hash must be the same on every target; the
// firmware reports it and tests assert it (tests/firmware).
#pragma once

#include <cstdint>

namespace namo::firmware {

// The hash every target must produce (x86-64, aarch64, Cortex-M7).
inline constexpr std::uint64_t kSelfTestHash = 0x38ad17f4e216739cULL;

[[nodiscard]] std::uint64_t selfTestHash();

}  // namespace namo::firmware
