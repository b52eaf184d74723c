#include "port/host/trc_writer.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "core/common/limits.hpp"

namespace namo::port::host {

using common::Status;

Status TrcWriter::begin(std::ostream& out, const TrcWriteSettings& settings) {
  m_out = nullptr;
  if (settings.units == "mm") {
    m_unitsPerMetre = 1000.0;
  } else if (settings.units == "cm") {
    m_unitsPerMetre = 100.0;
  } else if (settings.units == "m") {
    m_unitsPerMetre = 1.0;
  } else {
    return Status::kInvalidArgument;
  }
  const std::size_t n = settings.markerNames.size();
  if (n == 0 || n > limits::kMaxMarkersPerFrame || !(settings.dataRate > 0.0) || settings.decimals < 0 ||
      settings.decimals > 12) {
    return Status::kInvalidArgument;
  }
  for (const std::string& name : settings.markerNames) {
    if (name.empty() || name.find_first_of("\t\r\n ") != std::string::npos) return Status::kInvalidArgument;
  }
  m_settings = settings;
  char rate[64];
  std::snprintf(rate, sizeof rate, "%.6g", settings.dataRate);
  out << "PathFileType\t4\t(X/Y/Z)\t" << settings.fileName << "\n";
  out << "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n";
  out << rate << "\t" << rate << "\t" << settings.numFrames << "\t" << n << "\t" << settings.units << "\t" << rate
      << "\t1\t" << settings.numFrames << "\n";
  out << "Frame#\tTime";
  for (std::size_t i = 0; i < n; ++i) out << "\t" << settings.markerNames[i] << (i + 1 < n ? "\t\t" : "");
  out << "\n\t";
  for (std::size_t i = 0; i < n; ++i) out << "\tX" << i + 1 << "\tY" << i + 1 << "\tZ" << i + 1;
  out << "\n\n";
  m_out = &out;
  return out ? Status::kOk : Status::kInvalidArgument;
}

Status TrcWriter::write(const perception::MarkerFrame& frame) {
  if (m_out == nullptr || frame.count != m_settings.markerNames.size() || !std::isfinite(frame.time)) {
    return Status::kInvalidArgument;
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "%" PRId64 "\t%.*f", frame.frameNumber, 6, frame.time);
  *m_out << buf;
  for (std::size_t i = 0; i < frame.count; ++i) {
    const perception::Marker& m = frame.markers[i];
    if (!frame.valid[i] || !std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.z)) {
      *m_out << "\t\t\t";
      continue;
    }
    std::snprintf(buf, sizeof buf, "\t%.*f\t%.*f\t%.*f", m_settings.decimals, m.x * m_unitsPerMetre,
                  m_settings.decimals, m.y * m_unitsPerMetre, m_settings.decimals, m.z * m_unitsPerMetre);
    *m_out << buf;
  }
  *m_out << "\n";
  return *m_out ? Status::kOk : Status::kInvalidArgument;
}

}  // namespace namo::port::host
