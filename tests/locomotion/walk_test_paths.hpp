// Torso paths for walking tests: built from the lattice actions.
#pragma once

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/locomotion/nav_lattice.hpp"

namespace namo::locomotion::test_paths {

using Path = common::FixedVector<geometry::Pose2, limits::kMaxNavPathPoses>;

// `steps` forward actions with turn `turnBins` each, from `start`.
inline Path forwardPath(geometry::Pose2 start, int steps, int turnBins) {
  Path p;
  (void)p.pushBack(start);
  NavAction a;
  a.kind = NavActionKind::kForward;
  a.turnBins = turnBins;
  for (int i = 0; i < steps; ++i) (void)p.pushBack(applyNavAction(p.back(), a));
  return p;
}

}  // namespace namo::locomotion::test_paths
