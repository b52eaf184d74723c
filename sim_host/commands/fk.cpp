// `namo fk --urdf FILE --base LINK --tip LINK Q1 Q2 ...`: forward kinematics
// of the chain base -> tip read from the URDF at run time (same reader as the
// chain generator). Prints the tip frame in the base frame: x y z qw qx qy qz
// ([m], unit quaternion with qw >= 0). Joint values must be finite with
// |q| <= kMaxJointValue (rad or m). Exit 0, or 2 on a bad file, link or value.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "port/host/text.hpp"
#include "port/host/urdf_chain.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

namespace {

struct FkOptions {
  std::string urdf, base, tip;
  std::vector<std::string> q;
};

void runFk(const FkOptions& opt) {
  try {
    const auto loaded = port::host::loadChain(opt.urdf, opt.base, opt.tip);
    const control::Chain& chain = loaded->chain;
    if (opt.q.size() != chain.dof()) {
      std::string joints;
      for (std::size_t i = 0; i < chain.dof(); ++i) joints += std::string(" ") + chain.jointName(i);
      fail("fk", kExitBadInput,
           "chain " + port::host::inQuotes(opt.base) + " -> " + port::host::inQuotes(opt.tip) + " has " +
               std::to_string(chain.dof()) + " joints, got " + std::to_string(opt.q.size()) + " values; joints:" +
               joints);
      return;
    }
    control::JointVector q = control::JointVector::Zero();
    for (std::size_t i = 0; i < chain.dof(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(opt.q[i].c_str(), &end);
      if (opt.q[i].empty() || end != opt.q[i].c_str() + opt.q[i].size() || !std::isfinite(v) ||
          std::fabs(v) > kMaxJointValue) {
        // Beyond this a joint value means nothing for a robot, and far beyond
        // it trigonometry loses every digit (dmath returns NaN past 1e9 rad).
        fail("fk", kExitBadInput,
             "joint value " + std::to_string(i + 1) + " (" + chain.jointName(i) + "): " +
                 port::host::inQuotes(opt.q[i]) + " is not a number in " + rangeText(-kMaxJointValue, kMaxJointValue));
        return;
      }
      q(static_cast<Eigen::Index>(i)) = v;
    }
    control::Pose3 T;
    const common::Status st = chain.forward(q, T);
    const Eigen::Vector4d qt = control::quaternionWxyz(T.R);
    if (st != common::Status::kOk || !T.p.allFinite() || !qt.allFinite()) {
      fail("fk", kExitBadInput, std::string("the chain gave no finite pose for these values (") +
                                    common::toString(st) + ")");
      return;
    }
    std::printf("%.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", T.p.x(), T.p.y(), T.p.z(), qt(0), qt(1), qt(2), qt(3));
    setExitCode(kExitOk);
  } catch (const std::exception& e) {
    fail("fk", kExitBadInput, port::host::printable(e.what(), 300));
  }
}

}  // namespace

void registerCommand_fk(CLI::App& app) {
  auto opt = std::make_shared<FkOptions>();
  CLI::App* cmd = app.add_subcommand("fk", "forward kinematics of a URDF chain: prints x y z qw qx qy qz");
  cmd->add_option("--urdf", opt->urdf, "URDF file")->required();
  cmd->add_option("--base", opt->base, "base link")->required();
  cmd->add_option("--tip", opt->tip, "tip link")->required();
  cmd->add_option("q", opt->q, "joint values in chain order [rad] or [m], in " + rangeText(-kMaxJointValue, kMaxJointValue));
  describeExitCodes(cmd);
  cmd->callback([opt] { runFk(*opt); });
}

}  // namespace namo::sim_host
