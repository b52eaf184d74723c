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

void Body::placeFeet(const Pose2 (&T_odom_sole)[2]) {
  m_planted[0] = T_odom_sole[0];
  m_planted[1] = T_odom_sole[1];
}

void Body::placeFeetBeside(const Pose2& torso) {
  const Pose2 feet[2] = {torso.compose({0.0, m_footsteps.footOffset, 0.0}),
                         torso.compose({0.0, -m_footsteps.footOffset, 0.0})};
  placeFeet(feet);
}

Status Body::startWalk(const common::VectorBase<Pose2>& path, const Pose2& T_world_odom, const Vec2& comNow) {
  const Pose2 feet[2] = {T_world_odom.compose(m_planted[0]), T_world_odom.compose(m_planted[1])};
  NAMO_TRY(locomotion::planFootsteps(path, feet, m_footsteps, m_walk));
  // The pattern's first ZMP point is where the COM stands now (the walk
  // generator starts the COM at rest over it).
  m_walk->phases[0].zmp_world = comNow;
  NAMO_TRY(m_walker.start(m_walk, m_gains));
  m_balancer.reset();
  m_onStep[0] = 0;  // planFootsteps: [0] the left foot, [1] the right one as they stand
  m_onStep[1] = 1;
  return Status::kOk;
}

// A landed foot is planted where the walk put it; a swinging one moves from
// where it was planted (in the world now) to its next footstep.
void Body::moveFeet(const Pose2& T_world_odom, BodySample* out) {
  locomotion::FootPhase phases[2];
  locomotion::footPhasesAt(*m_walk, m_sample.t, m_footsteps, phases);
  const Pose2 T_odom_world = T_world_odom.inverse();
  for (std::size_t side = 0; side < 2; ++side) {
    const locomotion::FootPhase& ph = phases[side];
    if (ph.landed && ph.on != m_onStep[side]) {
      m_onStep[side] = ph.on;
      m_planted[side] = T_odom_world.compose(m_walk->footsteps[ph.on].T_world_foot);
    }
    const Pose2 from = T_world_odom.compose(m_planted[side]);
    out->feet[side].T_world_foot = ph.swinging ? geometry::lerp(from, m_walk->footsteps[ph.to].T_world_foot, ph.s) : from;
    out->feet[side].lift_m = ph.swinging ? ph.lift_m : 0.0;
  }
}

bool Body::tickWalk(bool zmpValid, const Vec2& zmpMeasured, const Pose2& T_world_odom, BodySample* out) {
  if (m_walker.done() || m_walker.tick(&m_sample) != Status::kOk) return false;
  const Vec2 offset = zmpValid ? m_balancer.update(zmpMeasured, m_sample.zmpModel_world) : m_balancer.offset();
  moveFeet(T_world_odom, out);
  out->walking = true;
  out->com_world = m_sample.com_world + offset;
  out->comPattern_world = m_sample.com_world;
  out->torsoYaw = m_sample.T_world_torso.yaw;
  out->zmpReference_world = m_sample.zmpReference_world;
  out->zmpModel_world = m_sample.zmpModel_world;
  out->balancerOffset_world = offset;
  return true;
}

Status Body::stopWalk(bool noNewSwing) {
  NAMO_TRY(locomotion::stopWalk(m_sample.t, noNewSwing, m_footsteps, m_walk));
  return m_walker.planChanged();
}

// Footsteps [0], [1] are the feet at the start; footstep i + 1 stands beside path pose i.
std::size_t Body::nextPathPose() const {
  std::size_t landed = 0;
  while (landed < m_walk->footsteps.size() && m_walk->footsteps[landed].tLand <= m_sample.t) ++landed;
  return landed > 2 ? landed - 1 : 1;
}

void Body::stand(double torsoYaw, const Pose2& T_world_odom, BodySample* out) const {
  for (std::size_t side = 0; side < 2; ++side) {
    out->feet[side].T_world_foot = T_world_odom.compose(m_planted[side]);
    out->feet[side].lift_m = 0.0;
  }
  // Where the walks stand: zmpForward ahead of the soles' midpoint.
  const Vec2 ahead{m_footsteps.zmpForward, 0.0};
  const Vec2 mid = (out->feet[0].T_world_foot.apply(ahead) + out->feet[1].T_world_foot.apply(ahead)) * 0.5;
  out->walking = false;
  out->com_world = mid;
  out->comPattern_world = mid;
  out->torsoYaw = torsoYaw;
  out->zmpReference_world = mid;
  out->zmpModel_world = mid;
  out->balancerOffset_world = Vec2{};
}

}  // namespace namo::exec
