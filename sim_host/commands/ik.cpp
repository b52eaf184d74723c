// `namo ik --urdf FILE --base LINK --tip LINK X Y Z [QW QX QY QZ] [--seed Q...]`:
// inverse kinematics of the chain base -> tip (URDF read at run time).
// Three numbers: position-only target [m]; seven: full pose (unit
// quaternion). The seed defaults to the middle of each joint's range.
// Prints: status, iterations, joint angles, residual. Exit 0 when
// converged, 4 when the iteration cap ran out first (the best in-limit
// configuration is printed), 2 for bad input.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "core/control/ik.hpp"
#include "port/host/text.hpp"
#include "port/host/urdf_chain.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

namespace {

struct IkOptions {
  std::string urdf, base, tip;
  std::vector<double> target, seed;
  int maxIterations = control::IkSettings{}.maxIterations;
};

bool valuesOk(const std::vector<double>& v, const char* what) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || std::fabs(v[i]) > kMaxJointValue) {
      fail("ik", kExitBadInput,
           std::string(what) + " value " + std::to_string(i + 1) + " is not a number in " +
               rangeText(-kMaxJointValue, kMaxJointValue));
      return false;
    }
  }
  return true;
}

void runIk(const IkOptions& opt) {
  if (opt.target.size() != 3 && opt.target.size() != 7) {
    fail("ik", kExitBadInput,
         "target needs 3 (X Y Z) or 7 (X Y Z QW QX QY QZ) numbers, got " + std::to_string(opt.target.size()));
    return;
  }
  if (!valuesOk(opt.target, "target") || !valuesOk(opt.seed, "--seed")) return;
  const auto loaded = port::host::loadChain(opt.urdf, opt.base, opt.tip);
  const control::Chain& chain = loaded->chain;
  control::IkTarget target;
  target.T_base_tip.p = Eigen::Vector3d(opt.target[0], opt.target[1], opt.target[2]);
  target.mode = control::IkMode::kPosition;
  if (opt.target.size() == 7) {
    target.mode = control::IkMode::kPose;
    const Eigen::Vector4d wxyz(opt.target[3], opt.target[4], opt.target[5], opt.target[6]);
    if (control::rotationFromQuaternion(wxyz, target.T_base_tip.R) != common::Status::kOk) {
      fail("ik", kExitBadInput, "target quaternion QW QX QY QZ must be non-zero");
      return;
    }
  }
  control::JointVector seed = control::JointVector::Zero();
  for (std::size_t i = 0; i < chain.dof(); ++i) {
    const double lo = chain.lower(i), hi = chain.upper(i);
    seed(static_cast<Eigen::Index>(i)) = (std::isfinite(lo) && std::isfinite(hi)) ? 0.5 * (lo + hi) : 0.0;
  }
  if (!opt.seed.empty()) {
    if (opt.seed.size() != chain.dof()) {
      fail("ik", kExitBadInput,
           "--seed needs " + std::to_string(chain.dof()) + " values, got " + std::to_string(opt.seed.size()));
      return;
    }
    for (std::size_t i = 0; i < chain.dof(); ++i) seed(static_cast<Eigen::Index>(i)) = opt.seed[i];
  }
  control::IkSettings settings;
  settings.maxIterations = opt.maxIterations;
  control::IkWorkspace ws;
  control::IkResult r;
  const common::Status st = control::solveIk({chain, target, seed}, settings, ws, r);
  if (st == common::Status::kInvalidArgument) {
    fail("ik", kExitBadInput, "the solver refused the target or seed (invalid_argument)");
    return;
  }
  std::printf("status %s\n", common::toString(st));
  std::printf("iterations %d restarts %d\n", r.iterations, r.restarts);
  std::printf("q");
  for (std::size_t i = 0; i < chain.dof(); ++i) std::printf(" %.9f", r.q(static_cast<Eigen::Index>(i)));
  std::printf("\n");
  std::printf("residual position_m %.3e orientation_rad %.3e\n", r.positionError_m, r.orientationError_rad);
  setExitCode(st == common::Status::kOk ? kExitOk : kExitBudget);
}

}  // namespace

void registerCommand_ik(CLI::App& app) {
  auto opt = std::make_shared<IkOptions>();
  CLI::App* cmd = app.add_subcommand("ik", "inverse kinematics of a URDF chain");
  cmd->add_option("--urdf", opt->urdf, "URDF file")->required();
  cmd->add_option("--base", opt->base, "base link")->required();
  cmd->add_option("--tip", opt->tip, "tip link")->required();
  cmd->add_option("target", opt->target,
                  "X Y Z [QW QX QY QZ] in the base frame [m], each in " + rangeText(-kMaxJointValue, kMaxJointValue))
      ->required();
  cmd->add_option("--seed", opt->seed, "initial joint values, chain order")->expected(1, -1);
  cmd->add_option("--max-iterations", opt->maxIterations, "iteration cap over all restarts (then exit 4)")
      ->check(integerIn(1, kMaxIkIterations));
  describeExitCodes(cmd);
  cmd->callback([opt] {
    try {
      runIk(*opt);
    } catch (const std::exception& e) {
      fail("ik", kExitBadInput, port::host::printable(e.what(), 300));
    }
  });
}

}  // namespace namo::sim_host
