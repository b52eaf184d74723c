#include "sim_host/plant/kinematic_plant.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/common/hash.hpp"
#include "core/geometry/hull.hpp"
#include "core/geometry/intersect.hpp"

namespace namo::sim_host {

using common::Side;
using common::Status;
using geometry::Pose2;
using geometry::Vec2;

namespace {

constexpr Side kSides[2] = {Side::kLeft, Side::kRight};

// The planar pose (x, y, yaw about z) of a 3D frame.
Pose2 planar(const control::Pose3& T) { return {T.p.x(), T.p.y(), common::datan2(T.R(1, 0), T.R(0, 0))}; }

control::Pose3 flatPose(const Pose2& p) {
  control::Pose3 T;
  double s = 0.0;
  double c = 0.0;
  common::dsincos(p.yaw, &s, &c);
  T.R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  T.p = Eigen::Vector3d(p.x, p.y, 0.0);
  return T;
}

double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

}  // namespace

Status KinematicPlant::configure(const planner::Scene& scene, const control::RobotModel& model,
                                 const control::ModelJointVector& initialJoints, const PlantSettings& s) {
  if (s.dtUs <= 0 || !(s.gravity > 0.0) || model.dof() == 0 || !initialJoints.allFinite()) {
    return Status::kInvalidArgument;
  }
  m_scene = &scene;
  m_model = &model;
  m_settings = s;
  m_rng = SimRandom(s.seed * 2 + 1);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    NAMO_TRY(geometry::convexHull(scene.objects[i].footprint.data(), scene.objects[i].footprint.size(), m_hull[i]));
    m_motion[i] = Pose2{};
  }
  const char* wrists[2] = {"l_wrist", "r_wrist"};
  for (int h = 0; h < 2; ++h) {
    const common::Result<std::size_t> link = model.findLink(wrists[h]);
    if (!link.ok()) return link.status();
    m_wristLink[h] = link.value();
    m_hand[h] = HandState{};
  }
  const double u0 = m_rng.uniform();  // sequenced draws
  const double u1 = m_rng.uniform();
  m_scaleError = s.noise ? (2.0 * u0 - 1.0) * s.stepScaleError : 0.0;
  m_yawPerMetre = s.noise ? (2.0 * u1 - 1.0) * s.yawPerMetre : 0.0;
  m_held = -1;
  m_heldHands = 0;
  m_manipCount = 0;
  m_carryTravel = 0.0;
  m_slipped = false;
  m_gripGoneObject = -1;
  m_faultUs = s.fault == PlantFault::kHeavy ? 0 : -1;
  m_nowUs = 0;
  m_comCount = 0;
  m_jointLimitTicks = 0;
  m_collisions = SimCollisions{};
  // Standing over the start pose: the lower sole on the floor.
  port::RobotCommand first;
  first.jointCount = model.dof();
  for (std::size_t i = 0; i < model.dof(); ++i) first.jointTarget_rad[i] = initialJoints(static_cast<int>(i));
  setJoints(first);
  m_stance = m_T_pelvis_sole[0].p.z() <= m_T_pelvis_sole[1].p.z() ? Side::kLeft : Side::kRight;
  // The start pose is the robot's reference point (the executive stands its
  // feet beside it, the COM between them), not the pelvis: the pelvis stands
  // where that puts it (7 cm behind for JVRC-1), so the first tracker frame
  // agrees with the leg odometry and nothing jumps at t = 0.
  Eigen::Vector2d feetMid_pelvis;
  NAMO_TRY(model.feetMidpoint(m_q, feetMid_pelvis));
  const control::Pose3 pelvisFlat =
      flatPose(scene.robot.start.compose(Pose2{-feetMid_pelvis.x(), -feetMid_pelvis.y(), 0.0}));
  const control::Pose3 T_world_sole = pelvisFlat * m_T_pelvis_sole[common::index(m_stance)];
  m_T_world_anchor = flatPose(planar(T_world_sole));
  m_anchor = m_stance;
  m_stanceLanded = planar(m_T_world_anchor);
  m_T_world_otherSole = pelvisFlat * m_T_pelvis_sole[common::index(common::other(m_stance))];
  m_otherOnFloor = false;
  m_qPrev = m_q;
  placeRobot();
  m_torsoPrev = m_torso;
  m_zmp_world = {m_com_world.x(), m_com_world.y()};
  for (geometry::Vec2& c : m_comHistory) c = m_zmp_world;
  updateHands();
  for (HandState& h : m_hand) h.p_prev = h.p_world;
  return Status::kOk;
}

Vec2 KinematicPlant::objectCentroid(std::size_t i) const {
  return m_motion[i].apply(geometry::centroid(m_hull[i]));
}

// --- robot -----------------------------------------------------------------

void KinematicPlant::setJoints(const port::RobotCommand& command) {
  const control::RobotModel& model = *m_model;
  m_qPrev = m_q;
  bool limited = false;
  for (std::size_t i = 0; i < model.dof(); ++i) {
    const double target = i < command.jointCount ? command.jointTarget_rad[i] : m_q(static_cast<int>(i));
    const double q = std::isfinite(target) ? clamp(target, model.lower(i), model.upper(i)) : m_q(static_cast<int>(i));
    if (q != target) limited = true;
    m_q(static_cast<int>(i)) = q;
  }
  if (limited) ++m_jointLimitTicks;
  for (Side side : kSides) (void)model.solePose(m_q, side, m_T_pelvis_sole[common::index(side)]);
  for (int h = 0; h < 2; ++h) (void)model.linkPose(m_q, m_wristLink[h], m_T_pelvis_wrist[h]);
}

// The body rests on the lower sole (the anchor), which stays where it is on
// the floor. A sole that becomes the lower one lands where the joints put it,
// but one that was already on the floor stays where it was at the last tick:
// this tick's joints already move the sole that lifts, and resting on that
// moved the whole robot with it (metres of ZMP at each lift-off). The
// stance, where a step's slip is drawn, passes with hysteresis: once the old
// stance is higher by more than contactHeight_m.
void KinematicPlant::placeRobot() {
  const Side other = common::other(m_anchor);
  if (soleHeight(other) < soleHeight(m_anchor)) reanchor(other);
  if (m_stance != m_anchor && soleHeight(m_stance) > soleHeight(m_anchor) + m_settings.contactHeight_m) {
    m_stance = m_anchor;
    slipStance();
  }
  m_T_world_pelvis = m_T_world_anchor * m_T_pelvis_sole[common::index(m_anchor)].inverse();
  m_T_world_otherSole = m_T_world_pelvis * m_T_pelvis_sole[common::index(common::other(m_anchor))];
  m_otherOnFloor = soleHeight(common::other(m_anchor)) <= soleHeight(m_anchor) + m_settings.contactHeight_m;
  m_torso = planar(m_T_world_pelvis);
  control::CenterOfMass com;
  (void)m_model->centerOfMass(m_q, control::PointLoads{}, com);
  m_com_world = m_T_world_pelvis.apply(com.p_root_m);
}

double KinematicPlant::soleHeight(Side side) const { return m_T_pelvis_sole[common::index(side)].p.z(); }

// Resting on `next`, flat where it lands (or stood at the last tick).
void KinematicPlant::reanchor(Side next) {
  const control::Pose3 T_pelvis_next_inv = m_T_pelvis_sole[common::index(next)].inverse();
  const control::Pose3 T_world_next =
      m_otherOnFloor ? m_T_world_otherSole
                     : m_T_world_anchor * m_T_pelvis_sole[common::index(m_anchor)].inverse() * m_T_pelvis_sole[common::index(next)];
  const control::Pose3 before = T_world_next * T_pelvis_next_inv;
  m_T_world_anchor = flatPose(planar(T_world_next));
  m_anchor = next;
  carryComHistory(m_T_world_anchor * T_pelvis_next_inv * before.inverse());
}

// Moving the whole body at once (a sole's flattening, a step's slip) is no
// acceleration of the COM: its history moves with the body, so the measured
// ZMP's second difference sees only the joints' motion.
void KinematicPlant::carryComHistory(const control::Pose3& T_after_before) {
  for (Vec2& c : m_comHistory) {
    const Eigen::Vector3d p = T_after_before.apply({c.x, c.y, m_com_world.z()});
    c = {p.x(), p.y()};
  }
}

// The new stance (the anchor) slips by the seeded error of its step from
// where the old stance landed.
void KinematicPlant::slipStance() {
  const control::Pose3 T_pelvis_anchor_inv = m_T_pelvis_sole[common::index(m_anchor)].inverse();
  const control::Pose3 before = m_T_world_anchor * T_pelvis_anchor_inv;
  Pose2 to = planar(m_T_world_anchor);
  const Vec2 step = to.position() - m_stanceLanded.position();
  const double len = geometry::norm(step);
  to.x += m_scaleError * step.x;
  to.y += m_scaleError * step.y;
  to.yaw = common::wrapAngle(to.yaw + m_yawPerMetre * len);
  if (m_settings.noise) {
    const double nx = m_rng.normal();  // sequenced draws
    const double ny = m_rng.normal();
    to.x += m_settings.stepSlipNoise_m * nx;
    to.y += m_settings.stepSlipNoise_m * ny;
  }
  m_T_world_anchor = flatPose(to);
  m_stanceLanded = to;
  carryComHistory(m_T_world_anchor * T_pelvis_anchor_inv * before.inverse());
}

void KinematicPlant::updateHands() {
  for (int h = 0; h < 2; ++h) {
    const control::Pose3 T = m_T_world_pelvis * m_T_pelvis_wrist[h];
    m_hand[h].p_world = T.p;
    m_hand[h].R_world = T.R;
  }
}

// --- objects ---------------------------------------------------------------

// The rail's height [m] on object i near p_world; NaN: no rail there.
double KinematicPlant::railHeight(std::size_t i, const Vec2& p_world) const {
  const planner::SceneObject& o = m_scene->objects[i];
  const planner::MeshView* mesh = m_scene->meshes == nullptr ? nullptr : &m_scene->meshes[i];
  if (mesh == nullptr || mesh->count == 0) return clamp(m_settings.railHeight_m, o.zMin, o.zMax);
  const geometry::Pose3 T = geometry::Pose3::fromPose2(m_motion[i].compose(mesh->T_world_model), 0.0);
  const double reach2 = m_settings.railReach_m * m_settings.railReach_m;
  double top = std::nan("");
  for (std::uint32_t k = 0; k < mesh->count; ++k) {
    const geometry::Vec3 v = T.apply(mesh->vertices_model[k]);
    const Vec2 d = v.xy() - p_world;
    if (v.z < 0.5 || v.z > 1.0 || geometry::dot(d, d) > reach2) continue;
    if (!(v.z <= top)) top = v.z;
  }
  return top;
}

// Contact force of the rails on a hand [N, world] (z: pressing down; the
// rest: pushing into an outline) and the grip it could close on.
double KinematicPlant::railForce(int h, double* grip) const {
  const PlantSettings& s = m_settings;
  *grip = 0.0;
  double force = 0.0;
  const HandState& hand = m_hand[h];
  const Vec2 p{hand.p_world.x(), hand.p_world.y()};
  for (std::size_t i = 0; i < m_scene->objects.size(); ++i) {
    const planner::SceneObject& o = m_scene->objects[i];
    if (!o.movable || static_cast<std::int32_t>(i) == m_held) continue;
    geometry::Polygon hull;
    movedHull(m_hull[i], m_motion[i], &hull);
    const double d = geometry::signedDistance(hull, p);
    const double out = d > 0.0 ? d : 0.0;
    if (out > s.railReach_m) continue;
    const double rail = railHeight(i, p);
    const double z = hand.p_world.z();
    if (std::isnan(rail)) {  // no rail here: only the outline pushes
      if (d < 0.0) force += s.railStiffness_N_m * -d;
      continue;
    }
    // Pressing down on the rail (while the hand still moves down; resting
    // on it loads the wrist no further), or into the outline.
    if (out <= s.railPressReach_m && z < rail && z < hand.p_prev.z() - 1e-6) force += s.railStiffness_N_m * (rail - z);
    if (d < 0.0) force += s.railStiffness_N_m * -d;
    const bool slipsOff = static_cast<std::int32_t>(i) == m_gripGoneObject;
    if (!slipsOff && hand.closure > s.gripStartClosure && out <= s.gripReach_m &&
        std::fabs(z - rail) < s.gripHeightRange_m) {
      const double g = s.maxGripForce_N * (hand.closure - s.gripStartClosure) / (1.0 - s.gripStartClosure);
      if (g > *grip) *grip = g;
    }
  }
  return force;
}

// The hand frame: one hand, its position (no rotation); two, the pair.
Pose2 KinematicPlant::handsFrame(int mask) const {
  const Vec2 l{m_hand[0].p_world.x(), m_hand[0].p_world.y()};
  const Vec2 r{m_hand[1].p_world.x(), m_hand[1].p_world.y()};
  if (mask == 3) {
    const Vec2 mid = (r + l) * 0.5;
    const Vec2 d = l - r;
    return {mid.x, mid.y, common::datan2(d.y, d.x)};
  }
  return mask == 1 ? Pose2{l.x, l.y, 0.0} : Pose2{r.x, r.y, 0.0};
}

// Attach when the closing hands grip one object (a large one with both).
void KinematicPlant::attach() {
  int mask = 0;
  std::int32_t object = -1;
  for (int h = 0; h < 2; ++h) {
    if (m_hand[h].grip_N < m_settings.attachGripForce_N) continue;
    const Vec2 p{m_hand[h].p_world.x(), m_hand[h].p_world.y()};
    for (std::size_t i = 0; i < m_scene->objects.size(); ++i) {
      if (!m_scene->objects[i].movable) continue;
      geometry::Polygon hull;
      movedHull(m_hull[i], m_motion[i], &hull);
      if (geometry::signedDistance(hull, p) <= m_settings.gripReach_m) {
        object = static_cast<std::int32_t>(i);
        mask |= 1 << h;
        break;
      }
    }
  }
  if (object < 0) return;
  const bool large = m_scene->objects[static_cast<std::size_t>(object)].objectClass == planner::ObjectClass::kLarge;
  if (large && mask != 3) return;
  m_held = object;
  m_heldHands = mask;
  m_T_hands_object = handsFrame(mask).inverse().compose(m_motion[object]);
  ++m_manipCount;
  m_carryTravel = 0.0;
}

void KinematicPlant::updateHeld() {
  for (int h = 0; h < 2; ++h) {
    double grip = 0.0;
    m_hand[h].force_world = Eigen::Vector3d(0.0, 0.0, railForce(h, &grip));
    m_hand[h].grip_N = grip;
  }
  if (m_held < 0) {
    // A slip that a fresh grasp recovers: the fingers take the object again
    // once both hands have opened (m_manipCount keeps it from giving way twice).
    if (m_settings.gripSlipOnce && m_gripGoneObject >= 0 && m_hand[0].closure <= m_settings.gripStartClosure &&
        m_hand[1].closure <= m_settings.gripStartClosure) {
      m_gripGoneObject = -1;
    }
    attach();
    return;
  }
  // Held while every holding hand stays closed (and the grip holds).
  const std::size_t obj = static_cast<std::size_t>(m_held);
  if (m_settings.fault == PlantFault::kGripSlip && m_gripGoneObject < 0 && m_manipCount == 1 &&
      m_carryTravel > m_settings.slipAfterTravel_m) {
    m_gripGoneObject = m_held;  // from now on the fingers slide off this object
    m_faultUs = m_nowUs;
  }
  for (int h = 0; h < 2; ++h) {
    if ((((m_heldHands >> h) & 1) != 0 && m_hand[h].closure < m_settings.holdClosure) ||
        m_held == m_gripGoneObject) {
      m_held = -1;
      m_heldHands = 0;
      for (HandState& hand : m_hand) hand.grip_N = 0.0;
      return;
    }
  }
  const Pose2 before = m_motion[obj];
  m_motion[obj] = handsFrame(m_heldHands).compose(m_T_hands_object);
  if (m_heldHands != 3) m_motion[obj].yaw = before.yaw;  // one hand: the casters keep the heading
  const Vec2 step = m_motion[obj].position() - before.position();
  const double len = geometry::norm(step);
  m_carryTravel += len;
  // Caster friction against the motion, shared by the holding hands.
  const int hands = m_heldHands == 3 ? 2 : 1;
  const double sceneMass =
      m_scene->objects[obj].mass > 0.0 ? m_scene->objects[obj].mass : m_settings.defaultObjectMass_kg;
  const double mass = m_settings.fault == PlantFault::kHeavy ? m_settings.heavyFactor * sceneMass : sceneMass;
  const double f = m_settings.casterFriction * mass * m_settings.gravity / hands;
  for (int h = 0; h < 2; ++h) {
    const bool holds = ((m_heldHands >> h) & 1) != 0;
    m_hand[h].grip_N = holds ? m_settings.heldGripForce_N : 0.0;
    if (holds && len > 1e-7) m_hand[h].force_world = Eigen::Vector3d(-f * step.x / len, -f * step.y / len, 0.0);
  }
  // Fault: the object slips along the carry, once, late in the first one.
  if (m_settings.fault == PlantFault::kSlip && !m_slipped && m_manipCount == 1 &&
      m_carryTravel > m_settings.slipAfterTravel_m && len > 1e-7) {
    m_slipped = true;
    m_faultUs = m_nowUs;
    const Vec2 slip = step * (m_settings.slipDistance_m / len);
    m_motion[obj].x += slip.x;
    m_motion[obj].y += slip.y;
    m_T_hands_object = handsFrame(m_heldHands).inverse().compose(m_motion[obj]);
  }
}

// Would object i moved by d keep bumpStandoff_m from every other object and
// the bounds, and stay out of the robot's cylinder?
bool KinematicPlant::bumpLeavesRoom(std::size_t i, const Vec2& d) const {
  Pose2 motion = m_motion[i];
  motion.x += d.x;
  motion.y += d.y;
  geometry::Polygon moved;
  movedHull(m_hull[i], motion, &moved);
  const double standoff = m_settings.bumpStandoff_m;
  if (geometry::signedDistance(moved, trueRobot().position()) < m_scene->robot.radius) return false;
  const geometry::Box2& b = m_scene->bounds;
  for (std::size_t k = 0; k < moved.size(); ++k) {
    const Vec2 v = moved[k];
    if (v.x < b.min.x + standoff || v.x > b.max.x - standoff || v.y < b.min.y + standoff || v.y > b.max.y - standoff) {
      return false;
    }
  }
  for (std::size_t j = 0; j < m_scene->objects.size(); ++j) {
    if (j == i) continue;
    geometry::Polygon other;
    movedHull(m_hull[j], m_motion[j], &other);
    if (!(geometry::convexDistance(moved, other) >= standoff)) return false;
  }
  return true;
}

// Fault: a movable object not held, the one nearest the robot, is pushed
// away from it, once, as far as bumpLeavesRoom allows (in 1 cm steps).
void KinematicPlant::bump() {
  if (m_settings.fault != PlantFault::kBump || m_faultUs >= 0 ||
      static_cast<double>(m_nowUs) < m_settings.bumpAt_s * 1e6) {
    return;
  }
  std::int32_t nearest = -1;
  double best = 1e300;
  for (std::size_t i = 0; i < m_scene->objects.size(); ++i) {
    if (!m_scene->objects[i].movable || static_cast<std::int32_t>(i) == m_held) continue;
    const double d = geometry::norm(objectCentroid(i) - m_torso.position());
    if (d < best) {
      best = d;
      nearest = static_cast<std::int32_t>(i);
    }
  }
  if (nearest < 0) return;
  const Vec2 away = objectCentroid(static_cast<std::size_t>(nearest)) - m_torso.position();
  const double len = geometry::norm(away);
  const Vec2 dir = len > 1e-9 ? away * (1.0 / len) : Vec2{1.0, 0.0};
  const std::size_t i = static_cast<std::size_t>(nearest);
  double far = m_settings.bumpDistance_m;
  while (far > 0.0 && !bumpLeavesRoom(i, dir * far)) far -= 0.01;
  if (far > 0.0) displaceObject(i, dir * far);
  m_faultUs = m_nowUs;
}

// --- sensors ---------------------------------------------------------------

// Cart-table ZMP of the whole-body COM, shifted by the hand forces' moments
// (a backward pull at hand height moves it back), plus bias and noise.
void KinematicPlant::updateZmp() {
  m_comHistory[2] = m_comHistory[1];
  m_comHistory[1] = m_comHistory[0];
  m_comHistory[0] = {m_com_world.x(), m_com_world.y()};
  if (m_comCount < 3) ++m_comCount;
  const double g = m_settings.gravity;
  Vec2 zmp = m_comHistory[0];
  if (m_comCount == 3) {
    const double dt = 1e-6 * static_cast<double>(m_settings.dtUs);
    const Vec2 acc = (m_comHistory[0] - m_comHistory[1] * 2.0 + m_comHistory[2]) * (1.0 / (dt * dt));
    zmp = zmp - acc * (m_com_world.z() / g);
  }
  const double weight = m_model->totalMass_kg() * g;
  for (const HandState& h : m_hand) {
    zmp.x += h.force_world.x() * h.p_world.z() / weight;
    zmp.y += h.force_world.y() * h.p_world.z() / weight;
  }
  if (m_settings.noise) {
    const double nx = m_rng.normal();  // sequenced draws
    const double ny = m_rng.normal();
    zmp.x += m_settings.zmpBias_m + m_settings.zmpNoise_m * nx;
    zmp.y += -0.5 * m_settings.zmpBias_m + m_settings.zmpNoise_m * ny;
  }
  m_zmp_world = zmp;
}

// The ankle wrench of a foot carrying `share` of the weight with its centre
// of pressure at the ZMP (each foot reports the one ZMP; their force-
// weighted mean is the ZMP).
void KinematicPlant::fillFoot(Side side, double share, port::Wrench* w) const {
  const control::SoleFrame& sole = m_model->sole(side);
  const control::Pose3 T_world_ankle =
      m_T_world_pelvis * m_T_pelvis_sole[common::index(side)] * sole.T_ankle_sole.inverse();
  const Eigen::Vector3d cop_ankle = T_world_ankle.inverse().apply({m_zmp_world.x, m_zmp_world.y, 0.0});
  const Eigen::Vector3d f_ankle = T_world_ankle.R.transpose() * Eigen::Vector3d(0.0, 0.0, share * m_model->totalMass_kg() * m_settings.gravity);
  const Eigen::Vector3d tau = cop_ankle.cross(f_ankle);
  for (int k = 0; k < 3; ++k) {
    w->force_N[k] = f_ankle(k);
    w->torque_Nm[k] = tau(k);
  }
}

Status KinematicPlant::read(port::RobotSensors* s) {
  *s = port::RobotSensors{};
  const double dt = 1e-6 * static_cast<double>(m_settings.dtUs);
  s->timeUs = m_nowUs;
  s->jointCount = m_model->dof();
  for (std::size_t i = 0; i < m_model->dof(); ++i) {
    s->jointAngle_rad[i] = m_q(static_cast<int>(i));
    s->jointVelocity_rad_s[i] = (m_q(static_cast<int>(i)) - m_qPrev(static_cast<int>(i))) / dt;
  }
  // Weight shared by the soles on the floor, the nearer to the ZMP more.
  const double zl = m_T_pelvis_sole[0].p.z();
  const double zr = m_T_pelvis_sole[1].p.z();
  const bool contact[2] = {zl <= zr + m_settings.contactHeight_m, zr <= zl + m_settings.contactHeight_m};
  double share[2] = {contact[0] ? 1.0 : 0.0, contact[1] ? 1.0 : 0.0};
  if (contact[0] && contact[1]) {
    const Vec2 pl = planar(m_T_world_pelvis * m_T_pelvis_sole[0]).position();
    const Vec2 pr = planar(m_T_world_pelvis * m_T_pelvis_sole[1]).position();
    const double d0 = geometry::norm(m_zmp_world - pl) + 0.02;
    const double d1 = geometry::norm(m_zmp_world - pr) + 0.02;
    share[0] = d1 / (d0 + d1);
    share[1] = d0 / (d0 + d1);
  }
  for (Side side : kSides) fillFoot(side, share[common::index(side)], &s->foot[common::index(side)]);
  for (int h = 0; h < 2; ++h) {
    const Eigen::Vector3d f = m_hand[h].R_world.transpose() * m_hand[h].force_world;
    for (int k = 0; k < 3; ++k) s->wrist[h].force_N[k] = f(k);
    s->gripForce_N[h] = m_hand[h].grip_N;
  }
  const double yawRate = common::wrapAngle(m_torso.yaw - m_torsoPrev.yaw) / dt;
  s->imu.gyro_rad_s[2] = yawRate;
  s->imu.accel_m_s2[2] = m_settings.gravity;
  return Status::kOk;
}

Status KinematicPlant::write(const port::RobotCommand& command) {
  if (m_model == nullptr) return Status::kInvalidArgument;
  if (command.jointCount != m_model->dof()) return Status::kInvalidArgument;
  m_torsoPrev = m_torso;
  for (HandState& h : m_hand) h.p_prev = h.p_world;
  setJoints(command);
  placeRobot();
  for (int h = 0; h < 2; ++h) m_hand[h].closure = clamp(command.grip[h], 0.0, 1.0);
  updateHands();
  updateHeld();
  bump();
  updateZmp();
  checkCollisions();
  m_nowUs += m_settings.dtUs;
  return Status::kOk;
}

void KinematicPlant::checkCollisions() {
  const Vec2 t = trueRobot().position();
  const std::int32_t hitWhat =
      discHit(*m_scene, m_hull, *this, m_held, t, m_settings.bodyMargin_m, &m_collisions.minRobotClearance);
  const bool robotHit = hitWhat != -2;
  bool objectHit = false;
  if (m_held >= 0) {
    geometry::Polygon held;
    movedHull(m_hull[m_held], m_motion[m_held], &held);
    for (std::size_t i = 0; i < m_scene->objects.size() && !objectHit; ++i) {
      if (static_cast<std::int32_t>(i) == m_held) continue;
      geometry::Polygon hull;
      movedHull(m_hull[i], m_motion[i], &hull);
      objectHit = geometry::penetrationDepth(held, hull) > 0.001;
    }
  }
  if (robotHit) ++m_collisions.robotTicks;
  if (objectHit) ++m_collisions.objectTicks;
  if ((robotHit || objectHit) && m_collisions.firstUs < 0) {
    m_collisions.firstUs = m_nowUs;
    m_collisions.firstObject = robotHit ? hitWhat : -2;
    m_collisions.firstRobotX = t.x;
    m_collisions.firstRobotY = t.y;
  }
}

double KinematicPlant::pelvisTilt() const { return tiltFromVertical(m_T_world_pelvis.R(2, 2)); }

void KinematicPlant::displaceObject(std::size_t i, const Vec2& d) {
  if (i >= m_scene->objects.size()) return;
  m_motion[i].x += d.x;
  m_motion[i].y += d.y;
}

std::uint64_t KinematicPlant::stateHash() const {
  common::Hash64 h;
  h.add(m_torso.x);
  h.add(m_torso.y);
  h.add(m_torso.yaw);
  for (std::size_t i = 0; i < m_scene->objects.size(); ++i) {
    h.add(m_motion[i].x);
    h.add(m_motion[i].y);
    h.add(m_motion[i].yaw);
  }
  h.add(m_collisions.robotTicks);
  h.add(m_collisions.objectTicks);
  return h.value();
}

}  // namespace namo::sim_host
