// One tracker frame: unlabelled marker positions at one instant.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/limits.hpp"

namespace namo::perception {

// Marker position in the tracker (world) frame [m].
struct Marker {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

// A frame as the tracker delivers it. Markers may be missing (valid false):
// the tracker lost them. Order carries no meaning for labelling.
struct MarkerFrame {
  std::int64_t frameNumber = 0;  // tracker's frame counter
  double time = 0.0;             // [s] since the start of the recording
  std::size_t count = 0;         // entries used in markers/valid
  Marker markers[limits::kMaxMarkersPerFrame];
  bool valid[limits::kMaxMarkersPerFrame] = {};
};

}  // namespace namo::perception
