// Portable seeded random numbers for perception tests: SplitMix64 and plain
// arithmetic only, so the same seed gives the same draws on every target
// (the standard distributions are implementation-defined).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "core/common/dmath.hpp"
#include "core/perception/rigid_fit.hpp"
#include "tests/support/split_mix.hpp"

namespace namo::perception::synth {

class Rng : public namo::test::SplitMix64 {
 public:
  using SplitMix64::SplitMix64;
  // Index in [0, n).
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(next() % n); }
  // Zero mean, standard deviation sigma: sum of 4 uniforms (Irwin-Hall),
  // scaled to unit variance. Not Gaussian tails, but the second moments
  // the tests check are exact, and no libm call is involved.
  double normal(double sigma) {
    double s = 0.0;
    for (int i = 0; i < 4; ++i) s += uniform();
    return (s - 2.0) * std::sqrt(3.0) * sigma;
  }
  Eigen::Vector3d vector(double halfWidth) {
    const double x = uniform(-halfWidth, halfWidth);
    const double y = uniform(-halfWidth, halfWidth);
    const double z = uniform(-halfWidth, halfWidth);
    return {x, y, z};
  }
  Eigen::Vector3d noise(double sigma) {
    const double x = normal(sigma);
    const double y = normal(sigma);
    const double z = normal(sigma);
    return {x, y, z};
  }
  // A uniformly distributed rotation from a random unit quaternion.
  Eigen::Matrix3d rotation() {
    double q[4];
    double n2 = 0.0;
    do {
      n2 = 0.0;
      for (double& c : q) {
        c = uniform(-1.0, 1.0);
        n2 += c * c;
      }
    } while (n2 > 1.0 || n2 < 1e-6);
    const double inv = 1.0 / std::sqrt(n2);
    const double w = q[0] * inv, x = q[1] * inv, y = q[2] * inv, z = q[3] * inv;
    Eigen::Matrix3d r;
    r << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
         2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
         2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
    return r;
  }
  // Rotation about +z by a uniform yaw, with a small tilt.
  Eigen::Matrix3d yawRotation(double maxTiltRad) {
    const double yaw = uniform(-common::kPi, common::kPi);
    const double tilt = uniform(-maxTiltRad, maxTiltRad);
    double sy = 0.0, cy = 0.0, st = 0.0, ct = 0.0;
    common::dsincos(yaw, &sy, &cy);
    common::dsincos(tilt, &st, &ct);
    Eigen::Matrix3d rz;
    rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
    Eigen::Matrix3d rx;
    rx << 1, 0, 0, 0, ct, -st, 0, st, ct;
    return rz * rx;
  }

};

// Angle of the rotation a^T b [rad].
inline double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d d = a.transpose() * b;
  // Small-angle safe: the axis vector of the skew part has length sin(angle).
  const Eigen::Vector3d w(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1));
  const double s = 0.5 * w.norm();
  const double c = 0.5 * (d.trace() - 1.0);
  return std::atan2(s, c);
}

}  // namespace namo::perception::synth
