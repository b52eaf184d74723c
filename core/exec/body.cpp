#include "core/exec/body.hpp"

namespace namo::exec {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

Status Body::configure(const locomotion::FootstepSettings& footsteps, const locomotion::BalancerSettings& balancer,
                       const locomotion::PreviewGains* gains, locomotion::WalkPlan* walk) {
  if (gains == nullptr || walk == nullptr) return Status::kInvalidArgument;
  NAMO_TRY(m_balancer.configure(balancer));
  m_footsteps = footsteps;
  m_gains = gains;
  m_walk = walk;
  m_sample = locomotion::WalkSample{};
  return Status::kOk;
}

void Body::placeAt(const Pose2& torso) {
  m_feet[0] = {torso.compose({0.0, m_footsteps.footOffset, 0.0}), 0.0};
  m_feet[1] = {torso.compose({0.0, -m_footsteps.footOffset, 0.0}), 0.0};
}

Status Body::startWalk(const common::VectorBase<Pose2>& path) {
  NAMO_TRY(locomotion::planFootsteps(path, m_footsteps, m_walk));
  NAMO_TRY(m_walker.start(m_walk, m_gains));
  m_balancer.reset();
  return Status::kOk;
}

bool Body::tickWalk(bool zmpValid, const Vec2& zmpMeasured, BodySample* out) {
  if (m_walker.done() || m_walker.tick(&m_sample) != Status::kOk) {
    m_feet[0].lift_m = 0.0;
    m_feet[1].lift_m = 0.0;
    return false;
  }
  const Vec2 offset = zmpValid ? m_balancer.update(zmpMeasured, m_sample.zmpModel_world) : m_balancer.offset();
  const Pose2& plan = m_sample.T_world_torso;
  locomotion::feetAt(*m_walk, m_sample.t, m_footsteps, m_feet);
  out->T_world_torso = {plan.x + offset.x, plan.y + offset.y, plan.yaw};
  out->com_world = m_sample.com_world;
  out->zmpReference_world = m_sample.zmpReference_world;
  out->zmpModel_world = m_sample.zmpModel_world;
  out->balancerOffset_world = offset;
  out->feet[0] = m_feet[0];
  out->feet[1] = m_feet[1];
  return true;
}

void Body::stand(const Pose2& torso, BodySample* out) {
  m_feet[0].lift_m = 0.0;
  m_feet[1].lift_m = 0.0;
  const Vec2 mid = (m_feet[0].T_world_foot.position() + m_feet[1].T_world_foot.position()) * 0.5;
  out->T_world_torso = torso;
  out->com_world = torso.position();
  out->zmpReference_world = mid;
  out->zmpModel_world = mid;
  out->balancerOffset_world = Vec2{};
  out->feet[0] = m_feet[0];
  out->feet[1] = m_feet[1];
}

}  // namespace namo::exec
