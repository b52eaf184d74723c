// Forward kinematics, Jacobian and rotation helpers on the generated chains.
#include "core/control/kinematics.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "core/common/dmath.hpp"
#include "tests/control/test_chains.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::control {
namespace {

using common::Status;
using test::buildChain;

TEST(Kinematics, GeneratedChainsHaveTheUrdfJoints) {
  const Chain r = buildChain(generated::kPelvisToRightWrist);
  ASSERT_EQ(r.dof(), 10u);
  const char* names[] = {"WAIST_Y", "WAIST_P", "WAIST_R", "R_SHOULDER_P", "R_SHOULDER_R",
                         "R_SHOULDER_Y", "R_ELBOW_P", "R_ELBOW_Y", "R_WRIST_R", "R_WRIST_Y"};
  for (std::size_t i = 0; i < 10; ++i) EXPECT_STREQ(r.jointName(i), names[i]);
  EXPECT_STREQ(r.baseLink(), "PELVIS_S");
  EXPECT_STREQ(r.tipLink(), "r_wrist");
  EXPECT_DOUBLE_EQ(r.lower(6), -2.53072741539);  // R_ELBOW_P
  EXPECT_DOUBLE_EQ(r.upper(6), 0.0);
  EXPECT_EQ(buildChain(generated::kWaistToLeftWrist).dof(), 7u);
  EXPECT_EQ(buildChain(generated::kPelvisToWaist).dof(), 3u);
  EXPECT_EQ(buildChain(generated::kRightElbowToLeftElbow).dof(), 8u);
  ASSERT_TRUE(r.findJoint("WAIST_P").ok());
  EXPECT_EQ(r.findJoint("WAIST_P").value(), 1u);
  EXPECT_EQ(r.findJoint("NOPE").status(), Status::kNotFound);
}

TEST(Kinematics, ZeroConfigurationMatchesTheUrdfOffsets) {
  // At q = 0 every rotation is identity: the wrist is the sum of the origins
  // WAIST_Y (0,0,.192) + shoulder (0,-.24,.33) + elbow (.004,0,-.305) +
  // forearm (-.004,0,-.239) (sub-1e-15 terms aside).
  const Chain r = buildChain(generated::kPelvisToRightWrist);
  Pose3 T;
  ASSERT_EQ(r.forward(JointVector::Zero(), T), Status::kOk);
  EXPECT_NEAR(T.p.x(), 0.0, 1e-12);
  EXPECT_NEAR(T.p.y(), -0.24, 1e-12);
  EXPECT_NEAR(T.p.z(), 0.192 + 0.33 - 0.305 - 0.239, 1e-12);
  EXPECT_TRUE(T.R.isApprox(Eigen::Matrix3d::Identity(), 1e-15));
}

TEST(Kinematics, ElbowPitchRotatesTheForearmAboutY) {
  // Elbow pitch -pi/2 (forearm forward): the wrist moves from below the
  // elbow to in front of it.
  const Chain a = buildChain(generated::kWaistToRightWrist);
  JointVector q = JointVector::Zero();
  q(3) = -common::kHalfPi;
  Pose3 T;
  ASSERT_EQ(a.forward(q, T), Status::kOk);
  // Elbow at (0.004, -0.24, 0.33 - 0.305); forearm 0.239 along +x after the
  // rotation (R_y(-pi/2) maps -z to +x, -x to -z): the -0.004 x offset
  // now points down.
  EXPECT_NEAR(T.p.x(), 0.004 + 0.239, 1e-12);
  EXPECT_NEAR(T.p.y(), -0.24, 1e-12);
  EXPECT_NEAR(T.p.z(), 0.33 - 0.305 - 0.004, 1e-12);
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng = test::seededRng(1234, "Kinematics.JacobianMatchesFiniteDifferences");
  for (const ChainSpec* spec : {&generated::kPelvisToRightWrist, &generated::kWaistToLeftWrist,
                                &generated::kRightElbowToLeftElbow}) {
    const Chain c = buildChain(*spec);
    for (int trial = 0; trial < 50; ++trial) {
      const JointVector q = test::randomConfig(c, rng);
      Pose3 T;
      Jacobian J;
      ASSERT_EQ(c.jacobian(q, T, J), Status::kOk);
      const double h = 1e-6;
      for (std::size_t i = 0; i < c.dof(); ++i) {
        JointVector qp = q, qm = q;
        qp(static_cast<Eigen::Index>(i)) += h;
        qm(static_cast<Eigen::Index>(i)) -= h;
        Pose3 Tp, Tm;
        ASSERT_EQ(c.forward(qp, Tp), Status::kOk);
        ASSERT_EQ(c.forward(qm, Tm), Status::kOk);
        const Eigen::Vector3d v = (Tp.p - Tm.p) / (2 * h);
        const Eigen::Vector3d w = rotationVector(Tp.R * Tm.R.transpose()) / (2 * h);
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(J(k, static_cast<Eigen::Index>(i)), v(k), 1e-7) << spec->name << " joint " << i;
          EXPECT_NEAR(J(3 + k, static_cast<Eigen::Index>(i)), w(k), 1e-7) << spec->name << " joint " << i;
        }
      }
      for (std::size_t i = c.dof(); i < limits::kMaxChainDof; ++i) {
        EXPECT_EQ(J.col(static_cast<Eigen::Index>(i)).norm(), 0.0);
      }
    }
  }
}

// The first `segments` segments of a spec (a chain to an intermediate link).
ChainSpec truncated(const ChainSpec& spec, std::size_t segments) {
  ChainSpec s = spec;
  s.segmentCount = segments;
  s.tipLink = spec.segments[segments - 1].childLink;
  return s;
}

TEST(Kinematics, ReversedChainEqualsComposedForwardChains) {
  // R_ELBOW_P_S -> L_ELBOW_P_S climbs the right arm (reversed joints) and
  // descends the left one: it must equal T_pelvis_relbow^-1 T_pelvis_lelbow.
  const Chain elbows = buildChain(generated::kRightElbowToLeftElbow);
  const ChainSpec toR = truncated(generated::kPelvisToRightWrist, 7);
  const ChainSpec toL = truncated(generated::kPelvisToLeftWrist, 7);
  ASSERT_STREQ(toR.tipLink, "R_ELBOW_P_S");
  ASSERT_STREQ(toL.tipLink, "L_ELBOW_P_S");
  const Chain r = buildChain(toR);
  const Chain l = buildChain(toL);
  std::mt19937_64 rng = test::seededRng(99, "Kinematics.ReversedChain");
  for (int trial = 0; trial < 200; ++trial) {
    JointVector qr = test::randomConfig(r, rng);
    JointVector ql = test::randomConfig(l, rng);
    ql.head<3>() = qr.head<3>();  // shared waist
    JointVector qe = JointVector::Zero();
    for (int i = 0; i < 4; ++i) qe(i) = qr(6 - i);      // R_ELBOW_P .. R_SHOULDER_P
    for (int i = 0; i < 4; ++i) qe(4 + i) = ql(3 + i);  // L_SHOULDER_P .. L_ELBOW_P
    Pose3 Tr, Tl, Te;
    ASSERT_EQ(r.forward(qr, Tr), Status::kOk);
    ASSERT_EQ(l.forward(ql, Tl), Status::kOk);
    ASSERT_EQ(elbows.forward(qe, Te), Status::kOk);
    const Pose3 expected = Tr.inverse() * Tl;
    EXPECT_LT((expected.p - Te.p).norm(), 1e-12);
    EXPECT_LT((expected.R - Te.R).norm(), 1e-12);
  }
}

TEST(Kinematics, RotationHelpersRoundTrip) {
  std::mt19937_64 rng = test::seededRng(7, "Kinematics.RotationHelpersRoundTrip");
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::Vector3d axis(u(rng), u(rng), u(rng));
    axis.normalize();
    const double angle = common::kPi * (0.5 * (u(rng) + 1.0));
    const Eigen::Matrix3d R = rotationAboutAxis(axis, angle);
    EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    const Eigen::Vector3d rv = rotationVector(R);
    EXPECT_LT((rv - axis * angle).norm(), 1e-8) << angle;
    Eigen::Matrix3d back;
    ASSERT_EQ(rotationFromQuaternion(quaternionWxyz(R), back), Status::kOk);
    EXPECT_LT((back - R).norm(), 1e-14);
  }
  // Exactly pi, exactly zero.
  EXPECT_NEAR(rotationVector(rotationAboutAxis(Eigen::Vector3d::UnitY(), common::kPi)).norm(), common::kPi, 1e-12);
  EXPECT_EQ(rotationVector(Eigen::Matrix3d::Identity()).norm(), 0.0);
  const Eigen::Matrix3d rpy = rotationFromRpy(0.1, 0.2, 0.3);
  EXPECT_LT((rpy - rotationAboutAxis(Eigen::Vector3d::UnitZ(), 0.3) * rotationAboutAxis(Eigen::Vector3d::UnitY(), 0.2) *
                       rotationAboutAxis(Eigen::Vector3d::UnitX(), 0.1)).norm(), 1e-15);
  Eigen::Matrix3d R;
  EXPECT_EQ(rotationFromQuaternion(Eigen::Vector4d::Zero(), R), Status::kInvalidArgument);
}

TEST(Kinematics, BadInputGivesStatus) {
  const Chain c = buildChain(generated::kWaistToRightWrist);
  JointVector q = JointVector::Zero();
  q(2) = std::numeric_limits<double>::quiet_NaN();
  Pose3 T;
  Jacobian J;
  EXPECT_EQ(c.forward(q, T), Status::kInvalidArgument);
  EXPECT_EQ(c.jacobian(q, T, J), Status::kInvalidArgument);
  EXPECT_FALSE(c.withinLimits(q));
  q = JointVector::Zero();
  q(8) = std::numeric_limits<double>::quiet_NaN();  // unused entry: ignored
  EXPECT_EQ(c.forward(q, T), Status::kOk);

  ChainSpec bad = generated::kWaistToRightWrist;
  bad.segments[1].axis[0] = bad.segments[1].axis[1] = bad.segments[1].axis[2] = 0.0;
  Chain out;
  EXPECT_EQ(Chain::build(bad, out), Status::kDegenerate);
  bad = generated::kWaistToRightWrist;
  bad.segments[0].xyz_m[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Chain::build(bad, out), Status::kInvalidArgument);
  bad = generated::kWaistToRightWrist;
  bad.segments[0].lower = 1.0;
  bad.segments[0].upper = -1.0;
  EXPECT_EQ(Chain::build(bad, out), Status::kInvalidArgument);
  bad = generated::kWaistToRightWrist;
  bad.segmentCount = limits::kMaxChainSegments + 1;
  EXPECT_EQ(Chain::build(bad, out), Status::kCapacityExceeded);
  // More moving joints than kMaxChainDof.
  ChainSpec many;
  many.segmentCount = limits::kMaxChainDof + 1;
  for (std::size_t i = 0; i < many.segmentCount; ++i) {
    many.segments[i].type = JointType::kRevolute;
    many.segments[i].lower = -1.0;
    many.segments[i].upper = 1.0;
  }
  EXPECT_EQ(Chain::build(many, out), Status::kCapacityExceeded);
}

TEST(Kinematics, PrismaticAndGeneralAxes) {
  // A tilted revolute axis and a prismatic joint, checked against Rodrigues.
  ChainSpec s;
  s.segmentCount = 2;
  s.segments[0] = {.jointName = "a", .type = JointType::kRevolute, .xyz_m = {0.1, 0.0, 0.0},
                   .rpy_rad = {0.0, 0.0, 0.0}, .axis = {0.0, 3.0, 4.0}, .lower = -3.0, .upper = 3.0};
  s.segments[1] = {.jointName = "b", .type = JointType::kPrismatic, .xyz_m = {0.0, 0.0, 0.2},
                   .rpy_rad = {0.3, 0.0, 0.0}, .axis = {1.0, 0.0, 0.0}, .lower = 0.0, .upper = 1.0};
  const Chain c = buildChain(s);
  ASSERT_EQ(c.dof(), 2u);
  JointVector q = JointVector::Zero();
  q(0) = 0.7;
  q(1) = 0.25;
  Pose3 T;
  ASSERT_EQ(c.forward(q, T), Status::kOk);
  const Eigen::Matrix3d R0 = rotationAboutAxis(Eigen::Vector3d(0.0, 0.6, 0.8), 0.7);
  const Eigen::Matrix3d R1 = rotationFromRpy(0.3, 0.0, 0.0);
  const Eigen::Vector3d p = Eigen::Vector3d(0.1, 0, 0) + R0 * (Eigen::Vector3d(0, 0, 0.2) + R1 * Eigen::Vector3d(0.25, 0, 0));
  EXPECT_LT((T.p - p).norm(), 1e-15);
  EXPECT_LT((T.R - R0 * R1).norm(), 1e-15);
}

TEST(Kinematics, NoHeapAllocation) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  const Chain c = buildChain(generated::kPelvisToRightWrist);
  JointVector q = JointVector::Constant(0.1);
  Pose3 T;
  Jacobian J;
  ::namo::test::AllocationCounter counter;
  Chain built;
  EXPECT_EQ(Chain::build(generated::kPelvisToLeftWrist, built), Status::kOk);
  EXPECT_EQ(c.forward(q, T), Status::kOk);
  EXPECT_EQ(c.jacobian(q, T, J), Status::kOk);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace namo::control
