// Every joint's target from what the walk and the arms want (the paper's
// onboard computer, 6.1 to 6.3): the whole-body COM where the body wants
// it, the pelvis at its heading and height, the soles where the feet go
// (lifted while they swing), the waist, arms and fingers as the arms set
// them. control::solveWholeBody places the pelvis so that the whole-body
// COM (URDF masses, arms and held loads included) follows, with both legs
// from leg IK. The pelvis it chose last tick, relative to the COM, predicts
// where it will be (the arms are solved for that pelvis first). No heap.
#pragma once

#include "core/common/status.hpp"
#include "core/control/leg_ik.hpp"
#include "core/control/robot_model.hpp"
#include "core/control/whole_body.hpp"
#include "core/exec/body.hpp"

namespace namo::exec {

struct PostureSettings {
  double pelvisHeight_m = 0.8;  // PELVIS_S above the floor, > 0
  control::WholeBodySettings wholeBody;
};

struct PostureResult {
  control::ModelJointVector q = control::ModelJointVector::Zero();  // every joint's target [rad]
  control::Pose3 T_world_pelvis;
  Eigen::Vector3d com_world = Eigen::Vector3d::Zero();  // achieved whole-body COM [m]
  int iterations = 0;
};

class Posture {
 public:
  // The model and legs must outlive the posture.
  [[nodiscard]] common::Status configure(const control::RobotModel& model, const control::LegModel& legs,
                                         const PostureSettings& settings);
  // The pelvis expected for a COM target and heading: last tick's pelvis
  // offset from its COM (before the first solve, the pelvis under the COM).
  [[nodiscard]] control::Pose3 predictPelvis(const geometry::Vec2& com_world, double yaw) const;
  // Solves the legs and the pelvis for the body's wish and the given upper
  // body (q_upper: every non-leg joint; its leg entries seed leg IK). The
  // status is solveWholeBody's; the result holds its last iterate always.
  [[nodiscard]] common::Status solve(const BodySample& body, const control::ModelJointVector& q_upper,
                                     const common::VectorBase<control::PointLoad>& loads, PostureResult& result);
  // The pelvis of the last solve (world estimate at that tick).
  [[nodiscard]] const control::Pose3& lastPelvis() const { return m_lastPelvis; }


 private:
  [[nodiscard]] common::Status finish(common::Status status, PostureResult& result);

  const control::RobotModel* m_model = nullptr;
  const control::LegModel* m_legs = nullptr;
  PostureSettings m_settings;
  control::WholeBodyWorkspace m_ws;
  control::WholeBodyResult m_wb;
  control::ModelJointVector m_legSeed = control::ModelJointVector::Zero();
  Eigen::Vector2d m_pelvisFromCom = Eigen::Vector2d::Zero();  // world, last solve
  control::Pose3 m_lastPelvis;
};

}  // namespace namo::exec
