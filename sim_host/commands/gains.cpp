// `namo gains --dt S --zc M --g G --q Q --r R --horizon S`: the cart-table
// preview-control gains (core/locomotion/preview_control.hpp). After one
// header line, one number a line: the integral gain Gi, the three state
// gains Gx (on c, c', c''), then the preview gains Gp(1..N), in the sign
// convention u = -Gi sum(e) - Gx x + sum Gp(j) r(k+j) (so Gp(1) == Gi).
// Exit 0; 2 for a value outside its range or gains that are not finite;
// 4 when horizon / dt exceeds the preview capacity or the Riccati iteration
// does not converge within its cap.
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/locomotion/preview_control.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

namespace {

bool gainsFinite(const locomotion::PreviewGains& g) {
  bool ok = std::isfinite(g.gi);
  for (double v : g.gx) ok = ok && std::isfinite(v);
  for (std::size_t j = 0; j < g.count; ++j) ok = ok && std::isfinite(g.gp[j]);
  return ok;
}

void runGains(const locomotion::PreviewSettings& settings) {
  auto gains = std::make_unique<locomotion::PreviewGains>();
  const common::Status status = locomotion::computePreviewGains(settings, gains.get());
  if (status == common::Status::kCapacityExceeded) {
    fail("gains", kExitBudget,
         "--horizon / --dt = " + std::to_string(std::lround(settings.horizon / settings.dt)) +
             " preview samples exceed the capacity of " + std::to_string(limits::kMaxPreviewSamples) +
             " (limits::kMaxPreviewSamples)");
    return;
  }
  if (status == common::Status::kNotConverged) {
    fail("gains", kExitBudget,
         "the Riccati iteration did not converge in " + std::to_string(settings.maxIterations) +
             " iterations for these --q and --r");
    return;
  }
  if (status != common::Status::kOk || !gainsFinite(*gains)) {
    fail("gains", kExitBadInput,
         std::string("no finite gains for these values (") + common::toString(status) +
             "): --horizon must be at least --dt, and --q / --r within a few decades of each other");
    return;
  }
  std::printf("# dt=%g zc=%g g=%g q=%g r=%g horizon=%g N=%zu riccati_iterations=%d; lines: Gi, Gx[3], Gp[1..N]\n",
              settings.dt, settings.comHeight, settings.gravity, settings.q, settings.r, settings.horizon,
              gains->count, gains->iterations);
  std::printf("%.10g\n", gains->gi);
  for (double v : gains->gx) std::printf("%.10g\n", v);
  for (std::size_t j = 0; j < gains->count; ++j) std::printf("%.10g\n", gains->gp[j]);
  setExitCode(kExitOk);
}

}  // namespace

void registerCommand_gains(CLI::App& app) {
  auto settings = std::make_shared<locomotion::PreviewSettings>();
  CLI::App* cmd = app.add_subcommand("gains", "print the ZMP preview-control gains (Kajita 2003)");
  cmd->add_option("--dt", settings->dt, "control period [s]")->check(finiteIn(1e-4, 1.0));
  cmd->add_option("--zc", settings->comHeight, "COM height [m]")->check(finiteIn(0.01, 100.0));
  cmd->add_option("--g", settings->gravity, "gravity [m/s^2]")->check(finiteIn(0.01, 1000.0));
  cmd->add_option("--q", settings->q, "weight of the integrated ZMP error")->check(finiteIn(1e-12, 1e12));
  cmd->add_option("--r", settings->r, "weight of the jerk input")->check(finiteIn(1e-12, 1e12));
  cmd->add_option("--horizon", settings->horizon, "preview horizon [s]")->check(finiteIn(1e-4, 100.0));
  describeExitCodes(cmd);
  cmd->callback([settings] { runGains(*settings); });
}

}  // namespace namo::sim_host
