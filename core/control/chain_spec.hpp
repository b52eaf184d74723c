// Compile-time description of a kinematic chain between two URDF links, as
// written by tools/urdf_chain_gen into core/control/generated/. Plain data
// (constexpr-constructible): the runtime Chain (kinematics.hpp) is built from
// it once at start-up.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "core/common/limits.hpp"

namespace namo::control {

enum class JointType : std::uint8_t {
  kFixed = 0,
  kRevolute = 1,   // limited revolute or URDF "continuous" (infinite limits)
  kPrismatic = 2,
};

// Limit of a URDF continuous joint.
inline constexpr double kUnlimited = std::numeric_limits<double>::infinity();

// One URDF joint on the path from the chain's base link to its tip link.
// Forward segment (parent -> child, reversed = false):
//   T_prev_next = T_origin(xyz, rpy) * Motion(axis, q)
// Reversed segment (the path climbs from child to parent):
//   T_prev_next = Motion(axis, -q) * T_origin^-1
// where q is the URDF joint value, so joint angles keep their URDF meaning.
struct SegmentSpec {
  const char* jointName = "";
  const char* parentLink = "";  // URDF parent link of the joint
  const char* childLink = "";   // URDF child link of the joint
  JointType type = JointType::kFixed;
  bool reversed = false;
  double xyz_m[3] = {0.0, 0.0, 0.0};          // joint origin in the parent link [m]
  double rpy_rad[3] = {0.0, 0.0, 0.0};        // URDF fixed-axis roll, pitch, yaw [rad]
  double axis[3] = {1.0, 0.0, 0.0};           // joint axis in the joint frame (unit)
  double lower = 0.0;                         // [rad] or [m]
  double upper = 0.0;                         // [rad] or [m]
  double velocity = 0.0;                      // [rad/s] or [m/s]; 0 = not given
};

// A chain: segments in order from baseLink to tipLink.
struct ChainSpec {
  const char* name = "";
  const char* baseLink = "";
  const char* tipLink = "";
  std::size_t segmentCount = 0;
  SegmentSpec segments[limits::kMaxChainSegments] = {};
};

}  // namespace namo::control
