#include "sim_host/sim/pictures.hpp"

#include <cairo.h>

#include <algorithm>
#include <cstdio>
#include <functional>

#include "port/host/render.hpp"  // writePng

namespace namo::sim_host {

using geometry::Pose2;
using geometry::Vec2;

namespace {

void drawPolygon(cairo_t* cr, const std::vector<Vec2>& pts, const auto& X, const auto& Y) {
  if (pts.empty()) return;
  cairo_move_to(cr, X(pts[0].x), Y(pts[0].y));
  for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr, X(pts[i].x), Y(pts[i].y));
  cairo_close_path(cr);
}

}  // namespace

// The scene with the plan(s) and the executed traces (paper Figure 4b).
bool writeScenePicture(const std::string& path, const planner::Scene& scene, const planner::Plan& plan,
                       const std::vector<TrajRow>& rows, const std::vector<Pose2>& finalMotion, bool live) {
  const double sx = scene.bounds.max.x - scene.bounds.min.x;
  const double sy = scene.bounds.max.y - scene.bounds.min.y;
  const double scale = 900.0 / std::max(sx, sy);
  const int w = static_cast<int>(sx * scale) + 40;
  const int h = static_cast<int>(sy * scale) + 70;
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const auto X = [&](double x) { return 20.0 + (x - scene.bounds.min.x) * scale; };
  const auto Y = [&](double y) { return 50.0 + (scene.bounds.max.y - y) * scale; };
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 2.0);
  cairo_rectangle(cr, X(scene.bounds.min.x), Y(scene.bounds.max.y), sx * scale, sy * scale);
  cairo_stroke(cr);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const planner::SceneObject& o = scene.objects[i];
    std::vector<Vec2> start(o.footprint.begin(), o.footprint.end());
    if (!o.movable) {
      drawPolygon(cr, start, X, Y);
      cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
      cairo_fill(cr);
      continue;
    }
    // Start: dashed outline; end: filled.
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 1.5);
    drawPolygon(cr, start, X, Y);
    cairo_set_source_rgb(cr, 0.8, 0.5, 0.1);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    std::vector<Vec2> end;
    for (const Vec2& p : start) end.push_back(finalMotion[i].apply(p));
    drawPolygon(cr, end, X, Y);
    cairo_set_source_rgba(cr, 0.95, 0.7, 0.3, 0.6);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.6, 0.35, 0.05);
    cairo_stroke(cr);
    Vec2 c;
    for (const Vec2& p : end) c = c + p;
    c = c * (1.0 / static_cast<double>(end.size()));
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_font_size(cr, 12);
    cairo_move_to(cr, X(c.x) - 15, Y(c.y) + 4);
    cairo_show_text(cr, o.id.text);
  }
  // Plan (the last one made): navigate blue, manipulate red.
  for (const planner::PlanStep& s : plan.steps) {
    const Pose2* p = plan.poses.data() + s.firstPose;
    if (s.type == planner::StepType::kNavigate) {
      cairo_set_source_rgba(cr, 0.1, 0.3, 0.9, 0.7);
    } else {
      cairo_set_source_rgba(cr, 0.9, 0.1, 0.1, 0.8);
    }
    cairo_set_line_width(cr, s.type == planner::StepType::kNavigate ? 2.0 : 4.0);
    for (std::uint32_t k = 0; k < s.poseCount; ++k) {
      if (k == 0) cairo_move_to(cr, X(p[k].x), Y(p[k].y));
      else cairo_line_to(cr, X(p[k].x), Y(p[k].y));
    }
    cairo_stroke(cr);
    for (int k = 0; k < s.contactCount; ++k) {
      cairo_arc(cr, X(s.contacts[k].x), Y(s.contacts[k].y), 4, 0, 6.2832);
      cairo_set_source_rgb(cr, 0.9, 0.1, 0.1);
      cairo_fill(cr);
    }
  }
  // Executed: estimated torso (green) and, live, the true torso (black).
  for (int pass = 0; pass < (live ? 2 : 1); ++pass) {
    cairo_set_line_width(cr, 1.0);
    if (pass == 0) cairo_set_source_rgb(cr, 0.1, 0.6, 0.1);
    else cairo_set_source_rgb(cr, 0, 0, 0);
    bool first = true;
    for (std::size_t i = 0; i < rows.size(); i += 10) {
      const Pose2 p = pass == 0 ? rows[i].estimatedRobot() : rows[i].trueRobot;
      if (first) cairo_move_to(cr, X(p.x), Y(p.y));
      else cairo_line_to(cr, X(p.x), Y(p.y));
      first = false;
    }
    cairo_stroke(cr);
  }
  // Start and goal.
  cairo_set_source_rgb(cr, 0.1, 0.6, 0.1);
  cairo_arc(cr, X(scene.robot.start.x), Y(scene.robot.start.y), scene.robot.radius * scale, 0, 6.2832);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.8, 0.0, 0.6);
  cairo_arc(cr, X(scene.goal.x), Y(scene.goal.y), std::max(4.0, scene.goalTolerance * scale), 0, 6.2832);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 14);
  cairo_move_to(cr, 20, 20);
  cairo_show_text(cr, (std::string(scene.name.text) +
                       ": plan (blue walk, red manipulate), executed robot (COM) estimate (green) and true (black), "
                       "objects start (dashed) and end (filled)")
                          .c_str());
  std::string error;
  const bool ok = port::host::writePng(surf, path, error);
  cairo_destroy(cr);
  cairo_surface_destroy(surf);
  return ok;
}

// ZMP, COM and arm angles against time (paper Figure 6).
bool writePlots(const std::string& path, const control::RobotModel& model, const std::vector<TrajRow>& rows) {
  if (rows.empty()) return true;
  const int w = 1400;
  const int panelH = 260;
  const int panels = 3;
  const int h = panels * panelH + 40;
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const double t0 = 1e-6 * static_cast<double>(rows.front().c.timeUs);
  const double t1 = std::max(t0 + 1.0, 1e-6 * static_cast<double>(rows.back().c.timeUs));
  const double left = 70, right = 20;
  const auto X = [&](double t) { return left + (w - left - right) * (t - t0) / (t1 - t0); };
  struct Curve {
    const char* name;
    double r, g, b;
    std::function<double(const TrajRow&)> f;
  };
  const auto panel = [&](int k, const char* title, std::vector<Curve> curves) {
    const double top = 30 + k * panelH;
    const double bottom = top + panelH - 40;
    double lo = 1e18, hi = -1e18;
    for (const TrajRow& r : rows)
      for (const Curve& c : curves) {
        const double v = c.f(r);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    if (hi - lo < 1e-6) {
      hi += 0.5;
      lo -= 0.5;
    }
    const auto Y = [&](double v) { return bottom - (bottom - top) * (v - lo) / (hi - lo); };
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, left, top, w - left - right, bottom - top);
    cairo_stroke(cr);
    cairo_set_font_size(cr, 12);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, left, top - 6);
    cairo_show_text(cr, title);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g", hi);
    cairo_move_to(cr, 5, top + 10);
    cairo_show_text(cr, buf);
    std::snprintf(buf, sizeof buf, "%.3g", lo);
    cairo_move_to(cr, 5, bottom);
    cairo_show_text(cr, buf);
    double lx = left + 300;
    for (const Curve& c : curves) {
      cairo_set_source_rgb(cr, c.r, c.g, c.b);
      cairo_set_line_width(cr, 1.0);
      bool first = true;
      const std::size_t stride = std::max<std::size_t>(1, rows.size() / 4000);
      for (std::size_t i = 0; i < rows.size(); i += stride) {
        const double x = X(1e-6 * static_cast<double>(rows[i].c.timeUs));
        const double y = Y(c.f(rows[i]));
        if (first) cairo_move_to(cr, x, y);
        else cairo_line_to(cr, x, y);
        first = false;
      }
      cairo_stroke(cr);
      cairo_move_to(cr, lx, top - 6);
      cairo_show_text(cr, c.name);
      lx += 120;
    }
    std::snprintf(buf, sizeof buf, "time %.0f .. %.0f s", t0, t1);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, w - 200, bottom + 15);
    cairo_show_text(cr, buf);
  };
  // Lateral values in the torso frame make the sway visible whatever the heading.
  const auto lateral = [](const TrajRow& r, const Vec2& p) { return r.c.T_world_torso.inverse().apply(p).y; };
  panel(0, "lateral ZMP and COM in the torso frame [m]",
        {{"ZMP ref", 0.1, 0.6, 0.1, [&](const TrajRow& r) { return lateral(r, r.c.zmpReference_world); }},
         {"ZMP measured", 0.85, 0.1, 0.1, [&](const TrajRow& r) { return lateral(r, r.c.zmpMeasured_world); }},
         {"COM", 0.1, 0.2, 0.9, [&](const TrajRow& r) { return lateral(r, r.c.com_world); }}});
  panel(1, "balancer torso offset [m]",
        {{"x", 0.8, 0.2, 0.2, [](const TrajRow& r) { return r.c.balancerOffset_world.x; }},
         {"y", 0.2, 0.2, 0.8, [](const TrajRow& r) { return r.c.balancerOffset_world.y; }}});
  // Joints by their URDF names.
  const auto joint = [&model](const char* name) {
    const common::Result<std::size_t> i = model.findJoint(name);
    return static_cast<int>(i.valueOr(0));
  };
  const int rShoulder = joint("R_SHOULDER_P");
  const int rElbow = joint("R_ELBOW_P");
  const int lShoulder = joint("L_SHOULDER_P");
  const int lElbow = joint("L_ELBOW_P");
  const int waist = joint("WAIST_P");
  const int rKnee = joint("R_KNEE");
  const int lKnee = joint("L_KNEE");
  panel(2, "joint angles [rad]",
        {{"R shoulder P", 0.8, 0.1, 0.1, [=](const TrajRow& r) { return r.c.jointTarget(rShoulder); }},
         {"R elbow P", 0.9, 0.5, 0.1, [=](const TrajRow& r) { return r.c.jointTarget(rElbow); }},
         {"L shoulder P", 0.1, 0.3, 0.9, [=](const TrajRow& r) { return r.c.jointTarget(lShoulder); }},
         {"L elbow P", 0.1, 0.7, 0.7, [=](const TrajRow& r) { return r.c.jointTarget(lElbow); }},
         {"waist P", 0.3, 0.3, 0.3, [=](const TrajRow& r) { return r.c.jointTarget(waist); }},
         {"R knee", 0.6, 0.2, 0.6, [=](const TrajRow& r) { return r.c.jointTarget(rKnee); }},
         {"L knee", 0.2, 0.6, 0.2, [=](const TrajRow& r) { return r.c.jointTarget(lKnee); }}});
  std::string error;
  const bool ok = port::host::writePng(surf, path, error);
  cairo_destroy(cr);
  cairo_surface_destroy(surf);
  return ok;
}

}  // namespace namo::sim_host
