// Grasp sequence (paper 6.2.1) as a state machine ticked at the control
// rate. All positions are in the arm chain's base frame (the torso, z up).
//   1. IK for the preshape point: preshapeHeight_m above the contact and
//      preshapeBack_m closer to the robot (against the approach direction).
//   2. Rest-to-rest minimum-jerk motion of the hand to the preshape point
//      (position along the straight line, orientation about one axis),
//      solved by IK every tick.
//   3. Move down (-z) at approachSpeed until the wrist force passes
//      wristForceThreshold_N, then
//   4. move forward (approach direction) likewise. Each approach re-solves
//      IK every tick, travels at most approachMaxTravel_m and fails with
//      kTimeout after approachTimeout_s without contact.
//   5. Close the hand at closeRate until the finger force passes
//      fingerForceThreshold_N (kTimeout after closeTimeout_s).
// Phase kDone is success; kFailed keeps the failure status and the phase it
// failed in. Commands stay at the last good configuration after a failure.
#pragma once

#include <cstdint>

#include "core/common/status.hpp"
#include "core/control/ik.hpp"
#include "core/control/kinematics.hpp"

namespace namo::control {

enum class GraspPhase : std::uint8_t {
  kIdle = 0,
  kMoveToPreshape = 1,
  kApproachDown = 2,
  kApproachForward = 3,
  kClosing = 4,
  kDone = 5,
  kFailed = 6,
};

[[nodiscard]] const char* toString(GraspPhase phase);

struct GraspSettings {
  double preshapeHeight_m = 0.05;
  double preshapeBack_m = 0.05;
  double preshapeDuration_s = 1.5;       // spline duration to the preshape
  double approachSpeed_m_per_s = 0.03;
  double approachMaxTravel_m = 0.10;     // per approach; then wait for contact or time-out
  double approachTimeout_s = 6.0;        // per approach
  double wristForceThreshold_N = 8.0;
  double closeRate_per_s = 0.5;          // hand closure fraction per second
  double closeTimeout_s = 4.0;
  double fingerForceThreshold_N = 4.0;
  IkSettings ik;                         // preshape solve
  IkSettings trackingIk = trackingDefaults();  // per-tick approach solves (warm start)

  static IkSettings trackingDefaults() {
    IkSettings s;
    s.maxIterations = 30;
    s.maxRestarts = 0;
    s.iterationsPerAttempt = 30;
    return s;
  }
};

// Sensor readings for one tick.
struct GraspInput {
  double dt_s = 0.005;
  double wristForce_N = 0.0;   // magnitude of the wrist F/T force [N]
  double fingerForce_N = 0.0;  // fingertip / hand closing force [N]
};

// Commands for one tick.
struct GraspCommand {
  JointVector q = JointVector::Zero();  // arm chain joint command [rad]
  double handClosure = 0.0;             // 0 open .. 1 closed
  Eigen::Vector3d p_base_hand = Eigen::Vector3d::Zero();  // commanded hand position [m]
  GraspPhase phase = GraspPhase::kIdle;
};

class GraspSequence {
 public:
  // p_base_contact: contact point [m]; approachDir_base: horizontal
  // direction from the robot towards the object (normalised here, z
  // ignored); R_base_hand: desired hand orientation for the whole sequence.
  // Solves the preshape IK from q_current; its failure is returned (and the
  // sequence is kFailed). The chain must outlive the sequence.
  [[nodiscard]] common::Status start(const Chain& arm, const JointVector& q_current,
                                     const Eigen::Vector3d& p_base_contact,
                                     const Eigen::Vector3d& approachDir_base,
                                     const Eigen::Matrix3d& R_base_hand, const GraspSettings& settings);

  // Advances by input.dt_s and writes the command. Returns the sequence
  // status: kOk while running or done, the failure once kFailed;
  // kInvalidArgument for a bad sample (the sequence goes on).
  [[nodiscard]] common::Status tick(const GraspInput& input, GraspCommand& command);
  // The chain's base moved (the whole-body balance moves the pelvis as the
  // arm reaches): every point and direction of the sequence is re-expressed
  // in the new base frame, so the hand keeps its course in the world.
  void rebase(const Pose3& T_newBase_oldBase);

  [[nodiscard]] GraspPhase phase() const { return m_phase; }
  [[nodiscard]] GraspPhase failedPhase() const { return m_failedPhase; }
  [[nodiscard]] common::Status status() const { return m_status; }
  [[nodiscard]] const Eigen::Vector3d& preshapePoint() const { return m_preshape; }

 private:
  void fail(common::Status status);
  void enter(GraspPhase phase);
  [[nodiscard]] common::Status track(const Eigen::Vector3d& p_target);
  [[nodiscard]] common::Status track(const Eigen::Vector3d& p_target, const Eigen::Matrix3d& R_target, bool tolerant);
  void fillCommand(GraspCommand& command) const;

  const Chain* m_arm = nullptr;
  GraspSettings m_settings;
  IkWorkspace m_ikWorkspace;
  JointVector m_q = JointVector::Zero();
  Eigen::Vector3d m_contact = Eigen::Vector3d::Zero();
  Eigen::Vector3d m_forward = Eigen::Vector3d::UnitX();
  Eigen::Matrix3d m_R = Eigen::Matrix3d::Identity();       // hand orientation from the preshape on
  Eigen::Matrix3d m_startR = Eigen::Matrix3d::Identity();  // at the start of the move to the preshape
  Eigen::Vector3d m_preshape = Eigen::Vector3d::Zero();
  Eigen::Vector3d m_hand = Eigen::Vector3d::Zero();
  Eigen::Vector3d m_phaseStart = Eigen::Vector3d::Zero();
  double m_phaseTime_s = 0.0;
  double m_closure = 0.0;
  GraspPhase m_phase = GraspPhase::kIdle;
  GraspPhase m_failedPhase = GraspPhase::kIdle;
  common::Status m_status = common::Status::kOk;
};

}  // namespace namo::control
