// Planar vectors and poses in the world's ground plane (z = 0, z up).
#pragma once

#include <cmath>

#include "core/common/dmath.hpp"

namespace namo::geometry {

// A point or direction in the ground plane [m].
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2 operator+(const Vec2& o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(const Vec2& o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr bool operator==(const Vec2& o) const { return x == o.x && y == o.y; }
  constexpr bool operator!=(const Vec2& o) const { return !(*this == o); }
};

[[nodiscard]] constexpr double dot(const Vec2& a, const Vec2& b) { return a.x * b.x + a.y * b.y; }
// z of the 3D cross product: > 0 when b is counter-clockwise of a.
[[nodiscard]] constexpr double cross(const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; }
[[nodiscard]] inline double norm(const Vec2& a) { return std::sqrt(dot(a, a)); }
[[nodiscard]] inline bool isFinite(const Vec2& a) { return std::isfinite(a.x) && std::isfinite(a.y); }

// A planar rigid pose: position [m] and heading yaw [rad] about +z, of a
// body frame B in frame A (T_A_B). Maps body coordinates to A coordinates.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  [[nodiscard]] Vec2 position() const { return {x, y}; }
  // p_A = R(yaw) p_B + t
  [[nodiscard]] Vec2 apply(const Vec2& p) const {
    double s = 0.0;
    double c = 0.0;
    common::dsincos(yaw, &s, &c);
    return {c * p.x - s * p.y + x, s * p.x + c * p.y + y};
  }
  [[nodiscard]] Vec2 rotate(const Vec2& v) const {
    double s = 0.0;
    double c = 0.0;
    common::dsincos(yaw, &s, &c);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
  }
  // T_B_A
  [[nodiscard]] Pose2 inverse() const {
    double s = 0.0;
    double c = 0.0;
    common::dsincos(yaw, &s, &c);
    return {-(c * x + s * y), -(-s * x + c * y), -yaw};
  }
  // T_A_C = T_A_B * T_B_C
  [[nodiscard]] Pose2 compose(const Pose2& bc) const {
    const Vec2 p = apply({bc.x, bc.y});
    return {p.x, p.y, common::wrapAngle(yaw + bc.yaw)};
  }
};

// The pose a fraction s of the way from a to b (yaw along the shorter arc).
[[nodiscard]] inline Pose2 lerp(const Pose2& a, const Pose2& b, double s) {
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), common::wrapAngle(a.yaw + s * common::wrapAngle(b.yaw - a.yaw))};
}

}  // namespace namo::geometry
