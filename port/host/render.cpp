#include "port/host/render.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "core/common/dmath.hpp"
#include "core/geometry/hull.hpp"
#include "core/geometry/polygon.hpp"
#include "port/host/atomic_file.hpp"
#include "port/host/plan_io.hpp"

namespace namo::port::host {

using geometry::Pose2;
using geometry::Vec2;
using planner::Plan;
using planner::Scene;

namespace {

struct Rgb {
  double r, g, b;
};

// Distinguishable colours for movable objects (index order).
constexpr Rgb kPalette[] = {{0.90, 0.50, 0.10}, {0.20, 0.60, 0.20}, {0.60, 0.30, 0.70}, {0.85, 0.25, 0.35},
                            {0.10, 0.60, 0.70}, {0.75, 0.65, 0.10}, {0.45, 0.35, 0.20}, {0.95, 0.45, 0.65}};
constexpr Rgb kStatic{0.22, 0.22, 0.24};
constexpr Rgb kNavigate{0.15, 0.35, 0.85};
constexpr Rgb kManipulate{0.85, 0.20, 0.10};

class View {
 public:
  View(const Scene& s, const RenderOptions& o) : m_scale(o.pixelsPerMetre), m_y1(s.bounds.max.y) {
    m_x0 = s.bounds.min.x;
    m_top = o.title ? 28.0 : 0.0;
    m_width = (s.bounds.max.x - s.bounds.min.x) * m_scale + 2 * kMargin;
    m_height = (s.bounds.max.y - s.bounds.min.y) * m_scale + 2 * kMargin + m_top;
  }
  double x(double wx) const { return kMargin + (wx - m_x0) * m_scale; }
  double y(double wy) const { return m_top + kMargin + (m_y1 - wy) * m_scale; }
  double len(double metres) const { return metres * m_scale; }
  double width() const { return m_width; }
  double height() const { return m_height; }

 private:
  static constexpr double kMargin = 24.0;
  double m_scale;
  double m_y1;
  double m_x0 = 0.0;
  double m_top = 0.0;
  double m_width = 0.0;
  double m_height = 0.0;
};

using Hull = geometry::Polygon;

Hull hullOf(const planner::SceneObject& o) {
  Hull h;
  if (geometry::convexHull(o.footprint.data(), o.footprint.size(), h) != common::Status::kOk) {
    h.clear();
    for (const Vec2& p : o.footprint) (void)h.pushBack(p);
  }
  return h;
}

void polygonPath(cairo_t* cr, const View& v, const Hull& h) {
  cairo_new_path(cr);
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (i == 0) {
      cairo_move_to(cr, v.x(h[i].x), v.y(h[i].y));
    } else {
      cairo_line_to(cr, v.x(h[i].x), v.y(h[i].y));
    }
  }
  cairo_close_path(cr);
}

// Outline of hull (+) disc(r) for a ccw convex hull: offset edges joined by
// arcs around the vertices. Image y points down, so angles flip sign.
void cspacePath(cairo_t* cr, const View& v, const Hull& h, double r) {
  const std::size_t n = h.size();
  if (n < 3) return;
  cairo_new_path(cr);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 prev = h[(i + n - 1) % n];
    const Vec2 cur = h[i];
    const Vec2 next = h[(i + 1) % n];
    const Vec2 e0 = cur - prev;
    const Vec2 e1 = next - cur;
    // Outward normals of a ccw polygon: (dy, -dx).
    const double a0 = std::atan2(-e0.x, e0.y);
    double a1 = std::atan2(-e1.x, e1.y);
    while (a1 < a0) a1 += 2 * common::kPi;
    // World angle a is image angle -a; walking ccw in the world is cw on screen.
    cairo_arc_negative(cr, v.x(cur.x), v.y(cur.y), v.len(r), -a0, -a1);
  }
  cairo_close_path(cr);
}

void setColour(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

void label(cairo_t* cr, double x, double y, const char* text, double size) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text, &ext);
  cairo_move_to(cr, x - ext.width / 2 - ext.x_bearing, y - ext.height / 2 - ext.y_bearing);
  cairo_show_text(cr, text);
}

void robotDisc(cairo_t* cr, const View& v, const Pose2& p, double radius, Rgb c, bool filled) {
  cairo_new_path(cr);
  cairo_arc(cr, v.x(p.x), v.y(p.y), v.len(radius), 0, 2 * common::kPi);
  setColour(cr, c, filled ? 0.35 : 1.0);
  if (filled) cairo_fill_preserve(cr);
  setColour(cr, c);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  cairo_move_to(cr, v.x(p.x), v.y(p.y));
  cairo_line_to(cr, v.x(p.x + radius * std::cos(p.yaw)), v.y(p.y + radius * std::sin(p.yaw)));
  cairo_stroke(cr);
}

constexpr double kDash[] = {6.0, 4.0};

Rgb colourOf(const Scene& s, std::size_t i) {
  std::size_t k = 0;
  for (std::size_t j = 0; j < i; ++j) k += s.objects[j].movable ? 1 : 0;
  return s.objects[i].movable ? kPalette[k % (sizeof kPalette / sizeof kPalette[0])] : kStatic;
}

// Bounds and, dashed, where the torso centre may go.
void drawBounds(cairo_t* cr, const View& v, const Scene& s, const RenderOptions& o) {
  cairo_rectangle(cr, v.x(s.bounds.min.x), v.y(s.bounds.max.y), v.len(s.bounds.max.x - s.bounds.min.x),
                  v.len(s.bounds.max.y - s.bounds.min.y));
  setColour(cr, kStatic);
  cairo_set_line_width(cr, 3.0);
  cairo_stroke(cr);
  const double r = s.robot.radius;
  if (o.cspace && s.bounds.max.x - s.bounds.min.x > 2 * r && s.bounds.max.y - s.bounds.min.y > 2 * r) {
    cairo_rectangle(cr, v.x(s.bounds.min.x + r), v.y(s.bounds.max.y - r), v.len(s.bounds.max.x - s.bounds.min.x - 2 * r),
                    v.len(s.bounds.max.y - s.bounds.min.y - 2 * r));
    cairo_set_dash(cr, kDash, 2, 0);
    cairo_set_line_width(cr, 1.0);
    setColour(cr, kStatic, 0.5);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
}

// The objects, over their C-space outlines.
void drawObjects(cairo_t* cr, const View& v, const Scene& s, const Hull* hulls, const RenderOptions& o) {
  const std::size_t n = s.objects.size();
  if (o.cspace) {
    cairo_set_dash(cr, kDash, 2, 0);
    cairo_set_line_width(cr, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      cspacePath(cr, v, hulls[i], s.robot.radius);
      setColour(cr, colourOf(s, i), 0.6);
      cairo_stroke(cr);
    }
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Rgb c = colourOf(s, i);
    polygonPath(cr, v, hulls[i]);
    setColour(cr, c, s.objects[i].movable ? 0.55 : 1.0);
    cairo_fill_preserve(cr);
    setColour(cr, c);
    cairo_set_line_width(cr, s.objects[i].movable && s.objects[i].objectClass == planner::ObjectClass::kLarge ? 2.5 : 1.2);
    cairo_stroke(cr);
  }
}

// Where a manipulation leaves its object (dashed) and the displacement
// arrow; `hull` becomes the moved one.
void drawMoved(cairo_t* cr, const View& v, const Pose2* path, std::uint32_t poseCount, Hull& hull, Rgb colour) {
  const Pose2 motion = path[poseCount - 1].compose(path[0].inverse());
  Hull moved;
  if (geometry::transformPolygon(motion, hull, moved) != common::Status::kOk) return;
  const Vec2 c0 = geometry::centroid(hull);
  const Vec2 c1 = geometry::centroid(moved);
  hull = moved;
  polygonPath(cr, v, moved);
  setColour(cr, colour);
  cairo_set_dash(cr, kDash, 2, 0);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  // Displacement arrow, centroid to centroid.
  cairo_move_to(cr, v.x(c0.x), v.y(c0.y));
  cairo_line_to(cr, v.x(c1.x), v.y(c1.y));
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  const double ang = std::atan2(-(c1.y - c0.y), c1.x - c0.x);
  if (geometry::norm(c1 - c0) > 1e-6) {
    cairo_move_to(cr, v.x(c1.x), v.y(c1.y));
    cairo_line_to(cr, v.x(c1.x) - 9 * std::cos(ang - 0.4), v.y(c1.y) - 9 * std::sin(ang - 0.4));
    cairo_line_to(cr, v.x(c1.x) - 9 * std::cos(ang + 0.4), v.y(c1.y) - 9 * std::sin(ang + 0.4));
    cairo_close_path(cr);
    cairo_fill(cr);
  }
}

// Plan: paths, contacts, final object positions and displacements.
void drawPlan(cairo_t* cr, const View& v, const Scene& s, const Plan& plan, Hull* hulls) {
  const std::size_t n = s.objects.size();
  for (const planner::PlanStep& st : plan.steps) {
    if (st.firstPose + st.poseCount > plan.poses.size() || st.poseCount == 0) continue;
    const Pose2* path = plan.poses.data() + st.firstPose;
    const bool manip = st.type == planner::StepType::kManipulate;
    cairo_new_path(cr);
    for (std::uint32_t k = 0; k < st.poseCount; ++k) {
      if (k == 0) {
        cairo_move_to(cr, v.x(path[k].x), v.y(path[k].y));
      } else {
        cairo_line_to(cr, v.x(path[k].x), v.y(path[k].y));
      }
    }
    setColour(cr, manip ? kManipulate : kNavigate);
    cairo_set_line_width(cr, manip ? 3.0 : 2.0);
    cairo_stroke(cr);
    if (!manip || st.object < 0 || static_cast<std::size_t>(st.object) >= n) continue;
    const auto oi = static_cast<std::size_t>(st.object);
    for (std::uint8_t c = 0; c < st.contactCount && c < 2; ++c) {
      cairo_new_path(cr);
      cairo_arc(cr, v.x(st.contacts[c].x), v.y(st.contacts[c].y), 4.0, 0, 2 * common::kPi);
      cairo_set_source_rgb(cr, 0.9, 0.0, 0.0);
      cairo_fill(cr);
      cairo_move_to(cr, v.x(path[0].x), v.y(path[0].y));
      cairo_line_to(cr, v.x(st.contacts[c].x), v.y(st.contacts[c].y));
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
    }
    drawMoved(cr, v, path, st.poseCount, hulls[oi], colourOf(s, oi));
  }
}

// Object ids, start (filled) and goal (tolerance circle and a dot).
void drawMarks(cairo_t* cr, const View& v, const Scene& s, const RenderOptions& o) {
  if (o.labels) {
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      const Vec2 c = geometry::centroid(hullOf(s.objects[i]));
      cairo_set_source_rgb(cr, s.objects[i].movable ? 0.0 : 1.0, s.objects[i].movable ? 0.0 : 1.0,
                           s.objects[i].movable ? 0.0 : 1.0);
      label(cr, v.x(c.x), v.y(c.y), s.objects[i].id.text, 10.0);
    }
  }
  const double r = s.robot.radius;
  robotDisc(cr, v, s.robot.start, r, kNavigate, true);
  cairo_set_source_rgb(cr, 0.0, 0.55, 0.0);
  cairo_new_path(cr);
  cairo_arc(cr, v.x(s.goal.x), v.y(s.goal.y), v.len(r), 0, 2 * common::kPi);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  cairo_new_path(cr);
  cairo_arc(cr, v.x(s.goal.x), v.y(s.goal.y), std::fmax(2.0, v.len(s.goalTolerance)), 0, 2 * common::kPi);
  cairo_fill(cr);
  label(cr, v.x(s.goal.x), v.y(s.goal.y) - v.len(r) - 8, "goal", 11.0);
  cairo_set_source_rgb(cr, kNavigate.r, kNavigate.g, kNavigate.b);
  label(cr, v.x(s.robot.start.x), v.y(s.robot.start.y) - v.len(r) - 8, "start", 11.0);
}

// The scene's name and the plan's outcome, shrunk to the image's width.
void drawTitle(cairo_t* cr, const View& v, const Scene& s, const Plan* plan, const RenderOptions& o) {
  std::string t = s.name.text;
  if (plan) {
    t += std::string("  -  plan: ") + outcomeName(o.planOutcome);
    if (o.planOutcome == common::Status::kOk) {
      std::size_t manips = 0;
      for (const auto& st : plan->steps) manips += st.type == planner::StepType::kManipulate ? 1 : 0;
      t += ", " + std::to_string(plan->steps.size()) + " steps, " + std::to_string(manips) + " manipulations";
    }
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  (void)drawFittedText(cr, 24.0, 20.0, t, 14.0, v.width() - 48.0);
}

void draw(cairo_t* cr, const View& v, const Scene& s, const Plan* plan, const RenderOptions& o) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  drawBounds(cr, v, s, o);
  const std::size_t n = s.objects.size();
  auto hulls = std::make_unique<Hull[]>(n > 0 ? n : 1);
  for (std::size_t i = 0; i < n; ++i) hulls[i] = hullOf(s.objects[i]);
  drawObjects(cr, v, s, hulls.get(), o);
  if (plan && o.planOutcome == common::Status::kOk) drawPlan(cr, v, s, *plan, hulls.get());
  drawMarks(cr, v, s, o);
  if (o.title) drawTitle(cr, v, s, plan, o);
}

bool endsWith(const std::string& s, const char* suffix) {
  const std::string x = suffix;
  return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

}  // namespace

namespace {

cairo_status_t writeToAtomicFile(void* closure, const unsigned char* data, unsigned int length) {
  auto* f = static_cast<AtomicFile*>(closure);
  return f->write(std::string_view(reinterpret_cast<const char*>(data), length)) ? CAIRO_STATUS_SUCCESS
                                                                                 : CAIRO_STATUS_WRITE_ERROR;
}

}  // namespace

double fittedFontSize(cairo_t* cr, const std::string& text, double maxWidth, double size) {
  cairo_text_extents_t ext;
  for (;; size -= 0.5) {
    cairo_set_font_size(cr, size);
    cairo_text_extents(cr, text.c_str(), &ext);
    if (ext.x_advance <= maxWidth || size <= kMinFontSize) return size;
  }
}

double drawFittedText(cairo_t* cr, double x, double y, std::string text, double size, double maxWidth,
                      bool alignRight) {
  cairo_set_font_size(cr, fittedFontSize(cr, text, maxWidth, size));
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  while (ext.x_advance > maxWidth && text.size() > 3) {
    if (text.ends_with("...")) text.resize(text.size() - 3);
    // One UTF-8 character off (cairo refuses a cut one).
    while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) text.pop_back();
    if (!text.empty()) text.pop_back();
    text += "...";
    cairo_text_extents(cr, text.c_str(), &ext);
  }
  cairo_move_to(cr, alignRight ? x - ext.x_advance : x, y);
  cairo_show_text(cr, text.c_str());
  return ext.x_advance;
}

bool writePng(cairo_surface_t* surface, const std::string& path, std::string& error) {
  AtomicFile f;
  if (!f.open(path, error)) return false;
  const cairo_status_t st = cairo_surface_write_to_png_stream(surface, writeToAtomicFile, &f);
  if (st != CAIRO_STATUS_SUCCESS && st != CAIRO_STATUS_WRITE_ERROR) {
    error = path + ": " + cairo_status_to_string(st);
    return false;
  }
  return f.commit(error);
}

bool renderToFile(const Scene& scene, const Plan* plan, const std::string& path, std::string& error,
                  const RenderOptions& options) {
  const View view(scene, options);
  const bool svg = endsWith(path, ".svg");
  const bool png = endsWith(path, ".png");
  if (!svg && !png) {
    error = path + ": output must end in .svg or .png";
    return false;
  }
  // A PNG holds 4 bytes per pixel in memory: at most 8192 px a side (256 MiB).
  const double maxSide = svg ? 20000.0 : static_cast<double>(kMaxPngSide);
  if (!(view.width() > 0) || view.width() > maxSide || view.height() > maxSide) {
    error = path + ": a " + std::to_string(static_cast<long long>(view.width())) + " x " +
            std::to_string(static_cast<long long>(view.height())) + " px image is larger than " +
            std::to_string(static_cast<long long>(maxSide)) + " px a side (lower --scale)";
    return false;
  }
  AtomicFile out;
  if (!out.open(path, error)) return false;
  cairo_surface_t* surface =
      svg ? cairo_svg_surface_create_for_stream(writeToAtomicFile, &out, view.width(), view.height())
          : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(std::ceil(view.width())),
                                       static_cast<int>(std::ceil(view.height())));
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    error = path + ": " + cairo_status_to_string(cairo_surface_status(surface));
    cairo_surface_destroy(surface);
    return false;
  }
  cairo_t* cr = cairo_create(surface);
  draw(cr, view, scene, plan, options);
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  if (png && st == CAIRO_STATUS_SUCCESS) st = cairo_surface_write_to_png_stream(surface, writeToAtomicFile, &out);
  cairo_surface_finish(surface);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS && st != CAIRO_STATUS_WRITE_ERROR) {
    error = path + ": " + cairo_status_to_string(st);
    return false;
  }
  return out.commit(error);  // reports a write error with its cause
}

}  // namespace namo::port::host
