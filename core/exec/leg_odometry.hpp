// What the robot feels of itself, from its joint angles and force sensors
// (the robot port carries no pose):
//   - leg odometry: the stance sole stays where it was planted, so
//     T_odom_pelvis = T_odom_stance * T_pelvis_stance(q)^-1; the stance
//     passes to the other sole when that one carries more than
//     stanceShare of the feet's load, and the new stance is planted where
//     the joints put it (flat on the floor). The odometry frame is the world
//     at the start: reset() puts the pelvis at the scene's start pose.
//   - the measured ZMP: each foot's centre of pressure from its ankle
//     wrench, on the sole plane, weighted by its vertical force;
//   - wrist forces in the world, from the wrist sensors' frames.
// Planar poses are (x, y, yaw about z). No heap.
#pragma once

#include "core/common/side.hpp"
#include "core/common/status.hpp"
#include "core/control/robot_model.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::exec {

// A 6-axis force/torque reading in its sensor's frame.
struct Wrench {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();
};

struct LegOdometrySettings {
  double stanceShare = 0.6;   // (0.5, 1): the other sole's share of the load that takes the stance
  double minLoad_N = 50.0;    // less on both feet: not standing, the stance is kept
};

// The planar pose (x, y, yaw about z) of a 3D frame, and a flat frame of one.
[[nodiscard]] geometry::Pose2 planarPose(const control::Pose3& T);
[[nodiscard]] control::Pose3 flatPose(const geometry::Pose2& p, double z_m = 0.0);

class LegOdometry {
 public:
  // The model must outlive the odometry.
  [[nodiscard]] common::Status configure(const control::RobotModel& model, const LegOdometrySettings& settings);
  // The pelvis at T_odom_pelvis (its height from the joints), both soles
  // where the joints put them; the lower one is the stance.
  [[nodiscard]] common::Status reset(const geometry::Pose2& T_odom_pelvis, const control::ModelJointVector& q);
  // One tick: the measured joints and the feet's vertical loads [N].
  [[nodiscard]] common::Status update(const control::ModelJointVector& q, const double (&load_N)[2]);

  [[nodiscard]] const control::Pose3& pelvis() const { return m_T_odom_pelvis; }
  [[nodiscard]] geometry::Pose2 pelvisPlanar() const { return planarPose(m_T_odom_pelvis); }
  [[nodiscard]] const control::Pose3& sole(common::Side side) const { return m_T_odom_sole[common::index(side)]; }
  [[nodiscard]] const control::Pose3 (&soles() const)[common::kSideCount] { return m_T_odom_sole; }
  [[nodiscard]] common::Side stance() const { return m_stance; }

 private:
  [[nodiscard]] common::Status measureSoles(const control::ModelJointVector& q);
  void place();

  const control::RobotModel* m_model = nullptr;
  LegOdometrySettings m_settings;
  common::Side m_stance = common::Side::kLeft;
  control::Pose3 m_T_odom_stance;
  control::Pose3 m_T_odom_pelvis;
  control::Pose3 m_T_odom_sole[common::kSideCount];
  control::Pose3 m_T_pelvis_sole[common::kSideCount];  // this tick's
};

// The ZMP [m] in the odometry frame from the ankle wrenches ([0] left) and
// the soles' odometry poses (the ankle frames are the soles' without the
// sole offset). False (zmp untouched) when the feet carry less than
// minLoad_N together.
[[nodiscard]] bool measuredZmp(const control::RobotModel& model, const control::Pose3 (&T_odom_sole)[2],
                               const Wrench (&ankle)[2], double minLoad_N, geometry::Vec2* zmp_odom);

}  // namespace namo::exec
