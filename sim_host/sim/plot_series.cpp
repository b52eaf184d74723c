#include "sim_host/sim/plot_series.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/dmath.hpp"

namespace namo::sim_host {

using geometry::Pose2;
using geometry::Vec2;

namespace {

constexpr double kDegPerRad = 180.0 / common::kPi;

bool nearBand(const PlotBand& band, std::size_t i, double v) {
  if (band.valid.empty()) return true;  // no band to be near: every sample counts
  return i < band.valid.size() && band.valid[i] != 0 && v >= band.lo[i] - kNearBand_m &&
         v <= band.hi[i] + kNearBand_m;
}

PlotCurve curve(const char* name, double r, double g, double b, std::size_t n) {
  PlotCurve c;
  c.name = name;
  c.r = r;
  c.g = g;
  c.b = b;
  c.v.reserve(n);
  c.valid.reserve(n);
  return c;
}

// A sample; one without a finite value is a gap (a plant gone wrong must
// not put nan into cairo's paths).
void add(PlotCurve& c, double v, bool valid = true) {
  const bool ok = valid && std::isfinite(v);
  c.v.push_back(ok ? v : 0.0);
  c.valid.push_back(ok ? 1 : 0);
}

// The support polygon (the soles of the feet on the floor) in the torso
// frame, projected on its x (axis 0) or y (axis 1).
void addSupport(const control::RobotModel& model, const exec::ExecCommand& c, int axis, PlotBand& band) {
  double lo = 1e300, hi = -1e300;
  const Pose2 T_torso_odom = c.T_odom_torso.inverse();
  for (std::size_t s = 0; s < common::kSideCount; ++s) {
    if (c.footLift[s] != 0.0) continue;  // swinging
    const control::SoleFrame& sole = model.sole(static_cast<common::Side>(s));
    const Pose2 T_torso_sole = T_torso_odom.compose(c.T_odom_foot[s]);
    Vec2 corners_sole[4];
    sole.corners(corners_sole);
    for (const Vec2 corner : corners_sole) {
      const Vec2 p = T_torso_sole.apply(corner);
      lo = std::min(lo, axis == 0 ? p.x : p.y);
      hi = std::max(hi, axis == 0 ? p.x : p.y);
    }
  }
  const bool any = lo <= hi;
  band.lo.push_back(any ? lo : 0.0);
  band.hi.push_back(any ? hi : 0.0);
  band.valid.push_back(any ? 1 : 0);
}

// ZMP reference and measured, COM and the support polygon along the torso's
// x (forward) or y (lateral): the stepping and the sway whatever the heading.
PlotPanel zmpPanel(const control::RobotModel& model, const std::vector<TrajRow>& rows, int axis) {
  PlotPanel p;
  p.title = axis == 0 ? "ZMP and COM forward (x, torso frame) [m]" : "ZMP and COM lateral (y, torso frame) [m]";
  // Measured first, so that the reference and the COM are drawn over its noise.
  p.curves = {curve("ZMP measured", 0.95, 0.45, 0.45, rows.size()), curve("ZMP reference", 0.0, 0.5, 0.0, rows.size()),
              curve("COM", 0.1, 0.2, 0.9, rows.size())};
  p.curves[0].nearBandOnly = true;
  for (const TrajRow& r : rows) {
    const Pose2 T_torso_world = r.c.T_world_torso.inverse();
    const auto along = [&](const Vec2& p_world) {
      const Vec2 q = T_torso_world.apply(p_world);
      return axis == 0 ? q.x : q.y;
    };
    add(p.curves[0], along(r.c.zmpMeasured_world), r.c.zmpValid);
    add(p.curves[1], along(r.c.zmpReference_world));
    add(p.curves[2], along(r.c.com_world));
    addSupport(model, r.c, axis, p.band);
  }
  return p;
}

PlotPanel tiltAndBalancerPanel(const std::vector<TrajRow>& rows) {
  PlotPanel p;
  p.title = "torso tilt from upright (true) [deg], balancer torso offset (torso frame) [mm]";
  p.curves = {curve("tilt [deg]", 0.2, 0.2, 0.2, rows.size()), curve("offset x [mm]", 0.8, 0.2, 0.2, rows.size()),
              curve("offset y [mm]", 0.2, 0.2, 0.8, rows.size())};
  for (const TrajRow& r : rows) {
    add(p.curves[0], r.trueTilt * kDegPerRad, r.live);
    const Vec2 o = r.c.T_world_torso.inverse().rotate(r.c.balancerOffset_world);
    add(p.curves[1], 1000.0 * o.x);
    add(p.curves[2], 1000.0 * o.y);
  }
  return p;
}

PlotPanel handForcePanel(const std::vector<TrajRow>& rows) {
  PlotPanel p;
  p.title = "hand forces: wrist sensor magnitude and grip [N]";
  p.curves = {curve("wrist L", 0.1, 0.3, 0.9, rows.size()), curve("wrist R", 0.85, 0.1, 0.1, rows.size()),
              curve("grip L", 0.1, 0.7, 0.7, rows.size()), curve("grip R", 0.9, 0.5, 0.1, rows.size())};
  for (const TrajRow& r : rows) {
    add(p.curves[0], r.wristForce_N[0]);
    add(p.curves[1], r.wristForce_N[1]);
    add(p.curves[2], r.gripForce_N[0]);
    add(p.curves[3], r.gripForce_N[1]);
  }
  return p;
}

// Arm joints by their URDF names; a model without one leaves its curve out.
PlotPanel armPanel(const control::RobotModel& model, const std::vector<TrajRow>& rows) {
  struct Arm {
    const char* joint;
    const char* name;
    double r, g, b;
  };
  static constexpr Arm kArms[] = {{"L_SHOULDER_P", "L shoulder pitch", 0.1, 0.3, 0.9},
                                  {"L_ELBOW_P", "L elbow pitch", 0.1, 0.7, 0.7},
                                  {"R_SHOULDER_P", "R shoulder pitch", 0.85, 0.1, 0.1},
                                  {"R_ELBOW_P", "R elbow pitch", 0.9, 0.5, 0.1}};
  PlotPanel p;
  p.title = "arm joint angles (commanded) [deg]";
  for (const Arm& a : kArms) {
    const common::Result<std::size_t> j = model.findJoint(a.joint);
    if (!j.ok()) continue;
    PlotCurve c = curve(a.name, a.r, a.g, a.b, rows.size());
    for (const TrajRow& r : rows) add(c, r.c.jointTarget(static_cast<int>(j.value())) * kDegPerRad);
    p.curves.push_back(std::move(c));
  }
  return p;
}

}  // namespace

PlotRange panelRange(const PlotPanel& panel, double minSpan) {
  double lo = 1e300, hi = -1e300;
  for (const PlotCurve& c : panel.curves) {
    for (std::size_t i = 0; i < c.v.size(); ++i) {
      if (c.valid[i] == 0 || !std::isfinite(c.v[i])) continue;
      if (c.nearBandOnly && !nearBand(panel.band, i, c.v[i])) continue;
      lo = std::min(lo, c.v[i]);
      hi = std::max(hi, c.v[i]);
    }
  }
  for (std::size_t i = 0; i < panel.band.valid.size(); ++i) {
    if (panel.band.valid[i] == 0) continue;
    lo = std::min(lo, panel.band.lo[i]);
    hi = std::max(hi, panel.band.hi[i]);
  }
  if (!(lo <= hi)) lo = hi = 0.0;  // nothing to show
  if (hi - lo < minSpan) {
    const double mid = 0.5 * (lo + hi);
    lo = mid - 0.5 * minSpan;
    hi = mid + 0.5 * minSpan;
  }
  const double margin = kRangeMargin * (hi - lo);
  return {lo - margin, hi + margin};
}

std::size_t samplesOffRange(const PlotCurve& curve, const PlotRange& range) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < curve.v.size(); ++i) {
    if (curve.valid[i] != 0 && !(curve.v[i] >= range.lo && curve.v[i] <= range.hi)) ++n;
  }
  return n;
}

std::vector<double> niceTicks(double lo, double hi, int maxTicks) {
  std::vector<double> ticks;
  if (!(hi > lo) || maxTicks < 2 || !std::isfinite(hi - lo)) return ticks;
  const double raw = (hi - lo) / (maxTicks - 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * decade;
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= raw) {
      step = m * decade;
      break;
    }
  }
  for (double k = std::ceil(lo / step); k * step <= hi + 1e-9 * step; k += 1.0) {
    const double t = k * step;
    ticks.push_back(std::fabs(t) < 1e-9 * step ? 0.0 : t);  // no "-0"
  }
  return ticks;
}

PlotData figure6Data(const control::RobotModel& model, const std::vector<TrajRow>& rows) {
  PlotData d;
  if (rows.empty()) return d;
  const std::int64_t t0 = rows.front().c.timeUs;
  for (const TrajRow& r : rows) {
    d.t_s.push_back(1e-6 * static_cast<double>(r.c.timeUs - t0));
    d.held.push_back(r.c.heldObject >= 0 ? 1 : 0);
  }
  d.panels.push_back(zmpPanel(model, rows, 0));
  d.panels.push_back(zmpPanel(model, rows, 1));
  d.panels.push_back(tiltAndBalancerPanel(rows));
  d.panels.push_back(handForcePanel(rows));
  d.panels.push_back(armPanel(model, rows));
  return d;
}

}  // namespace namo::sim_host
