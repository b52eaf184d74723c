// Forward kinematics and the geometric Jacobian of a serial chain built from
// a ChainSpec (generated from the URDF, see chain_spec.hpp). Fixed-size
// Eigen only; a Chain is a few KiB and is built once, then used read-only.
#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/control/chain_spec.hpp"

namespace namo::control {

// Joint values of one chain in chain order (base to tip) [rad] or [m];
// entries at index >= Chain::dof() are unused and ignored.
using JointVector = Eigen::Matrix<double, static_cast<int>(limits::kMaxChainDof), 1>;
// Geometric Jacobian in the chain's base frame: rows 0-2 linear velocity of
// the tip origin [m/s], rows 3-5 angular velocity [rad/s], per unit joint
// rate. Columns at index >= dof() are zero.
using Jacobian = Eigen::Matrix<double, 6, static_cast<int>(limits::kMaxChainDof)>;

// A rigid transform T_A_B: orientation R_A_B and position p_A_B [m] of frame
// B in frame A. x_A = R * x_B + p.
struct Pose3 {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();

  [[nodiscard]] Pose3 operator*(const Pose3& bc) const { return {R * bc.R, R * bc.p + p}; }
  [[nodiscard]] Eigen::Vector3d apply(const Eigen::Vector3d& x_B) const { return R * x_B + p; }
  [[nodiscard]] Pose3 inverse() const {
    const Eigen::Matrix3d Rt = R.transpose();
    return {Rt, -(Rt * p)};
  }
  [[nodiscard]] bool isFinite() const;
};

// URDF rpy (fixed axes X, then Y, then Z): R = Rz(yaw) Ry(pitch) Rx(roll).
[[nodiscard]] Eigen::Matrix3d rotationFromRpy(double roll_rad, double pitch_rad, double yaw_rad);
// Rotation by angle_rad about a unit axis (Rodrigues).
[[nodiscard]] Eigen::Matrix3d rotationAboutAxis(const Eigen::Vector3d& unitAxis, double angle_rad);
// Unit quaternion (w, x, y, z) with w >= 0 of a rotation matrix.
[[nodiscard]] Eigen::Vector4d quaternionWxyz(const Eigen::Matrix3d& R);
// Rotation matrix of a quaternion (w, x, y, z); normalised first. A zero or
// non-finite quaternion gives Status::kInvalidArgument (R unchanged).
[[nodiscard]] common::Status rotationFromQuaternion(const Eigen::Vector4d& wxyz, Eigen::Matrix3d& R);
// Rotation vector (axis * angle, angle in [0, pi]) of R, i.e. log(R) [rad].
// Well-defined at 0 and at pi.
[[nodiscard]] Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R);

// The motion of one moving joint about (or along) its unit axis in the joint
// frame. Axis-aligned axes (the usual URDF case) take a cheaper rotation; a
// negative unit axis folds into the sign. Shared by Chain and RobotModel, so
// the chains and the whole-body model move joints with the same arithmetic.
struct JointAxis {
  enum class Kind : std::uint8_t { kX = 0, kY = 1, kZ = 2, kGeneral = 3 };
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit axis in the joint frame
  double sign = 1.0;  // motion by sign * q (reversed chain segments and -x/-y/-z axes)
  JointType type = JointType::kRevolute;
  Kind kind = Kind::kGeneral;

  // Unit axis a (non-zero, finite; normalised here); reversed: motion by -q.
  [[nodiscard]] static JointAxis make(const Eigen::Vector3d& a, JointType type, bool reversed);
  // T <- T * Motion(q).
  void apply(double q, Pose3& T) const;
  // The axis in the frame of T after apply() (the joint's own motion leaves it unchanged).
  [[nodiscard]] Eigen::Vector3d worldAxis(const Pose3& T) const { return T.R * (axis * sign); }
};

// A serial chain from spec.baseLink to spec.tipLink. Moving joints are
// numbered in path order; fixed segments are folded into constant transforms
// at build time. Names are pointers into the spec, which must outlive the
// Chain (generated specs are static).
class Chain {
 public:
  Chain() = default;

  // Validates the spec (capacities, finite values, non-zero axes, lower <=
  // upper) and precomputes the constant transforms.
  [[nodiscard]] static common::Status build(const ChainSpec& spec, Chain& out);

  [[nodiscard]] std::size_t dof() const { return m_dof; }
  [[nodiscard]] const char* name() const { return m_name; }
  [[nodiscard]] const char* baseLink() const { return m_baseLink; }
  [[nodiscard]] const char* tipLink() const { return m_tipLink; }
  [[nodiscard]] const char* jointName(std::size_t i) const { return m_joints[i].name; }
  [[nodiscard]] JointType jointType(std::size_t i) const { return m_joints[i].motion.type; }
  [[nodiscard]] double lower(std::size_t i) const { return m_joints[i].lower; }
  [[nodiscard]] double upper(std::size_t i) const { return m_joints[i].upper; }
  // Index of a joint by URDF name, or kNotFound.
  [[nodiscard]] common::Result<std::size_t> findJoint(const char* jointName) const;
  // True when every joint of q lies within its limits (inclusive) and is finite.
  [[nodiscard]] bool withinLimits(const JointVector& q) const;
  // Clamps each joint to its limits.
  void clampToLimits(JointVector& q) const;

  // T_base_tip for q. kInvalidArgument when a used entry of q is not finite.
  [[nodiscard]] common::Status forward(const JointVector& q, Pose3& T_base_tip) const;
  // T_base_tip and the geometric Jacobian (base frame, about the tip origin).
  [[nodiscard]] common::Status jacobian(const JointVector& q, Pose3& T_base_tip, Jacobian& J) const;

  // Unchecked versions for solvers that validated q already.
  void forwardUnchecked(const JointVector& q, Pose3& T_base_tip) const;
  void jacobianUnchecked(const JointVector& q, Pose3& T_base_tip, Jacobian& J) const;

 private:
  struct Joint {
    Eigen::Matrix3d preR = Eigen::Matrix3d::Identity();  // T_prev_jointframe (constant)
    Eigen::Vector3d preP = Eigen::Vector3d::Zero();
    JointAxis motion;
    double lower = 0.0;
    double upper = 0.0;
    const char* name = "";
    bool preRIdentity = true;    // skip a 3x3 product (most URDF origins have rpy 0)
  };

  // T <- T * Pre_i * Motion_i(q_i)
  void applyJoint(std::size_t i, double q, Pose3& T) const;

  Joint m_joints[limits::kMaxChainDof] = {};
  Pose3 m_post;  // T_lastjoint_tip (constant)
  std::size_t m_dof = 0;
  const char* m_name = "";
  const char* m_baseLink = "";
  const char* m_tipLink = "";
};

}  // namespace namo::control
