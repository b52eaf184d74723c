#include "core/locomotion/hand_trajectory.hpp"

#include <cmath>

namespace namo::locomotion {

using common::Status;

Status FixedHandTrajectory::build(const double* knotTimes, const geometry::Pose2* torso,
                                  std::size_t knotCount, const HandPoint* hands, std::size_t handCount) {
  m_knots = 0;
  m_hands = 0;
  if (knotTimes == nullptr || torso == nullptr || hands == nullptr) return Status::kInvalidArgument;
  if (knotCount < 2 || handCount == 0) return Status::kInvalidArgument;
  if (knotCount > limits::kMaxHandKnots || handCount > limits::kMaxHands) return Status::kCapacityExceeded;
  for (std::size_t i = 0; i < knotCount; ++i) {
    if (!std::isfinite(knotTimes[i]) || !std::isfinite(torso[i].x) || !std::isfinite(torso[i].y) ||
        !std::isfinite(torso[i].yaw)) {
      return Status::kInvalidArgument;
    }
    if (i > 0 && !(knotTimes[i] > knotTimes[i - 1])) return Status::kInvalidArgument;
  }
  for (std::size_t h = 0; h < handCount; ++h) {
    if (!std::isfinite(hands[h].x) || !std::isfinite(hands[h].y) || !std::isfinite(hands[h].z)) {
      return Status::kInvalidArgument;
    }
  }
  const geometry::Pose2 T_torso0_world = torso[0].inverse();
  for (std::size_t i = 0; i < knotCount; ++i) {
    m_t[i] = knotTimes[i];
    for (std::size_t h = 0; h < handCount; ++h) {
      const geometry::Vec2 inTorso0 = T_torso0_world.apply({hands[h].x, hands[h].y});
      const geometry::Vec2 p = torso[i].apply(inTorso0);
      m_y[i][3 * h + 0] = i == 0 ? hands[h].x : p.x;
      m_y[i][3 * h + 1] = i == 0 ? hands[h].y : p.y;
      m_y[i][3 * h + 2] = hands[h].z;
    }
  }
  // Clamped spline, one tridiagonal system per coordinate (Thomas algorithm:
  // the matrix is diagonally dominant, no pivoting needed).
  const std::size_t n = knotCount - 1;
  for (std::size_t c = 0; c < 3 * handCount; ++c) {
    double* cp = m_scratch;  // modified super-diagonal
    // Row 0: 2 h0 M0 + h0 M1 = 6 ((y1 - y0) / h0 - 0)
    double h0 = m_t[1] - m_t[0];
    double b = 2.0 * h0;
    cp[0] = h0 / b;
    m_m[0][c] = 6.0 * ((m_y[1][c] - m_y[0][c]) / h0) / b;
    for (std::size_t i = 1; i <= n; ++i) {
      const double hl = m_t[i] - m_t[i - 1];
      const double hr = i < n ? m_t[i + 1] - m_t[i] : 0.0;
      const double slopeL = (m_y[i][c] - m_y[i - 1][c]) / hl;
      const double slopeR = i < n ? (m_y[i + 1][c] - m_y[i][c]) / hr : 0.0;
      const double diag = i < n ? 2.0 * (hl + hr) : 2.0 * hl;
      const double rhs = 6.0 * (slopeR - slopeL);
      const double denom = diag - hl * cp[i - 1];
      cp[i] = i < n ? hr / denom : 0.0;
      m_m[i][c] = (rhs - hl * m_m[i - 1][c]) / denom;
    }
    for (std::size_t i = n; i-- > 0;) m_m[i][c] -= cp[i] * m_m[i + 1][c];
  }
  m_knots = knotCount;
  m_hands = handCount;
  return Status::kOk;
}

std::size_t FixedHandTrajectory::segmentAt(double t) const {
  std::size_t lo = 0;
  std::size_t hi = m_knots - 1;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (m_t[mid] <= t) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

HandPoint FixedHandTrajectory::knot(std::size_t hand, std::size_t i) const {
  if (hand >= m_hands || i >= m_knots) return {};
  return {m_y[i][3 * hand], m_y[i][3 * hand + 1], m_y[i][3 * hand + 2]};
}

HandPoint FixedHandTrajectory::position(std::size_t hand, double t) const {
  if (hand >= m_hands || m_knots < 2) return {};
  if (!(t > m_t[0])) return knot(hand, 0);
  if (t >= m_t[m_knots - 1]) return knot(hand, m_knots - 1);
  const std::size_t i = segmentAt(t);
  const double h = m_t[i + 1] - m_t[i];
  const double a = (m_t[i + 1] - t) / h;
  const double b = (t - m_t[i]) / h;
  double out[3];
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t c = 3 * hand + k;
    out[k] = a * m_y[i][c] + b * m_y[i + 1][c] +
             ((a * a * a - a) * m_m[i][c] + (b * b * b - b) * m_m[i + 1][c]) * h * h / 6.0;
  }
  return {out[0], out[1], out[2]};
}

HandPoint FixedHandTrajectory::velocity(std::size_t hand, double t) const {
  if (hand >= m_hands || m_knots < 2) return {};
  if (!(t > m_t[0]) || t >= m_t[m_knots - 1]) return {};
  const std::size_t i = segmentAt(t);
  const double h = m_t[i + 1] - m_t[i];
  const double a = (m_t[i + 1] - t) / h;
  const double b = (t - m_t[i]) / h;
  double out[3];
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t c = 3 * hand + k;
    out[k] = (m_y[i + 1][c] - m_y[i][c]) / h - (3.0 * a * a - 1.0) / 6.0 * h * m_m[i][c] +
             (3.0 * b * b - 1.0) / 6.0 * h * m_m[i + 1][c];
  }
  return {out[0], out[1], out[2]};
}

}  // namespace namo::locomotion
