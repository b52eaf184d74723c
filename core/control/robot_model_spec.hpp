// Compile-time description of a whole robot from its URDF, as written by
// tools/urdf_chain_gen into core/control/generated/: every joint and every
// link in URDF order, plus the sole frame of each foot. Plain constexpr data
// (it stays in flash on the embedded targets); RobotModel (robot_model.hpp)
// is built from it once and keeps pointers into it.
#pragma once

#include <cstddef>

#include "core/common/side.hpp"
#include "core/control/chain_spec.hpp"

namespace namo::control {

// One URDF <joint>. The joint frame is the child link's frame:
//   T_parent_child = T_origin(xyz, rpy) * Motion(axis, q).
struct JointSpec {
  const char* name = "";
  JointType type = JointType::kFixed;
  const char* parentLink = "";
  const char* childLink = "";
  double xyz_m[3] = {0.0, 0.0, 0.0};    // origin in the parent link [m]
  double rpy_rad[3] = {0.0, 0.0, 0.0};  // URDF fixed-axis roll, pitch, yaw [rad]
  double axis[3] = {1.0, 0.0, 0.0};     // in the joint frame; any non-zero length
  double lower = 0.0;                   // [rad] or [m]; -kUnlimited for continuous
  double upper = 0.0;                   // [rad] or [m]; kUnlimited for continuous
  double velocity = 0.0;                // limit [rad/s] or [m/s]; 0 = not given
  double effort = 0.0;                  // limit [N m] or [N]; 0 = not given
  // URDF <mimic>: q = mimicMultiplier * q(mimicJoint) + mimicOffset; "" = none.
  const char* mimicJoint = "";
  double mimicMultiplier = 1.0;
  double mimicOffset = 0.0;
};

// One URDF <link>: its mass and inertia (zero for frames without <inertial>).
struct LinkSpec {
  const char* name = "";
  double mass_kg = 0.0;
  double com_m[3] = {0.0, 0.0, 0.0};  // centre of mass in the link frame [m]
  // Inertia about the COM in the link frame's axes [kg m^2]: ixx ixy ixz iyy iyz izz.
  double inertia_kg_m2[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
};

// A foot's sole frame: on the floor plane under the ankle, axes parallel to
// the ankle link's (x forward, z up when the foot is flat), and the foot's
// contact face in it.
struct SoleSpec {
  const char* ankleLink = "";
  double xyz_m[3] = {0.0, 0.0, 0.0};  // sole origin in the ankle link frame [m]
  double xMin_m = 0.0;                // contact face (its bounding rectangle) in the sole frame [m]
  double xMax_m = 0.0;
  double yMin_m = 0.0;
  double yMax_m = 0.0;
};

struct RobotModelSpec {
  const char* name = "";
  std::size_t linkCount = 0;
  const LinkSpec* links = nullptr;  // linkCount entries, URDF order
  std::size_t jointCount = 0;
  const JointSpec* joints = nullptr;  // jointCount entries, URDF order
  SoleSpec soles[common::kSideCount] = {};  // indexed by common::index(Side)
};

}  // namespace namo::control
