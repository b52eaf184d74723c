// Cross-target determinism: control outputs on fixed inputs hash to a golden
// constant that must hold on x86-64, aarch64 and Cortex-M7.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>

#include "core/common/dmath.hpp"
#include "core/common/hash.hpp"
#include "core/control/compliance.hpp"
#include "core/control/fixed_hands.hpp"
#include "core/control/grasp.hpp"
#include "core/control/ik.hpp"
#include "core/control/leg_ik.hpp"
#include "core/control/whole_body.hpp"
#include "core/control/generated/jvrc1_model.hpp"
#include "core/control/generated/jvrc1_chains.hpp"

namespace namo::control {
namespace {

using common::Status;

// Golden values; update only for an intended change of control numerics.
constexpr std::uint64_t kGoldenHash = 0x4bc988574e5f9812ULL;
constexpr std::uint64_t kModelGoldenHash = 0xaee18478401f0ec8ULL;

void addPose(common::Hash64* h, const Pose3& T) {
  for (int r = 0; r < 3; ++r) {
    h->add(T.p(r));
    for (int c = 0; c < 3; ++c) h->add(T.R(r, c));
  }
}
void addJoints(common::Hash64* h, const JointVector& q) {
  for (int i = 0; i < q.size(); ++i) h->add(q(i));
}

// Inputs from a fixed linear congruential sequence (no library RNG, whose
// distributions are not specified bit-for-bit across standard libraries).
struct Lcg {
  std::uint64_t s = 12345;
  double next01() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

TEST(ControlDeterminism, HashOfFixedScenarioMatchesGolden) {
  common::Hash64 h;
  Lcg lcg;
  Chain arm, full, waist, left;
  ASSERT_EQ(Chain::build(generated::kWaistToRightWrist, arm), Status::kOk);
  ASSERT_EQ(Chain::build(generated::kPelvisToRightWrist, full), Status::kOk);
  ASSERT_EQ(Chain::build(generated::kPelvisToWaist, waist), Status::kOk);
  ASSERT_EQ(Chain::build(generated::kWaistToLeftWrist, left), Status::kOk);

  // FK, Jacobian and IK on 20 configurations of each chain.
  IkSettings settings;
  IkWorkspace ws;
  IkResult r;
  for (const Chain* c : {&arm, &full}) {
    for (int k = 0; k < 20; ++k) {
      JointVector q = JointVector::Zero();
      for (std::size_t i = 0; i < c->dof(); ++i) {
        q(static_cast<Eigen::Index>(i)) = c->lower(i) + (c->upper(i) - c->lower(i)) * lcg.next01();
      }
      Pose3 T;
      Jacobian J;
      ASSERT_EQ(c->jacobian(q, T, J), Status::kOk);
      addPose(&h, T);
      for (int i = 0; i < J.size(); ++i) h.add(J(i));
      IkTarget target{T, k % 2 == 0 ? IkMode::kPose : IkMode::kPosition};
      JointVector seed = JointVector::Zero();
      for (std::size_t i = 0; i < c->dof(); ++i) seed(static_cast<Eigen::Index>(i)) = 0.5 * (c->lower(i) + c->upper(i));
      const Status st = solveIk({*c, target, seed}, settings, ws, r);
      h.add(static_cast<std::int64_t>(st));
      h.add(static_cast<std::int64_t>(r.iterations));
      addJoints(&h, r.q);
    }
  }

  // Compliance trajectory.
  Compliance comp;
  ASSERT_EQ(comp.configure(ComplianceSettings{}), Status::kOk);
  for (int i = 0; i < 200; ++i) {
    // Draws in separate statements: argument evaluation order is unspecified.
    const double fx = 10.0 * lcg.next01();
    const double fz = 3.0 * lcg.next01();
    ASSERT_EQ(comp.update(Eigen::Vector3d(fx, -5.0, fz), 0.005), Status::kOk);
    for (int a = 0; a < 3; ++a) h.add(comp.offset()(a));
  }

  // A grasp run with contact at fixed ticks.
  GraspSequence g;
  JointVector q0 = JointVector::Zero();
  q0(3) = -0.3;
  GraspSettings gs;
  gs.approachMaxTravel_m = 0.07;
  ASSERT_EQ(g.start(arm, q0, Eigen::Vector3d(0.28, -0.26, 0.08), Eigen::Vector3d::UnitX(),
                    rotationAboutAxis(Eigen::Vector3d::UnitY(), -common::kHalfPi), gs),
            Status::kOk);
  GraspCommand cmd;
  for (int i = 0; i < 1200; ++i) {
    GraspInput in;
    in.wristForce_N = (i == 500 || i == 800) ? 10.0 : 0.0;
    in.fingerForce_N = i > 1000 ? 5.0 : 0.0;
    (void)g.tick(in, cmd);
    if (i % 50 == 0) {
      addJoints(&h, cmd.q);
      h.add(cmd.handClosure);
      h.add(static_cast<std::int64_t>(cmd.phase));
    }
  }

  // Fixed-hand walking ticks.
  FixedHandsController fh;
  JointVector qr = JointVector::Zero(), ql = JointVector::Zero();
  qr(3) = -0.6;
  qr(6) = -1.2;
  ql(0) = -0.6;
  ql(3) = -1.2;
  ASSERT_EQ(fh.init(full, waist, left, qr, ql, FixedHandsSettings{}), Status::kOk);
  Pose3 T_pr, T_pw, T_wl;
  full.forwardUnchecked(qr, T_pr);
  waist.forwardUnchecked(qr, T_pw);
  left.forwardUnchecked(ql, T_wl);
  FixedHandsWorkspace fws;
  FixedHandsOutput out;
  for (int i = 0; i < 50; ++i) {
    Pose3 T_world_pelvis;
    T_world_pelvis.p = Eigen::Vector3d(0.002 * i, 0.01 * common::dsin(0.1 * i), 0.8);
    T_world_pelvis.R = rotationFromRpy(0.0, 0.01 * common::dcos(0.2 * i), 0.0);
    FixedHandsTargets targets;
    targets.T_world_right = T_pr;
    targets.T_world_left = T_pw * T_wl;
    targets.T_world_right.p += Eigen::Vector3d(0.002 * i, 0.0, 0.8);
    targets.T_world_left.p += Eigen::Vector3d(0.002 * i, 0.0, 0.8);
    (void)fh.tick(T_world_pelvis, targets, fws, out);
    addJoints(&h, out.qRight);
    addJoints(&h, out.qLeft);
  }

  std::printf("control determinism hash = 0x%016" PRIx64 "\n", h.value());
  EXPECT_EQ(h.value(), kGoldenHash) << std::hex << "got 0x" << h.value();
}

// The robot model, leg IK and whole-body placement on a fixed input set:
// whole-body FK and COM of 20 postures, 200 leg IK solves per leg, and 40
// whole-body placements (half with 15 kg in the hands).
TEST(ControlDeterminism, ModelLegIkAndWholeBodyHashMatchesGolden) {
  common::Hash64 h;
  Lcg lcg;
  RobotModel model;
  LegModel legs;
  ASSERT_EQ(RobotModel::build(generated::kJvrc1Model, model), Status::kOk);
  ASSERT_EQ(LegModel::build(model, "PELVIS_S", kJvrc1LegJoints, legs), Status::kOk);
  LinkPoses poses;
  CenterOfMass com;
  for (int k = 0; k < 20; ++k) {
    ModelJointVector q = ModelJointVector::Zero();
    for (std::size_t i = 0; i < model.dof(); ++i) {
      q(static_cast<Eigen::Index>(i)) = model.lower(i) + (model.upper(i) - model.lower(i)) * lcg.next01();
    }
    ASSERT_EQ(model.forwardKinematics(q, poses), Status::kOk);
    ASSERT_EQ(model.centerOfMass(poses, PointLoads{}, com), Status::kOk);
    for (int c = 0; c < 3; ++c) h.add(com.p_root_m(c));
    addPose(&h, poses.T_root_link[model.findLink("r_wrist").value()]);
  }
  LegIkWorkspace lws;
  LegIkResult lr;
  int ok = 0;
  for (common::Side side : {common::Side::kLeft, common::Side::kRight}) {
    const Chain& chain = legs.chain(side).chain;
    for (int k = 0; k < 200; ++k) {
      JointVector q = JointVector::Zero();
      for (std::size_t i = 0; i < chain.dof(); ++i) {
        q(static_cast<Eigen::Index>(i)) = chain.lower(i) + (chain.upper(i) - chain.lower(i)) * lcg.next01();
      }
      const Status st = solveLegIk(LegIkInput{legs, side, legs.T_pelvis_sole(side, q)}, LegIkSettings{}, lws, lr);
      h.add(static_cast<std::int64_t>(st));
      ok += st == Status::kOk ? 1 : 0;
      addJoints(&h, lr.q);
      h.add(lr.positionError_m);
    }
  }
  WholeBodyWorkspace wws;
  WholeBodyResult wr;
  for (int k = 0; k < 40; ++k) {
    WholeBodyInput in{model, legs};
    const double yaw = common::kPi * (2.0 * lcg.next01() - 1.0);
    const double stagger = 0.2 * lcg.next01() - 0.1;
    const double c = common::dcos(yaw), s = common::dsin(yaw);
    for (common::Side side : {common::Side::kLeft, common::Side::kRight}) {
      const double along = side == common::Side::kLeft ? stagger : -stagger;
      const double across = common::lateralSign(side) * (0.09 + 0.015 * lcg.next01());
      Pose3& T = in.T_world_sole[common::index(side)];
      T.R = rotationAboutAxis(Eigen::Vector3d::UnitZ(), yaw);
      T.p = Eigen::Vector3d(c * along - s * across, s * along + c * across, 0.0);
    }
    in.pelvisYaw_rad = yaw;
    in.pelvisHeight_m = 0.74 + 0.04 * lcg.next01();
    // Draws in separate statements: argument evaluation order is unspecified.
    const double comX = 0.02 * lcg.next01() - 0.01;
    const double comY = 0.04 * lcg.next01() - 0.02;
    in.com_world_m = Eigen::Vector2d(comX, comY);
    in.q(static_cast<Eigen::Index>(model.findJoint("R_ELBOW_P").value())) = -1.2;
    in.q(static_cast<Eigen::Index>(model.findJoint("L_ELBOW_P").value())) = -1.2;
    if (k % 2 == 1) {
      for (const char* wrist : {"r_wrist", "l_wrist"}) {
        ASSERT_EQ(in.loads.pushBack({model.findLink(wrist).value(), 7.5, Eigen::Vector3d(0.0, 0.0, -0.1)}),
                  Status::kOk);
      }
    }
    const Status st = solveWholeBody(in, WholeBodySettings{}, wws, wr);
    h.add(static_cast<std::int64_t>(st));
    ok += st == Status::kOk ? 1 : 0;
    h.add(static_cast<std::int64_t>(wr.iterations));
    addPose(&h, wr.T_world_pelvis);
    for (int i = 0; i < wr.q.size(); ++i) h.add(wr.q(i));
    for (int i = 0; i < 3; ++i) h.add(wr.com_world_m(i));
  }
  EXPECT_EQ(ok, 400 + 40);  // every solve succeeds: the hash covers answers, not failures
  std::printf("model, leg IK and whole-body determinism hash = 0x%016" PRIx64 "\n", h.value());
  EXPECT_EQ(h.value(), kModelGoldenHash) << std::hex << "got 0x" << h.value();
}

}  // namespace
}  // namespace namo::control
