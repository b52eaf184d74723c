// HOST_ONLY: the generated whole-robot model against the URDF read by an
// independent parser (urdfdom) and an independent kinematics library (KDL):
// every joint and link as written, the pose of every link and the
// whole-body COM on random postures.
#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "core/control/generated/jvrc1_model.hpp"
#include "core/control/robot_model.hpp"
#include "tests/control/kdl_support.hpp"
#include "tests/control/test_chains.hpp"

namespace namo::control {
namespace {

using common::Status;

JointType typeOf(const urdf::Joint& j) {
  if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) return JointType::kRevolute;
  if (j.type == urdf::Joint::PRISMATIC) return JointType::kPrismatic;
  return JointType::kFixed;
}

const JointSpec* specJoint(const std::string& name) {
  const RobotModelSpec& s = generated::kJvrc1Model;
  for (std::size_t k = 0; k < s.jointCount; ++k) {
    if (name == s.joints[k].name) return &s.joints[k];
  }
  return nullptr;
}

TEST(ModelUrdfCompare, EveryJointAndLinkIsTheUrdfs) {
  const urdf::ModelInterfaceSharedPtr urdf = test::loadModel();
  ASSERT_TRUE(urdf);
  const RobotModelSpec& spec = generated::kJvrc1Model;
  EXPECT_EQ(spec.jointCount, urdf->joints_.size());
  EXPECT_EQ(spec.linkCount, urdf->links_.size());
  for (const auto& [name, j] : urdf->joints_) {
    const JointSpec* s = specJoint(name);
    ASSERT_NE(s, nullptr) << name;
    EXPECT_EQ(s->type, typeOf(*j)) << name;
    EXPECT_EQ(s->parentLink, j->parent_link_name) << name;
    EXPECT_EQ(s->childLink, j->child_link_name) << name;
    const urdf::Pose& o = j->parent_to_joint_origin_transform;
    EXPECT_EQ(s->xyz_m[0], o.position.x) << name;
    EXPECT_EQ(s->xyz_m[1], o.position.y) << name;
    EXPECT_EQ(s->xyz_m[2], o.position.z) << name;
    const KDL::Rotation R = test::toKdl(o).M;
    const Eigen::Matrix3d ours = rotationFromRpy(s->rpy_rad[0], s->rpy_rad[1], s->rpy_rad[2]);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(ours(r, c), R(r, c), 1e-12) << name;
    }
    if (s->type == JointType::kFixed) continue;
    EXPECT_EQ(s->axis[0], j->axis.x) << name;
    EXPECT_EQ(s->axis[1], j->axis.y) << name;
    EXPECT_EQ(s->axis[2], j->axis.z) << name;
    ASSERT_TRUE(j->limits) << name;
    EXPECT_EQ(s->lower, j->limits->lower) << name;
    EXPECT_EQ(s->upper, j->limits->upper) << name;
    EXPECT_EQ(s->velocity, j->limits->velocity) << name;
    EXPECT_EQ(s->effort, j->limits->effort) << name;
    EXPECT_EQ(std::string(s->mimicJoint), j->mimic ? j->mimic->joint_name : std::string()) << name;
    if (j->mimic) {
      EXPECT_EQ(s->mimicMultiplier, j->mimic->multiplier) << name;
    }
  }
  for (std::size_t k = 0; k < spec.linkCount; ++k) {
    const LinkSpec& l = spec.links[k];
    const urdf::LinkConstSharedPtr u = urdf->getLink(l.name);
    ASSERT_TRUE(u) << l.name;
    if (!u->inertial) {
      EXPECT_EQ(l.mass_kg, 0.0) << l.name;
      continue;
    }
    const urdf::Inertial& in = *u->inertial;
    EXPECT_EQ(l.mass_kg, in.mass) << l.name;
    EXPECT_EQ(l.com_m[0], in.origin.position.x) << l.name;
    EXPECT_EQ(l.com_m[1], in.origin.position.y) << l.name;
    EXPECT_EQ(l.com_m[2], in.origin.position.z) << l.name;
    const double inertia[6] = {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz};
    for (int c = 0; c < 6; ++c) EXPECT_EQ(l.inertia_kg_m2[c], inertia[c]) << l.name;
  }
}

// Every link's pose and the whole-body COM against KDL chains from the root.
TEST(ModelUrdfCompare, LinkPosesAndComMatchKdlOnRandomPostures) {
  const urdf::ModelInterfaceSharedPtr urdf = test::loadModel();
  ASSERT_TRUE(urdf);
  RobotModel m;
  ASSERT_EQ(RobotModel::build(generated::kJvrc1Model, m), Status::kOk);
  const std::string root = m.linkName(m.rootLink());
  struct KdlLink {
    KDL::Chain chain;
    std::size_t modelJoint[limits::kMaxModelDof];
  };
  std::vector<KdlLink> chains(m.linkCount());
  for (std::size_t k = 0; k < m.linkCount(); ++k) {
    chains[k].chain = test::kdlChain(*urdf, root, m.linkName(k));
    for (unsigned s = 0, i = 0; s < chains[k].chain.getNrOfSegments(); ++s) {
      const KDL::Joint& j = chains[k].chain.getSegment(s).getJoint();
      if (j.getType() != KDL::Joint::None) chains[k].modelJoint[i++] = m.findJoint(j.getName().c_str()).value();
    }
  }
  std::mt19937_64 rng = test::seededRng(4401, "ModelUrdfCompare.LinkPosesAndComMatchKdlOnRandomPostures");
  constexpr int kPostures = 1000;
  double worstPose = 0.0, worstCom = 0.0;
  for (int n = 0; n < kPostures; ++n) {
    ModelJointVector q = ModelJointVector::Zero();
    for (std::size_t i = 0; i < m.dof(); ++i) {
      q(static_cast<Eigen::Index>(i)) = std::uniform_real_distribution<double>(m.lower(i), m.upper(i))(rng);
    }
    LinkPoses poses;
    ASSERT_EQ(m.forwardKinematics(q, poses), Status::kOk);
    CenterOfMass com;
    ASSERT_EQ(m.centerOfMass(poses, PointLoads{}, com), Status::kOk);
    KDL::Vector moment = KDL::Vector::Zero();
    double mass = 0.0;
    for (std::size_t k = 0; k < m.linkCount(); ++k) {
      const KDL::Chain& c = chains[k].chain;
      KDL::JntArray qk(c.getNrOfJoints());
      for (unsigned i = 0; i < c.getNrOfJoints(); ++i) qk(i) = q(static_cast<Eigen::Index>(chains[k].modelJoint[i]));
      KDL::Frame F;
      KDL::ChainFkSolverPos_recursive fk(c);
      ASSERT_GE(fk.JntToCart(qk, F), 0);
      const Pose3& T = poses.T_root_link[k];
      for (int r = 0; r < 3; ++r) {
        worstPose = std::max(worstPose, std::fabs(T.p(r) - F.p(r)));
        for (int cc = 0; cc < 3; ++cc) worstPose = std::max(worstPose, std::fabs(T.R(r, cc) - F.M(r, cc)));
      }
      const urdf::LinkConstSharedPtr u = urdf->getLink(m.linkName(k));
      if (!u->inertial) continue;
      const urdf::Vector3& c0 = u->inertial->origin.position;
      moment = moment + u->inertial->mass * (F * KDL::Vector(c0.x, c0.y, c0.z));
      mass += u->inertial->mass;
    }
    const KDL::Vector kdlCom = moment / mass;
    for (int r = 0; r < 3; ++r) worstCom = std::max(worstCom, std::fabs(com.p_root_m(r) - kdlCom(r)));
  }
  std::printf("[model] %d postures, %zu links: max pose difference %.3g, max COM difference %.3g m\n", kPostures,
              m.linkCount(), worstPose, worstCom);
  EXPECT_LE(worstPose, 1e-12);
  EXPECT_LE(worstCom, 1e-12);
}

}  // namespace
}  // namespace namo::control
