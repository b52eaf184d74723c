// The whole-robot model built from the generated JVRC-1 spec: joint order and
// lookups, limits, masses, whole-body FK and COM, chains from the model, and
// refusal of malformed specs. (The HOST_ONLY model_urdf_compare_test checks
// every number against urdfdom and KDL.)
#include "core/control/robot_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

#include "core/control/generated/jvrc1_model.hpp"
#include "tests/control/model_spec_copy.hpp"
#include "tests/control/test_chains.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::control {
namespace {

using common::Side;
using common::Status;

RobotModel jvrc1() {
  RobotModel m;
  EXPECT_EQ(RobotModel::build(generated::kJvrc1Model, m), Status::kOk);
  return m;
}

ModelJointVector randomPosture(const RobotModel& m, std::mt19937_64& rng) {
  ModelJointVector q = ModelJointVector::Zero();
  for (std::size_t i = 0; i < m.dof(); ++i) {
    q(static_cast<Eigen::Index>(i)) = std::uniform_real_distribution<double>(m.lower(i), m.upper(i))(rng);
  }
  return q;
}

TEST(RobotModel, Jvrc1HasItsUrdfJointsInUrdfOrder) {
  const RobotModel m = jvrc1();
  std::printf("[model] sizeof(RobotModel) = %zu B, sizeof(LinkPoses) = %zu B, sizeof(ModelJointVector) = %zu B\n",
              sizeof(RobotModel), sizeof(LinkPoses), sizeof(ModelJointVector));
  EXPECT_STREQ(m.name(), "jvrc1");
  EXPECT_EQ(m.linkCount(), 60u);
  ASSERT_EQ(m.dof(), 44u);
  // Legs first (right, then left), then waist, neck, right arm and hand, left arm and hand.
  const char* first[] = {"R_HIP_P", "R_HIP_R", "R_HIP_Y", "R_KNEE", "R_ANKLE_R", "R_ANKLE_P", "L_HIP_P"};
  for (std::size_t i = 0; i < 7; ++i) EXPECT_STREQ(m.jointName(i), first[i]);
  EXPECT_STREQ(m.jointName(43), "L_LLITTLE");
  int fingers = 0;
  for (std::size_t i = 0; i < m.dof(); ++i) {
    const char* n = m.jointName(i);
    if (std::strstr(n, "THUMB") || std::strstr(n, "INDEX") || std::strstr(n, "LITTLE")) ++fingers;
    EXPECT_EQ(m.findJoint(n).value(), i) << n;
    EXPECT_STREQ(m.linkName(m.jointLink(i)), m.joint(i).childLink);
  }
  EXPECT_EQ(fingers, 12);
  EXPECT_EQ(m.findJoint("waist").status(), Status::kNotFound);  // fixed
  EXPECT_EQ(m.findJoint("NOPE").status(), Status::kNotFound);
  EXPECT_EQ(m.findJoint(nullptr).status(), Status::kInvalidArgument);
  EXPECT_STREQ(m.linkName(m.rootLink()), "base_link");
  ASSERT_TRUE(m.findLink("r_wrist").ok());
  EXPECT_STREQ(m.linkName(m.findLink("r_wrist").value()), "r_wrist");
  EXPECT_EQ(m.findLink("nope").status(), Status::kNotFound);
}

TEST(RobotModel, LimitsMassesAndMimicAreTheUrdfs) {
  const RobotModel m = jvrc1();
  const std::size_t knee = m.findJoint("R_KNEE").value();
  EXPECT_EQ(m.lower(knee), 0.0);
  EXPECT_EQ(m.upper(knee), 2.61799387799);
  EXPECT_EQ(m.velocityLimit(knee), 14.66075);
  EXPECT_EQ(m.effortLimit(knee), 100.0);
  EXPECT_EQ(m.jointType(knee), JointType::kRevolute);
  const JointSpec& index = m.joint(m.findJoint("R_UINDEX").value());
  EXPECT_STREQ(index.mimicJoint, "R_UTHUMB");
  EXPECT_EQ(index.mimicMultiplier, -2.0);
  // 62.4 kg: the sum of the URDF's 45 <mass> elements (pelvis and upper torso 10 kg each).
  EXPECT_NEAR(m.totalMass_kg(), 62.4, 1e-12);
  EXPECT_EQ(m.linkMass_kg(m.findLink("WAIST_R_S").value()), 10.0);
  EXPECT_EQ(m.linkMass_kg(m.findLink("r_wrist").value()), 0.0);
}

TEST(RobotModel, SolesLieUnderTheAnklesOnTheFootMeshFace) {
  const RobotModel m = jvrc1();
  for (Side side : {Side::kLeft, Side::kRight}) {
    const SoleFrame& s = m.sole(side);
    EXPECT_STREQ(m.linkName(s.ankleLink), side == Side::kLeft ? "L_ANKLE_P_S" : "R_ANKLE_P_S");
    EXPECT_EQ(s.T_ankle_sole.p, Eigen::Vector3d(0.0, 0.0, -0.107736));
    EXPECT_EQ(s.T_ankle_sole.R, Eigen::Matrix3d::Identity());
    // A 0.20 m x 0.084 m flat face, mostly ahead of the ankle.
    EXPECT_NEAR(s.xMax_m - s.xMin_m, 0.1988, 1e-4);
    EXPECT_NEAR(s.yMax_m - s.yMin_m, 0.084, 1e-5);
    EXPECT_GT(s.xMax_m, -s.xMin_m);
  }
  // Zero posture: the sole 0.389 + 0.357 + 0.107736 m below the hip, the
  // knee and ankle offsets (-0.02, then +0.04) 2 cm ahead of it.
  LinkPoses poses;
  ASSERT_EQ(m.forwardKinematics(ModelJointVector::Zero(), poses), Status::kOk);
  const Pose3 right = m.T_root_sole(poses, Side::kRight);
  EXPECT_NEAR(right.p.x(), 0.02, 1e-12);
  EXPECT_NEAR(right.p.y(), -0.096, 1e-12);
  EXPECT_NEAR(right.p.z(), -(0.389 + 0.357 + 0.107736), 1e-12);
  EXPECT_NEAR(m.T_root_sole(poses, Side::kLeft).p.y(), 0.096, 1e-12);
}

TEST(RobotModel, ChainsFromTheModelAreTheGeneratedChains) {
  const RobotModel m = jvrc1();
  std::mt19937_64 rng = test::seededRng(71, "RobotModel.ChainsFromTheModelAreTheGeneratedChains");
  const ChainSpec* specs[] = {&generated::kPelvisToRightWrist, &generated::kWaistToLeftWrist,
                              &generated::kRightElbowToLeftElbow};
  for (const ChainSpec* spec : specs) {
    ModelChain mc;
    ASSERT_EQ(m.buildChain(spec->baseLink, spec->tipLink, mc), Status::kOk) << spec->name;
    const Chain generatedChain = test::buildChain(*spec);
    ASSERT_EQ(mc.chain.dof(), generatedChain.dof());
    for (std::size_t i = 0; i < mc.chain.dof(); ++i) {
      EXPECT_STREQ(mc.chain.jointName(i), generatedChain.jointName(i));
      EXPECT_STREQ(m.jointName(mc.modelJoint[i]), mc.chain.jointName(i));
    }
    for (int k = 0; k < 100; ++k) {
      const ModelJointVector q = randomPosture(m, rng);
      JointVector qc = JointVector::Zero();
      mc.gather(q, qc);
      Pose3 a, b;
      mc.chain.forwardUnchecked(qc, a);
      generatedChain.forwardUnchecked(qc, b);
      EXPECT_EQ(a.p, b.p);  // same URDF numbers, same arithmetic: same bits
      EXPECT_EQ(a.R, b.R);
      // And the whole-body FK agrees on the tip relative to the base.
      LinkPoses poses;
      ASSERT_EQ(m.forwardKinematics(q, poses), Status::kOk);
      const Pose3 T = poses.T_root_link[m.findLink(spec->baseLink).value()].inverse() *
                      poses.T_root_link[m.findLink(spec->tipLink).value()];
      EXPECT_LT((T.p - a.p).norm(), 1e-12);
      EXPECT_LT((T.R - a.R).norm(), 1e-12);
      ModelJointVector back = ModelJointVector::Zero();
      mc.scatter(qc, back);
      for (std::size_t i = 0; i < mc.chain.dof(); ++i) EXPECT_EQ(back(mc.modelJoint[i]), q(mc.modelJoint[i]));
    }
  }
  ModelChain mc;
  EXPECT_EQ(m.buildChain("PELVIS_S", "nope", mc), Status::kNotFound);
  // Wrist to wrist: 7 + 7 arm joints, more than a chain holds.
  EXPECT_EQ(m.buildChain("r_wrist", "l_wrist", mc), Status::kCapacityExceeded);
}

TEST(RobotModel, CenterOfMassWeighsLinksAndLoads) {
  const RobotModel m = jvrc1();
  LinkPoses poses;
  ASSERT_EQ(m.forwardKinematics(ModelJointVector::Zero(), poses), Status::kOk);
  const PointLoads none;
  CenterOfMass c0;
  ASSERT_EQ(m.centerOfMass(poses, none, c0), Status::kOk);
  EXPECT_NEAR(c0.mass_kg, 62.4, 1e-12);
  // The URDF is left-right symmetric: the zero posture's COM is on the mid-plane.
  EXPECT_NEAR(c0.p_root_m.y(), 0.0, 1e-12);
  // 7.5 kg at each wrist, 0.1 m along the wrist's z: the COM moves to the
  // mass-weighted mean exactly.
  PointLoads loads;
  const std::size_t rw = m.findLink("r_wrist").value(), lw = m.findLink("l_wrist").value();
  ASSERT_EQ(loads.pushBack({rw, 7.5, Eigen::Vector3d(0.0, 0.0, -0.1)}), Status::kOk);
  ASSERT_EQ(loads.pushBack({lw, 7.5, Eigen::Vector3d(0.0, 0.0, -0.1)}), Status::kOk);
  CenterOfMass c1;
  ASSERT_EQ(m.centerOfMass(poses, loads, c1), Status::kOk);
  const Eigen::Vector3d pr = poses.T_root_link[rw].apply(Eigen::Vector3d(0.0, 0.0, -0.1));
  const Eigen::Vector3d pl = poses.T_root_link[lw].apply(Eigen::Vector3d(0.0, 0.0, -0.1));
  EXPECT_NEAR(c1.mass_kg, 77.4, 1e-12);
  EXPECT_LT((c1.p_root_m - (62.4 * c0.p_root_m + 7.5 * pr + 7.5 * pl) / 77.4).norm(), 1e-12);
  // Bad loads.
  PointLoads bad;
  ASSERT_EQ(bad.pushBack({m.linkCount(), 1.0, Eigen::Vector3d::Zero()}), Status::kOk);
  EXPECT_EQ(m.centerOfMass(poses, bad, c1), Status::kOutOfRange);
  bad[0] = {rw, -1.0, Eigen::Vector3d::Zero()};
  EXPECT_EQ(m.centerOfMass(poses, bad, c1), Status::kInvalidArgument);
  bad[0] = {rw, 1.0, Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0)};
  EXPECT_EQ(m.centerOfMass(poses, bad, c1), Status::kInvalidArgument);
}

TEST(RobotModel, LimitsHelpersAndBadPostures) {
  const RobotModel m = jvrc1();
  ModelJointVector q = ModelJointVector::Zero();
  EXPECT_TRUE(m.withinLimits(q));
  const std::size_t knee = m.findJoint("L_KNEE").value();
  q(static_cast<Eigen::Index>(knee)) = -0.1;
  EXPECT_FALSE(m.withinLimits(q));
  m.clampToLimits(q);
  EXPECT_EQ(q(static_cast<Eigen::Index>(knee)), 0.0);
  q(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(m.withinLimits(q));
  LinkPoses poses;
  EXPECT_EQ(m.forwardKinematics(q, poses), Status::kInvalidArgument);
}

// Builds the copy, and checks that a refused spec leaves the model empty.
Status buildCopy(const test::SpecCopy& c) {
  RobotModel m;
  const Status st = RobotModel::build(c.spec, m);
  if (st != Status::kOk) {
    EXPECT_EQ(m.dof(), 0u);
    EXPECT_EQ(m.linkCount(), 0u);
  }
  return st;
}

TEST(RobotModel, MalformedSpecsAreRefused) {
  EXPECT_EQ(buildCopy(test::SpecCopy()), Status::kOk);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    test::SpecCopy c;
    c.links[5].name = c.links[4].name;  // duplicate link name
    EXPECT_EQ(buildCopy(c), Status::kInvalidArgument);
  }
  {
    test::SpecCopy c;
    c.joint("R_KNEE").name = "R_HIP_P";  // duplicate joint name
    EXPECT_EQ(buildCopy(c), Status::kInvalidArgument);
  }
  {
    test::SpecCopy c;
    c.joint("R_KNEE").parentLink = "nope";
    EXPECT_EQ(buildCopy(c), Status::kInvalidArgument);
  }
  {
    test::SpecCopy c;
    c.joint("L_KNEE").childLink = "R_KNEE_S";  // R_KNEE_S gets a second parent
    EXPECT_EQ(buildCopy(c), Status::kInvalidArgument);
  }
  {
    test::SpecCopy c;
    c.joint("R_HIP_P").parentLink = "R_KNEE_S";  // a loop: the right leg hangs from itself
    EXPECT_EQ(buildCopy(c), Status::kInvalidArgument);
  }
  {
    test::SpecCopy c;
    c.joint("R_KNEE").xyz_m[2] = nan;
    EXPECT_EQ(buildCopy(c), Status::kInvalidArgument);
  }
  {
    test::SpecCopy c;
    for (double& a : c.joint("R_KNEE").axis) a = 0.0;
    EXPECT_EQ(buildCopy(c), Status::kDegenerate);
  }
  {
    test::SpecCopy c;
    c.joint("R_KNEE").lower = 3.0;  // above upper
    EXPECT_EQ(buildCopy(c), Status::kInvalidArgument);
  }
  {
    test::SpecCopy c;
    c.links[3].mass_kg = -1.0;
    EXPECT_EQ(buildCopy(c), Status::kInvalidArgument);
  }
  {
    test::SpecCopy c;
    c.links[3].inertia_kg_m2[4] = nan;
    EXPECT_EQ(buildCopy(c), Status::kInvalidArgument);
  }
  {
    test::SpecCopy c;
    c.joint("R_UINDEX").mimicJoint = "waist";  // a fixed joint
    EXPECT_EQ(buildCopy(c), Status::kInvalidArgument);
  }
  {
    test::SpecCopy c;
    c.spec.soles[1].ankleLink = "nope";
    EXPECT_EQ(buildCopy(c), Status::kInvalidArgument);
  }
  {
    test::SpecCopy c;
    c.spec.jointCount -= 1;  // not a tree: a link without a joint
    EXPECT_EQ(buildCopy(c), Status::kInvalidArgument);
  }
  {
    test::SpecCopy c;
    c.spec.linkCount = limits::kMaxModelLinks + 1;
    c.spec.jointCount = limits::kMaxModelLinks;
    EXPECT_EQ(buildCopy(c), Status::kCapacityExceeded);
  }
}

TEST(RobotModel, ForwardKinematicsAndComAllocateNothing) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  const RobotModel m = jvrc1();
  std::mt19937_64 rng = test::seededRng(72, "RobotModel.ForwardKinematicsAndComAllocateNothing");
  const ModelJointVector q = randomPosture(m, rng);
  LinkPoses poses;
  CenterOfMass c;
  const PointLoads none;
  ModelChain mc;
  ::namo::test::AllocationCounter counter;
  EXPECT_EQ(m.forwardKinematics(q, poses), Status::kOk);
  EXPECT_EQ(m.centerOfMass(poses, none, c), Status::kOk);
  EXPECT_EQ(m.buildChain("PELVIS_S", "r_ankle", mc), Status::kOk);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::control
