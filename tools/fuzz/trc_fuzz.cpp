// libFuzzer target for the TRC reader: any bytes must give frames or a
// located error, never a crash, a hang or a non-finite valid marker.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/perception/marker_frame.hpp"
#include "port/host/trc_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namo::common::Status;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  namo::port::host::TrcReader reader;
  static namo::perception::MarkerFrame frame;
  Status s = reader.open(in, "fuzz.trc");
  std::size_t frames = 0;
  while (s == Status::kOk) {
    s = reader.next(&frame);
    if (s != Status::kOk) break;
    ++frames;
    if (frame.count != reader.header().numMarkers) __builtin_trap();
    for (std::size_t i = 0; i < frame.count; ++i) {
      const namo::perception::Marker& m = frame.markers[i];
      if (frame.valid[i] && !(std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.z))) __builtin_trap();
    }
  }
  if (s == Status::kParseError) {
    const namo::port::host::TrcError& e = reader.error();
    if (e.line == 0 || e.column == 0 || e.message.empty()) __builtin_trap();
    if (e.format().empty()) __builtin_trap();
  } else if (s != Status::kNotFound) {
    __builtin_trap();
  }
  if (frames != reader.framesRead()) __builtin_trap();
  return 0;
}
