#include "firmware/sim_plant.hpp"

#include <cmath>

#include "core/common/dmath.hpp"
#include "core/common/hash.hpp"
#include "core/control/generated/jvrc1_chains.hpp"
#include "core/geometry/hull.hpp"
#include "core/locomotion/clearance.hpp"
#include "core/perception/rigid_fit.hpp"

namespace namo::firmware {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

std::uint64_t SimRandom::next() {
  m_state ^= m_state >> 12;
  m_state ^= m_state << 25;
  m_state ^= m_state >> 27;
  return m_state * 0x2545F4914F6CDD1Dull;
}
double SimRandom::uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
double SimRandom::normal() {
  // Draws sequenced one per statement: the operands of + (and function
  // arguments) are evaluated in a different order on x86-64 and aarch64.
  double sum = uniform();
  sum += uniform();
  sum += uniform();
  sum += uniform();
  return (sum - 2.0) * 1.7320508075688772;
}

const char* toString(SimFault fault) {
  switch (fault) {
    case SimFault::kNone: return "none";
    case SimFault::kSlip: return "slip";
    case SimFault::kOcclude: return "occlude";
    case SimFault::kSwap: return "swap";
  }
  return "?";
}

namespace {

double dist3(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm(); }

// Three side lengths, sorted.
void triangleSides(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double s[3]) {
  s[0] = dist3(a, b);
  s[1] = dist3(b, c);
  s[2] = dist3(a, c);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2 - i; ++j)
      if (s[j] > s[j + 1]) {
        const double t = s[j];
        s[j] = s[j + 1];
        s[j + 1] = t;
      }
}

// Some four markers of `a` match some four of `b` in all six distances
// within tol. Shared triangles are allowed: the labeller refuses a match of
// exactly three markers whose triangle another template also has, so two
// templates are only confusable through four or more markers.
bool congruentQuad(const perception::MarkerTemplate& a, const perception::MarkerTemplate& b, double tol) {
  if (a.count < 4 || b.count < 4) return false;
  const std::size_t na = a.count;
  const std::size_t nb = b.count;
  double da[limits::kMaxMarkersPerObject][limits::kMaxMarkersPerObject];
  double db[limits::kMaxMarkersPerObject][limits::kMaxMarkersPerObject];
  for (std::size_t i = 0; i < na; ++i)
    for (std::size_t j = 0; j < na; ++j) da[i][j] = dist3(a.p_model[i], a.p_model[j]);
  for (std::size_t i = 0; i < nb; ++i)
    for (std::size_t j = 0; j < nb; ++j) db[i][j] = dist3(b.p_model[i], b.p_model[j]);
  const auto near = [tol](double x, double y) { return std::fabs(x - y) < tol; };
  // Every ordered 4-tuple (p, q, r, t) of b against every 4-subset
  // i < j < k < l of a, pruned pair by pair.
  for (std::size_t i = 0; i < na; ++i)
    for (std::size_t j = i + 1; j < na; ++j)
      for (std::size_t k = j + 1; k < na; ++k)
        for (std::size_t l = k + 1; l < na; ++l)
          for (std::size_t p = 0; p < nb; ++p)
            for (std::size_t q = 0; q < nb; ++q) {
              if (q == p || !near(da[i][j], db[p][q])) continue;
              for (std::size_t r = 0; r < nb; ++r) {
                if (r == p || r == q || !near(da[i][k], db[p][r]) || !near(da[j][k], db[q][r])) continue;
                for (std::size_t t = 0; t < nb; ++t) {
                  if (t == p || t == q || t == r) continue;
                  if (near(da[i][l], db[p][t]) && near(da[j][l], db[q][t]) && near(da[k][l], db[r][t])) return true;
                }
              }
            }
  return false;
}

// Own triangles must differ too, or a template is ambiguous with itself.
bool selfAmbiguous(const perception::MarkerTemplate& a, double tol) {
  double s[16][3];
  int n = 0;
  for (std::size_t i = 0; i < a.count; ++i)
    for (std::size_t j = i + 1; j < a.count; ++j)
      for (std::size_t k = j + 1; k < a.count && n < 16; ++k) triangleSides(a.p_model[i], a.p_model[j], a.p_model[k], s[n++]);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (std::fabs(s[i][0] - s[j][0]) < tol && std::fabs(s[i][1] - s[j][1]) < tol && std::fabs(s[i][2] - s[j][2]) < tol)
        return true;
  // Pairwise distances must differ as well.
  for (std::size_t i = 0; i < a.count; ++i)
    for (std::size_t j = i + 1; j < a.count; ++j) {
      const double d = dist3(a.p_model[i], a.p_model[j]);
      if (d < 0.06) return true;
      for (std::size_t k = 0; k < a.count; ++k)
        for (std::size_t l = k + 1; l < a.count; ++l) {
          if ((k == i && l == j) || (k * 16 + l) <= (i * 16 + j)) continue;
          if (std::fabs(d - dist3(a.p_model[k], a.p_model[l])) < 0.5 * tol) return true;
        }
    }
  return false;
}

// The labeler rejects fits whose predicted rotation error exceeds its gate
// (RigidFitSettings::maxRotationSigma): a template must pass that gate with
// all markers and with any one of them occluded, or the object is never (or
// rarely) seen.
bool headingObservable(const perception::MarkerTemplate& a) {
  const perception::RigidFitSettings gate;
  Eigen::Vector3d subset[limits::kMaxMarkersPerObject];
  for (std::size_t skip = 0; skip <= a.count; ++skip) {  // skip == count: all markers
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.count; ++i) {
      if (i != skip) subset[n++] = a.p_model[i];
    }
    perception::RigidFitResult fit;
    if (perception::solveRigidFit({subset, subset, n}, gate, fit) != Status::kOk) return false;
  }
  return true;
}

bool drawTemplate(SimRandom& rng, const Vec2& lo, const Vec2& hi, double z0, double z1,
                  const perception::MarkerTemplate* others, std::size_t otherCount, perception::MarkerTemplate* out) {
  constexpr double kTol = 0.015;
  for (int attempt = 0; attempt < 4000; ++attempt) {
    out->count = 5;
    for (std::size_t m = 0; m < out->count; ++m) {
      const double ux = rng.uniform();  // sequenced draws (argument order is unspecified)
      const double uy = rng.uniform();
      const double uz = rng.uniform();
      out->p_model[m] = Eigen::Vector3d(lo.x + ux * (hi.x - lo.x), lo.y + uy * (hi.y - lo.y), z0 + uz * (z1 - z0));
    }
    if (perception::validateTemplate(*out, 0.06) != Status::kOk) continue;
    if (!headingObservable(*out)) continue;
    if (selfAmbiguous(*out, kTol)) continue;
    bool clash = false;
    for (std::size_t o = 0; o < otherCount && !clash; ++o) {
      if (others[o].count > 0 && congruentQuad(*out, others[o], kTol)) clash = true;
    }
    if (!clash) return true;
  }
  return false;
}

// Signed depth of p inside a CCW convex polygon (> 0 inside) [m].
double insideDepth(const geometry::PolygonBase& hull, const Vec2& p) {
  double depth = 1e9;
  const std::size_t n = hull.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = hull[i];
    const Vec2 b = hull[(i + 1) % n];
    const Vec2 e = b - a;
    const double len = geometry::norm(e);
    if (len <= 0.0) continue;
    const double d = geometry::cross(e, p - a) / len;
    if (d < depth) depth = d;
  }
  return depth;
}

void movedHull(const geometry::PolygonBase& hull, const Pose2& T, geometry::PolygonBase* out) {
  out->clear();
  for (std::size_t i = 0; i < hull.size(); ++i) (void)out->pushBack(T.apply(hull[i]));
}

// Convex polygons overlap by more than `tolerance` along every axis.
bool overlapping(const geometry::PolygonBase& a, const geometry::PolygonBase& b, double tolerance) {
  const geometry::PolygonBase* polys[2] = {&a, &b};
  for (const geometry::PolygonBase* p : polys) {
    const std::size_t n = p->size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 e = (*p)[(i + 1) % n] - (*p)[i];
      const Vec2 axis{-e.y, e.x};
      double amin = 1e18, amax = -1e18, bmin = 1e18, bmax = -1e18;
      for (std::size_t k = 0; k < a.size(); ++k) {
        const double v = geometry::dot(a[k], axis);
        amin = v < amin ? v : amin;
        amax = v > amax ? v : amax;
      }
      for (std::size_t k = 0; k < b.size(); ++k) {
        const double v = geometry::dot(b[k], axis);
        bmin = v < bmin ? v : bmin;
        bmax = v > bmax ? v : bmax;
      }
      const double len = geometry::norm(axis);
      if (len <= 0.0) continue;
      const double overlap = ((amax < bmax ? amax : bmax) - (amin > bmin ? amin : bmin)) / len;
      if (overlap < tolerance) return false;
    }
  }
  return true;
}

control::Pose3 pelvisOf(const Pose2& T, double height) {
  control::Pose3 P;
  double s = 0.0;
  double c = 0.0;
  common::dsincos(T.yaw, &s, &c);
  P.R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  P.p = Eigen::Vector3d(T.x, T.y, height);
  return P;
}

}  // namespace

Status generateTemplates(const planner::Scene& scene, std::uint64_t seed, exec::TrackingTemplates* t) {
  if (scene.objects.size() > limits::kMaxObjects) return Status::kCapacityExceeded;
  SimRandom rng(seed * 0x9E3779B97F4A7C15ull + 0x51ED);
  t->objectCount = scene.objects.size();
  perception::MarkerTemplate done[limits::kMaxObjects + 1];
  std::size_t doneCount = 0;
  if (!drawTemplate(rng, {-0.15, -0.2}, {0.15, 0.2}, 1.1, 1.5, done, 0, &t->robot)) return Status::kNotFound;
  done[doneCount++] = t->robot;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    t->objects[i] = perception::MarkerTemplate{};
    t->objects[i].count = 0;
    const planner::SceneObject& o = scene.objects[i];
    if (!o.movable) continue;
    Vec2 lo{1e18, 1e18};
    Vec2 hi{-1e18, -1e18};
    for (std::size_t k = 0; k < o.footprint.size(); ++k) {
      lo.x = std::fmin(lo.x, o.footprint[k].x);
      lo.y = std::fmin(lo.y, o.footprint[k].y);
      hi.x = std::fmax(hi.x, o.footprint[k].x);
      hi.y = std::fmax(hi.y, o.footprint[k].y);
    }
    // Markers on top, inside the bounding box shrunk by 10 % on each side;
    // on a small object a marker frame at least kMinMarkerSpan wide (as
    // tracker rigid bodies are mounted), or five markers cannot be told
    // apart or fix the heading.
    constexpr double kMinMarkerSpan = 0.3;  // [m]
    Vec2 mlo = lo + (hi - lo) * 0.1;
    Vec2 mhi = hi - (hi - lo) * 0.1;
    const Vec2 mid = (lo + hi) * 0.5;
    if (mhi.x - mlo.x < kMinMarkerSpan) {
      mlo.x = mid.x - 0.5 * kMinMarkerSpan;
      mhi.x = mid.x + 0.5 * kMinMarkerSpan;
    }
    if (mhi.y - mlo.y < kMinMarkerSpan) {
      mlo.y = mid.y - 0.5 * kMinMarkerSpan;
      mhi.y = mid.y + 0.5 * kMinMarkerSpan;
    }
    if (!drawTemplate(rng, mlo, mhi, o.zMax, o.zMax + 0.15, done, doneCount, &t->objects[i])) {
      return Status::kNotFound;
    }
    done[doneCount++] = t->objects[i];
  }
  return Status::kOk;
}

Status SimPlant::configure(const planner::Scene& scene, const exec::TrackingTemplates& templates,
                           const SimSettings& settings) {
  if (templates.objectCount != scene.objects.size() || settings.dtUs <= 0) return Status::kInvalidArgument;
  m_scene = scene;
  m_templates = templates;
  m_settings = settings;
  m_robotRng = SimRandom(settings.seed * 2 + 1);
  m_trackerRng = SimRandom(settings.seed * 2 + 2);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    NAMO_TRY(geometry::convexHull(scene.objects[i].footprint.data(), scene.objects[i].footprint.size(), m_hull[i]));
    m_motion[i] = Pose2{};
  }
  if (settings.noise) {
    m_scaleError = (2.0 * m_robotRng.uniform() - 1.0) * settings.odomScaleError;
    m_yawPerMetre = (2.0 * m_robotRng.uniform() - 1.0) * settings.odomYawPerMetre;
  } else {
    m_scaleError = 0.0;
    m_yawPerMetre = 0.0;
  }
  m_true = scene.robot.start;
  m_odom = scene.robot.start;
  m_lastCmd = scene.robot.start;
  m_haveCmd = false;
  m_cmdCount = 0;
  m_cmd = exec::ExecCommand{};
  m_cmd.T_odom_foot[0] = scene.robot.start.compose({0.0, 0.09, 0.0});
  m_cmd.T_odom_foot[1] = scene.robot.start.compose({0.0, -0.09, 0.0});
  m_held = -1;
  m_heldHands = 0;
  m_nowUs = 0;
  m_zmpOdom = scene.robot.start.position();
  for (int h = 0; h < 2; ++h) {
    m_grip[h] = 0.0;
    for (int k = 0; k < 3; ++k) m_wrist[h][k] = 0.0;
  }
  for (Vec2& c : m_cmdHistory) c = Vec2{};
  m_T_hands_object = Pose2{};
  m_collisions = SimCollisions{};
  m_frameIndex = 0;
  m_faultUs = -1;
  m_faultObject = -1;
  m_slipped = false;
  m_manipCount = 0;
  m_carryTravel = 0.0;
  namespace gen = control::generated;
  NAMO_TRY(control::Chain::build(gen::kPelvisToRightWrist, m_pelvisToRight));
  NAMO_TRY(control::Chain::build(gen::kPelvisToWaist, m_pelvisToWaist));
  NAMO_TRY(control::Chain::build(gen::kWaistToLeftWrist, m_waistToLeft));
  // Columns: robot, objects, spurious; then a fixed shuffle.
  m_columns = 0;
  for (std::size_t m = 0; m < templates.robot.count; ++m) {
    m_columnBody[m_columns] = -1;
    m_columnMarker[m_columns++] = static_cast<std::int8_t>(m);
  }
  for (std::size_t i = 0; i < templates.objectCount; ++i) {
    for (std::size_t m = 0; m < templates.objects[i].count; ++m) {
      if (m_columns >= limits::kMaxMarkersPerFrame) return Status::kCapacityExceeded;
      m_columnBody[m_columns] = static_cast<std::int32_t>(i);
      m_columnMarker[m_columns++] = static_cast<std::int8_t>(m);
    }
  }
  for (std::size_t k = 0; k < settings.spuriousSlots; ++k) {
    if (m_columns >= limits::kMaxMarkersPerFrame) return Status::kCapacityExceeded;
    m_columnBody[m_columns] = -2;
    m_columnMarker[m_columns++] = 0;
  }
  for (std::size_t k = m_columns; k > 1; --k) {
    const std::size_t j = static_cast<std::size_t>(m_trackerRng.next() % k);
    const std::int32_t b = m_columnBody[k - 1];
    const std::int8_t mk = m_columnMarker[k - 1];
    m_columnBody[k - 1] = m_columnBody[j];
    m_columnMarker[k - 1] = m_columnMarker[j];
    m_columnBody[j] = b;
    m_columnMarker[j] = mk;
  }
  m_joints = port::RobotCommand{};
  updateHands();
  for (int h = 0; h < 2; ++h) m_handPrev[h] = m_hand[h];
  return Status::kOk;
}

Vec2 SimPlant::objectCentroid(std::size_t i) const {
  Vec2 c;
  const geometry::Polygon& h = m_hull[i];
  for (std::size_t k = 0; k < h.size(); ++k) c = c + h[k];
  if (h.size() > 0) c = c * (1.0 / static_cast<double>(h.size()));
  return m_motion[i].apply(c);
}

Status SimPlant::read(port::RobotSensors* s) {
  *s = port::RobotSensors{};
  s->timeUs = m_nowUs;
  s->jointCount = kGripForceSlot + 2;
  for (std::size_t i = 0; i < kCommandJoints; ++i) s->jointAngle[i] = m_joints.jointTarget[i];
  s->jointAngle[kGripForceSlot] = m_grip[0];
  s->jointAngle[kGripForceSlot + 1] = m_grip[1];
  s->torsoPose[0] = m_odom.x;
  s->torsoPose[1] = m_odom.y;
  s->torsoPose[2] = m_odom.yaw;
  // Feet: weight shared by the feet in contact, nearer foot more.
  const bool contact[2] = {m_cmd.footLift[0] <= 0.0, m_cmd.footLift[1] <= 0.0};
  double w[2] = {0.0, 0.0};
  if (contact[0] && contact[1]) {
    const double d0 = geometry::norm(m_zmpOdom - m_cmd.T_odom_foot[0].position()) + 0.02;
    const double d1 = geometry::norm(m_zmpOdom - m_cmd.T_odom_foot[1].position()) + 0.02;
    w[0] = d1 / (d0 + d1);
    w[1] = d0 / (d0 + d1);
  } else if (contact[0]) {
    w[0] = 1.0;
  } else if (contact[1]) {
    w[1] = 1.0;
  }
  for (int f = 0; f < 2; ++f) {
    s->footForce[f][2] = w[f] * m_settings.weight;
    const Vec2 local = m_cmd.T_odom_foot[f].inverse().apply(m_zmpOdom);
    s->footZmp[f][0] = local.x;
    s->footZmp[f][1] = local.y;
  }
  for (int k = 0; k < 3; ++k) {
    s->handForce[1][k] = m_wrist[0][k];  // port order: left, right
    s->handForce[0][k] = m_wrist[1][k];
  }
  return Status::kOk;
}

Status SimPlant::write(const port::RobotCommand& command) {
  m_joints = command;
  return Status::kOk;
}

void SimPlant::updateHands() {
  const control::Pose3 P = pelvisOf(m_true, m_settings.pelvisHeight);
  control::Pose3 T_pr;
  control::Pose3 T_pw;
  control::Pose3 T_wl;
  m_pelvisToRight.forwardUnchecked(m_cmd.qRight, T_pr);
  m_pelvisToWaist.forwardUnchecked(m_cmd.qRight, T_pw);
  m_waistToLeft.forwardUnchecked(m_cmd.qLeft, T_wl);
  m_hand[0] = (P * T_pr).p;
  m_hand[1] = (P * T_pw * T_wl).p;
}

double SimPlant::railForce(int h, double* grip) const {
  *grip = 0.0;
  double force = 0.0;
  const Vec2 p{m_hand[h].x(), m_hand[h].y()};
  for (std::size_t i = 0; i < m_scene.objects.size(); ++i) {
    const planner::SceneObject& o = m_scene.objects[i];
    if (!o.movable || static_cast<std::int32_t>(i) == m_held) continue;
    geometry::Polygon hull;
    movedHull(m_hull[i], m_motion[i], &hull);
    const double out = locomotion::pointPolygonDistance(p, hull);
    if (out > 0.08) continue;
    const double rail = std::fmin(std::fmax(m_settings.handHeight, o.zMin), o.zMax);
    double f = 0.0;
    // Pressing down on the rail (while the hand still moves down; resting
    // on it loads the wrist no further).
    if (out <= 0.07 && m_hand[h].z() < rail && m_hand[h].z() < m_handPrev[h].z() - 1e-6)
      f += 500.0 * (rail - m_hand[h].z());
    if (out <= 0.0) f += 500.0 * insideDepth(hull, p);
    force += f;
    const double close = m_cmd.handClose[h];
    if (close > 0.3 && out <= 0.04 && std::fabs(m_hand[h].z() - rail) < 0.06) {
      const double g = 20.0 * (close - 0.3) / 0.7;
      if (g > *grip) *grip = g;
    }
  }
  return force;
}

void SimPlant::updateHeld() {
  // The hand frame: one hand, its position (no rotation); two, the pair.
  const auto handsFrame = [&](int mask) {
    if (mask == 3) {
      const Vec2 r{m_hand[0].x(), m_hand[0].y()};
      const Vec2 l{m_hand[1].x(), m_hand[1].y()};
      const Vec2 mid = (r + l) * 0.5;
      const Vec2 d = l - r;
      return Pose2{mid.x, mid.y, common::datan2(d.y, d.x)};
    }
    const int h = mask == 2 ? 1 : 0;
    return Pose2{m_hand[h].x(), m_hand[h].y(), 0.0};
  };
  double grip[2] = {0.0, 0.0};
  for (int h = 0; h < 2; ++h) {
    const double f = railForce(h, &grip[h]);
    m_wrist[h][0] = 0.0;
    m_wrist[h][1] = 0.0;
    m_wrist[h][2] = f;
  }
  if (m_held < 0) {
    // Attach when the closing hands grip one object.
    int mask = 0;
    std::int32_t object = -1;
    for (int h = 0; h < 2; ++h) {
      if (grip[h] < 3.0) continue;
      // The object the hand is on.
      const Vec2 p{m_hand[h].x(), m_hand[h].y()};
      for (std::size_t i = 0; i < m_scene.objects.size(); ++i) {
        if (!m_scene.objects[i].movable) continue;
        geometry::Polygon hull;
        movedHull(m_hull[i], m_motion[i], &hull);
        if (locomotion::pointPolygonDistance(p, hull) <= 0.04) {
          object = static_cast<std::int32_t>(i);
          mask |= 1 << h;
          break;
        }
      }
    }
    const bool large = object >= 0 && m_scene.objects[static_cast<std::size_t>(object)].objectClass ==
                                          planner::ObjectClass::kLarge;
    if (object >= 0 && (!large || mask == 3)) {
      m_held = object;
      m_heldHands = mask;
      m_T_hands_object = handsFrame(mask).inverse().compose(m_motion[object]);
      ++m_manipCount;
      m_carryTravel = 0.0;
    }
    for (int h = 0; h < 2; ++h) m_grip[h] = grip[h];
    return;
  }
  // Held: the grip is kept while the hands stay closed.
  const double needClose = 0.35;
  const bool keep = ((m_heldHands & 1) == 0 || m_cmd.handClose[0] >= needClose) &&
                    ((m_heldHands & 2) == 0 || m_cmd.handClose[1] >= needClose);
  const std::size_t obj = static_cast<std::size_t>(m_held);
  if (!keep) {
    m_held = -1;
    m_heldHands = 0;
    for (int h = 0; h < 2; ++h) m_grip[h] = 0.0;
    return;
  }
  const Pose2 before = m_motion[obj];
  m_motion[obj] = handsFrame(m_heldHands).compose(m_T_hands_object);
  if ((m_heldHands & 3) != 3) m_motion[obj].yaw = before.yaw;  // one hand: the casters keep the heading
  const Vec2 step = m_motion[obj].position() - before.position();
  const double len = geometry::norm(step);
  m_carryTravel += len;
  // Caster friction against the motion, shared by the holding hands.
  const int hands = m_heldHands == 3 ? 2 : 1;
  const double mass = m_scene.objects[obj].mass > 0.0 ? m_scene.objects[obj].mass : 5.0;
  const double f = m_settings.casterFriction * mass * 9.8 / hands;
  for (int h = 0; h < 2; ++h) {
    m_grip[h] = (m_heldHands >> h) & 1 ? 10.0 : 0.0;
    if (((m_heldHands >> h) & 1) && len > 1e-7) {
      m_wrist[h][0] = -f * step.x / len;
      m_wrist[h][1] = -f * step.y / len;
      m_wrist[h][2] = 0.0;
    }
  }
  // Fault: the object slips 10 cm along the carry, once, late in the first one.
  if (m_settings.fault == SimFault::kSlip && !m_slipped && m_manipCount == 1 && m_carryTravel > 0.15 && len > 1e-7) {
    m_slipped = true;
    m_faultUs = m_nowUs;
    m_faultObject = m_held;
    const Vec2 slip = step * (0.10 / len);
    m_motion[obj].x += slip.x;
    m_motion[obj].y += slip.y;
    m_T_hands_object = handsFrame(m_heldHands).inverse().compose(m_motion[obj]);
  }
}

// The robot's body: the safety cylinder of the scene (radius) covers the
// torso plus its lateral walking sway and tracking error; the body itself
// is kBodyMargin narrower.
constexpr double kBodyMargin = 0.05;

void SimPlant::checkCollisions() {
  const double r = m_scene.robot.radius;
  const Vec2 t = m_true.position();
  bool robotHit = false;
  std::int32_t hitWhat = -2;
  const geometry::Box2& b = m_scene.bounds;
  const double wall = std::fmin(std::fmin(t.x - b.min.x, b.max.x - t.x), std::fmin(t.y - b.min.y, b.max.y - t.y));
  if (wall < r - kBodyMargin) {
    robotHit = true;
    hitWhat = -1;
  }
  geometry::Polygon held;
  if (m_held >= 0) movedHull(m_hull[m_held], m_motion[m_held], &held);
  bool objectHit = false;
  for (std::size_t i = 0; i < m_scene.objects.size(); ++i) {
    if (static_cast<std::int32_t>(i) == m_held) continue;
    geometry::Polygon hull;
    movedHull(m_hull[i], m_motion[i], &hull);
    const double d = locomotion::pointPolygonDistance(t, hull);
    if (d - r < m_collisions.minRobotClearance) m_collisions.minRobotClearance = d - r;
    if (d < r - kBodyMargin && !robotHit) {
      robotHit = true;
      hitWhat = static_cast<std::int32_t>(i);
    }
    if (m_held >= 0 && overlapping(held, hull, 0.001)) objectHit = true;
  }
  if (robotHit) ++m_collisions.robotTicks;
  if (objectHit) ++m_collisions.objectTicks;
  if ((robotHit || objectHit) && m_collisions.firstUs < 0) {
    m_collisions.firstUs = m_nowUs;
    m_collisions.firstObject = hitWhat;
    m_collisions.firstRobotX = t.x;
    m_collisions.firstRobotY = t.y;
  }
}

void SimPlant::onCommand(const exec::ExecCommand& command) {
  // The robot moves by the commanded odometry motion, with drift.
  const Pose2 cmd = command.T_odom_torso;
  if (m_haveCmd) {
    const Pose2 delta = m_lastCmd.inverse().compose(cmd);
    const double len = std::sqrt(delta.x * delta.x + delta.y * delta.y);
    Pose2 perturbed{delta.x * (1.0 + m_scaleError), delta.y * (1.0 + m_scaleError), delta.yaw + m_yawPerMetre * len};
    if (m_settings.noise && len > 1e-6) {
      perturbed.x += m_settings.odomWalk * m_robotRng.normal();
      perturbed.y += m_settings.odomWalk * m_robotRng.normal();
    }
    m_true = m_true.compose(perturbed);
  }
  m_lastCmd = cmd;
  m_haveCmd = true;
  m_odom = cmd;
  m_cmd = command;
  // Cart-table ZMP of the commanded torso motion, odometry frame.
  m_cmdHistory[2] = m_cmdHistory[1];
  m_cmdHistory[1] = m_cmdHistory[0];
  m_cmdHistory[0] = cmd.position();
  if (m_cmdCount < 3) ++m_cmdCount;
  Vec2 zmp = cmd.position();
  if (m_cmdCount == 3) {
    const double dt = 1e-6 * static_cast<double>(m_settings.dtUs);
    const Vec2 acc = (m_cmdHistory[0] - m_cmdHistory[1] * 2.0 + m_cmdHistory[2]) * (1.0 / (dt * dt));
    zmp = m_cmdHistory[0] - acc * (m_settings.comHeight / 9.8);
  }
  if (m_settings.noise) {
    zmp.x += m_settings.zmpBias + m_settings.zmpNoise * m_robotRng.normal();
    zmp.y += -0.5 * m_settings.zmpBias + m_settings.zmpNoise * m_robotRng.normal();
  }
  m_zmpOdom = zmp;
  for (int h = 0; h < 2; ++h) m_handPrev[h] = m_hand[h];
  updateHands();
  updateHeld();
  checkCollisions();
  m_nowUs += m_settings.dtUs;
}

Status SimPlant::poll(std::int64_t nowUs, perception::MarkerFrame* frame) {
  if (!m_trackerEnabled) return Status::kNotFound;
  const double t = static_cast<double>(m_frameIndex) / 30.0;
  const double tq = m_hook != nullptr ? m_hook->quantizeTime(t) : t;
  const std::int64_t due = static_cast<std::int64_t>(std::llround(tq * 1e6));
  if (nowUs < due) return Status::kNotFound;
  frame->frameNumber = m_frameIndex + 1;
  frame->time = tq;
  frame->count = m_columns;
  SimRandom& rng = m_trackerRng;
  const bool noise = m_settings.noise;
  const bool dropFrame = noise && rng.uniform() < m_settings.frameDropout;
  // Fault triggers.
  if (m_settings.fault == SimFault::kOcclude && m_faultUs < 0 && nowUs > 1000000) {
    for (std::size_t i = 0; i < m_scene.objects.size(); ++i) {
      if (m_templates.objects[i].count == 0) continue;
      if (geometry::norm(objectCentroid(i) - m_true.position()) < 1.2) {
        m_faultUs = nowUs;
        m_faultObject = static_cast<std::int32_t>(i);
        break;
      }
    }
  }
  std::int32_t swapObject = -1;
  if (m_settings.fault == SimFault::kSwap && nowUs >= 5000000) {
    for (std::size_t i = 0; i < m_scene.objects.size() && swapObject < 0; ++i)
      if (m_templates.objects[i].count > 0) swapObject = static_cast<std::int32_t>(i);
    if (m_faultUs < 0) {
      m_faultUs = nowUs;
      m_faultObject = swapObject;
    }
  }
  const bool occluding = m_settings.fault == SimFault::kOcclude && m_faultUs >= 0 && nowUs < m_faultUs + 2000000;
  for (std::size_t c = 0; c < m_columns; ++c) {
    std::int32_t body = m_columnBody[c];
    const std::size_t mk = static_cast<std::size_t>(m_columnMarker[c]);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    bool valid = true;
    // Marker 0 of the robot and of the swap object trade bodies.
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    std::int32_t renderOn = body;
    if (swapObject >= 0 && mk == 0 && (body == -1 || body == swapObject)) {
      renderOn = body == -1 ? swapObject : -1;
      shift = Eigen::Vector3d(0.05, 0.03, 0.0);
    }
    if (body == -2) {
      const double ux = rng.uniform();  // sequenced draws (argument order is unspecified)
      const double uy = rng.uniform();
      const double uz = rng.uniform();
      p = Eigen::Vector3d(m_scene.bounds.min.x + ux * (m_scene.bounds.max.x - m_scene.bounds.min.x),
                          m_scene.bounds.min.y + uy * (m_scene.bounds.max.y - m_scene.bounds.min.y), uz * 2.0);
      valid = noise && rng.uniform() < 0.5;
    } else {
      const perception::MarkerTemplate& tm = body == -1 ? m_templates.robot : m_templates.objects[body];
      Eigen::Vector3d local = tm.p_model[mk];
      Pose2 T = renderOn == -1 ? m_true : m_motion[renderOn];
      if (renderOn != body) {
        // The moved sticker sits near the other body's first marker.
        const perception::MarkerTemplate& other = renderOn == -1 ? m_templates.robot : m_templates.objects[renderOn];
        local = other.p_model[0] + shift;
      }
      const Vec2 xy = T.apply({local.x(), local.y()});
      p = Eigen::Vector3d(xy.x, xy.y, local.z());
      if (noise) {
        const double nx = rng.normal();  // sequenced draws (argument order is unspecified)
        const double ny = rng.normal();
        const double nz = rng.normal();
        p += Eigen::Vector3d(nx, ny, nz) * m_settings.markerNoise;
        if (rng.uniform() < m_settings.markerDropout) valid = false;
        if (body >= 0 && geometry::norm(xy - m_true.position()) < 0.5 && rng.uniform() < m_settings.occlusionNearRobot)
          valid = false;
      }
      if (occluding && body == m_faultObject) valid = false;
    }
    if (dropFrame) valid = false;
    frame->valid[c] = valid;
    frame->markers[c] = valid ? perception::Marker{p.x(), p.y(), p.z()} : perception::Marker{};
  }
  for (std::size_t c = m_columns; c < limits::kMaxMarkersPerFrame; ++c) {
    frame->valid[c] = false;
    frame->markers[c] = perception::Marker{};
  }
  if (m_hook != nullptr) m_hook->onFrame(frame);
  ++m_frameIndex;
  return Status::kOk;
}

void SimPlant::displaceObject(std::size_t i, const Vec2& d) {
  if (i >= m_scene.objects.size()) return;
  m_motion[i].x += d.x;
  m_motion[i].y += d.y;
}

std::uint64_t SimPlant::stateHash() const {
  common::Hash64 h;
  h.add(m_true.x);
  h.add(m_true.y);
  h.add(m_true.yaw);
  for (std::size_t i = 0; i < m_scene.objects.size(); ++i) {
    h.add(m_motion[i].x);
    h.add(m_motion[i].y);
    h.add(m_motion[i].yaw);
  }
  h.add(m_collisions.robotTicks);
  h.add(m_collisions.objectTicks);
  return h.value();
}

}  // namespace namo::firmware
