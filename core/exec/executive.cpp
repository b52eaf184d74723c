#include "core/exec/executive.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/geometry/hull.hpp"
#include "core/geometry/intersect.hpp"

namespace namo::exec {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

namespace {

// The mean of an object's footprint vertices: the point whose motion tells
// how far an object is from where the plan expects it.
Vec2 vertexMean(const common::VectorBase<Vec2>& pts) {
  Vec2 c;
  if (pts.size() == 0) return c;
  for (std::size_t i = 0; i < pts.size(); ++i) c = c + pts[i];
  return c * (1.0 / static_cast<double>(pts.size()));
}

// One bit per scene object (Executive::m_gripLost, m_gripFixed).
bool objectBit(const std::uint32_t* words, std::size_t i) { return ((words[i / 32] >> (i % 32)) & 1u) != 0; }
void setObjectBit(std::uint32_t* words, std::size_t i) { words[i / 32] |= 1u << (i % 32); }

void addPose(const Pose2& p, common::Hash64* h) {
  h->add(p.x);
  h->add(p.y);
  h->add(p.yaw);
}
void addVec(const Vec2& p, common::Hash64* h) {
  h->add(p.x);
  h->add(p.y);
}

bool validSettings(const ExecSettings& s) {
  return s.controlPeriodUs > 0 && std::isfinite(s.tiltGain) && s.tiltGain >= 0.0 && std::isfinite(s.tiltDamping) &&
         s.tiltDamping >= 0.0 && std::isfinite(s.tiltTime) && s.tiltTime > 0.0 &&
         std::fabs(s.preview.dt * 1e6 - static_cast<double>(s.controlPeriodUs)) <= 0.5 &&
         std::fabs(s.balancer.dt - s.preview.dt) <= 1e-12 && s.localisationGain > 0.0 && s.localisationGain <= 1.0 &&
         validPlanting(s.planting) && s.graspStandBack >= 0.0 && s.graspStandBack <= 0.1 &&
         s.pelvisHeight > 0.0 && s.settleTime >= 0.0 && s.localisationTime >= 0.0 && s.releaseTime > 0.0 &&
         s.maxReplans >= 0 && s.walkReaimStep >= 0.0 && std::isfinite(s.walkReaimStep) &&
         s.walkReaimDeadBand >= 0.0 && std::isfinite(s.walkReaimDeadBand) && s.maxFinalWalks >= 0 &&
         s.finalToleranceFraction > 0.0 && s.goalAcceptMargin >= 0.0 && s.goalRoomShift >= 0.0 &&
         s.goalRoomShift <= 0.1 && s.graspRewalkBeyond >= 0.0 &&
         s.finalToleranceFraction <= 1.0 && s.releaseRetreat >= 0.0 && s.releaseRetreat <= 1.0 &&
         s.preferredExtraClearance >= 0.0 && s.preferredExtraClearance <= 0.5 && s.escapeShrink >= 0.0 &&
         s.gripLossFraction >= 0.0 && s.gripLossTicks >= 0 && std::isfinite(s.heldSlipDistance) &&
         s.heldSlipDistance > 0.0 && s.heldCorrectionTime > 0.0 && s.robot != nullptr && s.legJoints != nullptr;
}

}  // namespace

const char* toString(Phase phase) {
  switch (phase) {
    case Phase::kIdle: return "idle";
    case Phase::kSettle: return "settle";
    case Phase::kWalk: return "walk";
    case Phase::kGrasp: return "grasp";
    case Phase::kCarry: return "carry";
    case Phase::kRelease: return "release";
    case Phase::kDone: return "done";
    case Phase::kFailed: return "failed";
  }
  return "?";
}

void hashCommand(const ExecCommand& c, common::Hash64* h) {
  h->add(c.timeUs);
  h->addU64(static_cast<std::uint64_t>(c.phase));
  h->add(static_cast<std::int64_t>(c.step));
  h->addU64(c.jointCount);
  for (std::size_t i = 0; i < c.jointCount; ++i) h->add(c.jointTarget(static_cast<int>(i)));
  addPose(c.T_odom_torso, h);
  addPose(c.T_world_torso, h);
  h->add(c.pelvisHeight);
  for (int f = 0; f < 2; ++f) {
    addPose(c.T_odom_foot[f], h);
    h->add(c.footLift[f]);
    h->add(c.grip[f]);
    for (int k = 0; k < 3; ++k) h->add(c.handTarget_world[f][k]);
  }
  h->addU64(c.walking ? 1u : 0u);
  addVec(c.com_world, h);
  addVec(c.comPattern_world, h);
  addVec(c.comAchieved_world, h);
  addVec(c.zmpReference_world, h);
  addVec(c.zmpModel_world, h);
  addVec(c.zmpMeasured_world, h);
  h->addU64(c.zmpValid ? 1u : 0u);
  addVec(c.balancerOffset_world, h);
  h->add(static_cast<std::int64_t>(c.heldObject));
}

// --- set-up ----------------------------------------------------------------

Status Executive::configure(const planner::Scene& scene, const TrackingTemplates& templates,
                            const ExecSettings& settings, ExecWorkspace* workspace, EventSink* sink) {
  if (workspace == nullptr || sink == nullptr || !validSettings(settings) ||
      !(settings.escapeShrink < scene.robot.radius)) {
    return Status::kInvalidArgument;
  }
  if (templates.objectCount != scene.objects.size()) return Status::kInvalidArgument;
  if (hasMeshes(scene) && scene.objects.size() > limits::kMaxPlanMeshes) return Status::kCapacityExceeded;
  if (hasMeshes(scene) && workspace->mesh == nullptr) return Status::kInvalidArgument;
  m_settings = settings;
  // A scene whose grid at the set resolution exceeds the workspace is
  // planned on a coarser one (as `namo plan` does) rather than refused.
  m_settings.namo.resolution =
      planner::resolutionToFit(scene.bounds, settings.namo.resolution, workspace->planning.namoCellCapacity());
  m_scene = scene;
  m_ws = workspace;
  m_sink = sink;
  m_hash = common::Hash64{};
  m_result = ExecResult{};
  m_phase = Phase::kIdle;
  m_progress = PlanProgress{};
  m_carry = Carry{};
  m_sensed = Sensed{};
  m_finalWalks = 0;
  m_graspBegun = false;
  for (std::size_t w = 0; w < kObjectWords; ++w) m_gripLost[w] = m_gripFixed[w] = 0;
  m_graspView = GraspView{};
  m_nowUs = 0;
  m_phaseStartUs = 0;
  m_postureWarned = false;
  for (Pose2& e : m_expected) e = Pose2{};
  m_walkSettings = {settings.nav, settings.releaseRetreat, settings.preferredExtraClearance, settings.escapeShrink};
  m_walkSettings.taperExtraClearance = settings.taperExtraClearance;
  m_walkSettings.turnWhereExtraFits = settings.turnWhereExtraFits;
  NAMO_TRY(configureParts(templates));
  return standingStart();
}

// The robot and the parts of the executive.
Status Executive::configureParts(const TrackingTemplates& templates) {
  const ExecSettings& settings = m_settings;
  NAMO_TRY(control::RobotModel::build(*settings.robot, m_model));
  NAMO_TRY(control::LegModel::build(m_model, ArmsSettings{}.pelvisLink, *settings.legJoints, m_legs));
  NAMO_TRY(m_legOdometry.configure(m_model, settings.legOdometry));
  NAMO_TRY(locomotion::computePreviewGains(settings.preview, &m_ws->gains));
  NAMO_TRY(m_body.configure(settings.footsteps, settings.balancer, &m_ws->gains, &m_ws->walk));
  NAMO_TRY(m_posture.configure(m_model, m_legs, {settings.pelvisHeight, settings.wholeBody}));
  NAMO_TRY(m_world.configure(templates, settings.label));
  NAMO_TRY(m_localiser.configure({settings.localisationGain, settings.localisationTime, settings.preview.dt}));
  ArmsSettings arms;
  arms.grasp = settings.grasp;
  arms.fixedHands = settings.fixedHands;
  arms.twoHandIkMinDamping_m2 = settings.twoHand.ikMinDamping;
  arms.twoHandHoldClosure = settings.twoHand.holdClosure;
  arms.twoHandPreshapeHeight_m = settings.twoHand.preshapeHeight;
  arms.twoHandApproachMaxTravel_m = settings.twoHand.approachMaxTravel;
  arms.compliance = settings.compliance;
  arms.releaseTime_s = settings.releaseTime;
  arms.graspPelvisTime_s = settings.graspPelvisTime;
  arms.carryReach_m = settings.carryReach;
  arms.releaseRetract_m = settings.releaseRetract;
  for (std::size_t k = 0; settings.armsReady != nullptr && k < 6; ++k) arms.ready[k] = settings.armsReady[k];
  for (std::size_t k = 0; settings.armsReadyAfterOneHand != nullptr && k < 6; ++k) {
    arms.readyAfterOneHand[k] = settings.armsReadyAfterOneHand[k];
  }
  arms.readyByNextGrasp = settings.armsReadyByNextGrasp;
  arms.readyRate_radps = settings.armsReadyRate;
  arms.holdFreeHand = settings.holdFreeHand;
  arms.holdFreeHandFrom_m = settings.holdFreeHandFrom;
  for (std::size_t k = 0; settings.armsReadyBeforeOneHand != nullptr && k < 6; ++k) {
    arms.readyBeforeOneHand[k] = settings.armsReadyBeforeOneHand[k];
  }
  arms.dt_s = settings.preview.dt;
  arms.gripLossFraction = settings.gripLossFraction;
  arms.gripLossTicks = settings.gripLossTicks;
  return m_arms.configure(m_model, arms, this);
}

// Standing at the start pose (the odometry frame is the world at the
// start; the pose is the robot's reference, the whole-body COM with the
// torso's heading): the feet beside it, the COM between them, the arms ready.
Status Executive::standingStart() {
  const Pose2 start = m_scene.robot.start;
  m_standOdom = start;
  m_body.placeFeetBeside(start);
  BodySample body;
  m_body.stand(start.yaw, Pose2{}, &body);
  NAMO_TRY(m_posture.solve(body, m_arms.joints(), control::PointLoads{}, m_postureResult));
  m_initialJoints = m_postureResult.q;
  return Status::kOk;
}

// --- events ----------------------------------------------------------------

void Executive::emit(EventType type, Status status, double a, double b, double c, std::int32_t value) {
  Event e;
  e.timeUs = m_nowUs;
  e.type = type;
  e.status = status;
  e.step = m_progress.havePlan ? static_cast<std::int32_t>(m_progress.stepIndex) : -1;
  e.object = -1;
  if (m_progress.havePlan && m_progress.stepIndex < m_ws->plan.steps.size()) {
    e.object = m_ws->plan.steps[m_progress.stepIndex].object;
  }
  e.value = value;
  e.a = a;
  e.b = b;
  e.c = c;
  hashEvent(e, &m_hash);
  m_sink->onEvent(e);
}

void Executive::onArmsEvent(EventType type, Status status, double a, double b, double c, std::int32_t value) {
  if (type == EventType::kGraspBegin) m_graspBegun = true;
  emit(type, status, a, b, c, value);
}

void Executive::fail(Status status) {
  m_result.status = status;
  m_phase = Phase::kFailed;
  m_result.phase = m_phase;
  m_result.endUs = m_nowUs;
  holdStand(torsoEstimate());
  emit(EventType::kFailed, status);
}

void Executive::enter(Phase phase) {
  m_phase = phase;
  m_phaseStartUs = m_nowUs;
}

// --- perception ------------------------------------------------------------

Status Executive::perceive(const perception::MarkerFrame& frame, std::int64_t nowUs) {
  (void)nowUs;
  if (m_ws == nullptr) return Status::kInvalidArgument;
  if (!std::isfinite(frame.time)) return Status::kInvalidArgument;
  const std::int64_t frameUs = static_cast<std::int64_t>(std::floor(frame.time * 1e6 + 0.5));
  const Status s = m_world.update(frame, frameUs, &m_ws->label);
  // A frame the labeller refuses (pathological clutter) just sees nothing.
  if (s != Status::kOk && s != Status::kCapacityExceeded && s != Status::kInvalidArgument) return s;
  if (m_world.robotSeenThisFrame()) m_localiser.observe(frameUs, m_world.robot().pose);
  viewGraspObject(frameUs);
  return Status::kOk;
}

// --- planning --------------------------------------------------------------

// a, b of kPlanBegin: mesh objects posed, of them on their moved start footprint.
Status Executive::buildPlanScene(double* posed, double* fallbacks) {
  Pose2 motion[limits::kMaxObjects];
  for (std::size_t i = 0; i < m_scene.objects.size(); ++i) motion[i] = m_world.object(i).pose;
  PlanSceneWorkspace ws{m_ws->mesh};
  PlanSceneResult r;
  r.scene = &m_ws->planScene;
  r.meshes = m_ws->planMeshes;
  const Status s = solvePlanScene({&m_scene, motion, torsoEstimate()}, ws, r);
  *posed = static_cast<double>(r.meshesPosed);
  *fallbacks = static_cast<double>(r.hullFallbacks);
  // An object the hands could not keep twice is planned as fixed: no plan may need it.
  for (std::size_t i = 0; s == Status::kOk && i < m_ws->planScene.objects.size(); ++i) {
    if (objectBit(m_gripFixed, i)) m_ws->planScene.objects[i].movable = false;
  }
  return s;
}

bool Executive::replan() {
  if (m_result.plans > 0) {
    ++m_result.replans;
    emit(EventType::kReplan, Status::kOk, 0.0, 0.0, 0.0, m_result.replans);
    if (m_result.replans > m_settings.maxReplans) {
      fail(Status::kBudgetExhausted);
      return false;
    }
  }
  double posed = 0.0;
  double fallbacks = 0.0;
  const Status built = buildPlanScene(&posed, &fallbacks);
  emit(EventType::kPlanBegin, built, posed, fallbacks, 0.0, m_result.plans);
  if (built != Status::kOk) {
    fail(built);
    return false;
  }
  Status s = planner::planNamo(m_ws->planScene, m_settings.namo, m_ws->planning.namo(), m_ws->plan);
  ++m_result.plans;
  m_result.planExpansions += m_ws->plan.stats.expansions;
  if (s == Status::kNoSolution && m_settings.namo.graspRoom > 0.0) {
    // Grasp poses with room beside them are a preference: without it, any
    // the checker allows (physics: two_doors_stool_chair_mesh's replan).
    planner::NamoSettings tight = m_settings.namo;
    tight.graspRoom = 0.0;
    s = planner::planNamo(m_ws->planScene, tight, m_ws->planning.namo(), m_ws->plan);
    m_result.planExpansions += m_ws->plan.stats.expansions;
  }
  m_progress.havePlan = false;
  // A start the planner cannot move out of the margin touched nothing: not a collision.
  const Status reported = s == Status::kCollision ? Status::kWedged : s;
  emit(EventType::kPlanEnd, reported, static_cast<double>(m_ws->plan.steps.size()),
       static_cast<double>(m_ws->plan.stats.expansions));
  if (reported != Status::kOk) {
    fail(reported);
    return false;
  }
  m_progress = PlanProgress{};
  m_progress.havePlan = true;
  for (std::size_t i = 0; i < m_scene.objects.size(); ++i) m_expected[i] = m_world.object(i).pose;
  return true;
}

bool Executive::objectStale(std::int32_t object) const {
  if (object < 0 || static_cast<std::size_t>(object) >= m_scene.objects.size()) return false;
  const TrackedBody& b = m_world.object(static_cast<std::size_t>(object));
  return b.tracked && b.ageS(m_nowUs) > m_settings.maxObjectAge;
}

// Where the object's reference point is now, against where the plan expects it [m].
Vec2 Executive::objectOffset(std::size_t i) const { return trackedPoint(i) - expectedPoint(i); }

// The object's reference point (its footprint's vertex mean) where the
// tracker has it and where the plan expects it [m, world].
Vec2 Executive::trackedPoint(std::size_t i) const {
  return m_world.object(i).pose.apply(vertexMean(m_scene.objects[i].footprint));
}

Vec2 Executive::expectedPoint(std::size_t i) const {
  return m_expected[i].apply(vertexMean(m_scene.objects[i].footprint));
}

bool Executive::objectDrifted(std::int32_t object, double* distance) const {
  *distance = 0.0;
  if (object < 0 || static_cast<std::size_t>(object) >= m_scene.objects.size()) return false;
  const std::size_t i = static_cast<std::size_t>(object);
  *distance = geometry::norm(objectOffset(i));
  const Pose2 b = m_world.object(i).pose;
  return *distance > m_settings.replanDistance ||
         std::fabs(common::wrapAngle(b.yaw - m_expected[i].yaw)) > m_settings.replanYaw;
}

// --- actions ---------------------------------------------------------------

// The object the current step or the manipulation after it needs, -1 none.
std::int32_t Executive::nextManipulated() const {
  const planner::Plan& plan = m_ws->plan;
  const planner::PlanStep& step = plan.steps[m_progress.stepIndex];
  if (step.type == planner::StepType::kManipulate) return step.object;
  const std::size_t next = m_progress.stepIndex + 1;
  if (next < plan.steps.size() && plan.steps[next].type == planner::StepType::kManipulate) {
    return plan.steps[next].object;
  }
  return -1;
}

// False while the object has not been seen recently (it is waited for,
// then the executive fails with kNotSeen).
bool Executive::waitForObject(std::int32_t object) {
  if (object >= 0 && objectStale(object)) {
    if (m_progress.waitStartUs < 0) {
      m_progress.waitStartUs = m_nowUs;
      emit(EventType::kObjectLost, Status::kNotSeen, m_world.object(static_cast<std::size_t>(object)).ageS(m_nowUs));
    }
    if (1e-6 * static_cast<double>(m_nowUs - m_progress.waitStartUs) > m_settings.lostTimeout) fail(Status::kNotSeen);
    return false;
  }
  m_progress.waitStartUs = -1;
  return true;
}

// Every step done: at the goal, or one more walk to it.
void Executive::finishPlan() {
  const Pose2 t = torsoEstimate();
  const double d = geometry::norm(t.position() - m_scene.goal);
  m_result.goalDistance = d;
  // goalAcceptMargin while final walks are left, at most what keeps the
  // accepted distance beyond the final walk's own tolerance (a walk from
  // inside that would not move).
  const double tol = m_scene.goalTolerance;
  const double most = (1.0 - m_settings.finalToleranceFraction) * tol;
  const double margin = m_finalWalks < m_settings.maxFinalWalks ? std::fmin(m_settings.goalAcceptMargin, most) : 0.0;
  if (d <= tol - margin) {
    m_phase = Phase::kDone;
    m_result.phase = m_phase;
    m_result.endUs = m_nowUs;
    emit(EventType::kGoalReached, Status::kOk, d, t.x, t.y);
    return;
  }
  // Drift left the robot short of the goal.
  if (m_finalWalks >= m_settings.maxFinalWalks) {
    fail(Status::kOutOfRange);
    return;
  }
  ++m_finalWalks;
  const Pose2 goal{m_scene.goal.x, m_scene.goal.y, m_scene.goalHasYaw ? m_scene.goalYaw : t.yaw};
  if (!startNavigate(goal, true, -1)) fail(Status::kNoSolution);
}

void Executive::nextAction() {
  if (m_progress.forceReplan && retreatBeforeReplan()) return;
  if (!m_progress.havePlan || m_progress.forceReplan) {
    m_progress.forceReplan = false;
    if (!replan()) return;
  }
  const planner::Plan& plan = m_ws->plan;
  if (m_progress.stepIndex >= plan.steps.size()) {
    finishPlan();
    return;
  }
  const planner::PlanStep& step = plan.steps[m_progress.stepIndex];
  const bool last = m_progress.stepIndex + 1 == plan.steps.size();
  const std::int32_t manipObject = nextManipulated();
  if (!waitForObject(manipObject)) return;  // stay in kSettle and look again next tick
  double drift = 0.0;
  if (manipObject >= 0 && objectDrifted(manipObject, &drift)) {
    emit(EventType::kObjectDrift, Status::kOk, drift);
    if (replan()) m_phaseStartUs = m_nowUs;  // settle again, then start the new plan
    return;
  }
  if (step.type == planner::StepType::kManipulate && positionForGrasp(step)) return;  // an adjusting walk
  emit(EventType::kStepBegin);
  if (step.type == planner::StepType::kManipulate) {
    (void)startGrasp(step);
    return;
  }
  Pose2 target = plan.poses[step.firstPose + step.poseCount - 1];
  if (last) target = {m_scene.goal.x, m_scene.goal.y, m_scene.goalHasYaw ? m_scene.goalYaw : target.yaw};
  if (!startNavigate(target, last, manipObject)) {
    emit(EventType::kPathBlocked, m_ws->navStatus);
    if (replan()) enter(Phase::kSettle);
  }
}

bool Executive::startNavigate(const Pose2& target_in, bool last, std::int32_t nextObject) {
  Pose2 target = target_in;
  if (nextObject >= 0) {
    // Follow the object's small measured offset from where the plan put it,
    // graspStandBack behind the pose (the walk's torso ends that far ahead).
    const Vec2 delta = objectOffset(static_cast<std::size_t>(nextObject));
    double sy = 0.0;
    double cy = 0.0;
    common::dsincos(target.yaw, &sy, &cy);
    target.x += delta.x - m_settings.graspStandBack * cy;
    target.y += delta.y - m_settings.graspStandBack * sy;
  }
  (void)buildWorldObstacles();
  WalkInput in;
  in.obstacles = &m_ws->obstacles;
  in.start_world = torsoEstimate();
  in.target_world = target;
  in.robotRadius_m = m_scene.robot.radius;
  in.goalTolerance_m = last ? m_settings.finalToleranceFraction * m_scene.goalTolerance : m_settings.navTolerance;
  in.goalHasYaw = last ? m_scene.goalHasYaw : true;
  in.yawTolerance_rad = last ? m_settings.finalYawTolerance : m_settings.navYawTolerance;
  in.retreatFirst = m_carry.active;
  in.exactTarget = !last;
  // goalRoomShift: the first walk to the goal only; a final walk after it
  // aims at the goal itself.
  m_walkSettings.goalRoomShift_m = last && m_finalWalks == 0 ? m_settings.goalRoomShift : 0.0;
  // twoHand.straightApproach: only the walk to a large object's grasp.
  m_walkSettings.approachBackoff_m = m_carry.twoHands ? m_settings.twoHand.approachBackoff : 0.0;
  const bool roomier = m_carry.twoHands && m_settings.twoHand.extraClearance >= 0.0;
  m_walkSettings.preferredExtraClearance_m =
      roomier ? m_settings.twoHand.extraClearance : m_settings.preferredExtraClearance;
  m_walkSettings.straightWhenClear = m_settings.twoHand.straightApproach && nextObject >= 0 &&
                                     m_scene.objects[static_cast<std::size_t>(nextObject)].objectClass ==
                                         planner::ObjectClass::kLarge;
  emit(EventType::kNavBegin, Status::kOk, target.x, target.y, target.yaw);
  WalkWorkspace ws{m_ws->planning.nav(), m_ws->navResult};
  WalkResult& walk = m_ws->walkResult;
  const Status s = solveWalk(in, m_walkSettings, ws, walk);
  m_ws->navStatus = s;
  m_result.navQueries += walk.queries;
  m_result.navExpansions += walk.expansions;
  const locomotion::NavResult& r = m_ws->navResult;
  // a: poses, b: expansions, c: clearance margin used beyond radius - 1 cm [m].
  emit(EventType::kNavEnd, s, static_cast<double>(r.path.poses_world.size()), static_cast<double>(r.expansions),
       walk.margin_m);
  if (s != Status::kOk) return false;
  m_carry.active = false;
  if (walk.path_world.size() < 2) {
    if (m_progress.graspAdjusting) return false;  // a walk again with nothing to walk: grasp from here
    finishStep();
    return true;
  }
  return startWalk(Phase::kWalk);
}

// The lattice's obstacles: every object where it is estimated now.
Status Executive::buildWorldObstacles(std::int32_t excluded) {
  Pose2 motion[limits::kMaxObjects];
  for (std::size_t i = 0; i < m_scene.objects.size(); ++i) motion[i] = m_world.object(i).pose;
  return buildNavObstacles(m_scene, motion, excluded, m_ws->obstacles);
}

// A carry that ended early (slip, grip lost) left the torso at the object
// just released, maybe inside its margin: back steps first (walk_policy.hpp
// retreatWalk), then NAMO replans. False when there is no step to take.
bool Executive::retreatBeforeReplan() {
  if (!m_carry.active) return false;
  m_carry.active = false;
  (void)buildWorldObstacles();
  WalkInput in;
  in.obstacles = &m_ws->obstacles;
  in.start_world = torsoEstimate();
  in.target_world = in.start_world;
  in.robotRadius_m = m_scene.robot.radius;
  if (retreatWalk(in, m_walkSettings, m_ws->walkResult) != Status::kOk || m_ws->walkResult.path_world.size() < 2) {
    return false;
  }
  // The first single support shifts the COM 4 to 6 cm onto the stance foot:
  // from inside the margin that shift must go away from what is near.
  const Pose2& T_world_odom = m_localiser.worldFromOdom();
  const locomotion::Foot lead = firstSwingTowards(m_ws->obstacles, {T_world_odom.compose(m_body.planted(0)).position(),
                                                                    T_world_odom.compose(m_body.planted(1)).position()});
  if (!startWalk(Phase::kWalk, &lead)) return true;  // failed
  m_progress.walkStopping = true;  // ends in kSettle, not as a step; forceReplan stays
  return true;
}

// A walk from standing starts where the feet stand (leg odometry's soles),
// not where the walks planted them: in physics the soles slide at each
// lift-off and the planted feet ran up to 17 cm from them over Figure 1's
// carries, so every walk, planned from the estimate, ended that far from its
// goal (fault swap seeds 3 and 9: out_of_range after both final walks). The
// COM asked moves as far, so the joints do not. Not for a carry, whose hands
// keep their course in the world; a few mm of the kinematic plant's
// rounding are left as they are.
Vec2 Executive::replantFeet(Phase phase) {
  constexpr double kReplant_m = 0.01;
  if (phase == Phase::kCarry) return Vec2{};
  const Pose2& T_world_odom = m_localiser.worldFromOdom();
  Vec2 d_odom;
  for (common::Side side : {common::Side::kLeft, common::Side::kRight}) {
    const Pose2 sole = planarPose(m_legOdometry.sole(side));
    d_odom = d_odom + (sole.position() - m_body.planted(common::index(side)).position()) * 0.5;
  }
  if (!(geometry::norm(d_odom) > kReplant_m)) return Vec2{};
  Pose2 feet[2] = {m_body.planted(0), m_body.planted(1)};
  for (Pose2& f : feet) {
    f.x += d_odom.x;
    f.y += d_odom.y;
  }
  m_body.placeFeet(feet);
  return T_world_odom.apply(d_odom) - T_world_odom.apply(Vec2{});
}

bool Executive::startWalk(Phase phase, const locomotion::Foot* firstSwing) {
  const Vec2 comNow = Vec2{m_postureResult.com_world.x(), m_postureResult.com_world.y()} + replantFeet(phase);
  const Status s = m_body.startWalk(m_ws->walkResult.path_world, m_localiser.worldFromOdom(), comNow, firstSwing);
  if (s != Status::kOk) {
    fail(s);
    return false;
  }
  enter(phase);
  m_reaim = Reaim{};
  emit(EventType::kWalkBegin, Status::kOk, static_cast<double>(m_ws->walk.footsteps.size()), m_ws->walk.duration);
  return true;
}

// Grasp positioning (grasp_positioning.hpp), from the estimates after the
// settle: true when an adjusting walk has started (it ends in kSettle, and
// this looks again), false to grasp from here.
bool Executive::positionForGrasp(const planner::PlanStep& step) {
  GraspPositioningInput in;
  in.T_world_torsoPlanned = m_ws->plan.poses[step.firstPose];
  const std::size_t count = step.contactCount < 2 ? step.contactCount : 2;
  if (count == 0) return false;
  for (std::size_t k = 0; k < count; ++k) {
    in.p_world_contactPlanned = in.p_world_contactPlanned + Vec2{step.contacts[k].x, step.contacts[k].y};
  }
  in.p_world_contactPlanned = in.p_world_contactPlanned * (1.0 / static_cast<double>(count));
  in.p_world_contact = in.p_world_contactPlanned + graspOffset(static_cast<std::size_t>(step.object));
  in.T_world_torso = torsoEstimate();
  (void)buildWorldObstacles();
  in.obstacles = &m_ws->obstacles;
  in.robotRadius_m = m_scene.robot.radius;
  in.clearanceMargin_m = m_settings.nav.clearanceMargin;
  in.stepsTaken = m_progress.graspSteps;
  GraspPositioningWorkspace ws{m_ws->walkResult.path_world};
  GraspPositioningResult r;
  const Status s = solveGraspPositioning(in, m_settings.graspPositioning, ws, r);
  const bool step2 = s == Status::kOk && r.adjust == GraspAdjust::kStep;
  if (s != Status::kOk || r.adjust != GraspAdjust::kInRegion || m_progress.graspSteps > 0) {
    emit(EventType::kGraspAdjust, s, geometry::norm(r.error_torso), r.yawError_rad, static_cast<double>(r.adjust),
         m_progress.graspSteps);
  }
  if (!step2) {
    if (s == Status::kOk && rewalkToGrasp(step, geometry::norm(r.error_torso))) return true;
    m_progress.graspSteps = 0;
    m_progress.graspRewalked = false;
    return false;
  }
  ++m_progress.graspSteps;
  m_progress.graspAdjusting = true;
  (void)startWalk(Phase::kWalk);  // a failure has failed the run
  return true;
}

// graspRewalkBeyond: the walk to the grasp pose once more, from the
// estimate, when the contact is that far off; true when it has started.
bool Executive::rewalkToGrasp(const planner::PlanStep& step, double error_m) {
  if (!(m_settings.graspRewalkBeyond > 0.0) || m_progress.graspRewalked || !(error_m > m_settings.graspRewalkBeyond)) {
    return false;
  }
  m_progress.graspRewalked = true;
  m_progress.graspAdjusting = true;  // its end settles and looks again
  if (startNavigate(m_ws->plan.poses[step.firstPose], false, step.object)) return true;
  m_progress.graspAdjusting = false;
  return false;
}

// Standing before a grasp, every frame that sees its object adds to the mean;
// the grasp keeps it (what the hands aim at); any other phase or step starts
// it again.
void Executive::viewGraspObject(std::int64_t frameUs) {
  std::int32_t object = -1;
  const bool standing = m_phase == Phase::kSettle || m_phase == Phase::kGrasp;
  if (standing && m_progress.havePlan && m_progress.stepIndex < m_ws->plan.steps.size()) {
    const planner::PlanStep& step = m_ws->plan.steps[m_progress.stepIndex];
    if (step.type == planner::StepType::kManipulate) object = step.object;
  }
  if (object != m_graspView.object) m_graspView = GraspView{object, 0, {}};
  if (object < 0 || m_phase != Phase::kSettle || m_world.object(static_cast<std::size_t>(object)).lastSeenUs != frameUs) {
    return;
  }
  const std::size_t i = static_cast<std::size_t>(object);
  m_graspView.pointSum_world = m_graspView.pointSum_world + trackedPoint(i);
  ++m_graspView.frames;
}

// The object's offset from where the plan expects it, as the grasp sees it.
Vec2 Executive::graspOffset(std::size_t i) const {
  if (m_graspView.object != static_cast<std::int32_t>(i) || m_graspView.frames == 0) return objectOffset(i);
  const Vec2 mean = m_graspView.pointSum_world * (1.0 / static_cast<double>(m_graspView.frames));
  return mean - expectedPoint(i);
}

bool Executive::startGrasp(const planner::PlanStep& step) {
  const std::size_t object = static_cast<std::size_t>(step.object);
  const Vec2 delta = graspOffset(object);
  if (m_graspView.object != step.object || m_graspView.frames == 0) {
    // Unseen during the settle: the view keeps the estimate aimed at now.
    m_graspView = GraspView{step.object, 1, trackedPoint(object)};
  }
  Eigen::Vector3d contacts[2];
  const std::size_t count = step.contactCount < 2 ? step.contactCount : 2;
  for (std::size_t k = 0; k < count; ++k) {
    contacts[k] = Eigen::Vector3d(step.contacts[k].x + delta.x, step.contacts[k].y + delta.y, step.contacts[k].z);
  }
  holdStand(torsoEstimate());
  const Status s = m_arms.startGrasp(m_posture.lastPelvis(), contacts, count);
  if (s != Status::kOk) {
    fail(s);
    return false;
  }
  enter(Phase::kGrasp);
  return true;
}

void Executive::startCarry(const BodySample& body) {
  const planner::PlanStep& step = m_ws->plan.steps[m_progress.stepIndex];
  const Pose2 a = m_ws->plan.poses[step.firstPose];
  const Pose2 b = m_ws->plan.poses[step.firstPose + step.poseCount - 1];
  if (m_arms.startCarry() != Status::kOk) {
    fail(Status::kInvalidArgument);
    return;
  }
  m_progress.heldObject = step.object;
  if (step.object >= 0 && step.object < 64) m_result.movedMask |= (1ull << static_cast<unsigned>(step.object));
  ++m_result.manipulations;
  m_carry = Carry{};
  m_carry.pelvisStart = m_posture.lastPelvis();
  // twoHand.atGraspYaw: the heading the pelvis stood at (the hands' nominal pelvis has it).
  m_carry.twoHands = step.contactCount >= 2;
  const bool atGraspYaw = m_settings.twoHand.atGraspYaw && m_carry.twoHands;
  const double yaw = atGraspYaw ? planarPose(m_carry.pelvisStart).yaw : a.yaw;
  // Walk the planned displacement from where the torso stands, at the
  // plan's constant yaw (the action space of rule 5).
  Vec2 d = b.position() - a.position();
  const Pose2 torso = torsoEstimate();
  if (m_carry.twoHands && m_settings.twoHand.carryExtra > 0.0) {
    d = d + carryExtension(step.object, torso.position() + d, d);
  }
  m_carry.length = geometry::norm(d);
  m_carry.direction = m_carry.length > 1e-9 ? d * (1.0 / m_carry.length) : Vec2{1.0, 0.0};
  m_carry.yaw = a.yaw;
  m_carry.comStart = body.com_world;
  m_carry.objectStart = m_world.object(static_cast<std::size_t>(step.object)).pose;
  m_carry.active = true;
  const Status s = straightWalk({torso.x, torso.y, yaw}, d, m_ws->walkResult.path_world);
  if (s != Status::kOk) {
    fail(s);
    return;
  }
  (void)startWalk(Phase::kCarry);
}

Vec2 Executive::carryExtension(std::int32_t object, const Vec2& torsoEnd, const Vec2& d) {
  const double len = geometry::norm(d);
  if (!(len > 1e-6) || object < 0) return Vec2{};
  const std::size_t o = static_cast<std::size_t>(object);
  // Everything but the held object, where it is estimated now.
  if (buildWorldObstacles(object) != Status::kOk) return Vec2{};
  const locomotion::NavObstacles& others = m_ws->obstacles;
  geometry::Polygon held;
  if (footprintHull(m_scene.objects[o].footprint, m_world.object(o).pose, held) != Status::kOk) return Vec2{};
  const double disc = m_scene.robot.radius - locomotion::kClearanceSlack_m + m_settings.nav.clearanceMargin;
  // The full extra, then half of it.
  for (double extra = m_settings.twoHand.carryExtra; extra > 0.01; extra *= 0.5) {
    const Vec2 e = d * (extra / len);
    geometry::Polygon swept;
    if (geometry::sweptHull(geometry::ConvexView(held), d, d + e, swept) != Status::kOk) continue;
    bool clear = locomotion::segmentClear(others, torsoEnd, torsoEnd + e, disc);
    for (std::size_t k = 0; clear && k < swept.size(); ++k) {
      clear = geometry::insideDistance(others.bounds_world, swept[k]) > 0.0;
    }
    for (std::size_t k = 0; clear && k < others.obstacles.size(); ++k) {
      clear = !geometry::intersectSat(swept, others.obstacles[k].hull_world);
    }
    if (clear) return e;
  }
  return Vec2{};
}

std::size_t Executive::nextGraspHands(std::size_t from) const {
  if (!m_progress.havePlan) return 0;
  for (std::size_t k = from; k < m_ws->plan.steps.size(); ++k) {
    const planner::PlanStep& step = m_ws->plan.steps[k];
    if (step.type == planner::StepType::kManipulate) return step.contactCount;
  }
  return 0;
}

void Executive::startRelease() {
  m_arms.setNextGrasp(nextGraspHands(m_progress.stepIndex + 1));
  m_arms.startRelease();
  enter(Phase::kRelease);
  holdStand(torsoEstimate());
}

void Executive::finishStep() {
  emit(EventType::kStepEnd);
  ++m_progress.stepIndex;
  ++m_result.stepsDone;
  enter(Phase::kSettle);
  holdStand(torsoEstimate());
}

// The walk is over: release what was carried, or the step is done.
void Executive::endWalk() {
  const Pose2 t = torsoEstimate();
  emit(EventType::kWalkEnd, Status::kOk, t.x, t.y, t.yaw);
  holdStand(t);
  if (m_phase != Phase::kCarry) {
    if (m_progress.walkStopping || m_progress.graspAdjusting) {
      m_progress.graspAdjusting = false;
      enter(Phase::kSettle);  // the step is not done: replan (forceReplan) or look again
    } else {
      finishStep();
    }
    return;
  }
  if (m_progress.heldObject >= 0 && !m_progress.walkStopping) {
    Pose2& e = m_expected[static_cast<std::size_t>(m_progress.heldObject)];
    e.x += m_carry.direction.x * m_carry.length;
    e.y += m_carry.direction.y * m_carry.length;
  }
  startRelease();
}

// --- sensing ---------------------------------------------------------------

Status Executive::sense(const ExecSensors& sensors) {
  if (sensors.jointCount != m_model.dof()) return Status::kInvalidArgument;
  const control::ModelJointVector& q = sensors.jointAngle;
  if (!m_sensed.started) {
    // The start pose is the robot's reference point between the feet (where
    // standingStart stood them), not the pelvis: the pelvis is where the
    // joints put it from there.
    Eigen::Vector2d feetMid_pelvis;
    NAMO_TRY(m_model.feetMidpoint(q, feetMid_pelvis));
    NAMO_TRY(m_legOdometry.reset(m_scene.robot.start.compose(Pose2{-feetMid_pelvis.x(), -feetMid_pelvis.y(), 0.0}), q));
    const Pose2 feet[2] = {planarPose(m_legOdometry.sole(common::Side::kLeft)),
                           planarPose(m_legOdometry.sole(common::Side::kRight))};
    m_body.placeFeet(feet);
    m_sensed.started = true;
  } else {
    const double load[2] = {sensors.foot[0].force_N.z(), sensors.foot[1].force_N.z()};
    NAMO_TRY(m_legOdometry.update(q, load));
  }
  const Status s = m_localiser.tick(sensors.timeUs, m_legOdometry.pelvisPlanar());
  control::CenterOfMass com;
  if (m_model.centerOfMass(q, control::PointLoads{}, com) == Status::kOk) {
    m_sensed.comOffset = {com.p_root_m.x(), com.p_root_m.y()};
    m_sensed.com_root = com.p_root_m;
  }
  if (m_settings.tiltGain > 0.0) senseTilt(sensors);
  const control::Pose3 planted[2] = {flatPose(m_body.planted(0)), flatPose(m_body.planted(1))};
  m_sensed.zmpValid = measuredZmp(m_model, m_settings.zmpOnPlantedFeet ? planted : m_legOdometry.soles(), sensors.foot,
                                  m_settings.legOdometry.minLoad_N, &m_sensed.zmp_odom);
  // Wrist forces in the world estimate.
  const Eigen::Matrix3d R_world_pelvis = flatPose(m_localiser.worldFromOdom()).R * m_legOdometry.pelvis().R;
  for (common::Side side : {common::Side::kLeft, common::Side::kRight}) {
    const std::size_t i = common::index(side);
    control::Pose3 T_pelvis_hand;
    NAMO_TRY(m_model.linkPose(q, m_arms.handLink(side), T_pelvis_hand));
    m_sensed.arms.wristForce_world[i] = R_world_pelvis * T_pelvis_hand.R * sensors.wrist[i].force_N;
    m_sensed.arms.gripForce_N[i] = sensors.gripForce_N[i];
  }
  return s;
}

// The pelvis attitude from the IMU: the gyro integrated (small angles),
// pulled to gravity's direction over tiltTime; against the legs' attitude
// it is how far the feet have rolled.
void Executive::senseTilt(const ExecSensors& sensors) {
  const double dt = m_settings.preview.dt;
  const Eigen::Vector3d& a = sensors.accel_m_s2;
  m_sensed.imuRoll += dt * sensors.gyro_rad_s.x();
  m_sensed.imuPitch += dt * sensors.gyro_rad_s.y();
  if (a.z() > 0.5 * m_settings.preview.gravity) {  // not falling freely (nor an empty first reading)
    const double k = dt / m_settings.tiltTime;
    m_sensed.imuRoll += k * (common::datan2(a.y(), a.z()) - m_sensed.imuRoll);
    m_sensed.imuPitch += k * (common::datan2(-a.x(), a.z()) - m_sensed.imuPitch);
  }
  const Eigen::Matrix3d& R = m_legOdometry.pelvis().R;  // small angles: roll R(2,1), pitch -R(2,0)
  m_sensed.footRoll = m_sensed.imuRoll - R(2, 1);
  m_sensed.footPitch = m_sensed.imuPitch + R(2, 0);
  m_sensed.gyro = {sensors.gyro_rad_s.x(), sensors.gyro_rad_s.y()};
}

// Both ankles turn the soles back by the feet's roll (the swinging one so
// it lands flat).
void Executive::tiltFeet(ExecCommand* command) const {
  if (!(m_settings.tiltGain > 0.0)) return;
  const double roll = m_settings.tiltGain * (m_sensed.footRoll + m_settings.tiltDamping * m_sensed.gyro.x);
  const double pitch = m_settings.tiltGain * (m_sensed.footPitch + m_settings.tiltDamping * m_sensed.gyro.y);
  for (common::Side side : {common::Side::kLeft, common::Side::kRight}) {
    command->jointTarget(static_cast<int>(m_legs.modelJoint(side, 4))) -= roll;
    command->jointTarget(static_cast<int>(m_legs.modelJoint(side, 5))) -= pitch;
  }
}

// The whole-body COM from the measured joints, against the feet where the
// walk planted them (zmpOnPlantedFeet; else on leg odometry's), world.
Vec2 Executive::comMeasured() const {
  Eigen::Vector3d c = m_legOdometry.pelvis().apply(m_sensed.com_root);
  if (m_settings.zmpOnPlantedFeet) {
    const std::size_t st = common::index(m_legOdometry.stance());
    c = (flatPose(m_body.planted(st)) * m_legOdometry.sole(m_legOdometry.stance()).inverse()).apply(c);
  }
  return m_localiser.worldFromOdom().apply(Vec2{c.x(), c.y()});
}

Vec2 Executive::zmpMeasured() const { return m_localiser.worldFromOdom().apply(m_sensed.zmp_odom); }

// What the holding hands carry of an object's weight: the wrists' downward
// force as a point mass at each (objects on casters leave it near zero).
void Executive::heldLoads(common::VectorBase<control::PointLoad>& loads) const {
  loads.clear();
  const bool twoHands = m_arms.holding(common::Side::kLeft) && m_arms.holding(common::Side::kRight);
  if (twoHands && !m_settings.twoHand.wristLoads) return;
  for (common::Side side : {common::Side::kLeft, common::Side::kRight}) {
    const double fz = m_sensed.arms.wristForce_world[common::index(side)].z();
    if (!m_arms.holding(side) || !(fz < 0.0)) continue;
    (void)loads.pushBack({m_arms.handLink(side), -fz / m_settings.preview.gravity, Eigen::Vector3d::Zero()});
  }
}

// --- phases ----------------------------------------------------------------

// Standing, the torso keeps this heading (odometry frame: it turns with the feet, not the estimate).
void Executive::holdStand(const Pose2& T_world_torso) {
  m_standOdom = m_localiser.worldFromOdom().inverse().compose(T_world_torso);
}

void Executive::stand(BodySample* body) {
  const Pose2& T_world_odom = m_localiser.worldFromOdom();
  m_body.stand(T_world_odom.compose(m_standOdom).yaw, T_world_odom, body);
  m_body.balanceStanding(m_sensed.zmpValid, zmpMeasured(), comMeasured(), body);
}

void Executive::tickSettle(BodySample* body) {
  stand(body);
  if (1e-6 * static_cast<double>(m_nowUs - m_phaseStartUs) >= m_settings.settleTime) nextAction();
}

// Leg odometry's soles for Body::tickWalk when a share is set (and, in a
// carry, when carries take them).
MeasuredPlanting Executive::measuredPlanting(bool carry) const {
  MeasuredPlanting m;
  const PlantingSettings& p = m_settings.planting;
  if (!(p.yawShare > 0.0 || p.positionShare > 0.0) || (carry && !m_settings.plantingInCarry)) return m;
  m.T_odom_sole = m_legOdometry.soles();
  m.settings = p;
  return m;
}

void Executive::tickWalk(BodySample* body) {
  const MeasuredPlanting measured = measuredPlanting(false);
  if (!m_body.tickWalk(m_sensed.zmpValid, zmpMeasured(), comMeasured(), m_localiser.worldFromOdom(), body,
                       &measured)) {
    endWalk();
    stand(body);
    return;
  }
  reaimWalk();
  watchWalk(0.0);
}

// The estimated COM minus the commanded one, low-passed over two steps (the
// sway averages out), grows as the soles slide; at each landing the
// footsteps still to swing move against its growth since the walk began
// (beyond walkReaimDeadBand), by at most walkReaimStep a landing, so the
// true torso keeps to the planned path.
void Executive::reaimWalk() {
  if (!(m_settings.walkReaimStep > 0.0) || m_progress.walkStopping) return;
  if (m_settings.walkReaimFreePlansOnly && !freePlan()) return;
  constexpr double kFilterTime_s = 1.6;
  const Vec2 v = torsoEstimate().position() - Vec2{m_postureResult.com_world.x(), m_postureResult.com_world.y()};
  const std::size_t landed = m_body.nextPathPose();
  if (m_reaim.landed == 0) {
    m_reaim.base = v;
    m_reaim.filtered = v;
    m_reaim.landed = landed;
    return;
  }
  m_reaim.filtered = m_reaim.filtered + (v - m_reaim.filtered) * (m_settings.preview.dt / kFilterTime_s);
  if (landed == m_reaim.landed) return;
  m_reaim.landed = landed;
  const Vec2 growth = m_reaim.filtered - m_reaim.base;
  const double grown = geometry::norm(growth);
  const double beyond = grown > m_settings.walkReaimDeadBand ? 1.0 - m_settings.walkReaimDeadBand / grown : 0.0;
  Vec2 step = growth * -beyond - m_reaim.applied;
  const double size = geometry::norm(step);
  if (size > m_settings.walkReaimStep) step = step * (m_settings.walkReaimStep / size);
  if (m_body.shiftWalk(step) != Status::kOk) return;  // left as it was
  m_reaim.applied = m_reaim.applied + step;
}

// No grasp begun yet and none in the plan: the walks go to the goal.
bool Executive::freePlan() const {
  if (m_graspBegun) return false;
  for (const planner::PlanStep& step : m_ws->plan.steps) {
    if (step.type == planner::StepType::kManipulate) return false;
  }
  return true;
}

// The walk under way ends at its next footstep, then NAMO replans.
void Executive::stopWalk(bool noNewSwing) {
  const Status s = m_body.stopWalk(noNewSwing);
  if (s != Status::kOk) {
    fail(s);
    return;
  }
  m_progress.walkStopping = true;
  m_progress.forceReplan = true;
}

// Is the rest of the walk still safe? Carrying (carried_m along the carry),
// the held object where the grasp carries it; any walk, no object that has
// moved since the plan (replanDistance) on the path ahead.
void Executive::watchWalk(double carried_m) {
  if (m_progress.walkStopping) return;
  const double disc = m_scene.robot.radius - locomotion::kClearanceSlack_m + m_settings.nav.clearanceMargin;
  const Vec2 torso = torsoEstimate().position();
  const std::int32_t held = m_phase == Phase::kCarry ? m_progress.heldObject : -1;
  geometry::Polygon hull;
  if (held >= 0) {
    const std::size_t h = static_cast<std::size_t>(held);
    HeldWatchInput in;
    in.T_world_object = m_world.object(h).pose;
    in.T_world_carried = m_carry.objectStart;
    in.T_world_carried.x += carried_m * m_carry.direction.x;
    in.T_world_carried.y += carried_m * m_carry.direction.y;
    in.reference_object = vertexMean(m_scene.objects[h].footprint);
    in.torso_world = torso;
    if (footprintHull(m_scene.objects[h].footprint, in.T_world_object, hull) == Status::kOk) {
      in.hull_world = hull;
      Vec2 slip;
      const HeldVerdict v = checkHeld(in, {m_settings.heldSlipDistance, disc}, &slip);
      if (v != HeldVerdict::kHeld) {
        emit(EventType::kHeldSlipped, Status::kOk, geometry::norm(slip), slip.x, slip.y,
             v == HeldVerdict::kInside ? 1 : 0);
        // The hands take the object back where the grasp held it (it would
        // stand inside the robot's margin once let go), while the walk stops.
        m_carry.correction = slip * -1.0;
        m_carry.correctionStartUs = m_nowUs;
        stopWalk(v == HeldVerdict::kInside);
        return;
      }
    }
  }
  const std::size_t first = m_body.nextPathPose();
  for (std::size_t i = 0; i < m_scene.objects.size(); ++i) {
    const std::int32_t id = static_cast<std::int32_t>(i);
    if (!m_scene.objects[i].movable || id == held || !(geometry::norm(objectOffset(i)) > m_settings.replanDistance)) {
      continue;
    }
    if (footprintHull(m_scene.objects[i].footprint, m_world.object(i).pose, hull) != Status::kOk) continue;
    if (pathBlocked(hull, torso, m_ws->walkResult.path_world, first, disc)) {
      emit(EventType::kWalkStopped, Status::kOk, geometry::norm(objectOffset(i)), 0.0, 0.0, id);
      stopWalk(false);
      return;
    }
  }
}

void Executive::tickCarry(BodySample* body) {
  const MeasuredPlanting measured = measuredPlanting(true);
  if (!m_body.tickWalk(m_sensed.zmpValid, zmpMeasured(), comMeasured(), m_localiser.worldFromOdom(), body,
                       &measured)) {
    endWalk();
    stand(body);
    return;
  }
  // Hands follow the straight carry path (not the COM sway): the nominal
  // pelvis moves from where it was as the pattern's COM progresses on the path.
  double s = geometry::dot(body->comPattern_world - m_carry.comStart, m_carry.direction);
  s = s < 0.0 ? 0.0 : (s > m_carry.length ? m_carry.length : s);
  control::Pose3 nominal = m_carry.pelvisStart;
  nominal.p.x() += s * m_carry.direction.x;
  nominal.p.y() += s * m_carry.direction.y;
  if (m_carry.correctionStartUs >= 0) {  // over correctionTime, smoothly for the arms
    double k = 1e-6 * static_cast<double>(m_nowUs - m_carry.correctionStartUs) / m_settings.heldCorrectionTime;
    k = k > 1.0 ? 1.0 : k;
    nominal.p.x() += k * m_carry.correction.x;
    nominal.p.y() += k * m_carry.correction.y;
  }
  const ArmsProgress p =
      m_arms.tickCarry(nominal, m_posture.predictPelvis(body->com_world, body->torsoYaw), m_sensed.arms);
  if (p == ArmsProgress::kGripLost) {
    const std::size_t held = static_cast<std::size_t>(m_progress.heldObject);
    if (objectBit(m_gripLost, held)) setObjectBit(m_gripFixed, held);  // the second time: fixed
    setObjectBit(m_gripLost, held);
    m_progress.forceReplan = true;
    startRelease();
    stand(body);
    return;
  }
  watchWalk(s);
}

void Executive::tickGrasp(BodySample* body) {
  Status status = Status::kOk;
  const ArmsProgress p = m_arms.tickGrasp(m_sensed.arms, m_posture.lastPelvis(), &status);
  const std::int32_t timedOut = p == ArmsProgress::kFailed ? graspTimedOutObject(status) : -1;
  const bool noHoldAgain = graspFoundNoHoldAgain(timedOut);
  if (noHoldAgain) setObjectBit(m_gripFixed, static_cast<std::size_t>(timedOut));  // no hold twice: fixed
  if (noHoldAgain || graspObjectMoved(timedOut)) {
    // The grip that gave way found no hold again, or the object was bumped
    // off its contacts while the hands came down: open them and replan from
    // where the object is now.
    m_progress.forceReplan = true;
    startRelease();
    stand(body);
    return;
  }
  if (p == ArmsProgress::kFailed) fail(status);
  stand(body);
  if (p == ArmsProgress::kDone) startCarry(*body);
}

std::int32_t Executive::graspTimedOutObject(Status status) const {
  if (status != Status::kTimeout || !m_progress.havePlan || m_progress.stepIndex >= m_ws->plan.steps.size()) {
    return -1;
  }
  const std::int32_t object = m_ws->plan.steps[m_progress.stepIndex].object;
  return object >= 0 && static_cast<std::size_t>(object) < m_scene.objects.size() ? object : -1;
}

bool Executive::graspObjectMoved(std::int32_t object) const {
  if (object < 0) return false;
  // Tracked farther from where the hands aimed (the settle's mean) than grasp
  // positioning lets a contact be: the hands came down where it no longer was.
  const std::size_t i = static_cast<std::size_t>(object);
  return geometry::norm(objectOffset(i) - graspOffset(i)) > m_settings.graspPositioning.regionHalf_m;
}

bool Executive::graspFoundNoHoldAgain(std::int32_t object) const {
  return object >= 0 && objectBit(m_gripLost, static_cast<std::size_t>(object));
}

std::int32_t Executive::handGraspObject(common::Side side) const {
  if (!m_arms.holding(side) || !m_progress.havePlan || m_progress.stepIndex >= m_ws->plan.steps.size()) return -1;
  const double t_s = 1e-6 * static_cast<double>(m_nowUs - m_phaseStartUs);  // as tickRelease times it
  if (m_phase == Phase::kRelease && t_s >= m_arms.releaseTimeline().drawBackEnd_s) return -1;
  return m_ws->plan.steps[m_progress.stepIndex].object;
}

void Executive::tickRelease(BodySample* body) {
  const ArmsProgress p = m_arms.tickRelease(1e-6 * static_cast<double>(m_nowUs - m_phaseStartUs));
  if (m_arms.handsOpen()) m_progress.heldObject = -1;
  stand(body);
  if (p != ArmsProgress::kDone) return;
  m_progress.heldObject = -1;
  emit(EventType::kReleaseEnd);
  finishStep();
}

// Every joint's target for the body's wish and the arms' joints.
Status Executive::solvePosture(const BodySample& body) {
  control::PointLoads loads;
  heldLoads(loads);
  const Status s = m_posture.solve(body, m_arms.joints(), loads, m_postureResult);
  if (s == Status::kOk) return s;
  ++m_result.postureWarnings;
  if (!m_postureWarned) {
    m_postureWarned = true;
    const Eigen::Vector3d& c = m_postureResult.com_world;
    emit(EventType::kIkWarning, s, geometry::norm(Vec2{c.x(), c.y()} - body.com_world), c.x(), c.y(), 1);
  }
  return s;
}

void Executive::fillCommand(const BodySample& body, ExecCommand* command) {
  const Pose2& T_world_odom = m_localiser.worldFromOdom();
  const Pose2 T_odom_world = T_world_odom.inverse();
  command->timeUs = m_nowUs;
  command->phase = m_phase;
  command->step = m_progress.havePlan ? static_cast<std::int32_t>(m_progress.stepIndex) : -1;
  command->jointCount = m_model.dof();
  command->jointTarget = m_postureResult.q;
  command->T_world_torso = planarPose(m_postureResult.T_world_pelvis);
  command->T_odom_torso = T_odom_world.compose(command->T_world_torso);
  command->pelvisHeight = m_postureResult.T_world_pelvis.p.z();
  command->walking = body.walking;
  command->com_world = body.com_world;
  command->comPattern_world = body.comPattern_world;
  command->comAchieved_world = {m_postureResult.com_world.x(), m_postureResult.com_world.y()};
  command->zmpReference_world = body.zmpReference_world;
  command->zmpModel_world = body.zmpModel_world;
  command->zmpMeasured_world = zmpMeasured();
  command->zmpValid = m_sensed.zmpValid;
  command->balancerOffset_world = body.balancerOffset_world;
  for (common::Side side : {common::Side::kLeft, common::Side::kRight}) {
    const std::size_t f = common::index(side);
    command->T_odom_foot[f] = T_odom_world.compose(body.feet[f].T_world_foot);
    command->footLift[f] = body.feet[f].lift_m;
    command->grip[f] = m_arms.handClose(side);
    for (int k = 0; k < 3; ++k) command->handTarget_world[f][k] = m_arms.handTarget(side)(k);
  }
  command->heldObject = m_progress.heldObject;
  tiltFeet(command);
  m_result.phase = m_phase;
  m_result.ikWarnings = m_arms.ikWarnings();
}

Status Executive::tick(const ExecSensors& sensors, ExecCommand* command) {
  if (m_ws == nullptr || command == nullptr) return Status::kInvalidArgument;
  m_nowUs = sensors.timeUs;
  if (sense(sensors) != Status::kOk && m_phase != Phase::kFailed) fail(Status::kInvalidArgument);
  *command = ExecCommand{};
  if (m_phase == Phase::kIdle) {
    m_result.startUs = m_nowUs;
    const Pose2 t = torsoEstimate();
    emit(EventType::kStart, Status::kOk, t.x, t.y, t.yaw);
    enter(Phase::kSettle);
    holdStand(t);
  }
  BodySample body;
  switch (m_phase) {
    case Phase::kSettle: tickSettle(&body); break;
    case Phase::kWalk: tickWalk(&body); break;
    case Phase::kCarry: tickCarry(&body); break;
    case Phase::kGrasp: tickGrasp(&body); break;
    case Phase::kRelease: tickRelease(&body); break;
    case Phase::kIdle:
    case Phase::kDone:
    case Phase::kFailed: stand(&body); break;
  }
  // Between manipulations the arms go to the ready posture the next grasp wants.
  // (Before the first plan the arms stay as they are.)
  const bool between = m_phase == Phase::kSettle || m_phase == Phase::kWalk || m_phase == Phase::kDone;
  if (m_progress.havePlan && between) {
    m_arms.setNextGrasp(nextGraspHands(m_progress.stepIndex));
    m_arms.tickIdle();
  }
  (void)solvePosture(body);
  fillCommand(body, command);
  hashCommand(*command, &m_hash);
  return m_phase == Phase::kFailed ? m_result.status : Status::kOk;
}

}  // namespace namo::exec
