#include "core/exec/walk_watch.hpp"

namespace namo::exec {

using geometry::Vec2;

HeldVerdict checkHeld(const HeldWatchInput& in, const HeldWatchSettings& s, Vec2* slip) {
  *slip = in.T_world_object.apply(in.reference_object) - in.T_world_carried.apply(in.reference_object);
  // A non-finite estimate is no evidence of a slip.
  if (!(geometry::norm(*slip) > s.slipDistance_m)) {
    *slip = Vec2{};
    return HeldVerdict::kHeld;
  }
  return geometry::regionDistance(in.hull_world, in.torso_world) < s.disc_m ? HeldVerdict::kInside
                                                                             : HeldVerdict::kSlipped;
}

bool pathBlocked(const geometry::ConvexView& hull, const Vec2& from, const common::VectorBase<geometry::Pose2>& path,
                 std::size_t first, double clearance) {
  Vec2 a = from;
  if (first >= path.size()) return geometry::regionDistance(hull, a) < clearance;
  for (std::size_t i = first; i < path.size(); ++i) {
    const Vec2 b = path[i].position();
    if (geometry::segmentRegionDistance(hull, a, b) < clearance) return true;
    a = b;
  }
  return false;
}

locomotion::Foot firstSwingTowards(const locomotion::NavObstacles& obstacles, const Vec2 (&sole)[2]) {
  const double left = locomotion::pointClearance(obstacles, sole[0]);
  const double right = locomotion::pointClearance(obstacles, sole[1]);
  return right < left ? locomotion::Foot::kRight : locomotion::Foot::kLeft;
}

}  // namespace namo::exec
