// The executive's walking body (paper 6.1): a walk's footsteps and ZMP
// reference, ZMP preview control for the COM and the torso, the online
// balancer's correction from the measured ZMP, and where both feet are.
// Standing, the torso holds a pose and the ZMP reference is the midpoint
// of the feet. World frame (the executive's estimate), [m], [rad]; no heap.
#pragma once

#include "core/common/fixed_vector.hpp"
#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"
#include "core/locomotion/balancer.hpp"
#include "core/locomotion/footsteps.hpp"
#include "core/locomotion/preview_control.hpp"
#include "core/locomotion/walk_generator.hpp"

namespace namo::exec {

// What the body does in one tick.
struct BodySample {
  geometry::Pose2 T_world_torso;        // commanded torso (pelvis), balancer included
  geometry::Vec2 com_world;             // planned COM [m]
  geometry::Vec2 zmpReference_world;    // r(k) [m]
  geometry::Vec2 zmpModel_world;        // cart-table ZMP of the plan [m]
  geometry::Vec2 balancerOffset_world;  // [m]
  locomotion::FootState feet[2];        // [0] left, [1] right
};

class Body {
 public:
  // Memory the caller owns (the walk plan is large): both must outlive the body.
  [[nodiscard]] common::Status configure(const locomotion::FootstepSettings& footsteps,
                                         const locomotion::BalancerSettings& balancer,
                                         const locomotion::PreviewGains* gains, locomotion::WalkPlan* walk);
  // Feet beside the pose, standing there.
  void placeAt(const geometry::Pose2& T_world_torso);

  // Footsteps along the torso path, then walking.
  [[nodiscard]] common::Status startWalk(const common::VectorBase<geometry::Pose2>& path_world);
  // One walking tick; false once the walk is over (nothing is written then).
  [[nodiscard]] bool tickWalk(bool zmpValid, const geometry::Vec2& zmpMeasured_world, BodySample* out);
  // Standing with the torso at T_world_torso.
  void stand(const geometry::Pose2& T_world_torso, BodySample* out);

  [[nodiscard]] const locomotion::WalkPlan& walk() const { return *m_walk; }

 private:
  locomotion::FootstepSettings m_footsteps;
  const locomotion::PreviewGains* m_gains = nullptr;
  locomotion::WalkPlan* m_walk = nullptr;
  locomotion::WalkGenerator m_walker;
  locomotion::ZmpBalancer m_balancer;
  locomotion::WalkSample m_sample;
  locomotion::FootState m_feet[2];
};

}  // namespace namo::exec
