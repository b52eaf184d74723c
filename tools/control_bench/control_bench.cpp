// Control benchmarks (Google Benchmark; figures, not pass/fail):
//   IK on the 7-DOF arm (WAIST_R_S -> r_wrist) and the 10-DOF waist + arm
//   (PELVIS_S -> r_wrist), full-pose targets from FK of random in-limit
//   configurations; cold start (mid-range seed) and warm start (the answer
//   perturbed by up to 0.05 rad, as in per-tick tracking).
//   One control tick of two-handed fixed-hand walking (both arms re-solved).
//   Leg IK per leg: sole targets from FK of random in-limit leg angles,
//   solved from the nominal seed. Whole-body FK + COM of all 60 links.
//   Whole-body placement per call: walking-like instants (feet 0.09-0.105 m
//   off the mid-line, 0.2 m steps, pelvis 0.75-0.82 m, arms ready), cold
//   (pelvis guessed under the COM) and warm (last tick's pelvis, the COM
//   target 1 mm on); with 15 kg in the hands the pelvis is 0.71-0.78 m.
// Counters: iters = mean IK iterations per solve, ok = success fraction.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "core/common/dmath.hpp"
#include "core/control/fixed_hands.hpp"
#include "core/control/generated/jvrc1_chains.hpp"
#include "core/control/generated/jvrc1_model.hpp"
#include "core/control/ik.hpp"
#include "core/control/leg_ik.hpp"
#include "core/control/whole_body.hpp"

namespace {

using namespace namo::control;

struct Case {
  IkTarget target;
  JointVector seed;
};

std::vector<Case> makeCases(const Chain& c, bool warm, std::size_t n) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> pert(-0.05, 0.05);
  std::vector<Case> cases(n);
  for (Case& k : cases) {
    JointVector q = JointVector::Zero();
    for (std::size_t i = 0; i < c.dof(); ++i) {
      q(static_cast<Eigen::Index>(i)) = std::uniform_real_distribution<double>(c.lower(i), c.upper(i))(rng);
    }
    c.forwardUnchecked(q, k.target.T_base_tip);
    k.target.mode = IkMode::kPose;
    k.seed = JointVector::Zero();
    for (std::size_t i = 0; i < c.dof(); ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      k.seed(e) = warm ? q(e) + pert(rng) : 0.5 * (c.lower(i) + c.upper(i));
    }
  }
  return cases;
}

void runIk(benchmark::State& state, const ChainSpec& spec, bool warm) {
  Chain c;
  if (Chain::build(spec, c) != namo::common::Status::kOk) {
    state.SkipWithError("chain build failed");
    return;
  }
  const std::vector<Case> cases = makeCases(c, warm, 2000);
  IkSettings settings;
  IkWorkspace ws;
  IkResult r;
  std::size_t k = 0;
  long iterations = 0, solves = 0, ok = 0;
  for (auto _ : state) {
    const Case& cs = cases[k];
    k = (k + 1) % cases.size();
    const namo::common::Status st = solveIk({c, cs.target, cs.seed}, settings, ws, r);
    benchmark::DoNotOptimize(r.q);
    iterations += r.iterations;
    ok += st == namo::common::Status::kOk ? 1 : 0;
    ++solves;
  }
  state.counters["iters"] = static_cast<double>(iterations) / static_cast<double>(solves);
  state.counters["ok"] = static_cast<double>(ok) / static_cast<double>(solves);
}

void BM_Ik7DofPoseColdStart(benchmark::State& s) { runIk(s, generated::kWaistToRightWrist, false); }
void BM_Ik7DofPoseWarmStart(benchmark::State& s) { runIk(s, generated::kWaistToRightWrist, true); }
void BM_Ik10DofPoseColdStart(benchmark::State& s) { runIk(s, generated::kPelvisToRightWrist, false); }
void BM_Ik10DofPoseWarmStart(benchmark::State& s) { runIk(s, generated::kPelvisToRightWrist, true); }
BENCHMARK(BM_Ik7DofPoseColdStart)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ik7DofPoseWarmStart)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ik10DofPoseColdStart)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ik10DofPoseWarmStart)->Unit(benchmark::kMicrosecond);

void BM_Fk7Dof(benchmark::State& state) {
  Chain c;
  (void)Chain::build(generated::kWaistToRightWrist, c);
  JointVector q = JointVector::Constant(-0.3);
  Pose3 T;
  for (auto _ : state) {
    q(0) += 1e-9;
    c.forwardUnchecked(q, T);
    benchmark::DoNotOptimize(T);
  }
}
BENCHMARK(BM_Fk7Dof)->Unit(benchmark::kNanosecond);

void BM_Jacobian7Dof(benchmark::State& state) {
  Chain c;
  (void)Chain::build(generated::kWaistToRightWrist, c);
  JointVector q = JointVector::Constant(-0.3);
  Pose3 T;
  Jacobian J;
  for (auto _ : state) {
    q(0) += 1e-9;
    c.jacobianUnchecked(q, T, J);
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_Jacobian7Dof)->Unit(benchmark::kNanosecond);

// Two hands on a box while the pelvis walks at 0.1 m/s with sway and
// balancer pitch/roll: one tick = right arm + torso pitch, then left arm.
void BM_FixedHandsWalkingTick(benchmark::State& state) {
  Chain right, waist, left;
  (void)Chain::build(generated::kPelvisToRightWrist, right);
  (void)Chain::build(generated::kPelvisToWaist, waist);
  (void)Chain::build(generated::kWaistToLeftWrist, left);
  JointVector qr = JointVector::Zero(), ql = JointVector::Zero();
  qr(1) = 0.05;
  qr(3) = -0.6;
  qr(4) = -0.15;
  qr(6) = -1.2;
  ql(0) = -0.6;
  ql(1) = 0.15;
  ql(3) = -1.2;
  Pose3 T_pr, T_pw, T_wl;
  right.forwardUnchecked(qr, T_pr);
  waist.forwardUnchecked(qr, T_pw);
  left.forwardUnchecked(ql, T_wl);
  FixedHandsController c;
  if (c.init(right, waist, left, qr, ql, FixedHandsSettings{}) != namo::common::Status::kOk) {
    state.SkipWithError("init failed");
    return;
  }
  FixedHandsWorkspace ws;
  FixedHandsOutput out;
  long tick = 0, iterations = 0, ok = 0;
  for (auto _ : state) {
    const double t = 0.005 * static_cast<double>(tick % 2000);  // 10 s of walking, repeated
    Pose3 T_world_pelvis;
    T_world_pelvis.p = Eigen::Vector3d(0.1 * t, 0.02 * namo::common::dsin(namo::common::kTwoPi * t), 0.8);
    T_world_pelvis.R = rotationFromRpy(0.02 * namo::common::dsin(namo::common::kTwoPi * t),
                                       0.03 * namo::common::dsin(namo::common::kPi * t), 0.0);
    FixedHandsTargets g;
    g.T_world_right = T_pr;
    g.T_world_left = T_pw * T_wl;
    g.T_world_right.p += Eigen::Vector3d(0.1 * t, 0.0, 0.8);
    g.T_world_left.p += Eigen::Vector3d(0.1 * t, 0.0, 0.8);
    ok += c.tick(T_world_pelvis, g, ws, out) == namo::common::Status::kOk ? 1 : 0;
    iterations += out.iterations;
    benchmark::DoNotOptimize(out);
    ++tick;
  }
  state.counters["iters"] = static_cast<double>(iterations) / static_cast<double>(tick);
  state.counters["ok"] = static_cast<double>(ok) / static_cast<double>(tick);
}
BENCHMARK(BM_FixedHandsWalkingTick)->Unit(benchmark::kMicrosecond);

// The JVRC-1 model and its legs, built once for the model benchmarks.
struct Jvrc1 {
  RobotModel model;
  LegModel legs;
  bool ok = false;
  Jvrc1() {
    ok = RobotModel::build(generated::kJvrc1Model, model) == namo::common::Status::kOk &&
         LegModel::build(model, "PELVIS_S", kJvrc1LegJoints, legs) == namo::common::Status::kOk;
  }
};
const Jvrc1& jvrc1() {
  static const Jvrc1 j;
  return j;
}

void runLegIk(benchmark::State& state, namo::common::Side side) {
  const Jvrc1& j = jvrc1();
  if (!j.ok) {
    state.SkipWithError("model build failed");
    return;
  }
  const Chain& chain = j.legs.chain(side).chain;
  std::mt19937_64 rng(2027);
  std::vector<Pose3> targets(2000);
  for (Pose3& t : targets) {
    JointVector q = JointVector::Zero();
    for (std::size_t i = 0; i < chain.dof(); ++i) {
      q(static_cast<Eigen::Index>(i)) = std::uniform_real_distribution<double>(chain.lower(i), chain.upper(i))(rng);
    }
    t = j.legs.T_pelvis_sole(side, q);
  }
  const LegIkSettings settings;
  LegIkWorkspace ws;
  LegIkResult r;
  std::size_t k = 0;
  long solves = 0, ok = 0;
  for (auto _ : state) {
    ok += solveLegIk(LegIkInput{j.legs, side, targets[k]}, settings, ws, r) == namo::common::Status::kOk ? 1 : 0;
    benchmark::DoNotOptimize(r.q);
    k = (k + 1) % targets.size();
    ++solves;
  }
  state.counters["ok"] = static_cast<double>(ok) / static_cast<double>(solves);
}
void BM_LegIkLeft(benchmark::State& s) { runLegIk(s, namo::common::Side::kLeft); }
void BM_LegIkRight(benchmark::State& s) { runLegIk(s, namo::common::Side::kRight); }
BENCHMARK(BM_LegIkLeft)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LegIkRight)->Unit(benchmark::kMicrosecond);

// Whole-body FK (all 60 links) and COM of a random posture.
void BM_WholeBodyFkAndCom(benchmark::State& state) {
  const Jvrc1& j = jvrc1();
  ModelJointVector q = ModelJointVector::Zero();
  for (std::size_t i = 0; i < j.model.dof(); ++i) q(static_cast<Eigen::Index>(i)) = 0.5 * j.model.upper(i);
  LinkPoses poses;
  CenterOfMass com;
  const PointLoads none;
  for (auto _ : state) {
    q(0) += 1e-9;
    (void)j.model.forwardKinematics(q, poses);
    (void)j.model.centerOfMass(poses, none, com);
    benchmark::DoNotOptimize(com);
  }
}
BENCHMARK(BM_WholeBodyFkAndCom)->Unit(benchmark::kMicrosecond);

// Walking-like whole-body instants (as in tests/control/whole_body_test.cpp).
std::vector<WholeBodyInput> wholeBodyCases(const Jvrc1& j, bool loaded, std::size_t n) {
  std::mt19937_64 rng(loaded ? 31 : 30);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto flat = [](double x, double y, double yaw) {
    Pose3 T;
    T.R = rotationAboutAxis(Eigen::Vector3d::UnitZ(), yaw);
    T.p = Eigen::Vector3d(x, y, 0.0);
    return T;
  };
  auto set = [&](WholeBodyInput& in, const char* joint, double v) {
    in.q(static_cast<Eigen::Index>(j.model.findJoint(joint).value())) = v;
  };
  std::vector<WholeBodyInput> cases;
  for (std::size_t k = 0; k < n; ++k) {
    WholeBodyInput in{j.model, j.legs};
    const double yaw = namo::common::kPi * u(rng), stagger = 0.1 * u(rng);
    const Pose3 mid = flat(2.0 * u(rng), 2.0 * u(rng), yaw);
    in.T_world_sole[0] = mid * flat(stagger, 0.0975 + 0.0075 * u(rng), 0.05 * u(rng));
    in.T_world_sole[1] = mid * flat(-stagger, -0.0975 - 0.0075 * u(rng), 0.05 * u(rng));
    in.pelvisYaw_rad = yaw;
    in.pelvisHeight_m = (loaded ? 0.745 : 0.785) + 0.035 * u(rng);
    const double dx = 0.02 * u(rng), dy = 0.05 * u(rng);
    in.com_world_m = mid.apply(Eigen::Vector3d(dx, dy, 0.0)).head<2>();
    set(in, "R_SHOULDER_P", -0.6);
    set(in, "R_SHOULDER_R", -0.15);
    set(in, "R_ELBOW_P", -1.2);
    set(in, "L_SHOULDER_P", -0.6);
    set(in, "L_SHOULDER_R", 0.15);
    set(in, "L_ELBOW_P", -1.2);
    if (loaded) {
      for (const char* wrist : {"r_wrist", "l_wrist"}) {
        (void)in.loads.pushBack({j.model.findLink(wrist).value(), 7.5, Eigen::Vector3d(0.0, 0.0, -0.1)});
      }
    }
    cases.push_back(in);
  }
  return cases;
}

void runWholeBody(benchmark::State& state, bool loaded, bool warm) {
  const Jvrc1& j = jvrc1();
  if (!j.ok) {
    state.SkipWithError("model build failed");
    return;
  }
  std::vector<WholeBodyInput> cases = wholeBodyCases(j, loaded, 500);
  const WholeBodySettings settings;
  WholeBodyWorkspace ws;
  WholeBodyResult r;
  if (warm) {
    // Each case becomes the tick after its cold answer.
    for (WholeBodyInput& in : cases) {
      (void)solveWholeBody(in, settings, ws, r);
      const Eigen::Vector2d move =
          0.001 * Eigen::Vector2d(namo::common::dcos(in.pelvisYaw_rad), namo::common::dsin(in.pelvisYaw_rad));
      in.com_world_m += move;
      in.q = r.q;
      in.usePelvisGuess = true;
      in.pelvisGuess_world_m = r.T_world_pelvis.p.head<2>() + move;
    }
  }
  std::size_t k = 0;
  long solves = 0, ok = 0, iterations = 0;
  for (auto _ : state) {
    ok += solveWholeBody(cases[k], settings, ws, r) == namo::common::Status::kOk ? 1 : 0;
    iterations += r.iterations;
    benchmark::DoNotOptimize(r.q);
    k = (k + 1) % cases.size();
    ++solves;
  }
  state.counters["iters"] = static_cast<double>(iterations) / static_cast<double>(solves);
  state.counters["ok"] = static_cast<double>(ok) / static_cast<double>(solves);
}
void BM_WholeBodyCold(benchmark::State& s) { runWholeBody(s, false, false); }
void BM_WholeBodyWarm(benchmark::State& s) { runWholeBody(s, false, true); }
void BM_WholeBodyCarrying15kgCold(benchmark::State& s) { runWholeBody(s, true, false); }
void BM_WholeBodyCarrying15kgWarm(benchmark::State& s) { runWholeBody(s, true, true); }
BENCHMARK(BM_WholeBodyCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WholeBodyWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WholeBodyCarrying15kgCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WholeBodyCarrying15kgWarm)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
