// `namo replay RUN_DIR`: replays a `namo sim` run (run.trc through a
// TrcReplaySource on the virtual clock, sensors.log as the robot) through
// the same firmware loop and executive; writes RUN_DIR/replay/ and compares
// the hash of every event and command with the live run's hash.txt.
// Every file is checked first (sim_host/sim/run_dir.hpp).
// Exit 0 identical, 1 different, 2 a missing or malformed run directory.
#include <unistd.h>

#include <memory>
#include <string>

#include "sim_host/command.hpp"
#include "sim_host/sim/run.hpp"

namespace namo::sim_host {

void registerCommand_replay(CLI::App& app) {
  struct Args {
    std::string dir;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("replay", "replay a sim run directory and check it is bit-identical");
  cmd->add_option("run_dir", args->dir, "directory written by namo sim")->required();
  cmd->add_flag("-q,--quiet", args->quiet, "no progress line (it is shown only when stderr is a terminal)");
  describeExitCodes(cmd);
  cmd->callback([args] {
    setExitCode(runReplay(args->dir, !args->quiet && ::isatty(STDERR_FILENO) == 1, nullptr, nullptr));
  });
}

}  // namespace namo::sim_host
