// Host writer for TRC marker files (the format trc_reader.hpp reads):
// tab-separated, LF line ends, missing markers as empty fields.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "core/common/status.hpp"
#include "core/perception/marker_frame.hpp"

namespace namo::port::host {

struct TrcWriteSettings {
  std::string fileName = "markers.trc";  // written on the PathFileType line
  double dataRate = 30.0;                // [Hz]
  std::string units = "mm";              // mm, cm or m
  long numFrames = 0;                    // declared in the header
  int decimals = 5;                      // digits after the point, in file units
  std::vector<std::string> markerNames;  // one per marker column
};

class TrcWriter {
 public:
  // Writes the header. kInvalidArgument for unknown units, no markers, more
  // than the frame capacity, or a name containing a tab or line break.
  [[nodiscard]] common::Status begin(std::ostream& out, const TrcWriteSettings& settings);
  // One row: frame positions [m] converted to the file's units; marker i is
  // column i. kInvalidArgument if frame->count differs from the names.
  [[nodiscard]] common::Status write(const perception::MarkerFrame& frame);

 private:
  std::ostream* m_out = nullptr;
  TrcWriteSettings m_settings;
  double m_unitsPerMetre = 1000.0;
};

}  // namespace namo::port::host
