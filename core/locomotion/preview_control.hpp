// Cart-table preview control of the centre of mass (Kajita et al. 2003,
// "Biped walking pattern generation by using preview control of ZMP"), in
// the integral-augmented (servo) form of Katayama et al. 1985.
//
// Per horizontal axis the COM is a cart on a table of height zc:
//   x(k) = [c, c', c''] ([m], [m/s], [m/s^2]), input u = c''' [m/s^3],
//   x(k+1) = A x(k) + B u(k),  ZMP p(k) = C x(k) = c - (zc / g) c''.
// The control law, with r(k) the reference ZMP [m]:
//   u(k) = -Gi * sum_{i<=k} (p(i) - r(i)) - Gx x(k) + sum_{j=1..N} Gp(j) r(k+j)
// Gi, Gx and Gp come from the discrete algebraic Riccati equation of the
// augmented state [sum of error; x], iterated to convergence at start-up.
// With this sign convention Gp(1) == Gi and the preview gains are positive
// (Kajita's paper plots them as -Gp).
#pragma once

#include <cstddef>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::locomotion {

struct PreviewSettings {
  double dt = 0.005;          // control period [s]
  double comHeight = 0.814;   // zc, COM height above the floor [m]
  double gravity = 9.8;       // g [m/s^2]
  double q = 1.0;             // weight on the integrated ZMP error
  double r = 1e-6;            // weight on the jerk input
  double horizon = 1.6;       // preview time [s]; N = round(horizon / dt) samples
  int maxIterations = 200000; // Riccati iterations before kNotConverged
  double tolerance = 1e-12;   // relative change of P that counts as converged
};

// Gains of one controller (both axes share them). ~4 KiB.
struct PreviewGains {
  double dt = 0.0;         // [s]
  double comHeight = 0.0;  // [m]
  double gravity = 0.0;    // [m/s^2]
  double gi = 0.0;         // integral gain [m/s^3 per m s]
  double gx[3] = {};       // state gains on [c, c', c'']
  double gp[limits::kMaxPreviewSamples] = {};  // gp[j - 1] = Gp(j), j = 1..count
  std::size_t count = 0;   // N, the preview samples
  int iterations = 0;      // Riccati iterations used
};

// Solves the DARE by fixed-point iteration with fixed-size Eigen (no heap).
// kInvalidArgument for non-finite or non-positive parameters,
// kCapacityExceeded when the horizon needs more than kMaxPreviewSamples,
// kNotConverged when the iteration cap is hit.
[[nodiscard]] common::Status computePreviewGains(const PreviewSettings& settings,
                                                 PreviewGains* gains);

// The cart-table state of both axes, world frame.
struct CartState {
  double x[3] = {};  // [c, c', c''] along world x
  double y[3] = {};  // along world y
};

// One axis pair of the servo; the caller feeds the reference a horizon
// ahead: the controller keeps r(k .. k+N) in a fixed ring.
class PreviewController {
 public:
  // COM at rest at com_world; the ring is filled with `zmpNow` (the reference
  // before the first tick). kInvalidArgument if the gains are empty.
  [[nodiscard]] common::Status reset(const PreviewGains* gains, geometry::Vec2 com_world,
                                     geometry::Vec2 zmpNow);
  // Replaces the reference sample r(k + i), i in [0, N]; used to prime the
  // ring after reset.
  [[nodiscard]] common::Status setReference(std::size_t i, geometry::Vec2 zmp_world);
  // One control period: computes u(k) from r(k .. k+N), advances the state,
  // shifts the ring and appends r(k+N+1) = `zmpFuture`.
  void tick(geometry::Vec2 zmpFuture);

  [[nodiscard]] const CartState& state() const { return m_state; }
  // p(k) = c - zc/g c'' of the current state [m].
  [[nodiscard]] geometry::Vec2 modelZmp() const;
  // r(k) [m].
  [[nodiscard]] geometry::Vec2 reference() const;

 private:
  const PreviewGains* m_gains = nullptr;
  CartState m_state;
  double m_errorSumX = 0.0;  // sum of (p - r) [m]
  double m_errorSumY = 0.0;
  geometry::Vec2 m_ring[limits::kMaxPreviewSamples + 1];
  std::size_t m_head = 0;  // index of r(k)
};

}  // namespace namo::locomotion
