#include "core/exec/body.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/exec/leg_odometry.hpp"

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
  m_comKnown = false;
  return Status::kOk;
}

void Body::placeFeet(const Pose2 (&T_odom_sole)[2]) {
  m_planted[0] = T_odom_sole[0];
  m_planted[1] = T_odom_sole[1];
  m_plantPending[0] = Pose2{};
  m_plantPending[1] = Pose2{};
}

void Body::placeFeetBeside(const Pose2& torso) {
  const Pose2 feet[2] = {torso.compose({0.0, m_footsteps.footOffset, 0.0}),
                         torso.compose({0.0, -m_footsteps.footOffset, 0.0})};
  placeFeet(feet);
}

Status Body::startWalk(const common::VectorBase<Pose2>& path, const Pose2& T_world_odom, const Vec2& comNow,
                       const locomotion::Foot* firstSwing) {
  const Pose2 feet[2] = {T_world_odom.compose(m_planted[0]), T_world_odom.compose(m_planted[1])};
  NAMO_TRY(firstSwing != nullptr ? locomotion::planFootsteps(path, feet, *firstSwing, m_footsteps, m_walk)
                                 : locomotion::planFootsteps(path, feet, m_footsteps, m_walk));
  // The pattern's first ZMP point is where the COM stands now (the walk
  // generator starts the COM at rest over it).
  m_walk->phases[0].zmp_world = comNow;
  NAMO_TRY(m_walker.start(m_walk, m_gains));
  if (!m_balancer.holdsAcrossPhases()) m_balancer.reset();
  m_onStep[0] = 0;  // planFootsteps: [0] the left foot, [1] the right one as they stand
  m_onStep[1] = 1;
  m_plantPending[0] = Pose2{};  // the walk starts from the feet as planted now
  m_plantPending[1] = Pose2{};
  return Status::kOk;
}

namespace {

// The part of a miss beyond the dead band, times the share.
double beyond(double miss, double deadBand, double share) {
  const double size = std::fabs(miss);
  return size > deadBand ? share * (miss - (miss > 0.0 ? deadBand : -deadBand)) : 0.0;
}

// The share of the landed foot's miss (measured sole minus where it was
// planted, odometry frame) to move it by: yaw and position each beyond
// their dead band.
Pose2 plantCorrection(const Pose2& planted, const Pose2& measured, const PlantingSettings& m) {
  const double yawMiss = common::wrapAngle(measured.yaw - planted.yaw);
  const Vec2 miss = measured.position() - planted.position();
  const double size = geometry::norm(miss);
  const double moved = beyond(size, m.deadBand_m, m.positionShare);
  const Vec2 d = size > 0.0 ? miss * (moved / size) : Vec2{};
  return Pose2{d.x, d.y, beyond(yawMiss, m.deadBand_rad, m.yawShare)};
}

}  // namespace

bool validPlanting(const PlantingSettings& s) {
  return s.yawShare >= 0.0 && s.yawShare <= 1.0 && s.positionShare >= 0.0 && s.positionShare <= 1.0 &&
         s.deadBand_rad >= 0.0 && std::isfinite(s.deadBand_rad) && s.deadBand_m >= 0.0 && std::isfinite(s.deadBand_m) &&
         s.easeTime_s >= 0.0 && std::isfinite(s.easeTime_s);
}

// The pending correction moves into the planted foot linearly, to be all
// in easeTime_s after the landing (one control period's part per tick).
void Body::easePlanted(std::size_t side, double easeTime_s) {
  Pose2& left = m_plantPending[side];
  if (left.x == 0.0 && left.y == 0.0 && left.yaw == 0.0) return;
  const double remaining_s = m_walk->footsteps[m_onStep[side]].tLand + easeTime_s - m_sample.t;
  const double part = remaining_s > m_gains->dt ? m_gains->dt / remaining_s : 1.0;
  const Pose2 step{left.x * part, left.y * part, left.yaw * part};
  m_planted[side] = Pose2{m_planted[side].x + step.x, m_planted[side].y + step.y,
                          common::wrapAngle(m_planted[side].yaw + step.yaw)};
  left = part < 1.0 ? Pose2{left.x - step.x, left.y - step.y, left.yaw - step.yaw} : Pose2{};
}

// A landed foot is planted where the walk put it, then eased towards the
// measured sole when given; a swinging one moves from where it was planted
// (in the world now) to its next footstep.
void Body::moveFeet(const Pose2& T_world_odom, const MeasuredPlanting* measured, BodySample* out) {
  locomotion::FootPhase phases[2];
  locomotion::footPhasesAt(*m_walk, m_sample.t, m_footsteps, phases);
  const Pose2 T_odom_world = T_world_odom.inverse();
  const bool correct = measured != nullptr && measured->T_odom_sole != nullptr;
  for (std::size_t side = 0; side < 2; ++side) {
    const locomotion::FootPhase& ph = phases[side];
    if (ph.landed && ph.on != m_onStep[side]) {
      m_onStep[side] = ph.on;
      m_planted[side] = T_odom_world.compose(m_walk->footsteps[ph.on].T_world_foot);
      m_plantPending[side] =
          correct ? plantCorrection(m_planted[side], planarPose(measured->T_odom_sole[side]), measured->settings) : Pose2{};
    }
    easePlanted(side, correct ? measured->settings.easeTime_s : 0.0);
    const Pose2 from = T_world_odom.compose(m_planted[side]);
    out->feet[side].T_world_foot = ph.swinging ? geometry::lerp(from, m_walk->footsteps[ph.to].T_world_foot, ph.s) : from;
    out->feet[side].lift_m = ph.swinging ? ph.lift_m : 0.0;
  }
}

bool Body::tickWalk(bool zmpValid, const Vec2& zmpMeasured, const Vec2& comMeasured, const Pose2& T_world_odom,
                    BodySample* out, const MeasuredPlanting* measured) {
  if (m_walker.done() || m_walker.tick(&m_sample) != Status::kOk) return false;
  const Vec2 offset = zmpValid ? m_balancer.updateWithCom(zmpMeasured, m_sample.zmpModel_world, comMeasured,
                                                          m_sample.com_world)
                               : m_balancer.offset();
  moveFeet(T_world_odom, measured, out);
  out->walking = true;
  out->com_world = m_sample.com_world + offset;
  out->comPattern_world = m_sample.com_world;
  out->torsoYaw = m_sample.T_world_torso.yaw;
  out->zmpReference_world = m_sample.zmpReference_world;
  out->zmpModel_world = m_sample.zmpModel_world;
  out->balancerOffset_world = offset;
  const Vec2 carried = m_balancer.holdsAcrossPhases() ? out->comPattern_world : out->com_world;
  if (m_comKnown) m_comRate_world = (carried - m_com_world) * (1.0 / m_gains->dt);
  m_com_world = carried;
  m_comKnown = true;
  return true;
}

Status Body::stopWalk(bool noNewSwing) {
  NAMO_TRY(locomotion::stopWalk(m_sample.t, noNewSwing, m_footsteps, m_walk));
  return m_walker.planChanged();
}

Status Body::shiftWalk(const Vec2& offset_world) {
  NAMO_TRY(locomotion::shiftWalk(m_sample.t, offset_world, m_footsteps, m_walk));
  return m_walker.planChanged();
}

// Footsteps [0], [1] are the feet at the start; footstep i + 1 stands beside path pose i.
std::size_t Body::nextPathPose() const {
  std::size_t landed = 0;
  while (landed < m_walk->footsteps.size() && m_walk->footsteps[landed].tLand <= m_sample.t) ++landed;
  return landed > 2 ? landed - 1 : 1;
}

// Critically damped second order towards the target (semi-implicit Euler at
// the control period): position and rate stay continuous, the acceleration
// starts at kGlide_rad_s^2 times the gap (5 mm: 0.08 m/s^2, 7 mm of ZMP).
Vec2 Body::glide(const Vec2& target_world) {
  constexpr double kGlide_rad_s = 4.0;  // 95 % of the gap closed in 1.2 s
  if (!m_comKnown) {
    m_com_world = target_world;
    m_comRate_world = Vec2{};
    m_comKnown = true;
    return Vec2{};
  }
  const double dt = m_gains->dt;
  const Vec2 acc = (target_world - m_com_world) * (kGlide_rad_s * kGlide_rad_s) - m_comRate_world * (2.0 * kGlide_rad_s);
  m_comRate_world = m_comRate_world + acc * dt;
  m_com_world = m_com_world + m_comRate_world * dt;
  return acc;
}

void Body::stand(double torsoYaw, const Pose2& T_world_odom, BodySample* out) {
  for (std::size_t side = 0; side < 2; ++side) {
    out->feet[side].T_world_foot = T_world_odom.compose(m_planted[side]);
    out->feet[side].lift_m = 0.0;
  }
  // Where the walks stand: zmpForward ahead of the soles' midpoint.
  const Vec2 ahead{m_footsteps.zmpForward, 0.0};
  const Vec2 mid = (out->feet[0].T_world_foot.apply(ahead) + out->feet[1].T_world_foot.apply(ahead)) * 0.5;
  const Vec2 acc = glide(mid);
  out->walking = false;
  out->com_world = m_com_world;
  out->comPattern_world = m_com_world;
  out->torsoYaw = torsoYaw;
  out->zmpReference_world = mid;
  out->zmpModel_world = m_com_world - acc * (m_gains->comHeight / m_gains->gravity);
  out->balancerOffset_world = Vec2{};
}

void Body::balanceStanding(bool zmpValid, const Vec2& zmpMeasured, const Vec2& comMeasured, BodySample* out) {
  if (!m_balancer.holdsAcrossPhases()) return;
  const Vec2 offset = zmpValid ? m_balancer.updateWithCom(zmpMeasured, out->zmpModel_world, comMeasured,
                                                          out->comPattern_world)
                               : m_balancer.offset();
  out->com_world = out->comPattern_world + offset;
  out->balancerOffset_world = offset;
}

}  // namespace namo::exec
