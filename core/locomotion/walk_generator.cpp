#include "core/locomotion/walk_generator.hpp"

#include <cmath>

namespace namo::locomotion {

using common::Status;

Status WalkGenerator::start(const WalkPlan* plan, const PreviewGains* gains) {
  m_done = true;
  if (plan == nullptr || gains == nullptr || plan->phases.empty() || gains->count == 0 ||
      !(gains->dt > 0.0)) {
    return Status::kInvalidArgument;
  }
  m_plan = plan;
  m_gains = gains;
  m_origin_world = zmpReferenceAt(*plan, 0.0);
  NAMO_TRY(m_controller.reset(gains, {0.0, 0.0}, {0.0, 0.0}));
  for (std::size_t i = 1; i <= gains->count; ++i) {
    NAMO_TRY(m_controller.setReference(
        i, zmpReferenceAt(*plan, static_cast<double>(i) * gains->dt) - m_origin_world));
  }
  m_tick = 0;
  m_lastTick = static_cast<std::int64_t>(std::ceil(plan->duration / gains->dt));
  m_done = false;
  return Status::kOk;
}

Status WalkGenerator::planChanged() {
  if (m_plan == nullptr || m_gains == nullptr || m_done) return Status::kInvalidArgument;
  // The ring holds r(k + i) for the next tick k = m_tick.
  for (std::size_t i = 1; i <= m_gains->count; ++i) {
    const double t = static_cast<double>(m_tick + static_cast<std::int64_t>(i)) * m_gains->dt;
    NAMO_TRY(m_controller.setReference(i, zmpReferenceAt(*m_plan, t) - m_origin_world));
  }
  const std::int64_t last = static_cast<std::int64_t>(std::ceil(m_plan->duration / m_gains->dt));
  m_lastTick = last > m_tick ? last : m_tick;
  return Status::kOk;
}

std::int64_t WalkGenerator::tickCount() const { return m_lastTick + 1; }

Status WalkGenerator::tick(WalkSample* sample) {
  if (m_done || m_plan == nullptr) return Status::kOutOfRange;
  const double dt = m_gains->dt;
  const CartState& s = m_controller.state();
  if (sample != nullptr) {
    sample->tick = m_tick;
    sample->t = static_cast<double>(m_tick) * dt;
    sample->zmpReference_world = m_controller.reference() + m_origin_world;
    sample->zmpModel_world = m_controller.modelZmp() + m_origin_world;
    sample->com_world = geometry::Vec2{s.x[0], s.y[0]} + m_origin_world;
    sample->comVelocity_world = {s.x[1], s.y[1]};
    sample->comAcceleration_world = {s.x[2], s.y[2]};
    sample->T_world_torso = {sample->com_world.x, sample->com_world.y, torsoYawAt(*m_plan, sample->t)};
  }
  const double tFuture = static_cast<double>(m_tick + 1 + static_cast<std::int64_t>(m_gains->count)) * dt;
  m_controller.tick(zmpReferenceAt(*m_plan, tFuture) - m_origin_world);
  if (m_tick >= m_lastTick) m_done = true;
  ++m_tick;
  return Status::kOk;
}

}  // namespace namo::locomotion
