// `namo check SCENE.json PLAN.json`: validates a plan with the core checker
// (core/planner/plan_check.hpp, the spec's six rules, the same verdicts as
// shared/tools/namo_check.py). Prints "ok: ..." or "invalid: rule N: ..."
// naming the step and place on stdout; exit 0 valid, 1 invalid, 2 a file
// that cannot be read or is not a scene or plan document (on stderr).
#include <cstdio>
#include <memory>
#include <string>

#include "port/host/plan_io.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

void registerCommand_check(CLI::App& app) {
  struct Args {
    std::string scene;
    std::string plan;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("check", "validate a plan against its scene (spec rules 1-6)");
  cmd->add_option("scene", args->scene, "scene file (*.scene.json)")->required();
  cmd->add_option("plan", args->plan, "plan file (*.plan.json)")->required();
  describeExitCodes(cmd);
  cmd->callback([args] {
    const port::host::PlanFileCheck r = port::host::checkPlanFiles(args->scene, args->plan);
    if (r.exitCode == kExitBadInput) {
      fail("check", kExitBadInput, r.message);
      return;
    }
    std::printf("%s\n", r.message.c_str());
    setExitCode(r.exitCode);
  });
}

}  // namespace namo::sim_host
