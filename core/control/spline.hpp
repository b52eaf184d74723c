// Clamped cubic splines through knots (t_i, y_i) with given end velocities,
// for joint-space (Dim = kMaxChainDof) and workspace (Dim = 3, positions
// [m]) motions. Twice continuously differentiable; with two knots and zero
// end velocities it is the rest-to-rest cubic y0 + (y1-y0)(3s^2 - 2s^3).
// Values are in the caller's units ([rad], [m]); time in [s].
#pragma once

#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"

namespace namo::control {

template <int Dim>
class CubicSpline {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  // Knot times strictly increasing and finite; 2..kMaxSplineKnots knots.
  // v0, v1: velocities at the first and last knot [unit/s].
  [[nodiscard]] common::Status build(const double* times_s, const Point* values, std::size_t count,
                                     const Point& v0, const Point& v1) {
    m_count = 0;
    if (times_s == nullptr || values == nullptr || count < 2) return common::Status::kInvalidArgument;
    if (count > limits::kMaxSplineKnots) return common::Status::kCapacityExceeded;
    if (!v0.allFinite() || !v1.allFinite()) return common::Status::kInvalidArgument;
    for (std::size_t i = 0; i < count; ++i) {
      if (!std::isfinite(times_s[i]) || !values[i].allFinite()) return common::Status::kInvalidArgument;
      if (i > 0 && !(times_s[i] > times_s[i - 1])) return common::Status::kInvalidArgument;
      m_t[i] = times_s[i];
      m_y[i] = values[i];
    }
    // Tridiagonal system for the second derivatives M_i (same matrix for
    // every dimension), solved by the Thomas algorithm.
    const std::size_t n = count;
    double diag[limits::kMaxSplineKnots];
    double upper[limits::kMaxSplineKnots];
    Point rhs[limits::kMaxSplineKnots];
    for (std::size_t i = 0; i < n; ++i) {
      if (i == 0) {
        const double h = m_t[1] - m_t[0];
        diag[i] = 2.0 * h;
        upper[i] = h;
        rhs[i] = 6.0 * ((m_y[1] - m_y[0]) / h - v0);
      } else if (i == n - 1) {
        const double h = m_t[n - 1] - m_t[n - 2];
        diag[i] = 2.0 * h;
        upper[i] = 0.0;
        rhs[i] = 6.0 * (v1 - (m_y[n - 1] - m_y[n - 2]) / h);
      } else {
        const double h0 = m_t[i] - m_t[i - 1];
        const double h1 = m_t[i + 1] - m_t[i];
        diag[i] = 2.0 * (h0 + h1);
        upper[i] = h1;
        rhs[i] = 6.0 * ((m_y[i + 1] - m_y[i]) / h1 - (m_y[i] - m_y[i - 1]) / h0);
      }
    }
    // Sub-diagonal entry of row i (i >= 1) is h_{i-1}.
    for (std::size_t i = 1; i < n; ++i) {
      const double lower = m_t[i] - m_t[i - 1];
      const double w = lower / diag[i - 1];
      diag[i] -= w * upper[i - 1];
      rhs[i] -= w * rhs[i - 1];
    }
    m_m[n - 1] = rhs[n - 1] / diag[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) m_m[i] = (rhs[i] - upper[i] * m_m[i + 1]) / diag[i];
    m_count = n;
    return common::Status::kOk;
  }

  // Rest-to-rest motion from y0 at t0 to y1 at t1.
  [[nodiscard]] common::Status buildRestToRest(double t0_s, const Point& y0, double t1_s, const Point& y1) {
    const double t[2] = {t0_s, t1_s};
    const Point y[2] = {y0, y1};
    return build(t, y, 2, Point::Zero(), Point::Zero());
  }

  [[nodiscard]] bool valid() const { return m_count >= 2; }
  [[nodiscard]] double startTime() const { return m_t[0]; }
  [[nodiscard]] double endTime() const { return m_count >= 2 ? m_t[m_count - 1] : m_t[0]; }

  // Position (and, when not null, velocity and acceleration) at t, clamped
  // to the knot range: before the start the first knot, after the end the
  // last (with zero velocity and acceleration outside). Requires valid().
  void evaluate(double t_s, Point& y, Point* dy = nullptr, Point* ddy = nullptr) const {
    if (!(t_s > m_t[0]) || !(t_s < m_t[m_count - 1])) {
      const std::size_t k = (t_s > m_t[0]) ? m_count - 1 : 0;
      y = m_y[k];
      if (dy != nullptr) dy->setZero();
      if (ddy != nullptr) ddy->setZero();
      return;
    }
    std::size_t i = 0;
    while (i + 2 < m_count && t_s >= m_t[i + 1]) ++i;
    const double h = m_t[i + 1] - m_t[i];
    const double a = m_t[i + 1] - t_s;
    const double b = t_s - m_t[i];
    const Point ci = m_y[i] / h - m_m[i] * (h / 6.0);
    const Point cj = m_y[i + 1] / h - m_m[i + 1] * (h / 6.0);
    y = m_m[i] * (a * a * a / (6.0 * h)) + m_m[i + 1] * (b * b * b / (6.0 * h)) + ci * a + cj * b;
    if (dy != nullptr) *dy = m_m[i + 1] * (b * b / (2.0 * h)) - m_m[i] * (a * a / (2.0 * h)) + cj - ci;
    if (ddy != nullptr) *ddy = m_m[i] * (a / h) + m_m[i + 1] * (b / h);
  }

 private:
  double m_t[limits::kMaxSplineKnots] = {};
  Point m_y[limits::kMaxSplineKnots];
  Point m_m[limits::kMaxSplineKnots];  // second derivatives at the knots
  std::size_t m_count = 0;
};

// Joint-space spline over a chain's joints and a workspace position spline.
using JointSpline = CubicSpline<static_cast<int>(limits::kMaxChainDof)>;
using PositionSpline = CubicSpline<3>;

}  // namespace namo::control
