// The executive's arms (paper 6.2 to 6.4): grasp, carry, release, with one
// hand (small objects) or two (large), on the robot model's waist and arms.
//   grasp:   one grasp sequence (core/control/grasp) per contact; the right
//            hand first, its solve moving the waist too, then the left with
//            the closed right hand kept on its grasp by an arm re-solve;
//   carry:   the hands fixed to the object's path (fixed-hand IK) with
//            spring-damper compliance from the wrist forces; a holding hand
//            whose grip force drops for a while has lost its object;
//   release: hands open over the first half of releaseTime_s, then the arms
//            return to the ready posture; with releaseRetract_m, the holding
//            hands first take the object back by the carry's reach, and once
//            open draw straight back before the arms return.
// The arms own the upper body's joints (waist, arms, fingers) in a model
// joint vector; the fingers follow each hand's closure (the thumb from open
// at 0 to its far limit, the other fingers as the URDF's mimic rules say).
// Joints are found by name through the model (ArmsSettings names them).
// Hands are indexed by common::Side. No heap.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "core/common/side.hpp"
#include "core/common/status.hpp"
#include "core/control/compliance.hpp"
#include "core/control/fixed_hands.hpp"
#include "core/control/grasp.hpp"
#include "core/control/ik.hpp"
#include "core/control/robot_model.hpp"
#include "core/exec/event.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::exec {

// A joint of the ready posture.
struct JointValue {
  const char* joint = "";
  double value_rad = 0.0;
};

struct ArmsSettings {
  control::GraspSettings grasp;
  control::FixedHandsSettings fixedHands;
  // Fixed-hand IK's lambda^2 floor while both hands hold [m^2] (0:
  // fixedHands'): a two-hand grasp can leave an elbow nearly straight,
  // where the undamped solve swings shoulder, elbow and wrist yaw.
  double twoHandIkMinDamping_m2 = 0.0;
  // While both hands hold, each closes at least this far, [0, 1] (0: as
  // the grasp closed it): a grasp ends as soon as the fingers press, and a
  // hand closed just enough to press a flat face reads no grip once the
  // carry draws the fingers off it.
  double twoHandHoldClosure = 0.0;
  // A two-hand grasp's preshape height and approach travel [m] (< 0: the
  // grasp's): a high preshape clears a one-hand grasp's fingers over the
  // object's rail, but a 15 kg table grasped so fell in its carry.
  double twoHandPreshapeHeight_m = -1.0;
  double twoHandApproachMaxTravel_m = -1.0;
  control::ComplianceSettings compliance;
  double releaseTime_s = 1.0;   // opening the hands and returning the arms, > 0
  // The pelvis the grasp keeps its world course against follows the
  // posture's through a first-order filter of this time constant (0: it is
  // the posture's, every tick). On a body whose balancer moves the pelvis
  // every tick, following it at once closes a loop arms -> COM -> pelvis ->
  // arms that rings at half the tick rate (physics: arm targets alternating
  // 0.001 -> 0.02 rad within 0.06 s, then a fall).
  double graspPelvisTime_s = 0.0;  // [s], >= 0
  // Holding hands move this far forward (pelvis x) over carryReachTime_s
  // from the carry's start, the object with them (0: where the grasp
  // closed). In physics the legs are solid: the grasp leaves the object's
  // face 0.3 m before the COM and a knee swinging forward touched it.
  double carryReach_m = 0.0;        // [m], >= 0
  double carryReachTime_s = 1.0;    // [s], > 0
  // Release with the hands drawn back (0: the joints go straight from the
  // grasp to ready). > 0: the closed hands first bring the object back by
  // the carry's reach over half of releaseTime_s (the object ends where
  // the plan put it), then open, then draw back this far along the pelvis
  // x over half of releaseTime_s, then the joints go to ready. In physics
  // the straight joint path swept the open fingers across the chair's face
  // (50 N at the wrist) and pushed it 10 cm on its casters.
  double releaseRetract_m = 0.0;    // [m], >= 0
  double dt_s = 0.005;          // the control tick
  // A holding hand whose grip force stays below gripLossFraction of the
  // grasp's finger-force threshold for more than gripLossTicks ticks has
  // lost its object.
  double gripLossFraction = 0.5;
  int gripLossTicks = 10;
  // JVRC-1's links and joints the arms use.
  const char* pelvisLink = "PELVIS_S";
  const char* torsoLink = "WAIST_R_S";       // after the waist joints
  const char* handLink[common::kSideCount] = {"l_wrist", "r_wrist"};
  const char* thumbJoint[common::kSideCount] = {"L_UTHUMB", "R_UTHUMB"};
  // Upper arms down, elbows bent: the hands in front of the hips, and the
  // arms' 16 kg close over the pelvis (the whole-body COM 4 cm in front of
  // it rather than 7 with the arms raised forward), so the pelvis swings
  // little off its path when the walk turns. Joints not named are 0.
  JointValue ready[6] = {{"R_SHOULDER_P", 0.0}, {"R_SHOULDER_R", -0.15}, {"R_ELBOW_P", -1.2},
                         {"L_SHOULDER_P", 0.0}, {"L_SHOULDER_R", 0.15},  {"L_ELBOW_P", -1.2}};
  // From the first release of a one-hand grasp on, these joints replace
  // ready's (physics: free hands rolled in for the walk out past the object
  // just placed, while two-hand grasps and what comes before keep ready).
  // An empty first joint name: off.
  JointValue readyAfterOneHand[6] = {};
  // The ready posture by the next grasp instead (readyAfterOneHand then
  // names the tucked joints; off: false): tucked before a one-hand grasp
  // or none, ready before a two-hand one and from a two-hand release to the
  // next one-hand release; chosen at each release and while standing or
  // walking between manipulations, where the joints move to it at
  // readyRate_radps. Physics, Figure 1 (one-hand chair): at ready the free
  // right hand brushed the chair on the approach walk (seeds 1, 2, 11).
  // Figure 4 (the table with two hands, then the chair): tucked after the
  // table, 4 of 12 seeds fell with a hip on the chair at the end of the
  // walk to it (ready: 2), and its grasp of the chair begun tucked closed
  // with the elbow 0.16 rad more bent and the elbow struck the chair in
  // the push (3 of 12).
  bool readyByNextGrasp = false;
  double readyRate_radps = 0.5;  // [rad/s] > 0
  // While the right hand alone grasps, the free left hand keeps the
  // position in the pelvis frame it had when the grasp began (the left arm
  // re-solved each tick on the waist the right hand's solve moves; false:
  // the left arm's joints stay). Physics, Figure 4 seed 9: reaching the
  // chair turned the waist 0.66 rad and rolled it 0.42, the free left hand
  // swung 0.28 m behind the COM and its fingers struck corridor_n (1,040 N
  // at the wrist as the push began, then a fall).
  bool holdFreeHand = false;
  // [m] >= 0: holdFreeHand only for a contact at least this far from the
  // pelvis in the floor plane (a reach that turns the waist far). Physics
  // 0.40: Figure 1's chair contact, 0.32 m ahead, lost 2 clean runs of 12
  // with the hold.
  double holdFreeHandFrom_m = 0.0;
  // readyByNextGrasp: before a one-hand grasp these joints replace
  // readyAfterOneHand's (empty first name: readyAfterOneHand's). Physics:
  // hands low and back for the walk up to the chair (higher, the forearms
  // reach forward and brushed it), above its rail for the walk away.
  JointValue readyBeforeOneHand[6] = {};
};

// What the arms read each tick.
struct ArmsSensors {
  Eigen::Vector3d wristForce_world[common::kSideCount] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // [N]
  double gripForce_N[common::kSideCount] = {};
};

// Receives the arms' events (the executive adds step and object, and hashes them).
class ArmsListener {
 public:
  virtual void onArmsEvent(EventType type, common::Status status, double a, double b, double c,
                           std::int32_t value) = 0;

 protected:
  ~ArmsListener() = default;
};

// The release's times from startRelease [s] (one timeline for tickRelease
// and whoever waits on it): with releaseRetract_m, the closed hands take the
// carry's reach back until reachBackEnd_s (0 with no reach), open until
// openEnd_s and draw back until drawBackEnd_s; without, they open until
// drawBackEnd_s (= openEnd_s, no draw-back). Then the arms go to ready
// until end_s.
struct ReleaseTimeline {
  double T_s = 0.0;             // ArmsSettings::releaseTime_s
  bool drawn = false;           // releaseRetract_m > 0
  double reachBackEnd_s = 0.0;
  double openEnd_s = 0.0;
  double drawBackEnd_s = 0.0;
  double end_s = 0.0;
};

enum class ArmsProgress : std::uint8_t {
  kRunning = 0,
  kDone = 1,      // grasp: every hand closed; release: arms back
  kFailed = 2,    // grasp failed (the status says why)
  kGripLost = 3,  // carry: a holding hand lost its object
};

class Arms {
 public:
  // Builds the chains and the ready posture from the model (which must
  // outlive the arms). kNotFound for a link or joint the model lacks,
  // kInvalidArgument for bad settings.
  [[nodiscard]] common::Status configure(const control::RobotModel& model, const ArmsSettings& settings,
                                         ArmsListener* listener);

  // Starts the grasp of up to two contacts (world frame [m]) with the pelvis
  // at T_world_pelvis. One contact: the right hand; two: each to the hand on
  // its side. The first failure is returned (after its kGraspEnd event).
  [[nodiscard]] common::Status startGrasp(const control::Pose3& T_world_pelvis, const Eigen::Vector3d* contacts_world,
                                          std::size_t count);
  // One grasp tick with the pelvis now at T_world_pelvis (it moves as the
  // arms reach: the grasp keeps its course in the world); *status holds the
  // failure when kFailed.
  [[nodiscard]] ArmsProgress tickGrasp(const ArmsSensors& sensors, const control::Pose3& T_world_pelvis,
                                       common::Status* status);

  // The grasp offsets in the pelvis frame from the arm angles that closed,
  // and the fixed-hand controller. kInvalidArgument when it cannot start.
  [[nodiscard]] common::Status startCarry();
  // One carry tick: the hands follow the nominal pelvis (the straight carry
  // path) with compliance; free hands keep their pose on the actual pelvis.
  [[nodiscard]] ArmsProgress tickCarry(const control::Pose3& T_world_pelvisNominal,
                                       const control::Pose3& T_world_pelvisActual, const ArmsSensors& sensors);

  // What the next grasp is (readyByNextGrasp): its hand count, 0 for none.
  // Chooses the ready posture the next release and tickIdle go to.
  void setNextGrasp(std::size_t hands);
  // One tick while no hand grasps, holds or releases (readyByNextGrasp):
  // every upper-body joint at most readyRate_radps x dt_s closer to ready.
  void tickIdle();

  void startRelease();
  // t_s: time since startRelease; kDone after releaseDuration_s().
  [[nodiscard]] ArmsProgress tickRelease(double t_s);
  [[nodiscard]] double releaseDuration_s() const;
  // The current release's timeline (valid from startRelease).
  [[nodiscard]] ReleaseTimeline releaseTimeline() const;

  // The upper body's joints (waist, arms, fingers; the rest 0), model order.
  [[nodiscard]] const control::ModelJointVector& joints() const { return m_q; }
  [[nodiscard]] double handClose(common::Side side) const { return m_hand[common::index(side)].close; }
  // Desired hand position [m] while grasping or holding, else zero.
  [[nodiscard]] const Eigen::Vector3d& handTarget(common::Side side) const {
    return m_hand[common::index(side)].target_world;
  }
  [[nodiscard]] bool holding(common::Side side) const { return m_hand[common::index(side)].active; }
  // Releasing: the hands have opened (the object is free).
  [[nodiscard]] bool handsOpen() const { return m_handsOpen; }
  [[nodiscard]] std::int32_t ikWarnings() const { return m_ikWarnings; }
  // The hand link of a side (for loads and wrist frames).
  [[nodiscard]] std::size_t handLink(common::Side side) const { return m_handLink[common::index(side)]; }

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

  [[nodiscard]] common::Status buildChains(const control::RobotModel& model);
  [[nodiscard]] common::Status buildFingers(const control::RobotModel& model);
  [[nodiscard]] common::Status startHand(common::Side side);
  // The grasp settings for this hand's grasp: the two-hand ones while the
  // other hand grasps too.
  [[nodiscard]] control::GraspSettings graspSettingsFor(common::Side side) const;
  [[nodiscard]] common::Status tickHand(common::Side side, const ArmsSensors& sensors, bool* done);
  void holdRightHand();
  void holdFreeHand();
  void chooseReady();
  [[nodiscard]] control::Pose3 followPelvis(const control::Pose3& T_world_pelvis) const;
  void setFingers();
  void fixedHandTargets(const control::Pose3& nominal, const control::Pose3& actual,
                        control::FixedHandsTargets* targets) const;
  [[nodiscard]] double reachNow() const;
  [[nodiscard]] common::Status holdPoses();
  void drawHandsBack(double back_m);
  void warn(common::Status status, double a, double b);
  [[nodiscard]] Hand& hand(common::Side side) { return m_hand[common::index(side)]; }
  [[nodiscard]] const Hand& hand(common::Side side) const { return m_hand[common::index(side)]; }

  ArmsSettings m_settings;
  ArmsListener* m_listener = nullptr;
  const control::RobotModel* m_model = nullptr;
  control::ModelChain m_pelvisToHand[common::kSideCount];  // waist + arm
  control::ModelChain m_pelvisToTorso;                     // the waist
  control::ModelChain m_torsoToLeft;                       // the left arm after the waist
  std::size_t m_handLink[common::kSideCount] = {};
  std::size_t m_thumb[common::kSideCount] = {};
  double m_thumbClosed[common::kSideCount] = {};
  control::ModelJointVector m_ready = control::ModelJointVector::Zero();
  control::ModelJointVector m_q = control::ModelJointVector::Zero();
  control::ModelJointVector m_releaseFrom = control::ModelJointVector::Zero();
  Hand m_hand[common::kSideCount];
  control::Pose3 m_graspPelvis;           // the pelvis while grasping (world)
  control::Pose3 m_T_pelvis_rightHold;    // the closed right hand while the left grasps
  Eigen::Vector3d m_p_pelvis_freeHand = Eigen::Vector3d::Zero();  // holdFreeHand's target
  bool m_holdFree = false;                // holdFreeHand applies to this grasp
  control::GraspSequence m_grasp[common::kSideCount];
  control::Compliance m_compliance[common::kSideCount];
  control::FixedHandsController m_fixedHands;
  control::FixedHandsWorkspace m_fixedWs;
  control::FixedHandsOutput m_fixedOut;
  control::IkWorkspace m_ikWs;
  control::IkResult m_ikResult;
  // readyByNextGrasp: which posture m_ready is; the next grasp's hands;
  // the last release was two-handed.
  std::uint8_t m_readyKind = 0;  // 0 ready, 1 tucked, 2 tucked before a one-hand grasp
  std::uint8_t m_nextHands = 0;
  bool m_afterTwoHand = false;
  int m_gripLostTicks = 0;
  int m_carryTicks = 0;
  double m_releaseReach = 0.0;  // [m] the reach the release takes back
  bool m_carried = false;       // the hands carried since the grasp (their reach is on)
  bool m_ikWarned = false;
  bool m_handsOpen = false;
  std::int32_t m_ikWarnings = 0;
};

}  // namespace namo::exec
