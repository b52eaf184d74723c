// `namo`: the host program. One binary, one subcommand per job.
#include <cstdio>

#include "sim_host/command.hpp"
#include "sim_host/command_list.hpp"  // generated: registerAllCommands()

namespace namo::sim_host {
namespace {
int g_exitCode = kExitOk;
}
void setExitCode(int code) { g_exitCode = code; }
int exitCode() { return g_exitCode; }
}  // namespace namo::sim_host

int main(int argc, char** argv) {
  CLI::App app{"namo: Navigation Among Movable Obstacles planner, host tools and simulation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "namo 0.1.0");
  namo::sim_host::registerAllCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : namo::sim_host::kExitBadInput;
  }
  return namo::sim_host::exitCode();
}
