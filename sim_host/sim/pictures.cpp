#include "sim_host/sim/pictures.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "port/host/render.hpp"  // writePng
#include "sim_host/sim/plot_series.hpp"

namespace namo::sim_host {

using geometry::Pose2;
using geometry::Vec2;
using port::host::drawFittedText;
using port::host::fittedFontSize;

namespace {

void drawPolygon(cairo_t* cr, const std::vector<Vec2>& pts, const auto& X, const auto& Y) {
  if (pts.empty()) return;
  cairo_move_to(cr, X(pts[0].x), Y(pts[0].y));
  for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr, X(pts[i].x), Y(pts[i].y));
  cairo_close_path(cr);
}

// The scene picture's view: the scene's bounds at a fixed size, centred in
// an image wide enough for its title.
struct SceneView {
  const planner::Scene& scene;
  double scale = 1.0;       // [px/m]
  double left = 20.0;       // [px] of bounds.min.x
  int width = 0, height = 0;
  static constexpr double kTop = 56.0;  // the title's two lines above the scene [px]
  [[nodiscard]] double X(double x) const { return left + (x - scene.bounds.min.x) * scale; }
  [[nodiscard]] double Y(double y) const { return kTop + (scene.bounds.max.y - y) * scale; }
};

SceneView sceneView(const planner::Scene& scene) {
  SceneView v{scene};
  const double sx = scene.bounds.max.x - scene.bounds.min.x;
  const double sy = scene.bounds.max.y - scene.bounds.min.y;
  v.scale = 900.0 / std::max(sx, sy);
  v.width = std::max(640, static_cast<int>(sx * v.scale) + 40);
  v.height = static_cast<int>(sy * v.scale + SceneView::kTop) + 20;
  v.left = 0.5 * (v.width - sx * v.scale);
  return v;
}

void drawPolyline(cairo_t* cr, const SceneView& v, const Pose2* p, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    if (k == 0) cairo_move_to(cr, v.X(p[k].x), v.Y(p[k].y));
    else cairo_line_to(cr, v.X(p[k].x), v.Y(p[k].y));
  }
}

// A movable object: start dashed, end (finalMotion) filled, with its id.
void drawMovable(cairo_t* cr, const SceneView& v, const planner::SceneObject& o, const Pose2& finalMotion) {
  const auto X = [&v](double x) { return v.X(x); };
  const auto Y = [&v](double y) { return v.Y(y); };
  std::vector<Vec2> start(o.footprint.begin(), o.footprint.end());
  const double dash[] = {6.0, 4.0};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 1.5);
  drawPolygon(cr, start, X, Y);
  cairo_set_source_rgb(cr, 0.8, 0.5, 0.1);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  std::vector<Vec2> end;
  for (const Vec2& p : start) end.push_back(finalMotion.apply(p));
  drawPolygon(cr, end, X, Y);
  cairo_set_source_rgba(cr, 0.95, 0.7, 0.3, 0.6);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.35, 0.05);
  cairo_stroke(cr);
  Vec2 c;
  for (const Vec2& p : end) c = c + p;
  c = c * (1.0 / static_cast<double>(std::max<std::size_t>(1, end.size())));
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 12);
  cairo_move_to(cr, v.X(c.x) - 15, v.Y(c.y) + 4);
  cairo_show_text(cr, o.id.text);
}

void drawObjects(cairo_t* cr, const SceneView& v, const std::vector<Pose2>& finalMotion) {
  const planner::Scene& scene = v.scene;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 2.0);
  cairo_rectangle(cr, v.X(scene.bounds.min.x), v.Y(scene.bounds.max.y),
                  (scene.bounds.max.x - scene.bounds.min.x) * v.scale,
                  (scene.bounds.max.y - scene.bounds.min.y) * v.scale);
  cairo_stroke(cr);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const planner::SceneObject& o = scene.objects[i];
    if (o.movable) {
      drawMovable(cr, v, o, i < finalMotion.size() ? finalMotion[i] : Pose2{});
      continue;
    }
    std::vector<Vec2> fp(o.footprint.begin(), o.footprint.end());
    drawPolygon(cr, fp, [&v](double x) { return v.X(x); }, [&v](double y) { return v.Y(y); });
    cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
    cairo_fill(cr);
  }
}

// The plan (the last one made): navigate blue, manipulate red, contacts.
void drawPlan(cairo_t* cr, const SceneView& v, const planner::Plan& plan) {
  for (const planner::PlanStep& s : plan.steps) {
    const bool walk = s.type == planner::StepType::kNavigate;
    if (walk) cairo_set_source_rgba(cr, 0.1, 0.3, 0.9, 0.7);
    else cairo_set_source_rgba(cr, 0.9, 0.1, 0.1, 0.8);
    cairo_set_line_width(cr, walk ? 2.0 : 4.0);
    drawPolyline(cr, v, plan.poses.data() + s.firstPose, s.poseCount);
    cairo_stroke(cr);
    for (int k = 0; k < s.contactCount; ++k) {
      cairo_arc(cr, v.X(s.contacts[k].x), v.Y(s.contacts[k].y), 4, 0, 2 * common::kPi);
      cairo_set_source_rgb(cr, 0.9, 0.1, 0.1);
      cairo_fill(cr);
    }
  }
}

// Executed: the commanded robot (green) and, live, the true one (black); start and goal.
void drawExecuted(cairo_t* cr, const SceneView& v, const std::vector<TrajRow>& rows, bool live) {
  for (int pass = 0; pass < (live ? 2 : 1); ++pass) {
    cairo_set_line_width(cr, 1.0);
    if (pass == 0) cairo_set_source_rgb(cr, 0.1, 0.6, 0.1);
    else cairo_set_source_rgb(cr, 0, 0, 0);
    for (std::size_t i = 0; i < rows.size(); i += 10) {
      const Pose2 p = pass == 0 ? rows[i].commandedRobot() : rows[i].trueRobot;
      if (i == 0) cairo_move_to(cr, v.X(p.x), v.Y(p.y));
      else cairo_line_to(cr, v.X(p.x), v.Y(p.y));
    }
    cairo_stroke(cr);
  }
  const planner::Scene& scene = v.scene;
  cairo_set_source_rgb(cr, 0.1, 0.6, 0.1);
  cairo_arc(cr, v.X(scene.robot.start.x), v.Y(scene.robot.start.y), scene.robot.radius * v.scale, 0, 2 * common::kPi);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.8, 0.0, 0.6);
  cairo_arc(cr, v.X(scene.goal.x), v.Y(scene.goal.y), std::max(4.0, scene.goalTolerance * v.scale), 0,
            2 * common::kPi);
  cairo_fill(cr);
}

}  // namespace

// The scene with the plan(s) and the executed traces (paper Figure 4b),
// titled in two lines that fit the image.
bool writeScenePicture(const std::string& path, const planner::Scene& scene, const planner::Plan& plan,
                       const std::vector<TrajRow>& rows, const std::vector<Pose2>& finalMotion, bool live) {
  const SceneView v = sceneView(scene);
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, v.width, v.height);
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  drawObjects(cr, v, finalMotion);
  drawPlan(cr, v, plan);
  drawExecuted(cr, v, rows, live);
  const double textW = v.width - 40.0;
  cairo_set_source_rgb(cr, 0, 0, 0);
  drawFittedText(cr, 20, 22, std::string(scene.name.text) + ": plan and execution", 15, textW);
  drawFittedText(cr, 20, 42,
                 std::string("plan: walk blue, manipulate red (contacts dots); executed COM: commanded green") +
                     (live ? ", true black" : "") + "; objects: start dashed, end filled; goal magenta",
                 12, textW);
  std::string error;
  const bool ok = port::host::writePng(surf, path, error);
  cairo_destroy(cr);
  cairo_surface_destroy(surf);
  return ok;
}

namespace {

// Plots.png's layout [px].
constexpr int kPlotWidth = 1400;
constexpr double kLeft = 70.0, kRight = 20.0;
constexpr double kHeaderH = 48.0;   // the image's title and key
constexpr double kPanelH = 200.0;   // a panel: title line, plot, tick labels
constexpr double kPlotH = 140.0;

// One panel's plot area and its scales.
struct Frame {
  double left, top, width, height;
  double t1;  // [s] at the right edge (the left is 0)
  PlotRange y;
  [[nodiscard]] double X(double t) const { return left + width * t / t1; }
  [[nodiscard]] double Y(double v) const { return top + height * (y.hi - v) / (y.hi - y.lo); }
};

// Decimals enough to tell ticks `step` apart.
int decimalsFor(const std::vector<double>& ticks) {
  if (ticks.size() < 2) return 2;
  return std::max(0, static_cast<int>(-std::floor(std::log10(ticks[1] - ticks[0]) + 1e-9)));
}

void drawAxes(cairo_t* cr, const Frame& f) {
  char buf[32];
  cairo_set_line_width(cr, 1.0);
  const std::vector<double> yTicks = niceTicks(f.y.lo, f.y.hi, 6);
  const int yDecimals = decimalsFor(yTicks);
  for (const double v : yTicks) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, f.left, f.Y(v));
    cairo_line_to(cr, f.left + f.width, f.Y(v));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    std::snprintf(buf, sizeof buf, "%.*f", yDecimals, v);
    drawFittedText(cr, f.left - 6, f.Y(v) + 4, buf, 11, kLeft - 10, true);
  }
  const std::vector<double> tTicks = niceTicks(0.0, f.t1, 16);
  const int tDecimals = decimalsFor(tTicks);
  for (const double t : tTicks) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, f.X(t), f.top + f.height);
    cairo_line_to(cr, f.X(t), f.top + f.height + 4);
    cairo_stroke(cr);
    std::snprintf(buf, sizeof buf, "%.*f", tDecimals, t);
    cairo_text_extents_t ext;
    cairo_set_font_size(cr, 11);
    cairo_text_extents(cr, buf, &ext);
    cairo_move_to(cr, f.X(t) - ext.x_advance / 2, f.top + f.height + 16);
    cairo_show_text(cr, buf);
  }
  drawFittedText(cr, f.left - 18, f.top + f.height + 16, "t [s]", 11, kLeft - 22, true);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_rectangle(cr, f.left, f.top, f.width, f.height);
  cairo_stroke(cr);
}

// Calls f(first, last) for each stretch of ticks whose flag is set.
void forEachStretch(const std::vector<char>& flags, const auto& f) {
  for (std::size_t i = 0; i < flags.size(); ++i) {
    if (flags[i] == 0) continue;
    std::size_t j = i;
    while (j + 1 < flags.size() && flags[j + 1] != 0) ++j;
    f(i, j);
    i = j;
  }
}

// Light shading while an object is in the hands.
void drawHeld(cairo_t* cr, const Frame& f, const PlotData& d) {
  cairo_set_source_rgb(cr, 1.0, 0.95, 0.8);
  forEachStretch(d.held, [&](std::size_t i, std::size_t j) {
    cairo_rectangle(cr, f.X(d.t_s[i]), f.top, std::max(1.0, f.X(d.t_s[j]) - f.X(d.t_s[i])), f.height);
    cairo_fill(cr);
  });
}

// The support polygon: one filled strip per stretch of ticks with a foot down.
void drawBand(cairo_t* cr, const Frame& f, const std::vector<double>& t, const PlotBand& band) {
  cairo_set_source_rgba(cr, 0.45, 0.45, 0.45, 0.3);
  forEachStretch(band.valid, [&](std::size_t i, std::size_t j) {
    cairo_move_to(cr, f.X(t[i]), f.Y(band.hi[i]));
    for (std::size_t k = i + 1; k <= j; ++k) cairo_line_to(cr, f.X(t[k]), f.Y(band.hi[k]));
    for (std::size_t k = j + 1; k-- > i;) cairo_line_to(cr, f.X(t[k]), f.Y(band.lo[k]));
    cairo_close_path(cr);
    cairo_fill(cr);
  });
}

// A curve, broken where it has no value, clipped to the plot area.
void drawCurve(cairo_t* cr, const Frame& f, const std::vector<double>& t, const PlotCurve& c) {
  cairo_save(cr);
  cairo_rectangle(cr, f.left, f.top, f.width, f.height);
  cairo_clip(cr);
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_set_line_width(cr, c.nearBandOnly ? 1.0 : 1.6);
  bool pen = false;
  for (std::size_t i = 0; i < c.v.size(); ++i) {
    if (c.valid[i] == 0) {
      pen = false;
      continue;
    }
    if (pen) cairo_line_to(cr, f.X(t[i]), f.Y(c.v[i]));
    else cairo_move_to(cr, f.X(t[i]), f.Y(c.v[i]));
    pen = true;
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

// The key, right-aligned on the panel's title line; returns its width.
double drawKey(cairo_t* cr, const Frame& f, const PlotPanel& p, double maxWidth) {
  std::vector<std::string> names;
  for (const PlotCurve& c : p.curves) {
    const std::size_t off = c.nearBandOnly ? samplesOffRange(c, f.y) : 0;
    names.push_back(off == 0 ? c.name : c.name + " (" + std::to_string(off) + " off scale)");
  }
  if (!p.band.valid.empty()) names.emplace_back("support polygon");
  std::string all;
  for (const std::string& n : names) all += n + "          ";  // room for each swatch
  const double size = fittedFontSize(cr, all, maxWidth, 12);
  double x = f.left + f.width;
  const double y = f.top - 7;
  for (std::size_t k = names.size(); k-- > 0;) {
    x -= drawFittedText(cr, x, y, names[k], size, maxWidth, true) + 22;
    if (k < p.curves.size()) {
      cairo_set_source_rgb(cr, p.curves[k].r, p.curves[k].g, p.curves[k].b);
      cairo_rectangle(cr, x + 2, y - 5, 16, 2.5);
    } else {
      cairo_set_source_rgba(cr, 0.45, 0.45, 0.45, 0.3);
      cairo_rectangle(cr, x + 2, y - 9, 16, 10);
    }
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    x -= 10;
  }
  return f.left + f.width - x;
}

void drawPanel(cairo_t* cr, const Frame& f, const PlotData& d, const PlotPanel& p) {
  drawHeld(cr, f, d);
  drawAxes(cr, f);
  if (!p.band.valid.empty()) drawBand(cr, f, d.t_s, p.band);
  for (const PlotCurve& c : p.curves) drawCurve(cr, f, d.t_s, c);
  cairo_set_source_rgb(cr, 0, 0, 0);
  const double key = drawKey(cr, f, p, 0.6 * f.width);
  cairo_set_source_rgb(cr, 0, 0, 0);
  drawFittedText(cr, f.left, f.top - 7, p.title, 13, f.width - key - 16);
}

}  // namespace

// ZMP, COM, torso tilt, hand forces and arm angles against time (paper
// Figure 6), one panel each, every range fitted to its data.
bool writePlots(const std::string& path, const std::string& sceneName, const control::RobotModel& model,
                const std::vector<TrajRow>& rows) {
  const PlotData d = figure6Data(model, rows);
  if (d.t_s.empty()) return true;
  const int h = static_cast<int>(kHeaderH + kPanelH * static_cast<double>(d.panels.size()));
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, kPlotWidth, h);
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double plotW = kPlotWidth - kLeft - kRight;
  cairo_set_source_rgb(cr, 0, 0, 0);
  drawFittedText(cr, kLeft, 20, sceneName + ": balance and arms against time (after Stilman et al. 2007, Figure 6)",
                 15, plotW);
  drawFittedText(cr, kLeft, 38,
                 "shaded: an object in the hands; ZMP and support polygon in the torso frame; measured ZMP drawn "
                 "only while the feet carry the robot",
                 11, plotW);
  for (std::size_t k = 0; k < d.panels.size(); ++k) {
    const double top = kHeaderH + kPanelH * static_cast<double>(k) + 26.0;
    const Frame f{kLeft, top, plotW, kPlotH, std::max(1.0, d.t_s.back()), panelRange(d.panels[k], 1e-3)};
    drawPanel(cr, f, d, d.panels[k]);
  }
  std::string error;
  const bool ok = port::host::writePng(surf, path, error);
  cairo_destroy(cr);
  cairo_surface_destroy(surf);
  return ok;
}

}  // namespace namo::sim_host
