// The executive's arms (paper 6.2 to 6.4): grasp, carry, release, with one
// hand (small objects) or two (large), on JVRC-1's waist and 7-DOF arms.
//   grasp:   one grasp sequence (core/control/grasp) per contact; the right
//            hand first, its solve moving the waist too, then the left with
//            the closed right hand kept on its grasp by an arm re-solve;
//   carry:   the hands fixed to the object's path (fixed-hand IK) with
//            spring-damper compliance from the wrist forces; a holding hand
//            whose grip force drops for a while has lost its object;
//   release: hands open over the first half of releaseTime_s, then the arms
//            return to the ready posture.
// Hands are indexed [0] right, [1] left. Joint vectors: qRight() is the
// pelvis-to-right-wrist chain (waist yaw, pitch, roll + 7 right arm joints),
// qLeft() the 7 left arm joints. No heap.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "core/common/status.hpp"
#include "core/control/compliance.hpp"
#include "core/control/fixed_hands.hpp"
#include "core/control/grasp.hpp"
#include "core/control/ik.hpp"
#include "core/control/kinematics.hpp"
#include "core/exec/event.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::exec {

struct ArmsSettings {
  control::GraspSettings grasp;
  control::FixedHandsSettings fixedHands;
  control::ComplianceSettings compliance;
  double releaseTime_s = 1.0;   // opening the hands and returning the arms, > 0
  double pelvisHeight_m = 0.8;  // PELVIS_S above the floor, > 0
  double dt_s = 0.005;          // the control tick
  // A holding hand whose grip force stays below gripLossFraction of the
  // grasp's finger-force threshold for more than gripLossTicks ticks has
  // lost its object.
  double gripLossFraction = 0.5;
  int gripLossTicks = 10;
};

// What the arms read each tick.
struct ArmsSensors {
  double wristForce_world[2][3] = {};  // [N], [0] right, [1] left
  double gripForce[2] = {};            // [N]
};

// Receives the arms' events (the executive adds step and object, and hashes them).
class ArmsListener {
 public:
  virtual void onArmsEvent(EventType type, common::Status status, double a, double b, double c,
                           std::int32_t value) = 0;

 protected:
  ~ArmsListener() = default;
};

enum class ArmsProgress : std::uint8_t {
  kRunning = 0,
  kDone = 1,      // grasp: every hand closed; release: arms back
  kFailed = 2,    // grasp failed (the status says why)
  kGripLost = 3,  // carry: a holding hand lost its object
};

class Arms {
 public:
  // Builds the chains and the ready posture. kInvalidArgument for bad settings.
  [[nodiscard]] common::Status configure(const ArmsSettings& settings, ArmsListener* listener);

  // Starts the grasp of up to two contacts (world frame [m]) from the
  // standing torso pose. One contact: the right hand; two: each to the hand
  // on its side. The first failure is returned (after its kGraspEnd event).
  [[nodiscard]] common::Status startGrasp(const geometry::Pose2& T_world_torso, const Eigen::Vector3d* contacts_world,
                                          std::size_t count);
  // One grasp tick; *status holds the failure when kFailed.
  [[nodiscard]] ArmsProgress tickGrasp(const ArmsSensors& sensors, common::Status* status);

  // The grasp offsets in the pelvis frame from the arm angles that closed,
  // and the fixed-hand controller. kInvalidArgument when it cannot start.
  [[nodiscard]] common::Status startCarry();
  // One carry tick: the hands follow the nominal pelvis (the straight carry
  // path) with compliance; free hands keep their pose on the actual pelvis.
  [[nodiscard]] ArmsProgress tickCarry(const control::Pose3& T_world_pelvisNominal,
                                       const control::Pose3& T_world_pelvisActual, const ArmsSensors& sensors);

  void startRelease();
  // t_s: time since startRelease.
  [[nodiscard]] ArmsProgress tickRelease(double t_s);

  [[nodiscard]] const control::JointVector& qRight() const { return m_q[0]; }
  [[nodiscard]] const control::JointVector& qLeft() const { return m_q[1]; }
  [[nodiscard]] double handClose(int hand) const { return m_hand[hand].close; }
  // Desired hand position [m] while grasping or holding, else zero.
  [[nodiscard]] const Eigen::Vector3d& handTarget(int hand) const { return m_hand[hand].target_world; }
  [[nodiscard]] bool holding(int hand) const { return m_hand[hand].active; }
  // Releasing: the hands have opened (the object is free).
  [[nodiscard]] bool handsOpen() const { return m_handsOpen; }
  [[nodiscard]] std::int32_t ikWarnings() const { return m_ikWarnings; }

  // The pelvis frame of a planar torso pose at the pelvis height.
  [[nodiscard]] control::Pose3 pelvisPose(const geometry::Pose2& T_world_torso) const;

 private:
  // What one hand does; reset together.
  struct Hand {
    bool active = false;   // grasping or holding
    bool pending = false;  // to start after the other hand closed
    double close = 0.0;
    Eigen::Vector3d contact_world = Eigen::Vector3d::Zero();
    Eigen::Vector3d target_world = Eigen::Vector3d::Zero();
    control::Pose3 T_pelvis_hand;  // grasp offset while holding
  };

  [[nodiscard]] common::Status startHand(int hand);
  [[nodiscard]] common::Status tickHand(int hand, const ArmsSensors& sensors, bool* done);
  void holdRightHand();
  void fixedHandTargets(const control::Pose3& nominal, const control::Pose3& actual,
                        control::FixedHandsTargets* targets) const;
  void warn(common::Status status, double a, double b);

  ArmsSettings m_settings;
  ArmsListener* m_listener = nullptr;
  control::Chain m_pelvisToRight;  // waist + right arm
  control::Chain m_pelvisToWaist;
  control::Chain m_pelvisToLeft;   // waist + left arm (grasping)
  control::Chain m_waistToLeft;
  control::JointVector m_ready[2];
  control::JointVector m_q[2];
  control::JointVector m_releaseFrom[2];
  Hand m_hand[2];
  geometry::Pose2 m_graspTorso;           // where the robot stands while grasping
  control::Pose3 m_T_pelvis_rightHold;    // the closed right hand while the left grasps
  control::GraspSequence m_grasp[2];
  control::Compliance m_compliance[2];
  control::FixedHandsController m_fixedHands;
  control::FixedHandsWorkspace m_fixedWs;
  control::FixedHandsOutput m_fixedOut;
  control::IkWorkspace m_ikWs;
  control::IkResult m_ikResult;
  int m_gripLostTicks = 0;
  bool m_ikWarned = false;
  bool m_handsOpen = false;
  std::int32_t m_ikWarnings = 0;
};

}  // namespace namo::exec
