#include "core/exec/executive.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/control/generated/jvrc1_chains.hpp"
#include "core/geometry/hull.hpp"

namespace namo::exec {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

namespace {

constexpr double kPi = 3.14159265358979311600;

double clampUnit(double v) { return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v); }

Vec2 centroidOf(const common::VectorBase<Vec2>& pts) {
  Vec2 c;
  if (pts.size() == 0) return c;
  for (std::size_t i = 0; i < pts.size(); ++i) c = c + pts[i];
  return c * (1.0 / static_cast<double>(pts.size()));
}

Pose2 lerpPose(const Pose2& a, const Pose2& b, double s) {
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), common::wrapAngle(a.yaw + s * common::wrapAngle(b.yaw - a.yaw))};
}

void addPose(const Pose2& p, common::Hash64* h) {
  h->add(p.x);
  h->add(p.y);
  h->add(p.yaw);
}
void addVec(const Vec2& p, common::Hash64* h) {
  h->add(p.x);
  h->add(p.y);
}

}  // namespace

const char* toString(EventType type) {
  switch (type) {
    case EventType::kStart: return "start";
    case EventType::kPlanBegin: return "plan_begin";
    case EventType::kPlanEnd: return "plan_end";
    case EventType::kNavBegin: return "nav_begin";
    case EventType::kNavEnd: return "nav_end";
    case EventType::kStepBegin: return "step_begin";
    case EventType::kWalkBegin: return "walk_begin";
    case EventType::kWalkEnd: return "walk_end";
    case EventType::kGraspBegin: return "grasp_begin";
    case EventType::kGraspEnd: return "grasp_end";
    case EventType::kReleaseEnd: return "release_end";
    case EventType::kStepEnd: return "step_end";
    case EventType::kObjectDrift: return "object_drift";
    case EventType::kPathBlocked: return "path_blocked";
    case EventType::kReplan: return "replan";
    case EventType::kGoalReached: return "goal_reached";
    case EventType::kFailed: return "failed";
    case EventType::kIkWarning: return "ik_warning";
    case EventType::kObjectLost: return "object_lost";
    case EventType::kGripLost: return "grip_lost";
  }
  return "?";
}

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

void hashEvent(const Event& e, common::Hash64* h) {
  h->add(e.timeUs);
  h->addU64(static_cast<std::uint64_t>(e.type));
  h->addU64(static_cast<std::uint64_t>(e.status));
  h->add(static_cast<std::int64_t>(e.step));
  h->add(static_cast<std::int64_t>(e.object));
  h->add(static_cast<std::int64_t>(e.value));
  h->add(e.a);
  h->add(e.b);
  h->add(e.c);
}

void hashCommand(const ExecCommand& c, common::Hash64* h) {
  h->add(c.timeUs);
  h->addU64(static_cast<std::uint64_t>(c.phase));
  h->add(static_cast<std::int64_t>(c.step));
  addPose(c.T_odom_torso, h);
  addPose(c.T_world_torso, h);
  for (int f = 0; f < 2; ++f) {
    addPose(c.T_odom_foot[f], h);
    h->add(c.footLift[f]);
    h->add(c.handClose[f]);
    for (int k = 0; k < 3; ++k) h->add(c.handTarget_world[f][k]);
  }
  addVec(c.com_world, h);
  addVec(c.zmpReference_world, h);
  addVec(c.zmpModel_world, h);
  addVec(c.zmpMeasured_world, h);
  addVec(c.balancerOffset_world, h);
  for (int i = 0; i < c.qRight.size(); ++i) h->add(c.qRight(i));
  for (int i = 0; i < c.qLeft.size(); ++i) h->add(c.qLeft(i));
  h->add(static_cast<std::int64_t>(c.heldObject));
}

// ---------------------------------------------------------------------------

Status Executive::configure(const planner::Scene& scene, const TrackingTemplates& templates,
                            const ExecSettings& settings, ExecWorkspace* workspace, EventSink* sink) {
  if (workspace == nullptr || sink == nullptr) return Status::kInvalidArgument;
  if (settings.controlPeriodUs <= 0 ||
      std::fabs(settings.preview.dt * 1e6 - static_cast<double>(settings.controlPeriodUs)) > 0.5 ||
      std::fabs(settings.balancer.dt - settings.preview.dt) > 1e-12) {
    return Status::kInvalidArgument;
  }
  if (!(settings.localisationGain > 0.0 && settings.localisationGain <= 1.0) || !(settings.pelvisHeight > 0.0) ||
      !(settings.settleTime >= 0.0) || !(settings.localisationTime >= 0.0) || !(settings.releaseTime > 0.0) || settings.maxReplans < 0 ||
      !(settings.releaseRetreat >= 0.0 && settings.releaseRetreat <= 1.0) ||
      !(settings.preferredExtraClearance >= 0.0 && settings.preferredExtraClearance <= 0.5)) {
    return Status::kInvalidArgument;
  }
  if (templates.objectCount != scene.objects.size()) return Status::kInvalidArgument;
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
  m_havePlan = false;
  m_stepIndex = 0;
  m_heldObject = -1;
  m_T_world_odom = Pose2{};
  m_T_world_odom_target = Pose2{};
  m_odomCount = 0;
  m_odomHead = 0;
  m_waitStartUs = -1;
  m_forceReplan = false;
  m_gripLostTicks = 0;
  m_finalRetries = 0;
  m_ikWarned = false;
  for (Pose2& e : m_expected) e = Pose2{};

  NAMO_TRY(locomotion::computePreviewGains(settings.preview, &workspace->gains));
  NAMO_TRY(m_balancer.configure(settings.balancer));
  for (control::Compliance& c : m_compliance) NAMO_TRY(c.configure(settings.compliance));
  NAMO_TRY(m_world.configure(templates, settings.label));

  namespace gen = control::generated;
  NAMO_TRY(control::Chain::build(gen::kPelvisToRightWrist, &m_pelvisToRight));
  NAMO_TRY(control::Chain::build(gen::kPelvisToWaist, &m_pelvisToWaist));
  NAMO_TRY(control::Chain::build(gen::kWaistToRightWrist, &m_waistToRight));
  NAMO_TRY(control::Chain::build(gen::kPelvisToLeftWrist, &m_pelvisToLeft));
  NAMO_TRY(control::Chain::build(gen::kWaistToLeftWrist, &m_waistToLeft));
  if (m_pelvisToRight.dof() != 10 || m_waistToRight.dof() != 7 || m_waistToLeft.dof() != 7 ||
      m_pelvisToWaist.dof() != 3 || m_pelvisToLeft.dof() != 10) {
    return Status::kInvalidArgument;
  }
  // Ready posture: arms forward, elbows bent (hands in front of the torso).
  m_readyRight.setZero();
  m_readyRight(3) = -0.6;   // R_SHOULDER_P
  m_readyRight(4) = -0.15;  // R_SHOULDER_R
  m_readyRight(6) = -1.2;   // R_ELBOW_P
  m_readyLeft.setZero();
  m_readyLeft(0) = -0.6;    // L_SHOULDER_P
  m_readyLeft(1) = 0.15;    // L_SHOULDER_R
  m_readyLeft(3) = -1.2;    // L_ELBOW_P
  m_qRight = m_readyRight;
  m_qLeft = m_readyLeft;
  NAMO_TRY(m_pelvisToWaist.forward(control::JointVector::Zero(), &m_T_pelvis_waist));
  control::JointVector armR = control::JointVector::Zero();
  for (int i = 0; i < 7; ++i) armR(i) = m_readyRight(3 + i);
  control::Pose3 T;
  NAMO_TRY(m_waistToRight.forward(armR, &T));
  m_R_waist_handRight = T.R;
  NAMO_TRY(m_waistToLeft.forward(m_readyLeft, &T));
  m_R_waist_handLeft = T.R;
  m_handClose[0] = m_handClose[1] = 0.0;
  m_graspActive[0] = m_graspActive[1] = false;
  m_graspPending[0] = m_graspPending[1] = false;
  m_handTarget[0].setZero();
  m_handTarget[1].setZero();
  m_sample = locomotion::WalkSample{};
  m_carrying = false;
  m_footLift[0] = m_footLift[1] = 0.0;
  m_nowUs = 0;
  m_phaseStartUs = 0;
  // Initial feet beside the start pose.
  const Pose2 s = scene.robot.start;
  m_feetWorld[0] = s.compose({0.0, settings.footsteps.footOffset, 0.0});
  m_feetWorld[1] = s.compose({0.0, -settings.footsteps.footOffset, 0.0});
  m_standPose = s;
  return Status::kOk;
}

void Executive::emit(EventType type, Status status, double a, double b, double c, std::int32_t value) {
  Event e;
  e.timeUs = m_nowUs;
  e.type = type;
  e.status = status;
  e.step = m_havePlan ? static_cast<std::int32_t>(m_stepIndex) : -1;
  e.object = -1;
  if (m_havePlan && m_stepIndex < m_ws->plan.steps.size()) e.object = m_ws->plan.steps[m_stepIndex].object;
  e.value = value;
  e.a = a;
  e.b = b;
  e.c = c;
  hashEvent(e, &m_hash);
  m_sink->onEvent(e);
}

void Executive::fail(Status status) {
  m_result.status = status;
  m_phase = Phase::kFailed;
  m_result.phase = m_phase;
  m_result.endUs = m_nowUs;
  m_standPose = torsoEstimate();
  emit(EventType::kFailed, status);
}

Pose2 Executive::torsoEstimate() const { return m_T_world_odom.compose(m_odomNow); }

control::Pose3 Executive::pelvisPose(const Pose2& T) const {
  control::Pose3 P;
  double s = 0.0;
  double c = 0.0;
  common::dsincos(T.yaw, &s, &c);
  P.R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  P.p = Eigen::Vector3d(T.x, T.y, m_settings.pelvisHeight);
  return P;
}

// --- perception ------------------------------------------------------------

Status Executive::perceive(const perception::MarkerFrame& frame, std::int64_t nowUs) {
  if (m_ws == nullptr) return Status::kInvalidArgument;
  if (!std::isfinite(frame.time)) return Status::kInvalidArgument;
  const std::int64_t frameUs = static_cast<std::int64_t>(std::floor(frame.time * 1e6 + 0.5));
  const Status s = m_world.update(frame, frameUs, &m_ws->label);
  // A frame the labeller refuses (pathological clutter) just sees nothing.
  if (s != Status::kOk && s != Status::kCapacityExceeded && s != Status::kInvalidArgument) return s;
  if (!m_world.robotSeenThisFrame() || m_odomCount == 0) return Status::kOk;
  // Odometry at the frame's time: the newest tick not after it.
  std::size_t best = (m_odomHead + kOdomHistory - 1) % kOdomHistory;
  for (std::size_t k = 0; k < m_odomCount; ++k) {
    const std::size_t i = (m_odomHead + kOdomHistory - 1 - k) % kOdomHistory;
    best = i;
    if (m_odomTimeUs[i] <= frameUs) break;
  }
  (void)nowUs;
  const Pose2 measured = m_world.robot().pose.compose(m_odomHistory[best].inverse());
  const double g = m_settings.localisationGain;
  Pose2& T = m_T_world_odom_target;
  T.x += g * (measured.x - T.x);
  T.y += g * (measured.y - T.y);
  T.yaw = common::wrapAngle(T.yaw + g * common::wrapAngle(measured.yaw - T.yaw));
  return Status::kOk;
}

// --- planning --------------------------------------------------------------

void Executive::buildPlanScene() {
  planner::Scene& ps = m_ws->planScene;
  ps = m_scene;
  ps.robot.start = torsoEstimate();
  for (std::size_t i = 0; i < ps.objects.size(); ++i) {
    if (!m_scene.objects[i].movable) continue;
    const Pose2 T = m_world.object(i).pose;
    planner::SceneObject& o = ps.objects[i];
    for (std::size_t k = 0; k < o.footprint.size(); ++k) o.footprint[k] = T.apply(m_scene.objects[i].footprint[k]);
  }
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
  buildPlanScene();
  emit(EventType::kPlanBegin, Status::kOk, 0.0, 0.0, 0.0, m_result.plans);
  const Status s = planner::planNamo(m_ws->planScene, m_settings.namo, m_ws->planning.namo(), m_ws->plan);
  ++m_result.plans;
  m_result.planExpansions += m_ws->plan.stats.expansions;
  m_havePlan = false;
  const Status reported = s;
  emit(EventType::kPlanEnd, reported, static_cast<double>(m_ws->plan.steps.size()),
       static_cast<double>(m_ws->plan.stats.expansions));
  if (reported != Status::kOk) {
    fail(reported);
    return false;
  }
  m_havePlan = true;
  m_stepIndex = 0;
  for (std::size_t i = 0; i < m_scene.objects.size(); ++i) m_expected[i] = m_world.object(i).pose;
  return true;
}

bool Executive::objectStale(std::int32_t object) const {
  if (object < 0 || static_cast<std::size_t>(object) >= m_scene.objects.size()) return false;
  const TrackedBody& b = m_world.object(static_cast<std::size_t>(object));
  return b.tracked && b.ageS(m_nowUs) > m_settings.maxObjectAge;
}

bool Executive::objectDrifted(std::int32_t object, double* distance) const {
  *distance = 0.0;
  if (object < 0 || static_cast<std::size_t>(object) >= m_scene.objects.size()) return false;
  const std::size_t i = static_cast<std::size_t>(object);
  const Vec2 c = centroidOf(m_scene.objects[i].footprint);
  const Pose2 b = m_world.object(i).pose;
  const Pose2 e = m_expected[i];
  *distance = geometry::norm(b.apply(c) - e.apply(c));
  return *distance > m_settings.replanDistance ||
         std::fabs(common::wrapAngle(b.yaw - e.yaw)) > m_settings.replanYaw;
}

void Executive::buildObstacles(std::int32_t skip) {
  locomotion::NavObstacles& obs = m_ws->obstacles;
  obs.obstacles.clear();
  obs.hasBounds = true;
  obs.bounds_world = m_scene.bounds;
  for (std::size_t i = 0; i < m_scene.objects.size(); ++i) {
    if (static_cast<std::int32_t>(i) == skip) continue;
    const planner::SceneObject& o = m_scene.objects[i];
    geometry::Vec2 pts[limits::kMaxFootprintVertices];
    const Pose2 T = o.movable ? m_world.object(i).pose : Pose2{};
    for (std::size_t k = 0; k < o.footprint.size(); ++k) pts[k] = T.apply(o.footprint[k]);
    geometry::Polygon hull;
    if (geometry::convexHull(pts, o.footprint.size(), hull) != Status::kOk) continue;
    (void)locomotion::addConvexObstacle(&obs, hull);
  }
}

// --- actions ---------------------------------------------------------------

void Executive::nextAction() {
  if (!m_havePlan || m_forceReplan) {
    m_forceReplan = false;
    if (!replan()) return;
  }
  const planner::Plan& plan = m_ws->plan;
  if (m_stepIndex >= plan.steps.size()) {
    const Pose2 t = torsoEstimate();
    const double d = geometry::norm(t.position() - m_scene.goal);
    m_result.goalDistance = d;
    if (d <= m_scene.goalTolerance) {
      m_phase = Phase::kDone;
      m_result.phase = m_phase;
      m_result.endUs = m_nowUs;
      emit(EventType::kGoalReached, Status::kOk, d, t.x, t.y);
      return;
    }
    // Drift left the robot short of the goal: one more walk to it.
    if (m_finalRetries >= 2) {
      fail(Status::kOutOfRange);
      return;
    }
    ++m_finalRetries;
    const Pose2 goal{m_scene.goal.x, m_scene.goal.y, m_scene.goalHasYaw ? m_scene.goalYaw : t.yaw};
    if (!startNavigate(goal, true, -1)) fail(Status::kNoSolution);
    return;
  }
  const planner::PlanStep& step = plan.steps[m_stepIndex];
  const bool last = m_stepIndex + 1 == plan.steps.size();
  std::int32_t manipObject = step.type == planner::StepType::kManipulate ? step.object : -1;
  if (step.type == planner::StepType::kNavigate && !last &&
      plan.steps[m_stepIndex + 1].type == planner::StepType::kManipulate) {
    manipObject = plan.steps[m_stepIndex + 1].object;
  }
  // The object the next manipulation needs must be in view recently.
  if (manipObject >= 0 && objectStale(manipObject)) {
    if (m_waitStartUs < 0) {
      m_waitStartUs = m_nowUs;
      emit(EventType::kObjectLost, Status::kNotSeen, m_world.object(static_cast<std::size_t>(manipObject)).ageS(m_nowUs));
    }
    if (1e-6 * static_cast<double>(m_nowUs - m_waitStartUs) > m_settings.lostTimeout) fail(Status::kNotSeen);
    return;  // stay in kSettle and look again next tick
  }
  m_waitStartUs = -1;
  double drift = 0.0;
  if (manipObject >= 0 && objectDrifted(manipObject, &drift)) {
    emit(EventType::kObjectDrift, Status::kOk, drift);
    if (replan()) m_phaseStartUs = m_nowUs;  // settle again, then start the new plan
    return;
  }
  emit(EventType::kStepBegin);
  const Pose2* poses = plan.poses.data() + step.firstPose;
  if (step.type == planner::StepType::kNavigate) {
    Pose2 target = poses[step.poseCount - 1];
    if (last) target = {m_scene.goal.x, m_scene.goal.y, m_scene.goalHasYaw ? m_scene.goalYaw : target.yaw};
    if (!startNavigate(target, last, manipObject)) {
      emit(EventType::kPathBlocked, m_ws->navResult.status);
      if (replan()) {
        m_phase = Phase::kSettle;
        m_phaseStartUs = m_nowUs;
      }
    }
    return;
  }
  if (!startGrasp(step)) return;
}

// [m] the disc is shrunk by this when the start estimate lies inside the
// safety margin (after a release, say), to walk out.
constexpr double kEscapeShrink = 0.03;

void Executive::planNav(const locomotion::NavQuery& query, const locomotion::NavSettings& settings) {
  locomotion::planNavigation(m_ws->obstacles, query, settings, &m_ws->planning.nav(), &m_ws->navResult);
  ++m_result.navQueries;
  m_result.navExpansions += static_cast<std::int64_t>(m_ws->navResult.expansions);
}

bool Executive::startNavigate(const Pose2& target_in, bool last, std::int32_t nextObject) {
  Pose2 target = target_in;
  if (nextObject >= 0) {
    // Follow the object's small measured offset from where the plan put it.
    const std::size_t i = static_cast<std::size_t>(nextObject);
    const Vec2 c = centroidOf(m_scene.objects[i].footprint);
    const Vec2 delta = m_world.object(i).pose.apply(c) - m_expected[i].apply(c);
    target.x += delta.x;
    target.y += delta.y;
  }
  const Pose2 stand = torsoEstimate();
  buildObstacles(-1);
  // Just released (see ExecSettings::releaseRetreat): back steps first, each
  // kept clear with the fallback disc below.
  m_ws->walkPath.clear();
  (void)m_ws->walkPath.pushBack(stand);
  Pose2 start = stand;
  double clearance = locomotion::pointClearance(m_ws->obstacles, start.position());  // [m] of `start`
  if (m_carrying) {
    const double backClear = m_scene.robot.radius - kEscapeShrink - 0.01 + m_settings.nav.clearanceMargin;
    const int steps = static_cast<int>(std::floor(m_settings.releaseRetreat / locomotion::kBackwardStep + 1e-9));
    const locomotion::NavAction back = locomotion::navAction(0);
    for (int k = 0; k < steps; ++k) {
      const Pose2 next = locomotion::applyNavAction(start, back);
      // Only while it gains room: backing towards a wall would not help.
      const double nextClearance = locomotion::pointClearance(m_ws->obstacles, next.position());
      if (!(nextClearance > clearance) ||
          !locomotion::segmentClear(m_ws->obstacles, start.position(), next.position(), backClear)) {
        break;
      }
      clearance = nextClearance;
      if (m_ws->walkPath.pushBack(next) != Status::kOk) break;
      start = next;
    }
  }
  locomotion::NavQuery q;
  q.start_world = start;
  q.goal_world = target.position();
  q.robotRadius = m_scene.robot.radius;
  if (last) {
    // Leave room for the drift of the walk inside the goal tolerance.
    q.goalTolerance = 0.5 * m_scene.goalTolerance;
    q.goalHasYaw = m_scene.goalHasYaw;
    q.goalYaw = m_scene.goalYaw;
  } else {
    q.goalTolerance = m_settings.navTolerance;
    q.goalHasYaw = true;
    q.goalYaw = target.yaw;
    q.yawTolerance = m_settings.navYawTolerance;
  }
  locomotion::NavResult& r = m_ws->navResult;
  emit(EventType::kNavBegin, Status::kOk, target.x, target.y, target.yaw);
  // Margin beyond radius - 1 cm that the start and the goal have (1 mm to
  // spare): a goal beside the next object to grasp leaves none.
  const double base = q.robotRadius - 0.01 + 0.001 + m_settings.nav.clearanceMargin;
  const double startRoom = clearance - base;
  const double goalRoom = locomotion::pointClearance(m_ws->obstacles, q.goal_world) - base;
  const double extra = std::fmin(m_settings.preferredExtraClearance, std::fmin(startRoom, goalRoom));
  double margin = m_settings.nav.clearanceMargin;
  bool found = false;
  // The full extra, then half of it (a doorway a little narrower), then none.
  for (double tryExtra = extra; tryExtra > 0.005 && !found; tryExtra *= 0.5) {
    locomotion::NavSettings roomy = m_settings.nav;
    roomy.clearanceMargin += tryExtra;
    planNav(q, roomy);
    if (r.status == Status::kOk) {
      margin = roomy.clearanceMargin;
      found = true;
    }
  }
  if (!found) planNav(q, m_settings.nav);
  if (r.status == Status::kCollision) {
    // The estimate put the start a little inside a safety margin (after a
    // release, say): plan with a slightly smaller disc to get out.
    q.robotRadius = m_scene.robot.radius - kEscapeShrink;
    planNav(q, m_settings.nav);
    margin -= kEscapeShrink;
  }
  // a: poses, b: expansions, c: clearance margin used beyond radius - 1 cm [m].
  emit(EventType::kNavEnd, r.status, static_cast<double>(r.path.poses_world.size()), static_cast<double>(r.expansions),
       margin);
  if (r.status != Status::kOk) return false;
  // poses_world[0] is `start`, already the last pose of walkPath.
  for (std::size_t i = 1; i < r.path.poses_world.size(); ++i) {
    if (m_ws->walkPath.pushBack(r.path.poses_world[i]) != Status::kOk) return false;
  }
  if (!last) {
    const Pose2 end = r.path.poses_world[r.path.poses_world.size() - 1];
    if (geometry::norm(end.position() - target.position()) > 1e-6 ||
        std::fabs(common::wrapAngle(end.yaw - target.yaw)) > 1e-9) {
      // A small shuffle onto the exact grasp pose (within navTolerance).
      if (m_ws->walkPath.pushBack(target) != Status::kOk) return false;
    }
  }
  m_carrying = false;
  if (m_ws->walkPath.size() < 2) {
    finishStep();
    return true;
  }
  return startWalk(Phase::kWalk);
}

bool Executive::startWalk(Phase phase) {
  Status s = locomotion::planFootsteps(m_ws->walkPath, m_settings.footsteps, &m_ws->walk);
  if (s == Status::kOk) s = m_walker.start(&m_ws->walk, &m_ws->gains);
  if (s != Status::kOk) {
    fail(s);
    return false;
  }
  m_balancer.reset();
  m_phase = phase;
  m_phaseStartUs = m_nowUs;
  emit(EventType::kWalkBegin, Status::kOk, static_cast<double>(m_ws->walk.footsteps.size()), m_ws->walk.duration);
  return true;
}

bool Executive::startGrasp(const planner::PlanStep& step) {
  const std::size_t obj = static_cast<std::size_t>(step.object);
  const Vec2 c = centroidOf(m_scene.objects[obj].footprint);
  const Vec2 delta = m_world.object(obj).pose.apply(c) - m_expected[obj].apply(c);
  const Pose2 torso = torsoEstimate();
  // Hand per contact: small objects the right hand; large ones by side.
  int handOfContact[2] = {0, 1};
  if (step.contactCount == 2) {
    const Vec2 a = torso.inverse().apply({step.contacts[0].x + delta.x, step.contacts[0].y + delta.y});
    const Vec2 b = torso.inverse().apply({step.contacts[1].x + delta.x, step.contacts[1].y + delta.y});
    if (a.y > b.y) {
      handOfContact[0] = 1;
      handOfContact[1] = 0;
    }
  }
  m_graspActive[0] = m_graspActive[1] = false;
  m_graspPending[0] = m_graspPending[1] = false;
  for (std::uint8_t k = 0; k < step.contactCount && k < 2; ++k) {
    const int hand = handOfContact[k];
    m_graspContact_world[hand] =
        Eigen::Vector3d(step.contacts[k].x + delta.x, step.contacts[k].y + delta.y, step.contacts[k].z);
    m_graspPending[hand] = true;
  }
  m_standPose = torso;
  // The right hand first (with the waist), then the left with the waist held.
  if (!startHand(m_graspPending[0] ? 0 : 1)) return false;
  m_phase = Phase::kGrasp;
  m_phaseStartUs = m_nowUs;
  return true;
}

bool Executive::startHand(int hand) {
  m_graspPending[hand] = false;
  if (hand == 1 && m_graspActive[0]) (void)m_pelvisToRight.forward(m_qRight, &m_T_pelvis_rightHold);
  const Pose2 torso = m_standPose;
  const control::Pose3 T_world_pelvis = pelvisPose(torso);
  const control::Pose3 T_pelvis_world = T_world_pelvis.inverse();
  const Eigen::Vector3d& p_world = m_graspContact_world[hand];
  const Eigen::Vector3d p_base = T_pelvis_world.apply(p_world);
  Eigen::Vector3d dirWorld(p_world.x() - torso.x, p_world.y() - torso.y, 0.0);
  if (dirWorld.norm() < 1e-6) dirWorld = Eigen::Vector3d(1.0, 0.0, 0.0);
  const Eigen::Vector3d dirBase = T_pelvis_world.R * dirWorld;
  // Chains from the pelvis: the waist helps the reach (the right hand's
  // solve moves it; the left hand's holds it where the right one left it).
  const control::Chain& arm = hand == 0 ? m_pelvisToRight : m_pelvisToLeft;
  control::JointVector q = control::JointVector::Zero();
  for (int i = 0; i < 3; ++i) q(i) = m_qRight(i);
  for (int i = 0; i < 7; ++i) q(3 + i) = hand == 0 ? m_qRight(3 + i) : m_qLeft(i);
  control::GraspSettings gs = m_settings.grasp;
  // The left hand's solve may move the waist too (its reach needs it); the
  // right hand, already closed, follows within the grip's tolerance.
  const bool holdWaist = false;
  if (holdWaist) {
    gs.ik.heldMask |= 0x7u;
    gs.trackingIk.heldMask |= 0x7u;
  }
  m_handTarget[hand] = p_world;
  // Hand orientation: the one a position-only solve reaches at the
  // preshape point from the current arm (the grasp keeps it throughout).
  Eigen::Vector3d dirFlat(dirBase.x(), dirBase.y(), 0.0);
  if (dirFlat.norm() > 1e-9) dirFlat.normalize();
  control::IkTarget pre;
  pre.mode = control::IkMode::kPosition;
  pre.T_base_tip.p =
      p_base + Eigen::Vector3d(0.0, 0.0, gs.preshapeHeight_m) - gs.preshapeBack_m * dirFlat;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  {
    control::Pose3 T;
    if (arm.forward(q, &T) == Status::kOk) R = T.R;
  }
  if (control::solveIk(arm, pre, q, gs.ik, &m_ikWs, &m_ikResult) == Status::kOk) {
    control::Pose3 T;
    if (arm.forward(m_ikResult.q, &T) == Status::kOk) R = T.R;
  }
  emit(EventType::kGraspBegin, Status::kOk, p_world.x(), p_world.y(), p_world.z(), hand);
  const Status s = m_grasp[hand].start(arm, q, p_base, dirBase, R, gs);
  if (s != Status::kOk) {
    emit(EventType::kGraspEnd, s, 0.0, 0.0, 0.0, hand);
    fail(s);
    return false;
  }
  m_graspActive[hand] = true;
  return true;
}

void Executive::startCarry() {
  const planner::PlanStep& step = m_ws->plan.steps[m_stepIndex];
  const Pose2* poses = m_ws->plan.poses.data() + step.firstPose;
  const Pose2 a = poses[0];
  const Pose2 b = poses[step.poseCount - 1];
  const Pose2 torso = torsoEstimate();
  // Grasp offsets in the torso frame, from the arm angles that closed.
  control::Pose3 T_pr;
  control::Pose3 T_wl;
  control::JointVector qL = control::JointVector::Zero();
  for (int i = 0; i < 3; ++i) qL(i) = m_qRight(i);
  for (int i = 0; i < 7; ++i) qL(3 + i) = m_qLeft(i);
  (void)m_pelvisToRight.forward(m_qRight, &T_pr);
  (void)m_pelvisToLeft.forward(qL, &T_wl);
  m_T_torso_hand[0] = T_pr;
  m_T_torso_hand[1] = T_wl;
  for (control::Compliance& c : m_compliance) c.reset();
  if (m_fixedHands.init(m_pelvisToRight, m_pelvisToWaist, m_waistToLeft, m_qRight, m_qLeft, m_settings.fixedHands) !=
      Status::kOk) {
    fail(Status::kInvalidArgument);
    return;
  }
  m_heldObject = step.object;
  if (step.object >= 0 && step.object < 64) m_result.movedMask |= (1ull << static_cast<unsigned>(step.object));
  ++m_result.manipulations;
  // Walk the planned displacement from where the torso stands, at the
  // plan's constant yaw (the action space of rule 5).
  const Vec2 d = b.position() - a.position();
  m_carryLength = geometry::norm(d);
  m_carryDir = m_carryLength > 1e-9 ? d * (1.0 / m_carryLength) : Vec2{1.0, 0.0};
  m_carryYaw = a.yaw;
  m_carryStart = torso.position();
  double s = 0.0;
  double cth = 0.0;
  common::dsincos(a.yaw, &s, &cth);
  const bool forward = m_carryLength > 0.0 && (d.x * cth + d.y * s) / m_carryLength > 0.99;
  const double maxStep = forward ? locomotion::kForwardStep : locomotion::kBackwardStep;
  int n = static_cast<int>(std::ceil(m_carryLength / maxStep - 1e-9));
  if (n < 1) n = 1;
  if (n > static_cast<int>(limits::kMaxNavPathPoses) - 1) n = static_cast<int>(limits::kMaxNavPathPoses) - 1;
  m_ws->walkPath.clear();
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    (void)m_ws->walkPath.pushBack({m_carryStart.x + t * d.x, m_carryStart.y + t * d.y, a.yaw});
  }
  m_carrying = true;
  (void)startWalk(Phase::kCarry);
}

void Executive::startRelease() {
  m_releaseFromRight = m_qRight;
  m_releaseFromLeft = m_qLeft;
  m_phase = Phase::kRelease;
  m_phaseStartUs = m_nowUs;
  m_standPose = torsoEstimate();
}

void Executive::finishStep() {
  emit(EventType::kStepEnd);
  ++m_stepIndex;
  ++m_result.stepsDone;
  m_phase = Phase::kSettle;
  m_phaseStartUs = m_nowUs;
  m_standPose = torsoEstimate();
}

// --- ticks -----------------------------------------------------------------

void Executive::feetAt(double t) {
  const locomotion::WalkPlan& w = m_ws->walk;
  for (int side = 0; side < 2; ++side) {
    const locomotion::Foot foot = side == 0 ? locomotion::Foot::kLeft : locomotion::Foot::kRight;
    const locomotion::Footstep* prev = nullptr;
    const locomotion::Footstep* next = nullptr;
    for (std::size_t i = 0; i < w.footsteps.size(); ++i) {
      const locomotion::Footstep& f = w.footsteps[i];
      if (f.foot != foot) continue;
      if (f.tLand <= t) {
        prev = &f;
      } else {
        next = &f;
        break;
      }
    }
    if (prev == nullptr) continue;
    m_feetWorld[side] = prev->T_world_foot;
    m_footLift[side] = 0.0;
    if (next != nullptr) {
      const double ss = m_settings.footsteps.singleSupport;
      const double t0 = next->tLand - ss;
      if (t > t0 && ss > 0.0) {
        const double s = clampUnit((t - t0) / ss);
        m_feetWorld[side] = lerpPose(prev->T_world_foot, next->T_world_foot, s);
        m_footLift[side] = m_settings.stepLift * common::dsin(kPi * s);
      }
    }
  }
}

void Executive::tickWalk(const ExecSensors& sensors, ExecCommand* command) {
  if (m_walker.done() || m_walker.tick(&m_sample) != Status::kOk) {
    // Walk over.
    const Pose2 t = torsoEstimate();
    emit(EventType::kWalkEnd, Status::kOk, t.x, t.y, t.yaw);
    m_standPose = t;
    m_footLift[0] = m_footLift[1] = 0.0;
    if (m_phase == Phase::kCarry) {
      if (m_heldObject >= 0) {
        Pose2& e = m_expected[static_cast<std::size_t>(m_heldObject)];
        e.x += m_carryDir.x * m_carryLength;
        e.y += m_carryDir.y * m_carryLength;
      }
      startRelease();
    } else {
      finishStep();
    }
    standing(command);
    return;
  }
  const Vec2 zmpMeasured = m_T_world_odom.apply(sensors.zmp_odom);
  const Vec2 offset = sensors.zmpValid ? m_balancer.update(zmpMeasured, m_sample.zmpModel_world) : m_balancer.offset();
  const Pose2 torso{m_sample.T_world_torso.x + offset.x, m_sample.T_world_torso.y + offset.y, m_sample.T_world_torso.yaw};
  feetAt(m_sample.t);
  command->T_world_torso = torso;
  command->com_world = m_sample.com_world;
  command->zmpReference_world = m_sample.zmpReference_world;
  command->zmpModel_world = m_sample.zmpModel_world;
  command->zmpMeasured_world = zmpMeasured;
  command->balancerOffset_world = offset;
  if (m_phase == Phase::kCarry) {
    // Hands follow the straight carry path (not the COM sway): the nominal
    // torso is the COM projected on the path.
    double s = geometry::dot(m_sample.com_world - m_carryStart, m_carryDir);
    s = s < 0.0 ? 0.0 : (s > m_carryLength ? m_carryLength : s);
    const Pose2 nominal{m_carryStart.x + s * m_carryDir.x, m_carryStart.y + s * m_carryDir.y, m_carryYaw};
    const control::Pose3 P = pelvisPose(nominal);
    control::FixedHandsTargets targets;
    targets.T_world_right = P * m_T_torso_hand[0];
    targets.T_world_left = P * m_T_torso_hand[1];
    const bool held[2] = {m_graspActive[0], m_graspActive[1]};
    // The grip must last: a hand that lost its object stops the carry.
    bool gripOk = true;
    for (int h = 0; h < 2; ++h) {
      if (held[h] && sensors.fingerForce[h] < 0.5 * m_settings.grasp.fingerForceThreshold_N) gripOk = false;
    }
    m_gripLostTicks = gripOk ? 0 : m_gripLostTicks + 1;
    if (m_gripLostTicks > 10) {
      emit(EventType::kGripLost, Status::kNotSeen);
      m_forceReplan = true;
      m_standPose = torsoEstimate();
      startRelease();
      standing(command);
      return;
    }
    const double dt = m_settings.preview.dt;
    for (int h = 0; h < 2; ++h) {
      if (!held[h]) continue;
      const Eigen::Vector3d f(sensors.handForce_world[h][0], sensors.handForce_world[h][1],
                              sensors.handForce_world[h][2]);
      if (f.allFinite()) (void)m_compliance[h].update(f, dt);
    }
    // A free hand keeps its ready pose relative to the actual torso.
    const control::Pose3 Pa = pelvisPose(torso);
    if (!held[0]) targets.T_world_right = Pa * m_T_torso_hand[0];
    if (!held[1]) targets.T_world_left = Pa * m_T_torso_hand[1];
    targets.rightOffset_world_m = held[0] ? m_compliance[0].offset() : Eigen::Vector3d::Zero();
    targets.leftOffset_world_m = held[1] ? m_compliance[1].offset() : Eigen::Vector3d::Zero();
    const Status s2 = m_fixedHands.tick(Pa, targets, &m_fixedWs, &m_fixedOut);
    m_qRight = m_fixedOut.qRight;
    m_qLeft = m_fixedOut.qLeft;
    if (s2 != Status::kOk) {
      ++m_result.ikWarnings;
      if (!m_ikWarned) {
        m_ikWarned = true;
        emit(EventType::kIkWarning, s2, m_fixedOut.rightPositionError_m, m_fixedOut.leftPositionError_m);
      }
    }
    for (int h = 0; h < 2; ++h) {
      const Eigen::Vector3d p = (h == 0 ? targets.T_world_right.p + targets.rightOffset_world_m
                                        : targets.T_world_left.p + targets.leftOffset_world_m);
      m_handTarget[h] = held[h] ? p : Eigen::Vector3d::Zero();
    }
  }
}

void Executive::tickGrasp(const ExecSensors& sensors, ExecCommand* command) {
  bool allDone = true;
  for (int h = 0; h < 2; ++h) {
    if (!m_graspActive[h]) continue;
    control::GraspInput in;
    in.dt_s = m_settings.preview.dt;
    const double* f = sensors.handForce_world[h];
    in.wristForce_N = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    in.fingerForce_N = sensors.fingerForce[h];
    control::GraspCommand gc;
    const Status s = m_grasp[h].tick(in, &gc);
    if (h == 0) {
      // Once closed, the right arm is held by the re-solve below while the left grasps.
      if (!(gc.phase == control::GraspPhase::kDone && m_graspActive[1])) {
        for (int i = 0; i < 10; ++i) m_qRight(i) = gc.q(i);
      }
    } else {
      // The left solve moves the waist too; the closed right hand keeps its
      // grasp pose by an arm re-solve with the new waist held.
      for (int i = 0; i < 3; ++i) m_qRight(i) = gc.q(i);
      for (int i = 0; i < 7; ++i) m_qLeft(i) = gc.q(3 + i);
      if (m_graspActive[0]) {
        control::IkTarget t;
        t.mode = control::IkMode::kPose;
        t.T_base_tip = m_T_pelvis_rightHold;
        control::IkSettings ik = m_settings.grasp.trackingIk;
        ik.heldMask |= 0x7u;
        if (control::solveIk(m_pelvisToRight, t, m_qRight, ik, &m_ikWs, &m_ikResult) != Status::kOk) {
          ++m_result.ikWarnings;
        }
        m_qRight = m_ikResult.q;
      }
    }
    m_handClose[h] = gc.handClosure;
    if (s != Status::kOk || gc.phase == control::GraspPhase::kFailed) {
      emit(EventType::kGraspEnd, s != Status::kOk ? s : gc.status, 0.0, 0.0, 0.0, h);
      fail(s != Status::kOk ? s : gc.status);
      standing(command);
      return;
    }
    if (gc.phase != control::GraspPhase::kDone) allDone = false;
  }
  standing(command);
  if (allDone && m_graspPending[1]) {
    (void)startHand(1);
    return;
  }
  if (allDone) {
    emit(EventType::kGraspEnd, Status::kOk);
    m_ikWarned = false;
    startCarry();
  }
}

void Executive::tickRelease(ExecCommand* command) {
  const double T = m_settings.releaseTime;
  const double t = 1e-6 * static_cast<double>(m_nowUs - m_phaseStartUs);
  const double open = clampUnit(t / (0.5 * T));
  const double back = clampUnit((t - 0.5 * T) / (0.5 * T));
  for (int h = 0; h < 2; ++h) {
    if (m_graspActive[h]) m_handClose[h] = m_handClose[h] < 1.0 - open ? m_handClose[h] : 1.0 - open;
  }
  if (open >= 1.0) m_heldObject = -1;
  m_qRight = m_releaseFromRight + back * (m_readyRight - m_releaseFromRight);
  m_qLeft = m_releaseFromLeft + back * (m_readyLeft - m_releaseFromLeft);
  m_handTarget[0].setZero();
  m_handTarget[1].setZero();
  standing(command);
  if (t >= T) {
    m_graspActive[0] = m_graspActive[1] = false;
    m_handClose[0] = m_handClose[1] = 0.0;
    m_heldObject = -1;
    emit(EventType::kReleaseEnd);
    finishStep();
  }
}

void Executive::standing(ExecCommand* command) {
  command->T_world_torso = m_standPose;
  command->com_world = m_standPose.position();
  const Vec2 mid = (m_feetWorld[0].position() + m_feetWorld[1].position()) * 0.5;
  command->zmpReference_world = mid;
  command->zmpModel_world = mid;
  command->balancerOffset_world = Vec2{};
}

Status Executive::tick(const ExecSensors& sensors, ExecCommand* command) {
  if (m_ws == nullptr || command == nullptr) return Status::kInvalidArgument;
  m_nowUs = sensors.timeUs;
  if (!std::isfinite(sensors.T_odom_torso.x) || !std::isfinite(sensors.T_odom_torso.y) ||
      !std::isfinite(sensors.T_odom_torso.yaw)) {
    if (m_phase != Phase::kFailed) fail(Status::kInvalidArgument);
  } else {
    m_odomNow = sensors.T_odom_torso;
  }
  m_odomTimeUs[m_odomHead] = sensors.timeUs;
  m_odomHistory[m_odomHead] = m_odomNow;
  m_odomHead = (m_odomHead + 1) % kOdomHistory;
  if (m_odomCount < kOdomHistory) ++m_odomCount;
  {
    const double k = m_settings.preview.dt / (m_settings.localisationTime + m_settings.preview.dt);
    m_T_world_odom.x += k * (m_T_world_odom_target.x - m_T_world_odom.x);
    m_T_world_odom.y += k * (m_T_world_odom_target.y - m_T_world_odom.y);
    m_T_world_odom.yaw =
        common::wrapAngle(m_T_world_odom.yaw + k * common::wrapAngle(m_T_world_odom_target.yaw - m_T_world_odom.yaw));
  }

  *command = ExecCommand{};
  command->zmpMeasured_world = m_T_world_odom.apply(sensors.zmp_odom);
  if (m_phase == Phase::kIdle) {
    m_result.startUs = m_nowUs;
    const Pose2 t = torsoEstimate();
    emit(EventType::kStart, Status::kOk, t.x, t.y, t.yaw);
    m_phase = Phase::kSettle;
    m_phaseStartUs = m_nowUs;
    m_standPose = t;
  }
  switch (m_phase) {
    case Phase::kSettle:
      standing(command);
      if (1e-6 * static_cast<double>(m_nowUs - m_phaseStartUs) >= m_settings.settleTime) nextAction();
      break;
    case Phase::kWalk:
    case Phase::kCarry:
      tickWalk(sensors, command);
      break;
    case Phase::kGrasp:
      tickGrasp(sensors, command);
      break;
    case Phase::kRelease:
      tickRelease(command);
      break;
    case Phase::kIdle:
    case Phase::kDone:
    case Phase::kFailed:
      standing(command);
      break;
  }
  if (m_phase != Phase::kWalk && m_phase != Phase::kCarry) m_footLift[0] = m_footLift[1] = 0.0;

  command->timeUs = m_nowUs;
  command->phase = m_phase;
  command->step = m_havePlan ? static_cast<std::int32_t>(m_stepIndex) : -1;
  const Pose2 T_odom_world = m_T_world_odom.inverse();
  command->T_odom_torso = T_odom_world.compose(command->T_world_torso);
  for (int f = 0; f < 2; ++f) {
    command->T_odom_foot[f] = T_odom_world.compose(m_feetWorld[f]);
    command->footLift[f] = m_footLift[f];
    command->handClose[f] = m_handClose[f];
    for (int k = 0; k < 3; ++k) command->handTarget_world[f][k] = m_handTarget[f](k);
  }
  command->qRight = m_qRight;
  command->qLeft = m_qLeft;
  command->heldObject = m_heldObject;
  m_result.phase = m_phase;
  hashCommand(*command, &m_hash);
  return m_phase == Phase::kFailed ? m_result.status : Status::kOk;
}

}  // namespace namo::exec
