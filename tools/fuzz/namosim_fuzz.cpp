// libFuzzer target for the namosim SVG importer (port/host/namosim_import)
// and the scene writer on what it accepts: any bytes must give a scene or
// a message, never a crash, a hang or an exception; an imported scene must
// pass the scene reader (validation included) after sceneToJson.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/planner/scene.hpp"
#include "port/host/namosim_import.hpp"
#include "port/host/scene_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace namo;
  // The importer reads a path: one temporary file per process, rewritten
  // for every input.
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr ? dir : "/tmp") + "/namosim_fuzz_" + std::to_string(::getpid()) + ".svg";
  }();
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size > 0) (void)std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    __builtin_trap();
  }
  static auto scene = std::make_unique<planner::Scene>();
  static auto again = std::make_unique<planner::Scene>();
  std::string error;
  std::vector<std::string> notes;
  port::host::NamosimImportOptions options;
  options.name = "fuzz";
  if (!port::host::importNamosim(path, *scene, error, options, &notes)) {
    if (error.empty()) __builtin_trap();
    return 0;
  }
  const std::string json = port::host::sceneToJson(*scene);
  if (!port::host::parseScene(json, *again, error)) __builtin_trap();
  return 0;
}
