// The data of plots.png (paper Figure 6), apart from its drawing so that
// what is plotted and each panel's range are testable without pixels: one
// panel per quantity, each a time axis, curves and, for the ZMP, the support
// polygon as a band. Samples without a value (the measured ZMP before the
// feet carry the robot, the tilt of a replay) are left out of the curve and
// of the range.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/control/robot_model.hpp"
#include "sim_host/sim/trajectory.hpp"

namespace namo::sim_host {

struct PlotRange {
  double lo = 0.0;
  double hi = 1.0;
};

struct PlotCurve {
  std::string name;
  double r = 0.0, g = 0.0, b = 0.0;
  std::vector<double> v;      // one per tick of the panel
  std::vector<char> valid;    // 0: no value that tick (gap, not in the range)
  // Only samples within kNearBand_m of the band that tick shape the range
  // (the measured ZMP: a centre of pressure far off the feet is a sensor
  // artefact, drawn clipped at the panel's edge and counted, not scaled to).
  bool nearBandOnly = false;
};

// The support polygon projected on the panel's axis: [lo, hi] each tick.
struct PlotBand {
  std::vector<double> lo, hi;
  std::vector<char> valid;    // 0: no foot on the floor
};

struct PlotPanel {
  std::string title;          // with its unit
  std::vector<PlotCurve> curves;
  PlotBand band;              // empty: none
};

struct PlotData {
  std::vector<double> t_s;    // time of each tick from the run's start [s]
  std::vector<char> held;     // an object in the hands
  std::vector<PlotPanel> panels;
};

inline constexpr double kNearBand_m = 0.10;
inline constexpr double kRangeMargin = 0.05;  // of the span, each side

// The y range of a panel: every valid sample of its curves (nearBandOnly
// ones near the band) and its band, with kRangeMargin each side; a flat or
// empty panel gets a span of at least minSpan around its value (0 if none).
[[nodiscard]] PlotRange panelRange(const PlotPanel& panel, double minSpan);

// Samples of a curve outside `range` (valid ones): drawn clipped.
[[nodiscard]] std::size_t samplesOffRange(const PlotCurve& curve, const PlotRange& range);

// Tick positions at a 1, 2 or 5 x 10^k step, at most maxTicks in [lo, hi].
[[nodiscard]] std::vector<double> niceTicks(double lo, double hi, int maxTicks);

// The panels of plots.png from a run's rows: ZMP x and y in the torso frame
// (reference, measured, COM, support polygon), torso tilt, hand forces, arm
// angles, balancer offset.
[[nodiscard]] PlotData figure6Data(const control::RobotModel& model, const std::vector<TrajRow>& rows);

}  // namespace namo::sim_host
