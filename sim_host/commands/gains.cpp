// `namo gains --dt S --zc M --g G --q Q --r R --horizon S`: the cart-table
// preview-control gains (core/locomotion/preview_control.hpp). After one
// header line, one number a line: the integral gain Gi, the three state
// gains Gx (on c, c', c''), then the preview gains Gp(1..N), in the sign
// convention u = -Gi sum(e) - Gx x + sum Gp(j) r(k+j) (so Gp(1) == Gi).
#include <cstdio>
#include <memory>

#include "core/common/status.hpp"
#include "core/locomotion/preview_control.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

void registerCommand_gains(CLI::App& app) {
  auto settings = std::make_shared<locomotion::PreviewSettings>();
  CLI::App* cmd = app.add_subcommand("gains", "print the ZMP preview-control gains (Kajita 2003)");
  cmd->add_option("--dt", settings->dt, "control period [s]")->capture_default_str();
  cmd->add_option("--zc", settings->comHeight, "COM height [m]")->capture_default_str();
  cmd->add_option("--g", settings->gravity, "gravity [m/s^2]")->capture_default_str();
  cmd->add_option("--q", settings->q, "weight of the integrated ZMP error")->capture_default_str();
  cmd->add_option("--r", settings->r, "weight of the jerk input")->capture_default_str();
  cmd->add_option("--horizon", settings->horizon, "preview horizon [s]")->capture_default_str();
  cmd->callback([settings] {
    auto gains = std::make_unique<locomotion::PreviewGains>();
    const common::Status status = locomotion::computePreviewGains(*settings, gains.get());
    if (status != common::Status::kOk) {
      std::fprintf(stderr, "gains: %s\n", common::toString(status));
      setExitCode(status == common::Status::kNotConverged ? kExitFailure : kExitBadInput);
      return;
    }
    std::printf("# dt=%g zc=%g g=%g q=%g r=%g horizon=%g N=%zu riccati_iterations=%d; lines: Gi, Gx[3], Gp[1..N]\n",
                settings->dt, settings->comHeight, settings->gravity, settings->q, settings->r,
                settings->horizon, gains->count, gains->iterations);
    std::printf("%.10g\n", gains->gi);
    for (double v : gains->gx) std::printf("%.10g\n", v);
    for (std::size_t j = 0; j < gains->count; ++j) std::printf("%.10g\n", gains->gp[j]);
    setExitCode(kExitOk);
  });
}

}  // namespace namo::sim_host
