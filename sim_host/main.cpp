// `namo`: the host program. One binary, one subcommand per job; the exit
// codes and the error format are one contract (sim_host/command.hpp).
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include "port/host/text.hpp"
#include "sim_host/command.hpp"
#include "sim_host/command_list.hpp"  // generated: registerAllCommands()

namespace {

// The subcommand the user asked for: the first argument naming one.
std::string subcommandName(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    for (const CLI::App* sub : app.get_subcommands({})) {
      if (sub->get_name() == argv[i]) return argv[i];
    }
  }
  return "";
}

// Errors writing stdout (a full disk, a closed pipe, /dev/full) are the
// command's failure too, never a silent exit 0.
int checkStdout(const std::string& sub, int code) {
  errno = 0;
  if (std::fflush(stdout) == 0 && std::ferror(stdout) == 0) return code;
  const int err = errno;
  namo::sim_host::reportError(sub, std::string("cannot write to stdout (") + std::strerror(err != 0 ? err : EIO) +
                                       ")");
  return code == namo::sim_host::kExitOk ? namo::sim_host::kExitBadInput : code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace namo::sim_host;
  // A write beyond `ulimit -f` fails with EFBIG (reported, the old file kept)
  // instead of killing the process; a closed pipe fails with EPIPE.
  std::signal(SIGXFSZ, SIG_IGN);
  std::signal(SIGPIPE, SIG_IGN);
  CLI::App app{"namo: Navigation Among Movable Obstacles planner, host tools and simulation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "namo 0.1.0");
  app.option_defaults()->always_capture_default();
  app.footer(kExitCodeHelp);
  registerAllCommands(app);
  const std::string sub = subcommandName(app, argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return checkStdout(sub, app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return checkStdout(sub, app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return checkStdout(sub, app.exit(e));
  } catch (const CLI::ParseError& e) {
    // CLI11 echoes the offending value: cut it to a readable length.
    reportError(sub.empty() ? std::string_view("") : std::string_view(sub),
                namo::port::host::printable(e.what(), 300) + " (namo " + (sub.empty() ? "" : sub + " ") +
                    "--help lists the options)");
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    reportError(sub, "out of memory");
    return checkStdout(sub, kExitBudget);
  } catch (const std::exception& e) {
    reportError(sub, std::string("internal error: ") + namo::port::host::printable(e.what(), 300));
    return checkStdout(sub, kExitBadInput);
  }
  return checkStdout(sub, exitCode());
}
