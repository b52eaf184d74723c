#include "sim_host/mujoco/mujoco_plant.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/geometry/hull.hpp"

namespace namo::sim_host::mujoco {

using common::Side;
using common::Status;
using geometry::Pose2;
using geometry::Vec2;

namespace {

constexpr const char* kFootBody[2] = {"L_ANKLE_P_S", "R_ANKLE_P_S"};
constexpr const char* kWristBody[2] = {"L_WRIST_Y_S", "R_WRIST_Y_S"};
constexpr const char* kFootSensor[2][2] = {{"LeftFootForceSensor_fsensor", "LeftFootForceSensor_tsensor"},
                                           {"RightFootForceSensor_fsensor", "RightFootForceSensor_tsensor"}};
constexpr const char* kWristSensor[2][2] = {{"LeftHandForceSensor_fsensor", "LeftHandForceSensor_tsensor"},
                                            {"RightHandForceSensor_fsensor", "RightHandForceSensor_tsensor"}};

double yawOfMat(const mjtNum* R) { return std::atan2(R[3], R[0]); }

Eigen::Matrix3d matOf(const mjtNum* R) {
  Eigen::Matrix3d M;
  M << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
  return M;
}

}  // namespace

MujocoPlant::~MujocoPlant() {
  if (m_d != nullptr) mj_deleteData(m_d);
  if (m_m != nullptr) mj_deleteModel(m_m);
}

// --- set-up ----------------------------------------------------------------

bool MujocoPlant::configure(const planner::Scene& scene, const control::RobotModel& model,
                            const control::ModelJointVector& q0, const MujocoPlantSettings& s, std::string* error) {
  m_scene = &scene;
  m_model = &model;
  m_settings = s;
  m_rng = SimRandom(s.seed * 2 + 1);
  if (m_d != nullptr) mj_deleteData(m_d);
  if (m_m != nullptr) mj_deleteModel(m_m);
  m_d = nullptr;
  m_m = buildSceneModel(scene, s.scene, &m_ids, error);
  if (m_m == nullptr) return false;
  m_d = mj_makeData(m_m);
  const double steps = 1e-6 * static_cast<double>(s.dtUs) / m_m->opt.timestep;
  m_substeps = static_cast<int>(std::lround(steps));
  if (s.dtUs <= 0 || m_substeps < 1 || std::fabs(steps - m_substeps) > 1e-9) {
    *error = "the control period is not a whole number of physics steps";
    return false;
  }
  if (!mapJoints(error) || !mapBodies(error)) return false;
  m_hull.clear();
  m_start.clear();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    geometry::Polygon hull;
    (void)geometry::convexHull(scene.objects[i].footprint.data(), scene.objects[i].footprint.size(), hull);
    m_hull.push_back(hull);
    const int b = m_ids.objectBody[i];
    m_start.push_back(b >= 0 ? Vec2{m_m->body_pos[3 * b], m_m->body_pos[3 * b + 1]} : Vec2{});
  }
  m_held[0] = m_held[1] = -1;
  m_closure[0] = m_closure[1] = 0.0;
  m_gripForce[0] = m_gripForce[1] = 0.0;
  m_nowUs = 0;
  m_manipCount = 0;
  m_carryTravel = 0.0;
  m_slipped = false;
  m_faultUs = -1;
  m_graspOf[0] = m_graspOf[1] = -1;
  standAtStart(q0);
  return startIsFree(error);  // also zeroes the contact counts and the fall
}

// A scene made for a smaller robot (namosim's 7 cm disc) can put JVRC-1's
// body inside a wall at the start: say so instead of a fall at 0.01 s. A
// hand or foot on an object would be a collision, not a fall: not refused.
// The counts start from zero either way.
bool MujocoPlant::startIsFree(std::string* error) {
  (void)checkContacts();  // the fall rule, on the robot standing at its start
  const bool fell = m_fall.fell;
  if (fell) {
    char what[160];
    std::snprintf(what, sizeof what, "JVRC-1 at the start pose: %s (scene robot.radius %.3f m)", m_fall.what,
                  m_scene->robot.radius);
    *error = what;
  }
  m_freeHand = FreeHandContacts{};
  m_collisions = SimCollisions{};
  m_fall = SimFall{};
  return !fell;
}

// Model joints to MJCF joints by name, each with its motor and gains.
bool MujocoPlant::mapJoints(std::string* error) {
  const control::RobotModel& model = *m_model;
  m_joints.assign(model.dof(), Joint{});
  for (std::size_t i = 0; i < model.dof(); ++i) {
    const char* name = model.jointName(i);
    const int j = mj_name2id(m_m, mjOBJ_JOINT, name);
    if (j < 0 || m_m->jnt_type[j] != mjJNT_HINGE) {
      *error = std::string("the MJCF has no hinge joint named ") + name + " (a joint of the robot model)";
      return false;
    }
    Joint& joint = m_joints[i];
    joint.qpos = m_m->jnt_qposadr[j];
    joint.dof = m_m->jnt_dofadr[j];
    for (int a = 0; a < m_m->nu; ++a) {
      if (m_m->actuator_trntype[a] == mjTRN_JOINT && m_m->actuator_trnid[2 * a] == j) joint.actuator = a;
    }
    if (joint.actuator < 0) continue;  // a finger that mimics its thumb
    const PdGain* gain = std::strstr(name, "THUMB") != nullptr ? &m_settings.fingerGain : nullptr;
    for (const PdGain& g : m_settings.gains) {
      if (gain == nullptr && std::strstr(name, g.prefix) != nullptr) gain = &g;
    }
    if (gain == nullptr) {
      *error = std::string("no PD gain for joint ") + name;
      return false;
    }
    joint.kp = gain->kp;
    joint.kd = gain->kd;
    // The servo's -kd qd as joint damping, which MuJoCo's Euler integrator
    // takes implicitly: stable for any kd at 1 ms (as motor torque it diverges
    // once kd dt / inertia nears 2, as 4x the published knee kd did).
    m_m->dof_damping[joint.dof] += joint.kd;
  }
  m_target.assign(model.dof(), 0.0);
  m_prevTarget.assign(model.dof(), 0.0);
  return true;
}

int MujocoPlant::bodySide(int body, bool hands) const {
  for (int b = body; b > 0; b = m_m->body_parentid[b]) {
    for (int h = 0; h < 2; ++h) {
      if (b == (hands ? m_wristBody[h] : mj_name2id(m_m, mjOBJ_BODY, kFootBody[h]))) return h;
    }
  }
  return -1;
}

bool MujocoPlant::mapBodies(std::string* error) {
  m_pelvisBody = mj_name2id(m_m, mjOBJ_BODY, "PELVIS_S");
  for (int h = 0; h < 2; ++h) {
    m_wristBody[h] = mj_name2id(m_m, mjOBJ_BODY, kWristBody[h]);
    const int foot = mj_name2id(m_m, mjOBJ_BODY, kFootBody[h]);
    const int sensors[4] = {mj_name2id(m_m, mjOBJ_SENSOR, kFootSensor[h][0]),
                            mj_name2id(m_m, mjOBJ_SENSOR, kFootSensor[h][1]),
                            mj_name2id(m_m, mjOBJ_SENSOR, kWristSensor[h][0]),
                            mj_name2id(m_m, mjOBJ_SENSOR, kWristSensor[h][1])};
    if (m_pelvisBody < 0 || m_wristBody[h] < 0 || foot < 0 || sensors[0] < 0 || sensors[1] < 0 || sensors[2] < 0 ||
        sensors[3] < 0) {
      *error = "the MJCF lacks the pelvis, a foot or wrist link, or their force/torque sensors";
      return false;
    }
    FtSensor* ft[2] = {&m_foot[h], &m_wrist[h]};
    for (int k = 0; k < 2; ++k) {
      ft[k]->forceAdr = m_m->sensor_adr[sensors[2 * k]];
      ft[k]->torqueAdr = m_m->sensor_adr[sensors[2 * k + 1]];
      ft[k]->site = m_m->sensor_objid[sensors[2 * k]];
      ft[k]->body = m_m->site_bodyid[ft[k]->site];
    }
  }
  const int gyro = mj_name2id(m_m, mjOBJ_SENSOR, "Accelerometer_gyro");
  const int accel = mj_name2id(m_m, mjOBJ_SENSOR, "Accelerometer_accelerometer");
  if (gyro < 0 || accel < 0) {
    *error = "the MJCF lacks the pelvis IMU (gyro and accelerometer)";
    return false;
  }
  m_gyroAdr = m_m->sensor_adr[gyro];
  m_accelAdr = m_m->sensor_adr[accel];
  m_footBody.assign(static_cast<std::size_t>(m_m->nbody), -1);
  m_handBody.assign(static_cast<std::size_t>(m_m->nbody), -1);
  m_fingerBody.assign(static_cast<std::size_t>(m_m->nbody), -1);
  for (int b = 0; b < m_m->nbody; ++b) {
    m_footBody[b] = static_cast<std::int8_t>(bodySide(b, false));
    m_handBody[b] = static_cast<std::int8_t>(bodySide(b, true));
    if (m_handBody[b] >= 0 && b != m_wristBody[m_handBody[b]]) m_fingerBody[b] = m_handBody[b];
  }
  // The hands' geoms report contacts graspReach_m before they touch (margin
  // and gap alike: such a contact exerts no force), so the grasp sees what is
  // within reach.
  for (int g = 0; g < m_m->ngeom; ++g) {
    if (m_handBody[m_m->geom_bodyid[g]] < 0) continue;
    m_m->geom_margin[g] = m_settings.graspReach_m;
    m_m->geom_gap[g] = m_settings.graspReach_m;
    if (m_m->geom_contype[g] != 0) m_m->geom_conaffinity[g] |= kRailContype;  // the hands feel the grasp rails
  }
  m_geomObject.assign(static_cast<std::size_t>(m_m->ngeom), -1);
  for (std::size_t i = 0; i < m_ids.objectGeom.size(); ++i) {
    m_geomObject[m_ids.objectGeom[i]] = static_cast<std::int32_t>(i);
    const int b = m_ids.objectBody[i];
    for (int g = 0; b >= 0 && g < m_m->ngeom; ++g) {
      if (m_m->geom_bodyid[g] == b) m_geomObject[g] = static_cast<std::int32_t>(i);  // the casters too
    }
  }
  return true;
}

// The joints at q, the soles' midpoint on the start pose (the robot's
// reference point, as the executive's leg odometry takes it; the pelvis is
// where the joints put it from there), at the height that puts the lower
// sole on the floor.
void MujocoPlant::standAtStart(const control::ModelJointVector& q) {
  mj_resetData(m_m, m_d);
  for (std::size_t i = 0; i < m_joints.size(); ++i) {
    m_d->qpos[m_joints[i].qpos] = q(static_cast<int>(i));
    m_target[i] = m_prevTarget[i] = q(static_cast<int>(i));
  }
  Eigen::Vector2d mid = Eigen::Vector2d::Zero();
  (void)m_model->feetMidpoint(q, mid);
  const Pose2 start = m_scene->robot.start.compose(Pose2{-mid.x(), -mid.y(), 0.0});
  const int root = m_m->body_jntadr[m_pelvisBody];
  mjtNum* free = m_d->qpos + m_m->jnt_qposadr[root];
  free[0] = start.x;
  free[1] = start.y;
  free[2] = 1.0;
  free[3] = std::cos(0.5 * start.yaw);
  free[4] = 0.0;
  free[5] = 0.0;
  free[6] = std::sin(0.5 * start.yaw);
  mj_kinematics(m_m, m_d);
  // The lowest vertex of the feet's collision meshes.
  double lowest = 1e9;
  for (int g = 0; g < m_m->ngeom; ++g) {
    const int b = m_m->geom_bodyid[g];
    if (m_footBody[b] < 0 || m_m->geom_type[g] != mjGEOM_MESH || m_m->geom_contype[g] == 0) continue;
    const int mesh = m_m->geom_dataid[g];
    const float* v = m_m->mesh_vert + 3 * m_m->mesh_vertadr[mesh];
    const mjtNum* R = m_d->geom_xmat + 9 * g;
    const mjtNum* p = m_d->geom_xpos + 3 * g;
    for (int k = 0; k < m_m->mesh_vertnum[mesh]; ++k) {
      const double z = p[2] + R[6] * v[3 * k] + R[7] * v[3 * k + 1] + R[8] * v[3 * k + 2];
      lowest = std::fmin(lowest, z);
    }
  }
  free[2] = 1.0 - lowest;
  mj_forward(m_m, m_d);
}

// --- robot -----------------------------------------------------------------

void MujocoPlant::servo(double alpha) {
  const double dt = 1e-6 * static_cast<double>(m_settings.dtUs);
  for (std::size_t i = 0; i < m_joints.size(); ++i) {
    const Joint& j = m_joints[i];
    if (j.actuator < 0) continue;
    const double qRef = m_prevTarget[i] + alpha * (m_target[i] - m_prevTarget[i]);
    const double vRef = m_settings.velocityFeedForward ? (m_target[i] - m_prevTarget[i]) / dt : 0.0;
    m_d->ctrl[j.actuator] = j.kp * (qRef - m_d->qpos[j.qpos]) + j.kd * vRef;  // - kd qd: the joint damping
  }
}

Status MujocoPlant::write(const port::RobotCommand& command) {
  if (m_m == nullptr || command.jointCount != m_joints.size()) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < m_joints.size(); ++i) {
    m_prevTarget[i] = m_target[i];
    const double t = command.jointTarget_rad[i];
    if (std::isfinite(t)) m_target[i] = t;
  }
  for (int h = 0; h < 2; ++h) {
    const double c = command.grip[h];
    m_closure[h] = std::isfinite(c) ? (c < 0.0 ? 0.0 : (c > 1.0 ? 1.0 : c)) : m_closure[h];
  }
  for (int k = 0; k < m_substeps; ++k) {
    servo(static_cast<double>(k + 1) / m_substeps);
    holdPlanar();
    mj_step(m_m, m_d);
  }
  // Positions of the state the steps ended in (mj_step leaves those of the step before).
  mj_kinematics(m_m, m_d);
  mj_comPos(m_m, m_d);
  m_nowUs += m_settings.dtUs;
  updateGrasp();
  slip();
  checkDisc(checkContacts());
  if (!m_fall.fell && pelvisHeight() < m_settings.fallPelvisHeight_m) {
    char what[96];
    std::snprintf(what, sizeof what, "pelvis at %.2f m", pelvisHeight());
    setFall(what);
  }
  return Status::kOk;
}

// --- sensors ---------------------------------------------------------------

// The environment's wrench on the load below a sensor (the sensor's body
// and its subtree), about the sensor site, in the site frame. The sensor
// reads the wrench the load takes from its parent body; at rest that and
// the environment's hold the load's weight, so the environment's is minus
// the reading minus the weight (the tare).
void MujocoPlant::readFt(const FtSensor& ft, port::Wrench* out) {
  const Eigen::Matrix3d R = matOf(m_d->site_xmat + 9 * ft.site);
  const Eigen::Vector3d p(m_d->site_xpos[3 * ft.site], m_d->site_xpos[3 * ft.site + 1], m_d->site_xpos[3 * ft.site + 2]);
  const Eigen::Vector3d fs(m_d->sensordata[ft.forceAdr], m_d->sensordata[ft.forceAdr + 1], m_d->sensordata[ft.forceAdr + 2]);
  const Eigen::Vector3d ts(m_d->sensordata[ft.torqueAdr], m_d->sensordata[ft.torqueAdr + 1],
                           m_d->sensordata[ft.torqueAdr + 2]);
  const double mass = m_m->body_subtreemass[ft.body];
  const Eigen::Vector3d c(m_d->subtree_com[3 * ft.body], m_d->subtree_com[3 * ft.body + 1],
                          m_d->subtree_com[3 * ft.body + 2]);
  const Eigen::Vector3d weight(0.0, 0.0, -mass * 9.81);
  const Eigen::Vector3d f_world = -(R * fs) - weight;
  const Eigen::Vector3d t_world = -(R * ts) - (c - p).cross(weight);
  Eigen::Vector3d f = R.transpose() * f_world;
  Eigen::Vector3d t = R.transpose() * t_world;
  if (m_settings.noise) {
    for (int k = 0; k < 3; ++k) {
      const double nf = m_rng.normal();  // sequenced draws
      const double nt = m_rng.normal();
      f(k) += m_settings.forceNoise_N * nf;
      t(k) += m_settings.torqueNoise_Nm * nt;
    }
  }
  for (int k = 0; k < 3; ++k) {
    out->force_N[k] = f(k);
    out->torque_Nm[k] = t(k);
  }
}

Status MujocoPlant::read(port::RobotSensors* s) {
  *s = port::RobotSensors{};
  if (m_m == nullptr) return Status::kInvalidArgument;
  s->timeUs = m_nowUs;
  s->jointCount = m_joints.size();
  for (std::size_t i = 0; i < m_joints.size(); ++i) {
    s->jointAngle_rad[i] = m_d->qpos[m_joints[i].qpos];
    s->jointVelocity_rad_s[i] = m_d->qvel[m_joints[i].dof];
  }
  for (int h = 0; h < 2; ++h) {
    readFt(m_foot[h], &s->foot[h]);
    readFt(m_wrist[h], &s->wrist[h]);
    s->gripForce_N[h] = m_gripForce[h];
  }
  for (int k = 0; k < 3; ++k) {
    s->imu.gyro_rad_s[k] = m_d->sensordata[m_gyroAdr + k];
    s->imu.accel_m_s2[k] = m_d->sensordata[m_accelAdr + k];
  }
  return Status::kOk;
}

// --- grasp -----------------------------------------------------------------

std::int32_t MujocoPlant::objectOfGeom(int geom) const { return geom >= 0 ? m_geomObject[geom] : -1; }

// Contact forces per hand on the objects (the fingers', and the whole
// hand's); welds on and off; the grip force the hand reads.
void MujocoPlant::updateGrasp() {
  const std::size_t n = m_scene->objects.size();
  std::vector<double> fingers(2 * n, 0.0);
  std::vector<double> hand(2 * n, 0.0);
  std::vector<std::uint8_t> near(2 * n, 0);  // within graspReach_m
  for (int c = 0; c < m_d->ncon; ++c) {
    const mjContact& con = m_d->contact[c];
    const int g[2] = {con.geom1, con.geom2};
    for (int k = 0; k < 2; ++k) {
      const int body = m_m->geom_bodyid[g[k]];
      const int side = m_handBody[body];
      const std::int32_t object = objectOfGeom(g[1 - k]);
      if (side < 0 || object < 0 || !m_scene->objects[object].movable) continue;
      mjtNum f[6];
      mj_contactForce(m_m, m_d, c, f);
      near[static_cast<std::size_t>(side) * n + object] = 1;
      hand[static_cast<std::size_t>(side) * n + object] += f[0];
      if (m_fingerBody[body] >= 0) fingers[static_cast<std::size_t>(side) * n + object] += f[0];
    }
  }
  for (int h = 0; h < 2; ++h) {
    if (m_held[h] >= 0 && m_closure[h] < m_settings.releaseClosure) {
      m_m->eq_active[m_ids.weld[h][m_held[h]]] = 0;
      m_held[h] = -1;
    }
    std::int32_t best = -1;  // the object pressed hardest, else the first within reach
    for (std::size_t i = 0; i < n; ++i) {
      const bool better = best < 0 ? near[h * n + i] != 0 : hand[h * n + i] > hand[h * n + best];
      if (better) best = static_cast<std::int32_t>(i);
    }
    if (m_held[h] < 0 && best >= 0 && m_closure[h] >= m_settings.gripClosure) attach(h, best);
    const double closing = (m_closure[h] - m_settings.gripClosure) / (1.0 - m_settings.gripClosure);
    m_gripForce[h] = m_held[h] >= 0 ? std::fmax(fingers[h * n + m_held[h]], m_settings.heldGripForce_N * closing)
                                    : (best >= 0 && closing >= 0.0 ? fingers[h * n + best] : 0.0);
  }
}

// The weld holds the object in the pose it has relative to the wrist now.
void MujocoPlant::attach(int h, std::int32_t object) {
  if (m_held[0] < 0 && m_held[1] < 0) {
    ++m_manipCount;
    m_carryTravel = 0.0;
    m_lastHeldPos = objectCentroid(static_cast<std::size_t>(object));
  }
  const int eq = m_ids.weld[h][object];
  const int b1 = m_wristBody[h];
  const int b2 = m_ids.objectBody[object];
  mjtNum q1inv[4];
  mju_negQuat(q1inv, m_d->xquat + 4 * b1);
  mjtNum dp[3];
  mju_sub3(dp, m_d->xpos + 3 * b2, m_d->xpos + 3 * b1);
  mjtNum* data = m_m->eq_data + mjNEQDATA * eq;
  data[0] = data[1] = data[2] = 0.0;            // anchor: the object's origin
  mju_rotVecQuat(data + 3, dp, q1inv);          // the object's position in the wrist frame
  mju_mulQuat(data + 6, q1inv, m_d->xquat + 4 * b2);  // and orientation
  m_m->eq_active[eq] = m_settings.planarGrip ? 0 : 1;  // planar: the pose is holdPlanar's target
  m_held[h] = object;
}

// Planar grip: a spring-damper in x, y and yaw pulls each held object to the
// pose the grasp took it in relative to the wrist (the weld's data), and
// pushes the wrist back as hard; height, roll and pitch stay the casters'.
void MujocoPlant::holdPlanar() {
  if (!m_settings.planarGrip) return;
  const MujocoPlantSettings& s = m_settings;
  for (int h = 0; h < 2; ++h) {
    const int w = m_wristBody[h];
    const int b = m_held[h] >= 0 ? m_ids.objectBody[m_held[h]] : -1;
    if (w >= 0) mju_zero(m_d->xfrc_applied + 6 * w, 6);
    if (b < 0) continue;
    mju_zero(m_d->xfrc_applied + 6 * b, 6);
    const mjtNum* data = m_m->eq_data + mjNEQDATA * m_ids.weld[h][m_held[h]];
    mjtNum target[3];
    mju_rotVecQuat(target, data + 3, m_d->xquat + 4 * w);
    mju_addTo3(target, m_d->xpos + 3 * w);
    mjtNum qTarget[4];
    mju_mulQuat(qTarget, m_d->xquat + 4 * w, data + 6);
    mjtNum vObj[6], vHand[6];
    mj_objectVelocity(m_m, m_d, mjOBJ_BODY, b, vObj, 0);   // [angular, linear], world frame
    mj_objectVelocity(m_m, m_d, mjOBJ_BODY, w, vHand, 0);
    const double yawErr = std::remainder(std::atan2(2.0 * (qTarget[0] * qTarget[3] + qTarget[1] * qTarget[2]),
                                                    1.0 - 2.0 * (qTarget[2] * qTarget[2] + qTarget[3] * qTarget[3])) -
                                             yawOfMat(m_d->xmat + 9 * b),
                                         2.0 * M_PI);
    mjtNum f[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
      f[k] = s.gripStiffness_N_m * (target[k] - m_d->xpos[3 * b + k]) -
             s.gripDamping_Ns_m * (vObj[3 + k] - vHand[3 + k]);
    }
    const double norm = std::hypot(f[0], f[1]);
    if (norm > s.gripMaxForce_N) mju_scl3(f, f, s.gripMaxForce_N / norm);
    const double tz = s.gripStiffness_Nm_rad * yawErr - s.gripDamping_Nms_rad * (vObj[2] - vHand[2]);
    // The force acts at the object's origin; at its COM that adds a torque.
    mjtNum arm[3];
    mju_sub3(arm, m_d->xpos + 3 * b, m_d->xipos + 3 * b);
    mjtNum t[3];
    mju_cross(t, arm, f);
    t[2] += tz;
    mju_addTo3(m_d->xfrc_applied + 6 * b, f);
    mju_addTo3(m_d->xfrc_applied + 6 * b + 3, t);
    // The reaction on the wrist, at the same point.
    mju_sub3(arm, m_d->xpos + 3 * b, m_d->xipos + 3 * w);
    mju_cross(t, arm, f);
    t[2] += tz;
    mju_subFrom3(m_d->xfrc_applied + 6 * w, f);
    mju_subFrom3(m_d->xfrc_applied + 6 * w + 3, t);
  }
}

// Fault: the held object slips slipDistance_m along the carry, once.
void MujocoPlant::slip() {
  const std::int32_t held = heldObject();
  if (held < 0) return;
  const Vec2 p = objectCentroid(static_cast<std::size_t>(held));
  const Vec2 step = p - m_lastHeldPos;
  m_lastHeldPos = p;
  const double len = geometry::norm(step);
  m_carryTravel += len;
  if (!m_settings.slipFault || m_slipped || m_manipCount != 1 || m_carryTravel < m_settings.slipAfterTravel_m ||
      len < 1e-7) {
    return;
  }
  m_slipped = true;
  m_faultUs = m_nowUs;
  for (int h = 0; h < 2; ++h) {
    if (m_held[h] < 0) continue;
    const mjtNum shift_world[3] = {step.x / len * m_settings.slipDistance_m, step.y / len * m_settings.slipDistance_m,
                                   0.0};
    mjtNum q1inv[4];
    mju_negQuat(q1inv, m_d->xquat + 4 * m_wristBody[h]);
    mjtNum shift[3];
    mju_rotVecQuat(shift, shift_world, q1inv);
    mjtNum* data = m_m->eq_data + mjNEQDATA * m_ids.weld[h][m_held[h]];
    mju_addTo3(data + 3, shift);
  }
}

// --- truth -----------------------------------------------------------------

Pose2 MujocoPlant::trueTorso() const {
  const int b = m_pelvisBody;
  return {m_d->xpos[3 * b], m_d->xpos[3 * b + 1], yawOfMat(m_d->xmat + 9 * b)};
}

Pose2 MujocoPlant::trueRobot() const {
  const int b = m_pelvisBody;
  return {m_d->subtree_com[3 * b], m_d->subtree_com[3 * b + 1], yawOfMat(m_d->xmat + 9 * b)};
}

Eigen::Vector3d MujocoPlant::trueCom() const {
  const int b = m_pelvisBody;
  return {m_d->subtree_com[3 * b], m_d->subtree_com[3 * b + 1], m_d->subtree_com[3 * b + 2]};
}

Eigen::Vector3d MujocoPlant::hand(Side side) const {
  const int b = m_wristBody[common::index(side)];
  return {m_d->xpos[3 * b], m_d->xpos[3 * b + 1], m_d->xpos[3 * b + 2]};
}

std::int32_t MujocoPlant::heldObject() const { return m_held[1] >= 0 ? m_held[1] : m_held[0]; }

Pose2 MujocoPlant::objectMotion(std::size_t i) const {
  const int b = m_ids.objectBody[i];
  if (b < 0) return Pose2{};
  const double yaw = yawOfMat(m_d->xmat + 9 * b);
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const Vec2 start = m_start[i];
  return {m_d->xpos[3 * b] - (c * start.x - s * start.y), m_d->xpos[3 * b + 1] - (s * start.x + c * start.y), yaw};
}

Vec2 MujocoPlant::objectCentroid(std::size_t i) const { return objectMotion(i).apply(geometry::centroid(m_hull[i])); }

double MujocoPlant::pelvisHeight() const { return m_d->xpos[3 * m_pelvisBody + 2]; }

double MujocoPlant::pelvisTilt() const { return tiltFromVertical(m_d->xmat[9 * m_pelvisBody + 8]); }

// --- contacts, falls, collisions -------------------------------------------

void MujocoPlant::setFall(const char* what) {
  m_fall.fell = true;
  m_fall.timeUs = m_nowUs;
  std::snprintf(m_fall.what, sizeof m_fall.what, "%s", what);
}

// A robot link other than a foot or hand on the floor or an object is a
// fall; a foot on an object, a hand on a static one or on a movable one it
// is not in a grasp of (a free hand shoving it) is a collision, and so are
// two objects pressed into each other. True when the robot collided.
bool MujocoPlant::checkContacts() {
  const int robotRoot = m_m->body_rootid[m_pelvisBody];
  bool robotHit = false;
  bool objectHit = false;
  std::int32_t hitWhat = -2;
  std::int32_t freeHand = -1;  // the first hand on a movable object outside a grasp of it
  std::int32_t freeHandWhat = -1;
  for (int c = 0; c < m_d->ncon; ++c) {
    const mjContact& con = m_d->contact[c];
    if (con.dist > 0.0) continue;  // a hand within reach, not touching
    const int g[2] = {con.geom1, con.geom2};
    const int b[2] = {m_m->geom_bodyid[g[0]], m_m->geom_bodyid[g[1]]};
    const std::int32_t o[2] = {objectOfGeom(g[0]), objectOfGeom(g[1])};
    if (o[0] >= 0 && o[1] >= 0 && o[0] != o[1] && con.dist < -m_settings.objectContactDepth_m) objectHit = true;
    for (int k = 0; k < 2; ++k) {
      const bool robot = m_m->body_rootid[b[k]] == robotRoot && b[k] != 0;
      const bool world = g[1 - k] == m_ids.floorGeom || o[1 - k] >= 0;
      if (!robot || !world) continue;
      const bool foot = m_footBody[b[k]] >= 0;
      const bool handLink = m_handBody[b[k]] >= 0;
      if (!foot && !handLink && !m_fall.fell) {
        char what[96];
        std::snprintf(what, sizeof what, "%s touched %s", mj_id2name(m_m, mjOBJ_BODY, b[k]),
                      o[1 - k] >= 0 ? m_scene->objects[o[1 - k]].id.text : "the floor");
        setFall(what);
      }
      const bool staticObject = o[1 - k] >= 0 && !m_scene->objects[o[1 - k]].movable;
      const int hand = m_handBody[b[k]];
      const bool freeHandOn = handLink && o[1 - k] >= 0 && !staticObject && m_graspOf[hand] != o[1 - k];
      if (freeHandOn && freeHand < 0) {
        freeHand = hand;
        freeHandWhat = o[1 - k];
      }
      if ((foot && o[1 - k] >= 0) || (handLink && staticObject) || freeHandOn) {
        if (!robotHit) hitWhat = o[1 - k];
        robotHit = true;
      }
    }
  }
  if (freeHand >= 0) m_freeHand.lastUs = m_nowUs;
  if (freeHand >= 0 && ++m_freeHand.ticks == 1) {
    m_freeHand.firstUs = m_nowUs;
    m_freeHand.firstObject = freeHandWhat;
    m_freeHand.firstHand = freeHand;
  }
  if (robotHit) ++m_collisions.robotTicks;
  if (objectHit) ++m_collisions.objectTicks;
  if ((robotHit || objectHit) && m_collisions.firstUs < 0) {
    const Pose2 t = trueRobot();
    m_collisions.firstUs = m_nowUs;
    m_collisions.firstObject = robotHit ? hitWhat : -2;
    m_collisions.firstRobotX = t.x;
    m_collisions.firstRobotY = t.y;
  }
  return robotHit;
}

// The kinematic plant's count: the robot disc around the COM against the
// true footprints (the held object excepted) and the scene's bounds. A tick
// the contacts already counted (a hand and the disc on the chair) counts once.
void MujocoPlant::checkDisc(bool counted) {
  const Vec2 t = trueRobot().position();
  const std::int32_t what = discHit(*m_scene, m_hull.data(), *this, heldObject(), t, m_settings.bodyMargin_m,
                                    &m_collisions.minRobotClearance);
  if (what == -2 || counted) return;
  ++m_collisions.robotTicks;
  if (m_collisions.firstUs < 0) {
    m_collisions.firstUs = m_nowUs;
    m_collisions.firstObject = what;
    m_collisions.firstRobotX = t.x;
    m_collisions.firstRobotY = t.y;
  }
}

}  // namespace namo::sim_host::mujoco
