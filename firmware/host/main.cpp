// Firmware image for Linux targets (host, aarch64): the same boot as
// onboard (firmware/image_main.hpp), with the same capacities, so every
// target proves the same bits. Exit status 0 on success; --log prints the
// executive's events.
#include <cstring>

#include "firmware/image_main.hpp"
#include "firmware/stdio_log.hpp"

namespace {

// Static instances: the firmware owns no heap.
namo::sim_host::EmbeddedBuiltinRunStorage g_storage;
namo::firmware::StdoutLog g_log;

}  // namespace

int main(int argc, char** argv) {
  const bool log = argc > 1 && std::strcmp(argv[1], "--log") == 0;
  return namo::firmware::runImage(g_storage, log ? &g_log : nullptr);
}
