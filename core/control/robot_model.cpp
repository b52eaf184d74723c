#include "core/control/robot_model.hpp"

#include <cmath>
#include <cstring>

namespace namo::control {

using common::Status;

static_assert(limits::kMaxModelLinks < 0xFF && limits::kMaxModelDof < 0xFF &&
                  limits::kMaxModelRotatedOrigins < 0xFF,
              "RobotModel stores link, joint and rotation indices in one byte");

namespace {

bool finite3(const double v[3]) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
bool named(const char* s) { return s != nullptr && s[0] != '\0'; }
bool moving(JointType t) { return t == JointType::kRevolute || t == JointType::kPrismatic; }

// Index of the link named `name` in the spec, or linkCount.
std::size_t specLink(const RobotModelSpec& spec, const char* name) {
  for (std::size_t k = 0; k < spec.linkCount; ++k) {
    if (std::strcmp(spec.links[k].name, name) == 0) return k;
  }
  return spec.linkCount;
}

Status checkLink(const LinkSpec& l) {
  if (!named(l.name) || !std::isfinite(l.mass_kg) || !(l.mass_kg >= 0.0) || !finite3(l.com_m)) {
    return Status::kInvalidArgument;
  }
  for (double v : l.inertia_kg_m2) {
    if (!std::isfinite(v)) return Status::kInvalidArgument;
  }
  return Status::kOk;
}

Status checkJoint(const JointSpec& j) {
  const bool typeOk = j.type == JointType::kFixed || moving(j.type);
  if (!named(j.name) || !named(j.parentLink) || !named(j.childLink) || !typeOk || !finite3(j.xyz_m) ||
      !finite3(j.rpy_rad) || !finite3(j.axis) || j.mimicJoint == nullptr || !std::isfinite(j.mimicMultiplier) ||
      !std::isfinite(j.mimicOffset)) {
    return Status::kInvalidArgument;
  }
  if (!moving(j.type)) return Status::kOk;
  // Limits may be infinite (continuous joints) but never NaN; velocity and
  // effort limits are 0 when not given, never negative.
  if (std::isnan(j.lower) || std::isnan(j.upper) || !(j.lower <= j.upper) || !std::isfinite(j.velocity) ||
      !(j.velocity >= 0.0) || !std::isfinite(j.effort) || !(j.effort >= 0.0)) {
    return Status::kInvalidArgument;
  }
  const Eigen::Vector3d axis(j.axis[0], j.axis[1], j.axis[2]);
  return axis.norm() > 1e-12 ? Status::kOk : Status::kDegenerate;
}

// Names unique within the links and within the joints.
bool uniqueNames(const RobotModelSpec& spec) {
  for (std::size_t a = 0; a < spec.linkCount; ++a) {
    for (std::size_t b = a + 1; b < spec.linkCount; ++b) {
      if (std::strcmp(spec.links[a].name, spec.links[b].name) == 0) return false;
    }
  }
  for (std::size_t a = 0; a < spec.jointCount; ++a) {
    for (std::size_t b = a + 1; b < spec.jointCount; ++b) {
      if (std::strcmp(spec.joints[a].name, spec.joints[b].name) == 0) return false;
    }
  }
  return true;
}

// A mimic names a moving joint other than itself.
bool validMimic(const RobotModelSpec& spec, const JointSpec& j) {
  if (j.mimicJoint[0] == '\0') return true;
  for (std::size_t k = 0; k < spec.jointCount; ++k) {
    const JointSpec& m = spec.joints[k];
    if (&m != &j && moving(m.type) && std::strcmp(m.name, j.mimicJoint) == 0) return true;
  }
  return false;
}

}  // namespace

void ModelChain::gather(const ModelJointVector& q_model, JointVector& q_chain) const {
  for (std::size_t i = 0; i < chain.dof(); ++i) {
    q_chain(static_cast<Eigen::Index>(i)) = q_model(static_cast<Eigen::Index>(modelJoint[i]));
  }
}

void ModelChain::scatter(const JointVector& q_chain, ModelJointVector& q_model) const {
  for (std::size_t i = 0; i < chain.dof(); ++i) {
    q_model(static_cast<Eigen::Index>(modelJoint[i])) = q_chain(static_cast<Eigen::Index>(i));
  }
}

Status RobotModel::checkSpec(const RobotModelSpec& spec) {
  if (spec.name == nullptr || spec.linkCount == 0 || spec.links == nullptr ||
      (spec.jointCount > 0 && spec.joints == nullptr)) {
    return Status::kInvalidArgument;
  }
  if (spec.linkCount > limits::kMaxModelLinks || spec.jointCount > limits::kMaxModelJoints) {
    return Status::kCapacityExceeded;
  }
  // A tree: one joint per link but the root.
  if (spec.jointCount + 1 != spec.linkCount) return Status::kInvalidArgument;
  for (std::size_t k = 0; k < spec.linkCount; ++k) NAMO_TRY(checkLink(spec.links[k]));
  for (std::size_t k = 0; k < spec.jointCount; ++k) {
    NAMO_TRY(checkJoint(spec.joints[k]));
    if (!validMimic(spec, spec.joints[k])) return Status::kInvalidArgument;
  }
  return uniqueNames(spec) ? Status::kOk : Status::kInvalidArgument;
}

Status RobotModel::buildTree() {
  const RobotModelSpec& spec = *m_spec;
  m_linkCount = spec.linkCount;
  for (std::size_t j = 0; j < spec.jointCount; ++j) {
    const std::size_t parent = specLink(spec, spec.joints[j].parentLink);
    const std::size_t child = specLink(spec, spec.joints[j].childLink);
    if (parent == spec.linkCount || child == spec.linkCount || parent == child) return Status::kInvalidArgument;
    Link& c = m_links[child];
    if (c.joint != kNone) return Status::kInvalidArgument;  // a second parent
    c.joint = static_cast<std::uint8_t>(j);
    c.parent = static_cast<std::uint8_t>(parent);
  }
  // With one joint per non-root link there is exactly one link without a
  // parent; every link is reached from it unless the joints form a loop.
  for (std::size_t k = 0; k < m_linkCount; ++k) {
    if (m_links[k].joint == kNone) m_root = k;
  }
  // Depth-first preorder (children in link order): a link's parent is the
  // last link visited one level up, so the COM needs only a pose per level.
  std::uint8_t stack[limits::kMaxModelLinks];
  std::size_t top = 0, count = 0;
  stack[top++] = static_cast<std::uint8_t>(m_root);
  m_depth[m_root] = 0;
  while (top > 0) {
    const std::uint8_t link = stack[--top];
    m_order[count++] = link;
    for (std::size_t k = m_linkCount; k-- > 0;) {
      if (m_links[k].parent != link) continue;
      m_depth[k] = static_cast<std::uint8_t>(m_depth[link] + 1);
      if (m_depth[k] >= limits::kMaxModelDepth) return Status::kCapacityExceeded;
      stack[top++] = static_cast<std::uint8_t>(k);
    }
  }
  return count == m_linkCount ? Status::kOk : Status::kInvalidArgument;
}

Status RobotModel::buildJoints() {
  const RobotModelSpec& spec = *m_spec;
  for (std::size_t j = 0; j < spec.jointCount; ++j) {
    const JointSpec& js = spec.joints[j];
    Link& l = m_links[specLink(spec, js.childLink)];
    l.originP = Eigen::Vector3d(js.xyz_m[0], js.xyz_m[1], js.xyz_m[2]);
    const Eigen::Matrix3d R = rotationFromRpy(js.rpy_rad[0], js.rpy_rad[1], js.rpy_rad[2]);
    if (R != Eigen::Matrix3d::Identity()) {
      if (m_rotatedCount >= limits::kMaxModelRotatedOrigins) return Status::kCapacityExceeded;
      l.originR = static_cast<std::uint8_t>(m_rotatedCount);
      m_originR[m_rotatedCount++] = R;
    }
    if (!moving(js.type)) continue;
    if (m_dof >= limits::kMaxModelDof) return Status::kCapacityExceeded;
    l.motion = JointAxis::make(Eigen::Vector3d(js.axis[0], js.axis[1], js.axis[2]), js.type, false);
    l.dof = static_cast<std::uint8_t>(m_dof);
    m_dofJoint[m_dof] = static_cast<std::uint8_t>(j);
    m_dofLink[m_dof] = static_cast<std::uint8_t>(&l - m_links);
    ++m_dof;
  }
  for (std::size_t k = 0; k < m_linkCount; ++k) m_totalMass_kg += spec.links[k].mass_kg;
  return Status::kOk;
}

Status RobotModel::buildSoles() {
  for (std::size_t s = 0; s < common::kSideCount; ++s) {
    const SoleSpec& ss = m_spec->soles[s];
    if (!named(ss.ankleLink) || !finite3(ss.xyz_m) || !std::isfinite(ss.xMin_m) || !std::isfinite(ss.xMax_m) ||
        !std::isfinite(ss.yMin_m) || !std::isfinite(ss.yMax_m) || !(ss.xMin_m <= ss.xMax_m) ||
        !(ss.yMin_m <= ss.yMax_m)) {
      return Status::kInvalidArgument;
    }
    SoleFrame& f = m_soles[s];
    f.ankleLink = specLink(*m_spec, ss.ankleLink);
    if (f.ankleLink == m_linkCount) return Status::kInvalidArgument;
    f.T_ankle_sole.p = Eigen::Vector3d(ss.xyz_m[0], ss.xyz_m[1], ss.xyz_m[2]);
    f.xMin_m = ss.xMin_m;
    f.xMax_m = ss.xMax_m;
    f.yMin_m = ss.yMin_m;
    f.yMax_m = ss.yMax_m;
  }
  return Status::kOk;
}

void RobotModel::clear() {
  m_spec = nullptr;
  for (Link& l : m_links) l = Link{};
  m_linkCount = m_dof = m_rotatedCount = m_root = 0;
  for (std::uint8_t& d : m_depth) d = 0;
  m_totalMass_kg = 0.0;
}

Status RobotModel::build(const RobotModelSpec& spec, RobotModel& out) {
  NAMO_TRY(checkSpec(spec));
  // Built in place (no second copy of a few KiB on the stack); a failure
  // leaves `out` empty.
  out.clear();
  out.m_spec = &spec;
  Status st = out.buildTree();
  if (st == Status::kOk) st = out.buildJoints();
  if (st == Status::kOk) st = out.buildSoles();
  if (st != Status::kOk) out.clear();
  return st;
}

common::Result<std::size_t> RobotModel::findJoint(const char* jointName) const {
  if (jointName == nullptr) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < m_dof; ++i) {
    if (std::strcmp(this->jointName(i), jointName) == 0) return i;
  }
  return Status::kNotFound;
}

common::Result<std::size_t> RobotModel::findLink(const char* linkName) const {
  if (linkName == nullptr) return Status::kInvalidArgument;
  const std::size_t k = specLink(*m_spec, linkName);
  if (k == m_linkCount) return Status::kNotFound;
  return k;
}

bool RobotModel::withinLimits(const ModelJointVector& q) const {
  for (std::size_t i = 0; i < m_dof; ++i) {
    const double v = q(static_cast<Eigen::Index>(i));
    if (!std::isfinite(v) || v < lower(i) || v > upper(i)) return false;
  }
  return true;
}

void RobotModel::clampToLimits(ModelJointVector& q) const {
  for (std::size_t i = 0; i < m_dof; ++i) {
    double& v = q(static_cast<Eigen::Index>(i));
    v = !(v >= lower(i)) ? lower(i) : (v > upper(i) ? upper(i) : v);
  }
}

void RobotModel::linkPose(std::size_t k, const Pose3& T_root_parent, const ModelJointVector& q, Pose3& T) const {
  const Link& l = m_links[k];
  T = T_root_parent;
  T.p += T.R * l.originP;
  if (l.originR != kNone) T.R = T.R * m_originR[l.originR];
  if (l.dof != kNone) l.motion.apply(q(l.dof), T);
}

Status RobotModel::forwardKinematics(const ModelJointVector& q, LinkPoses& poses) const {
  if (!q.head(static_cast<Eigen::Index>(m_dof)).allFinite()) return Status::kInvalidArgument;
  poses.T_root_link[m_root] = Pose3{};
  for (std::size_t n = 1; n < m_linkCount; ++n) {
    const std::size_t k = m_order[n];
    linkPose(k, poses.T_root_link[m_links[k].parent], q, poses.T_root_link[k]);
  }
  return Status::kOk;
}

Status RobotModel::checkLoads(const common::VectorBase<PointLoad>& loads) const {
  for (const PointLoad& load : loads) {
    if (load.link >= m_linkCount) return Status::kOutOfRange;
    if (!std::isfinite(load.mass_kg) || !(load.mass_kg >= 0.0) || !load.p_link_m.allFinite()) {
      return Status::kInvalidArgument;
    }
  }
  return Status::kOk;
}

// Adds link k's mass and the loads on it, at pose T, to the moment and mass.
void RobotModel::addMass(std::size_t k, const Pose3& T, const common::VectorBase<PointLoad>& loads,
                         Eigen::Vector3d& moment, double& mass) const {
  const LinkSpec& l = m_spec->links[k];
  if (l.mass_kg != 0.0) {
    moment += l.mass_kg * T.apply(Eigen::Vector3d(l.com_m[0], l.com_m[1], l.com_m[2]));
    mass += l.mass_kg;
  }
  for (const PointLoad& load : loads) {
    if (load.link != k) continue;
    moment += load.mass_kg * T.apply(load.p_link_m);
    mass += load.mass_kg;
  }
}

Status RobotModel::finishCom(const Eigen::Vector3d& moment, double mass, CenterOfMass& com) {
  if (!(mass > 0.0)) return Status::kInvalidArgument;
  com.p_root_m = moment / mass;
  com.mass_kg = mass;
  return Status::kOk;
}

Status RobotModel::centerOfMass(const LinkPoses& poses, const common::VectorBase<PointLoad>& loads,
                                CenterOfMass& com) const {
  NAMO_TRY(checkLoads(loads));
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // sum of m p [kg m]
  double mass = 0.0;
  for (std::size_t n = 0; n < m_linkCount; ++n) {
    const std::size_t k = m_order[n];
    addMass(k, poses.T_root_link[k], loads, moment, mass);
  }
  return finishCom(moment, mass, com);
}

Status RobotModel::centerOfMass(const ModelJointVector& q, const common::VectorBase<PointLoad>& loads,
                                CenterOfMass& com) const {
  if (!q.head(static_cast<Eigen::Index>(m_dof)).allFinite()) return Status::kInvalidArgument;
  NAMO_TRY(checkLoads(loads));
  // The pose of the current link's ancestors, one per level (preorder).
  Pose3 path[limits::kMaxModelDepth];
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (std::size_t n = 0; n < m_linkCount; ++n) {
    const std::size_t k = m_order[n];
    const std::size_t d = m_depth[k];
    if (n == 0) {
      path[0] = Pose3{};
    } else {
      linkPose(k, path[d - 1], q, path[d]);
    }
    addMass(k, path[d], loads, moment, mass);
  }
  return finishCom(moment, mass, com);
}

Pose3 RobotModel::T_root_sole(const LinkPoses& poses, common::Side side) const {
  const SoleFrame& s = sole(side);
  return poses.T_root_link[s.ankleLink] * s.T_ankle_sole;
}

Status RobotModel::linkPose(const ModelJointVector& q, std::size_t link, Pose3& T) const {
  if (link >= m_linkCount) return Status::kOutOfRange;
  std::uint8_t path[limits::kMaxModelLinks];
  const std::size_t n = ancestry(link, path);
  Pose3 at;  // the root
  for (std::size_t i = n - 1; i-- > 0;) {
    const Link& l = m_links[path[i]];
    if (l.dof != kNone && !std::isfinite(q(l.dof))) return Status::kInvalidArgument;
    Pose3 next;
    linkPose(path[i], at, q, next);
    at = next;
  }
  T = at;
  return Status::kOk;
}

Status RobotModel::solePose(const ModelJointVector& q, common::Side side, Pose3& T) const {
  const SoleFrame& sole = m_soles[common::index(side)];
  Pose3 ankle;
  NAMO_TRY(linkPose(q, sole.ankleLink, ankle));
  T = ankle * sole.T_ankle_sole;
  return Status::kOk;
}

Status RobotModel::feetMidpoint(const ModelJointVector& q, Eigen::Vector2d& mid) const {
  Pose3 left;
  Pose3 right;
  NAMO_TRY(solePose(q, common::Side::kLeft, left));
  NAMO_TRY(solePose(q, common::Side::kRight, right));
  mid = Eigen::Vector2d((left.p.x() + right.p.x()) * 0.5, (left.p.y() + right.p.y()) * 0.5);
  return Status::kOk;
}

std::size_t RobotModel::ancestry(std::size_t link, std::uint8_t* path) const {
  std::size_t n = 0;
  path[n++] = static_cast<std::uint8_t>(link);
  while (m_links[path[n - 1]].parent != kNone) {
    path[n] = m_links[path[n - 1]].parent;
    ++n;
  }
  return n;
}

Status RobotModel::buildChain(const char* baseLink, const char* tipLink, ModelChain& out) const {
  const common::Result<std::size_t> base = findLink(baseLink);
  const common::Result<std::size_t> tip = findLink(tipLink);
  if (!base.ok() || !tip.ok()) return Status::kNotFound;
  std::uint8_t up[limits::kMaxModelLinks];
  std::uint8_t down[limits::kMaxModelLinks];
  std::size_t nUp = ancestry(base.value(), up);
  std::size_t nDown = ancestry(tip.value(), down);
  // Drop the common part above the lowest common ancestor.
  while (nUp > 0 && nDown > 0 && up[nUp - 1] == down[nDown - 1]) {
    --nUp;
    --nDown;
  }
  if (nUp + nDown > limits::kMaxChainSegments) return Status::kCapacityExceeded;
  std::size_t modelJoint[limits::kMaxChainDof] = {};
  ChainSpec spec;
  spec.name = linkName(tip.value());
  spec.baseLink = linkName(base.value());
  spec.tipLink = spec.name;
  std::size_t dof = 0;
  // Up from the base (joints above up[0..nUp-1], reversed), then down to the tip.
  for (std::size_t s = 0; s < nUp + nDown; ++s) {
    const bool reversed = s < nUp;
    const Link& l = m_links[reversed ? up[s] : down[nUp + nDown - 1 - s]];
    const JointSpec& j = m_spec->joints[l.joint];
    SegmentSpec& seg = spec.segments[spec.segmentCount++];
    seg = {j.name, j.parentLink, j.childLink, j.type, reversed, {}, {}, {}, j.lower, j.upper, j.velocity};
    for (int c = 0; c < 3; ++c) {
      seg.xyz_m[c] = j.xyz_m[c];
      seg.rpy_rad[c] = j.rpy_rad[c];
      seg.axis[c] = j.axis[c];
    }
    if (l.dof == kNone) continue;
    if (dof >= limits::kMaxChainDof) return Status::kCapacityExceeded;
    modelJoint[dof++] = l.dof;
  }
  // Chain::build writes out.chain only on success (and holds the largest
  // temporary, so none is added here).
  NAMO_TRY(Chain::build(spec, out.chain));
  for (std::size_t i = 0; i < limits::kMaxChainDof; ++i) out.modelJoint[i] = modelJoint[i];
  return Status::kOk;
}

}  // namespace namo::control
