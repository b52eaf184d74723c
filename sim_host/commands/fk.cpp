// `namo fk --urdf FILE --base LINK --tip LINK Q1 Q2 ...`: forward kinematics
// of the chain base -> tip read from the URDF at run time (same reader as the
// chain generator). Prints the tip frame in the base frame: x y z qw qx qy qz
// ([m], unit quaternion with qw >= 0).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "port/host/urdf_chain.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

void registerCommand_fk(CLI::App& app) {
  struct Options {
    std::string urdf, base, tip;
    std::vector<double> q;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("fk", "forward kinematics of a URDF chain: prints x y z qw qx qy qz");
  cmd->add_option("--urdf", opt->urdf, "URDF file")->required();
  cmd->add_option("--base", opt->base, "base link")->required();
  cmd->add_option("--tip", opt->tip, "tip link")->required();
  cmd->add_option("q", opt->q, "joint values in chain order [rad] or [m]");
  cmd->callback([opt] {
    try {
      const auto loaded = port::host::loadChain(opt->urdf, opt->base, opt->tip);
      const control::Chain& chain = loaded->chain;
      if (opt->q.size() != chain.dof()) {
        std::fprintf(stderr, "fk: chain %s -> %s has %zu joints, got %zu values; joints:", opt->base.c_str(),
                     opt->tip.c_str(), chain.dof(), opt->q.size());
        for (std::size_t i = 0; i < chain.dof(); ++i) std::fprintf(stderr, " %s", chain.jointName(i));
        std::fprintf(stderr, "\n");
        setExitCode(kExitBadInput);
        return;
      }
      control::JointVector q = control::JointVector::Zero();
      for (std::size_t i = 0; i < chain.dof(); ++i) q(static_cast<Eigen::Index>(i)) = opt->q[i];
      control::Pose3 T;
      const common::Status st = chain.forward(q, T);
      if (st != common::Status::kOk) {
        std::fprintf(stderr, "fk: %s\n", common::toString(st));
        setExitCode(kExitBadInput);
        return;
      }
      const Eigen::Vector4d qt = control::quaternionWxyz(T.R);
      std::printf("%.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", T.p.x(), T.p.y(), T.p.z(), qt(0), qt(1), qt(2), qt(3));
      setExitCode(kExitOk);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fk: %s\n", e.what());
      setExitCode(kExitBadInput);
    }
  });
}

}  // namespace namo::sim_host
