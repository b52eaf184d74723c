// `namo selftest`: the firmware's determinism self test on this machine.
// Exit 0 when the hash is the shared constant, 1 when it differs.
#include <cinttypes>
#include <cstdio>

#include "firmware/selftest.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

void registerCommand_selftest(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("selftest", "print the cross-target determinism hash");
  describeExitCodes(cmd);
  cmd->callback([] {
    const std::uint64_t hash = firmware::selfTestHash();
    std::printf("selftest hash=0x%016" PRIx64 " %s\n", hash,
                hash == firmware::kSelfTestHash ? "ok" : "MISMATCH");
    setExitCode(hash == firmware::kSelfTestHash ? kExitOk : kExitDiffers);
  });
}

}  // namespace namo::sim_host
