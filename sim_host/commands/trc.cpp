// `namo trc FILE.trc`: what a TRC marker file holds (markers, frames, rate,
// units, missing samples). Malformed input: exit 2,
// "namo trc: error: FILE:LINE:COLUMN: message".
#include <cstdio>
#include <string>
#include <vector>

#include "core/perception/marker_frame.hpp"
#include "port/host/trc_reader.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

namespace {

int runTrc(const std::string& path) {
  port::host::TrcReader reader;
  const common::Status opened = reader.open(path);
  if (opened != common::Status::kOk) {
    const port::host::TrcError& e = reader.error();
    reportError("trc", e.line == 0 ? path + ": " + e.message : e.format());
    return kExitBadInput;
  }
  const port::host::TrcHeader& h = reader.header();
  std::vector<std::size_t> missingPerMarker(h.numMarkers, 0);
  perception::MarkerFrame frame;
  common::Status s = common::Status::kOk;
  double firstTime = 0.0;
  double lastTime = 0.0;
  while ((s = reader.next(&frame)) == common::Status::kOk) {
    if (reader.framesRead() == 1) firstTime = frame.time;
    lastTime = frame.time;
    for (std::size_t i = 0; i < h.numMarkers; ++i) missingPerMarker[i] += frame.valid[i] ? 0 : 1;
  }
  if (s == common::Status::kParseError) {
    reportError("trc", reader.error().format());
    return kExitBadInput;
  }
  const std::size_t frames = reader.framesRead();
  const std::size_t samples = frames * h.numMarkers;
  std::printf("file: %s\n", path.c_str());
  std::printf("markers: %zu\n", h.numMarkers);
  std::printf("frames read: %zu (header NumFrames %ld)%s\n", frames, h.numFrames,
              static_cast<long>(frames) == h.numFrames ? "" : "  WARNING: header and rows disagree");
  std::printf("rate: %g Hz (camera %g Hz), time %.5f .. %.5f s\n", h.dataRate, h.cameraRate, firstTime, lastTime);
  std::printf("units: %s (%g m per unit)\n", h.units.c_str(), h.metresPerUnit);
  std::printf("missing marker samples: %zu of %zu (%.2f%%)\n", reader.missingSamples(), samples,
              samples == 0 ? 0.0 : 100.0 * static_cast<double>(reader.missingSamples()) / static_cast<double>(samples));
  for (std::size_t i = 0; i < h.numMarkers; ++i) {
    std::printf("  %-16s missing %zu\n", h.markerNames[i].c_str(), missingPerMarker[i]);
  }
  return kExitOk;
}

}  // namespace

void registerCommand_trc(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("trc", "summarise a TRC marker file (markers, frames, rate, units, gaps)");
  auto path = std::make_shared<std::string>();
  cmd->add_option("file", *path, "TRC file")->required();
  describeExitCodes(cmd);
  cmd->callback([path] { setExitCode(runTrc(*path)); });
}

}  // namespace namo::sim_host
