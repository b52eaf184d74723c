// The executive (paper sections 6 and 7): carries out a NAMO plan as walk,
// grasp, manipulate, release, ..., walk to the goal, on a fixed-rate control
// tick (200 Hz default) with tracker updates in between (30 Hz).
//
// It is a phase state machine (one handler per Phase) over small parts:
//   WorldEstimate  the belief of the world, refreshed from every tracker frame;
//   Localiser      odometry history and the world-from-odometry estimate;
//   walk policy    the path of each walk (walk_policy.hpp, shared with `namo walk`);
//   Body           footsteps, ZMP preview control, the balancer, the feet;
//   Arms           grasp, carry (fixed hands, compliance), release.
// Per action (a plan step), from the current belief:
//   navigate:   the 41-action lattice plans a path from the estimated torso
//               pose in the current world; a path that cannot be planned is
//               "blocked": NAMO replans.
//   manipulate: the object must be within replanDistance of where the plan
//               expects it (else NAMO replans from the current state); the
//               grasp runs per hand on the contact moved by the object's
//               small measured offset; the robot then walks the step's
//               straight path with the hands fixed to the object, and
//               releases.
// NAMO replanning (core/planner planNamo) builds a scene from the belief
// (plan_scene.hpp): movable footprints moved by their estimated motion, mesh
// objects posed there with their hulls and contacts from the posed mesh as
// `namo plan` has them, the robot at its estimated pose.
//
// Frames. The robot executes torso and foot commands in its odometry frame
// (T_odom_torso); the tracker measures the true T_world_torso. The executive
// commands T_odom_torso = T_world_odom^-1 T_world_torso(plan), which closes
// the loop on odometry drift.
//
// Determinism: every Event and every tick's command are added to a Hash64
// (hash()); the same sensor and tracker inputs give the same hash on every
// target. Settings / Workspace / ExecStatus as the other solvers; no heap.
#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "core/common/fixed_vector.hpp"
#include "core/common/hash.hpp"
#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/common/side.hpp"
#include "core/control/compliance.hpp"
#include "core/control/fixed_hands.hpp"
#include "core/control/grasp.hpp"
#include "core/control/generated/jvrc1_model.hpp"
#include "core/control/kinematics.hpp"
#include "core/control/leg_ik.hpp"
#include "core/control/robot_model.hpp"
#include "core/control/whole_body.hpp"
#include "core/exec/arms.hpp"
#include "core/exec/body.hpp"
#include "core/exec/event.hpp"
#include "core/exec/grasp_positioning.hpp"
#include "core/exec/leg_odometry.hpp"
#include "core/exec/localiser.hpp"
#include "core/exec/plan_scene.hpp"
#include "core/exec/planning_memory.hpp"
#include "core/exec/posture.hpp"
#include "core/exec/walk_policy.hpp"
#include "core/exec/walk_watch.hpp"
#include "core/exec/world_estimate.hpp"
#include "core/geometry/vec2.hpp"
#include "core/locomotion/balancer.hpp"
#include "core/locomotion/clearance.hpp"
#include "core/locomotion/footsteps.hpp"
#include "core/locomotion/nav_lattice.hpp"
#include "core/locomotion/preview_control.hpp"
#include "core/locomotion/walk_generator.hpp"
#include "core/perception/marker_frame.hpp"
#include "core/perception/marker_labeler.hpp"
#include "core/planner/namo_planner.hpp"
#include "core/planner/namo_settings.hpp"
#include "core/planner/plan.hpp"
#include "core/planner/scene.hpp"

namespace namo::exec {

enum class Phase : std::uint8_t {
  kIdle = 0,     // not started
  kSettle = 1,   // standing, letting the estimate converge before an action
  kWalk = 2,     // walking a navigate step
  kGrasp = 3,    // grasp sequence
  kCarry = 4,    // walking a manipulate step holding the object
  kRelease = 5,  // opening the hands, arms back to the ready posture
  kDone = 6,     // goal reached
  kFailed = 7,   // stopped; ExecResult::status says why
};

[[nodiscard]] const char* toString(Phase phase);

struct ExecSettings {
  std::int64_t controlPeriodUs = 5000;   // [us] the tick; must match preview.dt
  planner::NamoSettings namo;
  locomotion::NavSettings nav = navDefaults();
  locomotion::FootstepSettings footsteps = footstepDefaults();
  locomotion::PreviewSettings preview;
  locomotion::BalancerSettings balancer;
  // Foot tilt control: the IMU's pelvis attitude against the legs' (leg
  // odometry stands the stance sole flat) is how far the feet have rolled
  // over a sole edge; the ankles turn them back by tiltGain of it, damped by
  // the gyro over tiltDamping. 0 (off): a robot whose joints hold exactly
  // (the kinematic plant) has feet that never roll.
  double tiltGain = 0.0;        // [-]
  double tiltDamping = 0.0;     // [s]
  double tiltTime = 1.0;        // [s] the accelerometer's pull on the integrated gyro
  // The measured ZMP on the feet where the walk planted them (true), not
  // where leg odometry has them: a sole that slides at lift-off (physics)
  // moves the robot against its plan, and the ZMP against the planned feet
  // is what the balancer can act on. false: leg odometry's soles.
  bool zmpOnPlantedFeet = false;
  // WalkSettings::taperExtraClearance (physics: on; with
  // preferredExtraClearance below; here it packs beside the flag above).
  bool taperExtraClearance = false;
  // A walking foot that lands is planted part of the way towards the sole
  // leg odometry measured (Body::tickWalk, PlantingSettings). In physics the
  // feet land short of the asked yaw; planted as asked, the miss carried
  // into every later step and the torso (0.10 rad on gen_012_m06 seed 1 in
  // 15 s). plantingInCarry: carries too.
  PlantingSettings planting;
  bool plantingInCarry = true;
  bool turnWhereExtraFits = false;  // WalkSettings::turnWhereExtraFits
  control::GraspSettings grasp;
  control::FixedHandsSettings fixedHands;
  control::ComplianceSettings compliance;
  // Before each grasp, up to maxSteps short walks that bring the contact
  // into the plan's grasp region (paper 6.5.1; maxSteps 0: none).
  GraspPositioningSettings graspPositioning;
  // [m] 0: off. A walk to a grasp that ended with the contact farther than
  // this from its planned spot (the torso estimate against the plan's grasp
  // pose) is walked again by the lattice, once per grasp, before the grasp:
  // long walks drift (physics suite: 7-18 cm after 40-55 s walks, and the
  // grasp then timed out or fell).
  double graspRewalkBeyond = 0.0;
  perception::LabelSettings label;
  LegOdometrySettings legOdometry;
  control::WholeBodySettings wholeBody;
  // The robot: its model (from the URDF) and the names of its leg joints.
  const control::RobotModelSpec* robot = &control::generated::kJvrc1Model;
  const control::LegJointNames (*legJoints)[common::kSideCount] = &control::kJvrc1LegJoints;

  double navTolerance = 0.05;      // [m] lattice goal tolerance before a manipulation
  double navYawTolerance = 0.05;   // [rad]
  // The walk to the goal aims within this fraction of the scene's goal
  // tolerance (room for the drift of the walk), with this yaw tolerance.
  double finalToleranceFraction = 0.5;
  double finalYawTolerance = 0.035;  // [rad]
  // Walks to the goal after the plan's last step when drift left the robot
  // short of it; then kFailed with kOutOfRange.
  int maxFinalWalks = 2;
  // [m] >= 0: the goal counts as reached when the estimate is this much
  // inside the scene's tolerance (at most down to the final walk's own,
  // finalToleranceFraction of it), else a final walk follows, while
  // maxFinalWalks are left (then the tolerance itself): the
  // estimate itself is a few cm off (physics: Figure 4 seed 6 ended 0.09996
  // m from the goal by its estimate, 0.1003 m by the truth).
  double goalAcceptMargin = 0.0;
  // [m] WalkSettings::goalRoomShift_m for the walks to the goal.
  double goalRoomShift = 0.0;
  // An object farther than this from where the plan expects it [m] (or
  // turned by more than replanYaw [rad]) invalidates the rest of the plan.
  double replanDistance = 0.05;
  double replanYaw = 0.1;
  int maxReplans = 8;              // then kFailed with kBudgetExhausted
  // Opt-in (0: off) [m]: walks are re-aimed at each footstep landing by up
  // to this much towards where the commanded COM must go so the estimated
  // one follows the path (Body::shiftWalk on the footsteps not yet
  // swinging). Physics: the soles slide at each lift-off and over a 40-90 s
  // walk the commanded COM ran 10-18 cm from the true one, which the
  // estimate tracked within 2 cm; shoulders and hips then touched walls.
  double walkReaimStep = 0.0;
  // [m] >= 0: only the drift's growth beyond this is re-aimed against (the
  // short walks' few cm are left as the other settings were tuned with).
  double walkReaimDeadBand = 0.0;
  // Only until the run's first grasp begins, and while the plan manipulates
  // nothing (physics: re-aimed, the walks among and after manipulations
  // fell more: Figure 4 seeds 1-12, 3 falls -> 6; gen100_013_m27, re-aimed
  // on the walk to the goal after a grasp that timed out, fell).
  bool walkReaimFreePlansOnly = false;
  double pelvisHeight = 0.72;      // [m] of PELVIS_S above the floor while walking
  double localisationGain = 0.2;   // per tracker frame in which the robot is seen
  // The applied correction follows the tracker's estimate through a first-
  // order filter at the tick rate, so commanded torso motion stays smooth
  // (a step would show as a ZMP spike) [s].
  double localisationTime = 0.5;
  double settleTime = 0.5;         // [s] standing before each action
  double releaseTime = 1.0;        // [s] opening the hands and returning the arms
  double graspPelvisTime = 0.0;    // [s] ArmsSettings::graspPelvisTime_s (physics: 0.2)
  double carryReach = 0.0;         // [m] ArmsSettings::carryReach_m (physics: 0.08)
  // [m] a walk to a grasp aims this far behind the grasp pose along its
  // heading, [0, 0.1]: with FootstepSettings::zmpForward the walk's last
  // COM, and so the torso, stands that far ahead of the feet planted at the
  // target (physics: 3 cm, and the true torso 2 cm more).
  double graspStandBack = 0.0;
  double releaseRetract = 0.0;     // [m] ArmsSettings::releaseRetract_m (physics: 0.1)
  // Two-hand carries (large objects, both hands holding) only; one-hand
  // carries and walks elsewhere never see these (off by default).
  struct TwoHandSettings {
    // The carry walks at the heading the robot stood at to grasp, not the
    // plan's: the hands' nominal pelvis keeps the grasp's heading, and at
    // the plan's the pelvis turned by the difference in one tick.
    bool atGraspYaw = false;
    // The wrists' measured downward forces enter the whole-body COM as
    // loads (true); false: none, for a grasp that leaves the object's
    // weight on its casters (physics' planar grip).
    bool wristLoads = true;
    // The approach walk to such a grasp goes straight when its target lies
    // straight ahead on a clear segment (WalkSettings::straightWhenClear).
    bool straightApproach = false;
    // Fixed-hand IK's lambda^2 floor [m^2] (0: fixedHands' own).
    double ikMinDamping = 0.0;
    // [m] WalkSettings::approachBackoff_m for the walks after such a carry
    // (until the next carry): past the object just placed to the next grasp.
    double approachBackoff = 0.0;
    // [m] ExecSettings::preferredExtraClearance for those walks (< 0: the same).
    double extraClearance = -1.0;
    // [0, 1] ArmsSettings::twoHandHoldClosure.
    double holdClosure = 0.0;
    // [m] ArmsSettings::twoHandPreshapeHeight_m, twoHandApproachMaxTravel_m.
    double preshapeHeight = -1.0;
    double approachMaxTravel = -1.0;
    // [m] the carry walks this much farther than the plan's placement (then
    // half of it, then none) where the robot's and the object's extra
    // travel is clear of everything else: the least-work placement leaves
    // the walk past it 5 cm of corridor beyond the robot's disc, and the
    // arms hang at the disc's edge.
    double carryExtra = 0.0;
  };
  TwoHandSettings twoHand;
  const JointValue* armsReady = nullptr;  // 6 joints: ArmsSettings::ready (null: its default)
  // 6 joints: ArmsSettings::readyAfterOneHand (null: off).
  const JointValue* armsReadyAfterOneHand = nullptr;
  // ArmsSettings::readyByNextGrasp, readyRate_radps [rad/s].
  bool armsReadyByNextGrasp = false;
  double armsReadyRate = 0.5;
  bool holdFreeHand = false;  // ArmsSettings::holdFreeHand (physics: true)
  double holdFreeHandFrom = 0.0;  // [m] ArmsSettings::holdFreeHandFrom_m (physics: 0.40)
  // 6 joints: ArmsSettings::readyBeforeOneHand (null: off).
  const JointValue* armsReadyBeforeOneHand = nullptr;
  // After a release the torso stands at the grasp standoff, a few cm outside
  // its safety disc; the next walk first steps straight back this far [m]
  // (in 0.1 m lattice back steps, as far as the space allows), so turning
  // away does not let the walking sway brush the object just placed.
  double releaseRetreat = 0.2;
  // Each walk is planned first with up to this much more clearance [m] than
  // nav.clearanceMargin (room for the walking sway, 5 to 7 cm at the torso,
  // and estimate error), limited to what the start pose has, so a walk never
  // comes closer to obstacles than where it starts, where the space allows;
  // where that finds no path, with the margin alone.
  double preferredExtraClearance = 0.05;
  // [m] the disc is shrunk by this when the start estimate lies inside the
  // safety margin (after a release, say), to walk out.
  double escapeShrink = 0.03;
  double maxObjectAge = 1.0;       // [s] an object unseen longer is waited for ...
  double lostTimeout = 6.0;        // [s] ... this long, then the executive fails (kNotSeen)
  // A holding hand whose grip force stays below this fraction of the
  // grasp's finger-force threshold for more than gripLossTicks ticks has
  // lost its object: the carry stops, the hands open and NAMO replans.
  double gripLossFraction = 0.5;
  int gripLossTicks = 10;
  // [m] a held object this far from where the grasp carries it has slipped:
  // the carry stops at its next footstep, releases and replans
  // (HeldWatchSettings::slipDistance_m says why 7 cm).
  double heldSlipDistance = 0.07;
  // [s] the hands then take the object back by its slip over this long
  // (smoothly: the arms' joints follow at the tick rate).
  double heldCorrectionTime = 0.5;

  static locomotion::FootstepSettings footstepDefaults() {
    locomotion::FootstepSettings s;
    // The whole-body COM sways less with the ZMP inside the sole centres, and
    // the pelvis sways 1.5 (walking) to 2.5 (carrying, the arms held on the
    // object) times as much as the COM: the legs' and arms' mass stays behind.
    s.zmpInward = 0.02;
    return s;
  }

  static locomotion::NavSettings navDefaults() {
    locomotion::NavSettings s;
    s.expansionBudget = 60000;
    s.heuristicWeight = 2.0;
    // 1.5 cm beyond the checker's radius - 1 cm: room for the walking sway.
    s.clearanceMargin = 0.015;
    return s;
  }
};

// Sensor values of one tick, as the firmware takes them from the robot port
// (port::RobotSensors; frames as stated there).
struct ExecSensors {
  std::int64_t timeUs = 0;
  std::size_t jointCount = 0;            // must be the robot model's dof()
  control::ModelJointVector jointAngle = control::ModelJointVector::Zero();  // [rad], model order
  Wrench foot[common::kSideCount];       // ankle frames (lfsensor, rfsensor)
  Wrench wrist[common::kSideCount];      // wrist frames (lhsensor, rhsensor)
  double gripForce_N[common::kSideCount] = {};
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();  // pelvis IMU, pelvis frame
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();  // specific force, pelvis frame
};

// Commands of one tick: a position target for every model joint and a grip
// per hand, then what they mean (plots and checks; world: the executive's
// estimate, odom: the robot's odometry frame). Sides: common::Side order.
struct ExecCommand {
  std::int64_t timeUs = 0;
  Phase phase = Phase::kIdle;
  std::int32_t step = -1;
  std::size_t jointCount = 0;            // the model's dof()
  control::ModelJointVector jointTarget = control::ModelJointVector::Zero();  // [rad], model order
  double grip[common::kSideCount] = {};  // 0 open .. 1 closed
  geometry::Pose2 T_world_torso;         // the pelvis the joints put (planar)
  geometry::Pose2 T_odom_torso;          // the same in the odometry frame
  double pelvisHeight = 0.0;             // [m]
  geometry::Pose2 T_odom_foot[common::kSideCount];  // sole centres asked for
  double footLift[common::kSideCount] = {};          // [m] swing height, 0 in contact
  bool walking = false;                  // the COM follows a walk's pattern (else it stands over the feet)
  geometry::Vec2 com_world;              // COM asked for: the pattern's plus the balancer's [m]
  geometry::Vec2 comPattern_world;       // the preview-control COM [m]
  geometry::Vec2 comAchieved_world;      // the whole-body COM of the targets [m]
  geometry::Vec2 zmpReference_world;     // r(k) [m]
  geometry::Vec2 zmpModel_world;         // cart-table ZMP of the pattern [m]
  geometry::Vec2 zmpMeasured_world;      // from the feet [m]
  bool zmpValid = false;                 // the feet carry the robot
  geometry::Vec2 balancerOffset_world;   // [m]
  double handTarget_world[common::kSideCount][3] = {};  // desired hand positions [m] (0 when free)
  std::int32_t heldObject = -1;          // scene object in the hands, -1 none
};

void hashCommand(const ExecCommand& command, common::Hash64* hash);

// What the run did.
struct ExecResult {
  common::Status status = common::Status::kOk;  // kOk while running or done
  Phase phase = Phase::kIdle;
  std::int32_t replans = 0;
  std::int32_t plans = 0;                 // NAMO plans made (1 + replans)
  std::int32_t navQueries = 0;
  std::int64_t navExpansions = 0;
  std::int64_t planExpansions = 0;
  std::int32_t stepsDone = 0;             // plan steps completed (all plans)
  std::int32_t manipulations = 0;
  std::int32_t ikWarnings = 0;           // arm solves that missed
  std::int32_t postureWarnings = 0;      // ticks whose whole-body solve missed (reach, limits)
  std::uint64_t movedMask = 0;            // bit i: scene object i was manipulated (i < 64)
  double goalDistance = 0.0;              // [m] at the end
  std::int64_t startUs = -1;              // first tick
  std::int64_t endUs = -1;                // tick of kDone / kFailed
};

// Caller-owned big buffers (static storage on the firmware). The NAMO and
// lattice workspaces come in through a PlanningMemory (core/exec/
// planning_memory.hpp), either two workspaces kept apart or one shared
// storage; NamoWorkspace<kCells> and NavWorkspaceN<...> are sized by their
// template parameters (host defaults NamoWorkspace100 and NavWorkspace).
struct ExecWorkspace {
  explicit ExecWorkspace(PlanningMemory& memory) : planning(memory) {}
  PlanningMemory& planning;
  perception::LabelWorkspace label;
  planner::Scene planScene;       // the belief as a scene, for replanning (plan_scene.hpp)
  planner::MeshView planMeshes[limits::kMaxPlanMeshes];  // its meshes, posed at the estimates
  // Needed for a scene with meshes (host only: 115 KiB), caller-owned.
  geometry::MeshWorkspace* mesh = nullptr;
  planner::Plan plan;
  locomotion::NavObstacles obstacles;
  locomotion::NavResult navResult;  // the last lattice query
  common::Status navStatus = common::Status::kInternal;  // its status (solveWalk's)
  WalkResult walkResult;            // the current walk's path
  locomotion::WalkPlan walk;
  locomotion::PreviewGains gains;
};

class Executive final : private ArmsListener {
 public:
  // Validates and prepares (gains, chains, labeller). scene and templates
  // are copied; the workspace, sink and the scene's meshes (Scene::meshes,
  // the caller's) must outlive the executive. kInvalidArgument for
  // inconsistent settings or templates, or a scene with meshes and no
  // workspace->mesh; kCapacityExceeded for meshes beyond kMaxPlanMeshes.
  [[nodiscard]] common::Status configure(const planner::Scene& scene, const TrackingTemplates& templates,
                                         const ExecSettings& settings, ExecWorkspace* workspace, EventSink* sink);

  // A tracker frame (positions in the world frame) received at nowUs.
  // The robot's odometry at the frame's time is taken from the recent ticks.
  [[nodiscard]] common::Status perceive(const perception::MarkerFrame& frame, std::int64_t nowUs);

  // One control tick. Returns kOk while running and when done; the first
  // failure otherwise (the command then holds the robot standing).
  [[nodiscard]] common::Status tick(const ExecSensors& sensors, ExecCommand* command);

  [[nodiscard]] bool finished() const { return m_phase == Phase::kDone || m_phase == Phase::kFailed; }
  [[nodiscard]] const ExecResult& result() const { return m_result; }
  [[nodiscard]] std::uint64_t hash() const { return m_hash.value(); }
  [[nodiscard]] const planner::Plan& plan() const { return m_ws->plan; }
  [[nodiscard]] const planner::Scene& scene() const { return m_scene; }
  [[nodiscard]] const WorldEstimate& world() const { return m_world; }
  [[nodiscard]] geometry::Pose2 worldFromOdom() const { return m_localiser.worldFromOdom(); }
  [[nodiscard]] Phase phase() const { return m_phase; }
  [[nodiscard]] const control::RobotModel& model() const { return m_model; }
  // The scene object a hand is in a grasp of after the last tick, -1 none:
  // from the start of that hand's grasp sequence (its preshape, then the
  // approach that seeks the object's face by touch) through the carry until
  // the release has drawn the open hand back (ReleaseTimeline::drawBackEnd_s;
  // without releaseRetract, until it is open). Then the arms swing to ready
  // and a touch is no longer the grasp's. A hand waiting for the other to
  // close is not in the grasp yet. For a simulation that tells the grasp's
  // contacts from collisions.
  [[nodiscard]] std::int32_t handGraspObject(common::Side side) const;
  // The posture of the first command (standing at the start pose): a
  // simulated robot starts in it, so the first tick does not jump.
  [[nodiscard]] const control::ModelJointVector& initialJoints() const { return m_initialJoints; }
  // The robot's reference pose now: the whole-body COM (x, y; from the
  // measured joints) with the torso's heading. Plans, walks and the safety
  // cylinder are about this point (the arms' 16 kg put it 4 to 12 cm in
  // front of the pelvis).
  [[nodiscard]] geometry::Pose2 torsoEstimate() const {
    return m_localiser.torso().compose({m_sensed.comOffset.x, m_sensed.comOffset.y, 0.0});
  }

 private:
  // Progress through the current plan; reset together when a plan is made.
  struct PlanProgress {
    bool havePlan = false;
    std::size_t stepIndex = 0;
    std::int32_t heldObject = -1;    // scene object in the hands, -1 none
    bool forceReplan = false;        // a carry lost its object, or a walk stopped
    bool walkStopping = false;       // the walk under way ends at its next footstep (walk_watch.hpp)
    std::int64_t waitStartUs = -1;   // waiting for an object to be seen again
    std::int32_t graspSteps = 0;     // grasp positioning: adjusting walks made for the next grasp
    bool graspAdjusting = false;     // the walk under way is one of them (ends in kSettle)
    bool graspRewalked = false;      // graspRewalkBeyond's walk made for the next grasp
  };
  // Re-aiming the walk under way (ExecSettings::walkReaimStep); reset per walk.
  // 56 B.
  struct Reaim {
    geometry::Vec2 base;        // estimated minus commanded COM on the walk's first tick [m]
    geometry::Vec2 filtered;    // the same, low-passed over the walk [m]
    geometry::Vec2 applied;     // the walk's footsteps moved by this so far [m]
    std::size_t landed = 0;     // Body::nextPathPose() at the last re-aim (0: first tick to come)
  };
  // The straight path of the current carry (world); reset per carry.
  struct Carry {
    bool active = false;             // the last walk was a carry (retreat first)
    bool twoHands = false;           // the carry held with both hands (kept until the next)
    geometry::Vec2 comStart;         // the COM when the carry started
    control::Pose3 pelvisStart;      // the pelvis then: the hands' offsets are from it
    geometry::Vec2 direction;        // unit
    double length = 0.0;             // [m]
    double yaw = 0.0;                // [rad]
    geometry::Pose2 objectStart;     // the held object's tracked pose when the carry started
    geometry::Vec2 correction;       // the hands move the slipped object back by this [m] ...
    std::int64_t correctionStartUs = -1;  // ... from then on (-1: no slip)
  };
  // What the executive senses this tick (from the joints and force sensors).
  struct Sensed {
    bool started = false;            // leg odometry has been reset
    bool zmpValid = false;
    geometry::Vec2 zmp_odom;
    geometry::Vec2 comOffset;        // the whole-body COM in the pelvis frame (x, y) [m]
    Eigen::Vector3d com_root = Eigen::Vector3d::Zero();  // the same in 3D [m]
    ArmsSensors arms;
    double imuRoll = 0.0;            // pelvis attitude from the IMU [rad]
    double imuPitch = 0.0;
    double footRoll = 0.0;           // the IMU's minus the legs' (the feet's roll over an edge) [rad]
    double footPitch = 0.0;
    geometry::Vec2 gyro;             // pelvis roll and pitch rates [rad/s]
  };

  void onArmsEvent(EventType type, common::Status status, double a, double b, double c,
                   std::int32_t value) override;
  void emit(EventType type, common::Status status = common::Status::kOk, double a = 0.0, double b = 0.0,
            double c = 0.0, std::int32_t value = 0);
  void fail(common::Status status);
  void enter(Phase phase);
  [[nodiscard]] geometry::Vec2 comMeasured() const;
  [[nodiscard]] geometry::Vec2 objectOffset(std::size_t object) const;
  [[nodiscard]] geometry::Vec2 trackedPoint(std::size_t object) const;
  [[nodiscard]] geometry::Vec2 expectedPoint(std::size_t object) const;
  [[nodiscard]] common::Status buildPlanScene(double* posed, double* fallbacks);
  [[nodiscard]] bool replan();
  [[nodiscard]] bool objectDrifted(std::int32_t object, double* distance) const;
  [[nodiscard]] bool objectStale(std::int32_t object) const;
  [[nodiscard]] std::int32_t nextManipulated() const;
  [[nodiscard]] bool waitForObject(std::int32_t object);
  void finishPlan();
  void nextAction();
  [[nodiscard]] bool startNavigate(const geometry::Pose2& target, bool last, std::int32_t nextObject);
  [[nodiscard]] geometry::Vec2 replantFeet(Phase phase);
  [[nodiscard]] MeasuredPlanting measuredPlanting(bool carry) const;
  [[nodiscard]] bool startWalk(Phase phase, const locomotion::Foot* firstSwing = nullptr);
  [[nodiscard]] bool positionForGrasp(const planner::PlanStep& step);
  [[nodiscard]] bool rewalkToGrasp(const planner::PlanStep& step, double error_m);
  void viewGraspObject(std::int64_t frameUs);
  [[nodiscard]] geometry::Vec2 graspOffset(std::size_t object) const;
  [[nodiscard]] bool startGrasp(const planner::PlanStep& step);
  // The object of the plan step whose grasp failed with status, when that
  // is a time-out (kTimeout); else -1.
  [[nodiscard]] std::int32_t graspTimedOutObject(common::Status status) const;
  // The grasp that timed out on object (-1: none did) found it tracked
  // farther from where the hands aimed (the settle's mean, GraspView) than
  // graspPositioning.regionHalf_m.
  [[nodiscard]] bool graspObjectMoved(std::int32_t object) const;
  // The grasp that timed out on object (-1: none did) found no hold on an
  // object whose grip gave way before (tickGrasp then marks it fixed).
  [[nodiscard]] bool graspFoundNoHoldAgain(std::int32_t object) const;
  void startCarry(const BodySample& body);
  // twoHand.carryExtra: the extension of the carry displacement d (world)
  // that is clear, zero when none is.
  [[nodiscard]] geometry::Vec2 carryExtension(std::int32_t object, const geometry::Vec2& torsoEnd,
                                              const geometry::Vec2& d);
  void startRelease();
  void finishStep();
  void endWalk();
  void watchWalk(double carried_m);
  [[nodiscard]] bool retreatBeforeReplan();
  // Obstacles of every object but `excluded` (-1: none) where the tracker
  // has it now, into m_ws->obstacles.
  common::Status buildWorldObstacles(std::int32_t excluded = -1);
  void stopWalk(bool noNewSwing);
  void reaimWalk();
  [[nodiscard]] bool freePlan() const;

  // One handler per phase.
  void tickSettle(BodySample* body);
  void tickWalk(BodySample* body);
  void tickCarry(BodySample* body);
  void tickGrasp(BodySample* body);
  void tickRelease(BodySample* body);
  // The hand count of the plan's first grasp from step `from` on (0: none).
  [[nodiscard]] std::size_t nextGraspHands(std::size_t from) const;
  void stand(BodySample* body);
  void holdStand(const geometry::Pose2& T_world_torso);
  [[nodiscard]] common::Status configureParts(const TrackingTemplates& templates);
  [[nodiscard]] common::Status standingStart();
  [[nodiscard]] common::Status sense(const ExecSensors& sensors);
  [[nodiscard]] geometry::Vec2 zmpMeasured() const;
  void senseTilt(const ExecSensors& sensors);
  void tiltFeet(ExecCommand* command) const;
  void heldLoads(common::VectorBase<control::PointLoad>& loads) const;
  [[nodiscard]] common::Status solvePosture(const BodySample& body);
  void fillCommand(const BodySample& body, ExecCommand* command);

  ExecSettings m_settings;
  planner::Scene m_scene;          // as given (object footprints at the start)
  ExecWorkspace* m_ws = nullptr;
  EventSink* m_sink = nullptr;
  WorldEstimate m_world;
  control::RobotModel m_model;
  control::LegModel m_legs;
  LegOdometry m_legOdometry;
  Localiser m_localiser;
  Body m_body;
  Posture m_posture;
  PostureResult m_postureResult;
  Reaim m_reaim;
  bool m_graspBegun = false;  // a grasp has begun in this run (walkReaimFreePlansOnly)
  Arms m_arms;
  Sensed m_sensed;
  control::ModelJointVector m_initialJoints = control::ModelJointVector::Zero();
  bool m_postureWarned = false;
  WalkSettings m_walkSettings;
  common::Hash64 m_hash;
  ExecResult m_result;
  Phase m_phase = Phase::kIdle;
  std::int64_t m_nowUs = 0;
  std::int64_t m_phaseStartUs = 0;
  PlanProgress m_progress;
  Carry m_carry;
  geometry::Pose2 m_expected[limits::kMaxObjects];  // object motion the plan expects now
  geometry::Pose2 m_standOdom;     // standing: the torso's heading (odometry frame)
  int m_finalWalks = 0;
  // One bit per scene object. Lost: the grip gave way on it once; replans
  // may plan it again (one more grasp: a grip that slipped may hold when
  // taken afresh). Fixed: it gave way twice, or the grasp taken again found
  // no hold; replans treat it as fixed. Embedded (16 objects): 8 B for
  // both (the single object id they replace was 4 B; the Executive grows 8 B).
  static constexpr std::size_t kObjectWords = (limits::kMaxObjects + 31) / 32;
  std::uint32_t m_gripLost[kObjectWords] = {};
  std::uint32_t m_gripFixed[kObjectWords] = {};
  // The object of the grasp step, seen while the robot stands before it
  // (kSettle): the sum of its reference point over the frames that saw it.
  // A single frame near the robot, whose body hides some of its markers, is
  // off by up to 4 cm (trap_avoidlist seed 1: 3.6 cm, and the grasp missed);
  // the grasp positions the torso and aims the hands at the mean, and keeps
  // it while the hands come down (what graspObjectMoved compares). 24 B.
  struct GraspView {
    std::int32_t object = -1;
    std::int32_t frames = 0;
    geometry::Vec2 pointSum_world;
  };
  GraspView m_graspView;
};

}  // namespace namo::exec
