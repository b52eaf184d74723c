// 3D points and rigid poses, for object meshes (model frame) and contact
// points (world frame). z is up; the ground plane is z = 0.
#pragma once

#include "core/common/dmath.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::geometry {

// A point or direction [m].
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  constexpr Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  constexpr bool operator==(const Vec3& o) const { return x == o.x && y == o.y && z == o.z; }
  constexpr bool operator!=(const Vec3& o) const { return !(*this == o); }
  // Horizontal part (drops z).
  [[nodiscard]] constexpr Vec2 xy() const { return {x, y}; }
};

[[nodiscard]] inline bool isFinite(const Vec3& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// A rigid pose T_A_B of frame B in frame A: p_A = R p_B + t. R is a rotation
// matrix, row-major (r[row][col]); t [m]. Plain data so it hashes cleanly.
struct Pose3 {
  double r[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  Vec3 t;

  [[nodiscard]] constexpr Vec3 apply(const Vec3& p) const {
    return {r[0][0] * p.x + r[0][1] * p.y + r[0][2] * p.z + t.x,
            r[1][0] * p.x + r[1][1] * p.y + r[1][2] * p.z + t.y,
            r[2][0] * p.x + r[2][1] * p.y + r[2][2] * p.z + t.z};
  }
  // A planar pose lifted to 3D: yaw about +z, model origin at height z [m].
  [[nodiscard]] static Pose3 fromPose2(const Pose2& pose, double z) {
    double s = 0.0;
    double c = 0.0;
    common::dsincos(pose.yaw, &s, &c);
    Pose3 out;
    out.r[0][0] = c;
    out.r[0][1] = -s;
    out.r[1][0] = s;
    out.r[1][1] = c;
    out.t = {pose.x, pose.y, z};
    return out;
  }
};

}  // namespace namo::geometry
