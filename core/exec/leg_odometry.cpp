#include "core/exec/leg_odometry.hpp"

#include "core/common/dmath.hpp"

namespace namo::exec {

using common::Side;
using common::Status;
using geometry::Pose2;

Pose2 planarPose(const control::Pose3& T) { return {T.p.x(), T.p.y(), common::datan2(T.R(1, 0), T.R(0, 0))}; }

control::Pose3 flatPose(const Pose2& p, double z) {
  control::Pose3 T;
  double s = 0.0;
  double c = 0.0;
  common::dsincos(p.yaw, &s, &c);
  T.R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  T.p = Eigen::Vector3d(p.x, p.y, z);
  return T;
}

Status LegOdometry::configure(const control::RobotModel& model, const LegOdometrySettings& settings) {
  if (model.dof() == 0 || !(settings.stanceShare > 0.5 && settings.stanceShare < 1.0) ||
      !(settings.minLoad_N >= 0.0)) {
    return Status::kInvalidArgument;
  }
  m_model = &model;
  m_settings = settings;
  return Status::kOk;
}

// The soles for q in the pelvis frame.
Status LegOdometry::measureSoles(const control::ModelJointVector& q) {
  for (Side side : {Side::kLeft, Side::kRight}) {
    NAMO_TRY(m_model->solePose(q, side, m_T_pelvis_sole[common::index(side)]));
  }
  return Status::kOk;
}

// The pelvis and the soles in the odometry frame, from the stance.
void LegOdometry::place() {
  m_T_odom_pelvis = m_T_odom_stance * m_T_pelvis_sole[common::index(m_stance)].inverse();
  for (Side side : {Side::kLeft, Side::kRight}) {
    m_T_odom_sole[common::index(side)] = m_T_odom_pelvis * m_T_pelvis_sole[common::index(side)];
  }
}

Status LegOdometry::reset(const Pose2& T_odom_pelvis, const control::ModelJointVector& q) {
  NAMO_TRY(measureSoles(q));
  const control::Pose3& left = m_T_pelvis_sole[common::index(Side::kLeft)];
  const control::Pose3& right = m_T_pelvis_sole[common::index(Side::kRight)];
  m_stance = left.p.z() <= right.p.z() ? Side::kLeft : Side::kRight;
  const control::Pose3& stance = m_stance == Side::kLeft ? left : right;
  // The pelvis height above the stance sole, its heading as given.
  const control::Pose3 pelvis = flatPose(T_odom_pelvis, -stance.p.z());
  m_T_odom_stance = flatPose(planarPose(pelvis * stance));
  place();
  return Status::kOk;
}

Status LegOdometry::update(const control::ModelJointVector& q, const double (&load)[2]) {
  NAMO_TRY(measureSoles(q));
  const Side other = common::other(m_stance);
  const double total = load[0] + load[1];
  if (total > m_settings.minLoad_N && load[common::index(other)] > m_settings.stanceShare * total) {
    // Planted where the joints put it now, flat on the floor.
    const control::Pose3 T_odom_pelvis = m_T_odom_stance * m_T_pelvis_sole[common::index(m_stance)].inverse();
    m_T_odom_stance = flatPose(planarPose(T_odom_pelvis * m_T_pelvis_sole[common::index(other)]));
    m_stance = other;
  }
  place();
  return Status::kOk;
}

bool measuredZmp(const control::RobotModel& model, const control::Pose3 (&T_odom_sole)[2], const Wrench (&ankle)[2],
                 double minLoad_N, geometry::Vec2* zmp_odom) {
  geometry::Vec2 sum;
  double fz = 0.0;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const control::SoleFrame& sole = model.sole(side);
    const Wrench& w = ankle[common::index(side)];
    const double f = w.force_N.z();
    if (!(f > 0.0)) continue;
    // Centre of pressure on the sole plane, d below the ankle:
    //   p = (-tau_y - f_x d, tau_x - f_y d) / f_z in the ankle frame.
    const double d = -sole.T_ankle_sole.p.z();
    const Eigen::Vector3d cop_ankle((-w.torque_Nm.y() - w.force_N.x() * d) / f,
                                    (w.torque_Nm.x() - w.force_N.y() * d) / f, -d);
    const control::Pose3 T_odom_ankle = T_odom_sole[common::index(side)] * sole.T_ankle_sole.inverse();
    const Eigen::Vector3d p = T_odom_ankle.apply(cop_ankle);
    sum = sum + geometry::Vec2{p.x(), p.y()} * f;
    fz += f;
  }
  if (!(fz > minLoad_N)) return false;
  *zmp_odom = sum * (1.0 / fz);
  return true;
}

}  // namespace namo::exec
