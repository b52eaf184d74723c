// Fixed-hand walking (paper 6.3.1): while the robot walks holding an object
// the hands keep their pose relative to the torso. Each hand's workspace
// target follows the torso trajectory moved to start at the hand's initial
// position: h(t) = T_world_torso(t) * T_world_torso(t0)^-1 * h(t0) (a pure
// translation while the yaw is constant, which is how manipulation paths
// walk), with z constant. The targets at the knots are interpolated with a
// clamped cubic spline per coordinate (zero velocity at both ends: the walk
// starts and ends at rest), C2 between knots, for the whole-body controller.
#pragma once

#include <cstddef>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::locomotion {

struct HandPoint {
  double x = 0.0;  // [m] world
  double y = 0.0;
  double z = 0.0;
};

// Holds the spline (about 110 KiB at capacity): caller-owned.
class FixedHandTrajectory {
 public:
  // knotTimes strictly increasing [s], torso poses at those times, the hands'
  // initial world positions (at knotTimes[0]). kInvalidArgument for fewer
  // than 2 knots, non-increasing times, non-finite input or no hands;
  // kCapacityExceeded beyond kMaxHandKnots / kMaxHands.
  [[nodiscard]] common::Status build(const double* knotTimes, const geometry::Pose2* T_world_torso,
                                     std::size_t knotCount, const HandPoint* handStart_world,
                                     std::size_t handCount);
  [[nodiscard]] std::size_t handCount() const { return m_hands; }
  [[nodiscard]] std::size_t knotCount() const { return m_knots; }
  // Target at time t (held constant outside the knot span).
  [[nodiscard]] HandPoint position(std::size_t hand, double t) const;
  [[nodiscard]] HandPoint velocity(std::size_t hand, double t) const;  // [m/s]
  // The value the spline passes through at knot i.
  [[nodiscard]] HandPoint knot(std::size_t hand, std::size_t i) const;

 private:
  static constexpr std::size_t kCoords = 3 * limits::kMaxHands;
  [[nodiscard]] std::size_t segmentAt(double t) const;
  double m_t[limits::kMaxHandKnots] = {};
  double m_y[limits::kMaxHandKnots][kCoords] = {};
  double m_m[limits::kMaxHandKnots][kCoords] = {};  // second derivatives
  double m_scratch[limits::kMaxHandKnots] = {};     // Thomas algorithm
  std::size_t m_knots = 0;
  std::size_t m_hands = 0;
};

}  // namespace namo::locomotion
