// Left and right, for every pair of limbs (hands, feet, wrist and foot
// sensors): one order everywhere, so an index never needs a comment.
#pragma once

#include <cstddef>
#include <cstdint>

namespace namo::common {

enum class Side : std::uint8_t { kLeft = 0, kRight = 1 };
inline constexpr std::size_t kSideCount = 2;

[[nodiscard]] constexpr std::size_t index(Side side) { return static_cast<std::size_t>(side); }
[[nodiscard]] constexpr Side other(Side side) { return side == Side::kLeft ? Side::kRight : Side::kLeft; }
[[nodiscard]] constexpr const char* toString(Side side) { return side == Side::kLeft ? "left" : "right"; }
// Lateral sign in a body frame with y to the left: +1 left, -1 right.
[[nodiscard]] constexpr double lateralSign(Side side) { return side == Side::kLeft ? 1.0 : -1.0; }

}  // namespace namo::common
