// HOST_ONLY: forward kinematics and Jacobians of the generated chains against
// an independent implementation: Orocos KDL, with its chains built here from
// the same URDF read by urdfdom (not by port/host/urdf_chain, which uses
// tinyxml2), walking from the tip link up to the base link.
#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>

#include <cstdio>

#include "tests/control/kdl_support.hpp"
#include "tests/control/test_chains.hpp"

namespace namo::control {
namespace {

using test::kdlChain;
using test::loadModel;

constexpr int kConfigsPerChain = 10000;

struct Worst {
  double position = 0.0, rotation = 0.0, jacobian = 0.0;
};

Worst compare(const Chain& ours, const KDL::Chain& kdl, std::mt19937_64& rng, int configs) {
  EXPECT_EQ(static_cast<std::size_t>(kdl.getNrOfJoints()), ours.dof());
  KDL::ChainFkSolverPos_recursive fk(kdl);
  KDL::ChainJntToJacSolver jac(kdl);
  KDL::JntArray q(kdl.getNrOfJoints());
  KDL::Jacobian Jk(kdl.getNrOfJoints());
  Worst w;
  for (int k = 0; k < configs; ++k) {
    const JointVector qo = test::randomConfig(ours, rng);
    for (unsigned i = 0; i < kdl.getNrOfJoints(); ++i) q(i) = qo(i);
    KDL::Frame F;
    EXPECT_GE(fk.JntToCart(q, F), 0);
    EXPECT_GE(jac.JntToJac(q, Jk), 0);
    Pose3 T;
    Jacobian J;
    EXPECT_EQ(ours.jacobian(qo, T, J), common::Status::kOk);
    for (int r = 0; r < 3; ++r) {
      w.position = std::max(w.position, std::fabs(T.p(r) - F.p(r)));
      for (int c = 0; c < 3; ++c) w.rotation = std::max(w.rotation, std::fabs(T.R(r, c) - F.M(r, c)));
    }
    for (unsigned c = 0; c < kdl.getNrOfJoints(); ++c) {
      for (int r = 0; r < 6; ++r) w.jacobian = std::max(w.jacobian, std::fabs(J(r, c) - Jk(r, c)));
    }
  }
  return w;
}

TEST(KdlCompare, ForwardChainsMatchKdlOnTenThousandConfigurations) {
  const urdf::ModelInterfaceSharedPtr model = loadModel();
  ASSERT_TRUE(model);
  std::mt19937_64 rng = test::seededRng(20261213, "KdlCompare");
  for (const ChainSpec* spec : {&generated::kPelvisToRightWrist, &generated::kPelvisToLeftWrist,
                                &generated::kPelvisToWaist, &generated::kWaistToRightWrist,
                                &generated::kWaistToLeftWrist}) {
    const Chain ours = test::buildChain(*spec);
    const KDL::Chain kdl = kdlChain(*model, spec->baseLink, spec->tipLink);
    const Worst w = compare(ours, kdl, rng, kConfigsPerChain);
    std::printf("[kdl] %s (%zu joints, %d configs): max |dp| %.3g m, max |dR| %.3g, max |dJ| %.3g\n", spec->name,
                ours.dof(), kConfigsPerChain, w.position, w.rotation, w.jacobian);
    EXPECT_LE(w.position, 1e-9) << spec->name;
    EXPECT_LE(w.rotation, 1e-9) << spec->name;
    EXPECT_LE(w.jacobian, 1e-9) << spec->name;
  }
}

TEST(KdlCompare, ReversedChainMatchesComposedKdlChains) {
  // R_ELBOW_P_S -> L_ELBOW_P_S against KDL(pelvis->R elbow)^-1 KDL(pelvis->L elbow).
  const urdf::ModelInterfaceSharedPtr model = loadModel();
  ASSERT_TRUE(model);
  const Chain ours = test::buildChain(generated::kRightElbowToLeftElbow);
  const KDL::Chain toR = kdlChain(*model, "PELVIS_S", "R_ELBOW_P_S");
  const KDL::Chain toL = kdlChain(*model, "PELVIS_S", "L_ELBOW_P_S");
  ASSERT_EQ(toR.getNrOfJoints(), 7u);
  ASSERT_EQ(toL.getNrOfJoints(), 7u);
  KDL::ChainFkSolverPos_recursive fkR(toR), fkL(toL);
  std::mt19937_64 rng = test::seededRng(77, "KdlCompare.Reversed");
  double worst = 0.0;
  for (int k = 0; k < kConfigsPerChain; ++k) {
    const JointVector qe = test::randomConfig(ours, rng);
    std::uniform_real_distribution<double> waist(-0.5, 0.5);
    KDL::JntArray qr(7), ql(7);
    for (int i = 0; i < 3; ++i) qr(i) = ql(i) = waist(rng);
    for (int i = 0; i < 4; ++i) qr(6 - i) = qe(i);
    for (int i = 0; i < 4; ++i) ql(3 + i) = qe(4 + i);
    KDL::Frame Fr, Fl;
    ASSERT_GE(fkR.JntToCart(qr, Fr), 0);
    ASSERT_GE(fkL.JntToCart(ql, Fl), 0);
    const KDL::Frame F = Fr.Inverse() * Fl;
    Pose3 T;
    ASSERT_EQ(ours.forward(qe, T), common::Status::kOk);
    for (int r = 0; r < 3; ++r) {
      worst = std::max(worst, std::fabs(T.p(r) - F.p(r)));
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(T.R(r, c) - F.M(r, c)));
    }
  }
  std::printf("[kdl] kRightElbowToLeftElbow (reversed segments, %d configs): max difference %.3g\n",
              kConfigsPerChain, worst);
  EXPECT_LE(worst, 1e-9);
}

}  // namespace
}  // namespace namo::control
