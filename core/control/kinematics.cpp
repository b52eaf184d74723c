#include "core/control/kinematics.hpp"

#include <cmath>
#include <cstring>

#include "core/common/dmath.hpp"

namespace namo::control {

using common::Status;

namespace {

bool finite3(const double v[3]) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// Limits may be infinite (continuous joints) but never NaN.
bool validLimits(double lower, double upper) {
  return !std::isnan(lower) && !std::isnan(upper) && lower <= upper;
}

}  // namespace

bool Pose3::isFinite() const { return R.allFinite() && p.allFinite(); }

Eigen::Matrix3d rotationFromRpy(double roll_rad, double pitch_rad, double yaw_rad) {
  double sr = 0.0, cr = 1.0, sp = 0.0, cp = 1.0, sy = 0.0, cy = 1.0;
  common::dsincos(roll_rad, &sr, &cr);
  common::dsincos(pitch_rad, &sp, &cp);
  common::dsincos(yaw_rad, &sy, &cy);
  Eigen::Matrix3d R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

Eigen::Matrix3d rotationAboutAxis(const Eigen::Vector3d& a, double angle_rad) {
  double s = 0.0, c = 1.0;
  common::dsincos(angle_rad, &s, &c);
  const double v = 1.0 - c;
  Eigen::Matrix3d R;
  R << c + a.x() * a.x() * v, a.x() * a.y() * v - a.z() * s, a.x() * a.z() * v + a.y() * s,
      a.y() * a.x() * v + a.z() * s, c + a.y() * a.y() * v, a.y() * a.z() * v - a.x() * s,
      a.z() * a.x() * v - a.y() * s, a.z() * a.y() * v + a.x() * s, c + a.z() * a.z() * v;
  return R;
}

Eigen::Vector4d quaternionWxyz(const Eigen::Matrix3d& R) {
  // Shepperd: divide by the largest of the four candidates for stability.
  const double tr = R(0, 0) + R(1, 1) + R(2, 2);
  Eigen::Vector4d q;
  if (tr >= R(0, 0) && tr >= R(1, 1) && tr >= R(2, 2)) {
    const double s = std::sqrt(1.0 + tr) * 2.0;
    q << 0.25 * s, (R(2, 1) - R(1, 2)) / s, (R(0, 2) - R(2, 0)) / s, (R(1, 0) - R(0, 1)) / s;
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    const double s = std::sqrt(1.0 + R(0, 0) - R(1, 1) - R(2, 2)) * 2.0;
    q << (R(2, 1) - R(1, 2)) / s, 0.25 * s, (R(0, 1) + R(1, 0)) / s, (R(0, 2) + R(2, 0)) / s;
  } else if (R(1, 1) >= R(2, 2)) {
    const double s = std::sqrt(1.0 + R(1, 1) - R(0, 0) - R(2, 2)) * 2.0;
    q << (R(0, 2) - R(2, 0)) / s, (R(0, 1) + R(1, 0)) / s, 0.25 * s, (R(1, 2) + R(2, 1)) / s;
  } else {
    const double s = std::sqrt(1.0 + R(2, 2) - R(0, 0) - R(1, 1)) * 2.0;
    q << (R(1, 0) - R(0, 1)) / s, (R(0, 2) + R(2, 0)) / s, (R(1, 2) + R(2, 1)) / s, 0.25 * s;
  }
  if (q(0) < 0.0) q = -q;
  return q / q.norm();
}

Status rotationFromQuaternion(const Eigen::Vector4d& wxyz, Eigen::Matrix3d& R) {
  if (!wxyz.allFinite()) return Status::kInvalidArgument;
  const double n = wxyz.norm();
  if (!(n > 1e-12)) return Status::kInvalidArgument;
  const double w = wxyz(0) / n, x = wxyz(1) / n, y = wxyz(2) / n, z = wxyz(3) / n;
  R << 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),  //
      2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),      //
      2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y);
  return Status::kOk;
}

Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d v(0.5 * (R(2, 1) - R(1, 2)), 0.5 * (R(0, 2) - R(2, 0)),
                          0.5 * (R(1, 0) - R(0, 1)));
  const double s = v.norm();                                  // sin(angle)
  const double c = 0.5 * (R(0, 0) + R(1, 1) + R(2, 2) - 1.0);  // cos(angle)
  const double angle = common::datan2(s, c);
  if (s > 1e-7) return v * (angle / s);
  if (c > 0.0) return v;  // angle ~ 0: sin(angle) ~ angle
  // angle ~ pi: axis from the symmetric part, R = 2 a a^T - I.
  Eigen::Vector3d a;
  int k = 0;
  if (R(1, 1) > R(k, k)) k = 1;
  if (R(2, 2) > R(k, k)) k = 2;
  const double ak = std::sqrt(std::fmax(0.0, 0.5 * (R(k, k) + 1.0)));
  for (int i = 0; i < 3; ++i) a(i) = (i == k) ? ak : 0.5 * (R(i, k) + R(k, i)) * 0.5 / ak;
  // Keep the sign consistent with the (small) antisymmetric part.
  if (a.dot(v) < 0.0) a = -a;
  return a * (angle / a.norm());
}

JointAxis JointAxis::make(const Eigen::Vector3d& a, JointType type, bool reversed) {
  JointAxis m;
  m.type = type;
  m.sign = reversed ? -1.0 : 1.0;
  m.axis = a / a.norm();
  m.kind = Kind::kGeneral;
  for (int k = 0; k < 3; ++k) {
    if (m.axis(k) == 1.0 || m.axis(k) == -1.0) {
      m.kind = static_cast<Kind>(k);
      if (m.axis(k) < 0.0) m.sign = -m.sign;
      m.axis = Eigen::Vector3d::Unit(k);
    }
  }
  return m;
}

void JointAxis::apply(double q, Pose3& T) const {
  const double angle = sign * q;
  if (type == JointType::kPrismatic) {
    T.p += T.R * (axis * angle);
    return;
  }
  double s = 0.0, c = 1.0;
  common::dsincos(angle, &s, &c);
  Eigen::Matrix3d& R = T.R;
  switch (kind) {
    case Kind::kX: {
      const Eigen::Vector3d c1 = R.col(1), c2 = R.col(2);
      R.col(1) = c * c1 + s * c2;
      R.col(2) = c * c2 - s * c1;
      break;
    }
    case Kind::kY: {
      const Eigen::Vector3d c0 = R.col(0), c2 = R.col(2);
      R.col(0) = c * c0 - s * c2;
      R.col(2) = s * c0 + c * c2;
      break;
    }
    case Kind::kZ: {
      const Eigen::Vector3d c0 = R.col(0), c1 = R.col(1);
      R.col(0) = c * c0 + s * c1;
      R.col(1) = c * c1 - s * c0;
      break;
    }
    case Kind::kGeneral:
      R = R * rotationAboutAxis(axis, angle);
      break;
  }
}

Status Chain::build(const ChainSpec& spec, Chain& out) {
  if (spec.segmentCount > limits::kMaxChainSegments) return Status::kCapacityExceeded;
  Chain c;
  c.m_name = spec.name;
  c.m_baseLink = spec.baseLink;
  c.m_tipLink = spec.tipLink;
  Pose3 pending;  // fixed transform since the last moving joint
  for (std::size_t s = 0; s < spec.segmentCount; ++s) {
    const SegmentSpec& seg = spec.segments[s];
    if (!finite3(seg.xyz_m) || !finite3(seg.rpy_rad) || !finite3(seg.axis)) {
      return Status::kInvalidArgument;
    }
    Pose3 origin;
    origin.R = rotationFromRpy(seg.rpy_rad[0], seg.rpy_rad[1], seg.rpy_rad[2]);
    origin.p = Eigen::Vector3d(seg.xyz_m[0], seg.xyz_m[1], seg.xyz_m[2]);
    if (seg.type == JointType::kFixed) {
      pending = pending * (seg.reversed ? origin.inverse() : origin);
      continue;
    }
    if (seg.type != JointType::kRevolute && seg.type != JointType::kPrismatic) {
      return Status::kInvalidArgument;
    }
    if (c.m_dof >= limits::kMaxChainDof) return Status::kCapacityExceeded;
    if (!validLimits(seg.lower, seg.upper)) return Status::kInvalidArgument;
    const Eigen::Vector3d axis(seg.axis[0], seg.axis[1], seg.axis[2]);
    if (!(axis.norm() > 1e-12)) return Status::kDegenerate;
    Joint& j = c.m_joints[c.m_dof++];
    if (!seg.reversed) pending = pending * origin;
    j.preR = pending.R;
    j.preP = pending.p;
    j.preRIdentity = (pending.R == Eigen::Matrix3d::Identity());
    j.motion = JointAxis::make(axis, seg.type, seg.reversed);
    j.lower = seg.lower;
    j.upper = seg.upper;
    j.name = seg.jointName;
    pending = seg.reversed ? origin.inverse() : Pose3{};
  }
  c.m_post = pending;
  out = c;
  return Status::kOk;
}

common::Result<std::size_t> Chain::findJoint(const char* jointName) const {
  if (jointName == nullptr) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < m_dof; ++i) {
    if (std::strcmp(m_joints[i].name, jointName) == 0) return i;
  }
  return Status::kNotFound;
}

bool Chain::withinLimits(const JointVector& q) const {
  for (std::size_t i = 0; i < m_dof; ++i) {
    if (!std::isfinite(q(static_cast<Eigen::Index>(i)))) return false;
    if (q(static_cast<Eigen::Index>(i)) < m_joints[i].lower ||
        q(static_cast<Eigen::Index>(i)) > m_joints[i].upper) {
      return false;
    }
  }
  return true;
}

void Chain::clampToLimits(JointVector& q) const {
  for (std::size_t i = 0; i < m_dof; ++i) {
    double& v = q(static_cast<Eigen::Index>(i));
    // Plain comparisons (std::fmin/fmax are library calls); NaN -> lower.
    v = !(v >= m_joints[i].lower) ? m_joints[i].lower : (v > m_joints[i].upper ? m_joints[i].upper : v);
  }
}

void Chain::applyJoint(std::size_t i, double q, Pose3& T) const {
  const Joint& j = m_joints[i];
  T.p += T.R * j.preP;
  if (!j.preRIdentity) T.R = T.R * j.preR;
  j.motion.apply(q, T);
}

void Chain::forwardUnchecked(const JointVector& q, Pose3& T_base_tip) const {
  Pose3 T;
  for (std::size_t i = 0; i < m_dof; ++i) applyJoint(i, q(static_cast<Eigen::Index>(i)), T);
  T_base_tip = T * m_post;
}

void Chain::jacobianUnchecked(const JointVector& q, Pose3& T_base_tip, Jacobian& J) const {
  // Joint axes z_i and origins o_i in the base frame, then the tip.
  Eigen::Matrix<double, 3, static_cast<int>(limits::kMaxChainDof)> z;
  Eigen::Matrix<double, 3, static_cast<int>(limits::kMaxChainDof)> o;
  Pose3 T;
  for (std::size_t i = 0; i < m_dof; ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    // The joint's own motion leaves its axis and origin unchanged, so read
    // them after applying it.
    applyJoint(i, q(c), T);
    z.col(c) = m_joints[i].motion.worldAxis(T);
    o.col(c) = T.p;
  }
  T_base_tip = T * m_post;
  J.setZero();
  for (std::size_t i = 0; i < m_dof; ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    const Eigen::Vector3d zi = z.col(c);
    if (m_joints[i].motion.type == JointType::kPrismatic) {
      J.block<3, 1>(0, c) = zi;
    } else {
      const Eigen::Vector3d r = T_base_tip.p - o.col(c);
      J.block<3, 1>(0, c) = zi.cross(r);
      J.block<3, 1>(3, c) = zi;
    }
  }
}

Status Chain::forward(const JointVector& q, Pose3& T_base_tip) const {
  if (!q.head(static_cast<Eigen::Index>(m_dof)).allFinite()) return Status::kInvalidArgument;
  forwardUnchecked(q, T_base_tip);
  return Status::kOk;
}

Status Chain::jacobian(const JointVector& q, Pose3& T_base_tip, Jacobian& J) const {
  if (!q.head(static_cast<Eigen::Index>(m_dof)).allFinite()) return Status::kInvalidArgument;
  jacobianUnchecked(q, T_base_tip, J);
  return Status::kOk;
}

}  // namespace namo::control
