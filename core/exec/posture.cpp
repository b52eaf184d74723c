#include "core/exec/posture.hpp"

#include "core/exec/leg_odometry.hpp"

namespace namo::exec {

using common::Side;
using common::Status;

Status Posture::configure(const control::RobotModel& model, const control::LegModel& legs,
                          const PostureSettings& settings) {
  if (!(settings.pelvisHeight_m > 0.0)) return Status::kInvalidArgument;
  m_model = &model;
  m_legs = &legs;
  m_settings = settings;
  m_legSeed.setZero();
  m_pelvisFromCom.setZero();
  m_lastPelvis = control::Pose3{};
  m_ws = control::WholeBodyWorkspace{};
  m_wb = control::WholeBodyResult{};
  return Status::kOk;
}

control::Pose3 Posture::predictPelvis(const geometry::Vec2& com, double yaw) const {
  return flatPose({com.x + m_pelvisFromCom.x(), com.y + m_pelvisFromCom.y(), yaw}, m_settings.pelvisHeight_m);
}

Status Posture::solve(const BodySample& body, const control::ModelJointVector& q_upper,
                      const common::VectorBase<control::PointLoad>& loads, PostureResult& result) {
  if (m_model == nullptr) return Status::kInvalidArgument;
  control::WholeBodyInput in{*m_model, *m_legs};
  in.com_world_m = Eigen::Vector2d(body.com_world.x, body.com_world.y);
  in.pelvisYaw_rad = body.torsoYaw;
  in.pelvisHeight_m = m_settings.pelvisHeight_m;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const locomotion::FootState& f = body.feet[common::index(side)];
    in.T_world_sole[common::index(side)] = flatPose(f.T_world_foot, f.lift_m);
  }
  in.q = q_upper;
  // Leg IK picks the exact solution nearest last tick's legs.
  for (Side side : {Side::kLeft, Side::kRight}) {
    for (std::size_t k = 0; k < control::kLegDof; ++k) {
      const int j = static_cast<int>(m_legs->modelJoint(side, k));
      in.q(j) = m_legSeed(j);
    }
  }
  for (std::size_t i = 0; i < loads.size(); ++i) (void)in.loads.pushBack(loads[i]);
  const control::Pose3 guess = predictPelvis(body.com_world, body.torsoYaw);
  in.usePelvisGuess = true;
  in.pelvisGuess_world_m = Eigen::Vector2d(guess.p.x(), guess.p.y());
  const Status s = control::solveWholeBody(in, m_settings.wholeBody, m_ws, m_wb);
  if (s == Status::kInvalidArgument) return s;
  return finish(s, result);
}

// The last solve becomes the result and the next seed and prediction.
Status Posture::finish(Status s, PostureResult& result) {
  m_legSeed = m_wb.q;
  m_pelvisFromCom = Eigen::Vector2d(m_wb.T_world_pelvis.p.x() - m_wb.com_world_m.x(),
                                    m_wb.T_world_pelvis.p.y() - m_wb.com_world_m.y());
  m_lastPelvis = m_wb.T_world_pelvis;
  result.q = m_wb.q;
  result.T_world_pelvis = m_wb.T_world_pelvis;
  result.com_world = m_wb.com_world_m;
  result.iterations = m_wb.iterations;
  return s;
}

}  // namespace namo::exec
