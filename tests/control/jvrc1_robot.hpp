// JVRC-1's model and legs built once, the executive's ready arm posture, a
// carried 15 kg object and walking-like whole-body instants: shared by the
// control tests and tools/control_bench (so no gtest here).
#pragma once

#include <random>

#include "core/common/dmath.hpp"
#include "core/control/generated/jvrc1_model.hpp"
#include "core/control/whole_body.hpp"

namespace namo::control::test {

struct Jvrc1Robot {
  RobotModel model;
  LegModel legs;
  bool ok = false;  // both built

  Jvrc1Robot() {
    ok = RobotModel::build(generated::kJvrc1Model, model) == common::Status::kOk &&
         LegModel::build(model, "PELVIS_S", kJvrc1LegJoints, legs) == common::Status::kOk;
  }
  const Chain& legChain(common::Side side) const { return legs.chain(side).chain; }
  void set(ModelJointVector& q, const char* joint, double value) const {
    q(static_cast<Eigen::Index>(model.findJoint(joint).valueOr(0))) = value;
  }
  // The executive's ready posture: arms forward, elbows bent, hands in front.
  ModelJointVector ready() const {
    ModelJointVector q = ModelJointVector::Zero();
    set(q, "R_SHOULDER_P", -0.6);
    set(q, "R_SHOULDER_R", -0.15);
    set(q, "R_ELBOW_P", -1.2);
    set(q, "L_SHOULDER_P", -0.6);
    set(q, "L_SHOULDER_R", 0.15);
    set(q, "L_ELBOW_P", -1.2);
    return q;
  }
  // Half of a 15 kg object in each hand, 0.1 m below the wrist.
  PointLoads carried() const {
    PointLoads loads;
    for (const char* wrist : {"r_wrist", "l_wrist"}) {
      (void)loads.pushBack({model.findLink(wrist).valueOr(0), 7.5, Eigen::Vector3d(0.0, 0.0, -0.1)});
    }
    return loads;
  }
};

// One JVRC-1 for every test of a program (built on first use).
inline const Jvrc1Robot& jvrc1() {
  static const Jvrc1Robot robot;
  return robot;
}

// A sole (or any frame) flat on the floor.
inline Pose3 flatPose(double x, double y, double yaw) {
  Pose3 T;
  T.R = rotationAboutAxis(Eigen::Vector3d::UnitZ(), yaw);
  T.p = Eigen::Vector3d(x, y, 0.0);
  return T;
}

// A random walking-like instant: feet 0.09-0.105 m either side of the
// mid-line, one up to 0.1 m ahead and the other as far behind (0.2 m steps
// in double support), feet turned up to 0.05 rad, the pelvis
// maxPelvisHeight_m - 0.07 .. maxPelvisHeight_m high, arms ready, and the
// COM target within 2 cm of the feet's midpoint along the walk and 5 cm
// across (where preview control keeps it at 0.8 s per step). Draws are in
// separate declarators: their order is then defined.
inline WholeBodyInput walkingInstant(const Jvrc1Robot& r, std::mt19937_64& rng, double maxPelvisHeight_m) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double yaw = common::kPi * u(rng), x = 2.0 * u(rng), y = 2.0 * u(rng), stagger = 0.1 * u(rng);
  const double wl = 0.0975 + 0.0075 * u(rng), yawL = 0.05 * u(rng);
  const double wr = 0.0975 + 0.0075 * u(rng), yawR = 0.05 * u(rng);
  const double h = maxPelvisHeight_m - 0.035 + 0.035 * u(rng), dx = 0.02 * u(rng), dy = 0.05 * u(rng);
  const Pose3 T_world_mid = flatPose(x, y, yaw);
  WholeBodyInput in{r.model, r.legs};
  in.T_world_sole[common::index(common::Side::kLeft)] = T_world_mid * flatPose(stagger, wl, yawL);
  in.T_world_sole[common::index(common::Side::kRight)] = T_world_mid * flatPose(-stagger, -wr, yawR);
  in.pelvisYaw_rad = yaw;
  in.pelvisHeight_m = h;
  in.com_world_m = T_world_mid.apply(Eigen::Vector3d(dx, dy, 0.0)).head<2>();
  in.q = r.ready();
  return in;
}

// The next 5 ms tick after `answer`: the COM target 1 mm on along the
// heading, warm-started from the answer's joints and its pelvis moved as far.
inline void nextTick(WholeBodyInput& in, const WholeBodyResult& answer) {
  const Eigen::Vector2d move = 0.001 * Eigen::Vector2d(common::dcos(in.pelvisYaw_rad), common::dsin(in.pelvisYaw_rad));
  in.com_world_m += move;
  in.q = answer.q;
  in.usePelvisGuess = true;
  in.pelvisGuess_world_m = answer.T_world_pelvis.p.head<2>() + move;
}

}  // namespace namo::control::test
