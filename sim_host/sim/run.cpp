#include "sim_host/sim/run.hpp"

#if NAMO_HAVE_CAIRO
#include <cairo.h>
#endif

#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/exec/executive.hpp"
#include "firmware/main_loop.hpp"
#include "firmware/sim_plant.hpp"
#include "port/clock.hpp"
#include "port/host/plan_io.hpp"
#include "port/host/scene_io.hpp"
#include "port/host/trc_replay.hpp"
#include "port/host/trc_writer.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {
namespace {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Everything big, on the heap once (the firmware keeps the same statically).
struct Machine {
  exec::SeparatePlanningMemory<planner::NamoWorkspace100, locomotion::NavWorkspace> planning;
  exec::ExecWorkspace ws{planning};
  exec::Executive executive;
  firmware::SimPlant plant;
  exec::TrackingTemplates templates;
  planner::Scene scene;
};

class FileLog final : public port::LogSink {
 public:
  explicit FileLog(std::FILE* f) : m_f(f) {}
  void write(port::LogLevel level, std::int64_t timeUs, const char* line) override {
    if (m_f != nullptr) std::fprintf(m_f, "%.3f %s %s\n", 1e-6 * static_cast<double>(timeUs), port::toString(level), line);
  }

 private:
  std::FILE* m_f;
};

// Collects events and times planning and navigation on the wall clock.
class Recorder final : public exec::EventSink {
 public:
  void onEvent(const exec::Event& e) override {
    events.push_back(e);
    if (e.type == exec::EventType::kPlanBegin || e.type == exec::EventType::kNavBegin) t0 = Clock::now();
    if (e.type == exec::EventType::kPlanEnd) planS += secondsSince(t0);
    if (e.type == exec::EventType::kNavEnd) navS += secondsSince(t0);
  }
  std::vector<exec::Event> events;
  double planS = 0.0;
  double navS = 0.0;
  Clock::time_point t0 = Clock::now();
};

double quantize6(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return std::strtod(buf, nullptr);
}

// Rounds frames as the TRC file holds them and writes the file.
class TrcHook final : public firmware::FrameHook {
 public:
  double quantizeTime(double t) override { return quantize6(t); }
  void onFrame(perception::MarkerFrame* f) override {
    for (std::size_t i = 0; i < f->count; ++i) {
      if (!f->valid[i]) continue;
      f->markers[i].x = quantize6(f->markers[i].x);
      f->markers[i].y = quantize6(f->markers[i].y);
      f->markers[i].z = quantize6(f->markers[i].z);
    }
    if (writer != nullptr) (void)writer->write(*f);
  }
  port::host::TrcWriter* writer = nullptr;
};

// Sensors as the loop read them, one line per tick in hex floats (exact).
class RecordingRobotIo final : public port::RobotIo {
 public:
  RecordingRobotIo(port::RobotIo& inner, std::FILE* out) : m_inner(inner), m_out(out) {}
  Status read(port::RobotSensors* s) override {
    NAMO_TRY(m_inner.read(s));
    std::fprintf(m_out, "%" PRId64 " %zu", s->timeUs, s->jointCount);
    for (std::size_t i = 0; i < s->jointCount; ++i) std::fprintf(m_out, " %a", s->jointAngle[i]);
    for (int f = 0; f < 2; ++f)
      for (int k = 0; k < 3; ++k) std::fprintf(m_out, " %a", s->footForce[f][k]);
    for (int f = 0; f < 2; ++f)
      for (int k = 0; k < 2; ++k) std::fprintf(m_out, " %a", s->footZmp[f][k]);
    for (int f = 0; f < 2; ++f)
      for (int k = 0; k < 3; ++k) std::fprintf(m_out, " %a", s->handForce[f][k]);
    for (int k = 0; k < 3; ++k) std::fprintf(m_out, " %a", s->torsoPose[k]);
    std::fprintf(m_out, "\n");
    return Status::kOk;
  }
  Status write(const port::RobotCommand& c) override { return m_inner.write(c); }

 private:
  port::RobotIo& m_inner;
  std::FILE* m_out;
};

class PlaybackRobotIo final : public port::RobotIo {
 public:
  explicit PlaybackRobotIo(std::ifstream& in) : m_in(in) {}
  Status read(port::RobotSensors* s) override {
    std::string line;
    if (!std::getline(m_in, line)) return Status::kNotFound;
    std::istringstream is(line);
    *s = port::RobotSensors{};
    std::string tok;
    const auto num = [&](double* v) {
      is >> tok;
      *v = std::strtod(tok.c_str(), nullptr);
    };
    is >> s->timeUs >> s->jointCount;
    if (!is || s->jointCount > port::kMaxJoints) return Status::kParseError;
    for (std::size_t i = 0; i < s->jointCount; ++i) num(&s->jointAngle[i]);
    for (int f = 0; f < 2; ++f)
      for (int k = 0; k < 3; ++k) num(&s->footForce[f][k]);
    for (int f = 0; f < 2; ++f)
      for (int k = 0; k < 2; ++k) num(&s->footZmp[f][k]);
    for (int f = 0; f < 2; ++f)
      for (int k = 0; k < 3; ++k) num(&s->handForce[f][k]);
    for (int k = 0; k < 3; ++k) num(&s->torsoPose[k]);
    return is ? Status::kOk : Status::kParseError;
  }
  Status write(const port::RobotCommand&) override { return Status::kOk; }

 private:
  std::ifstream& m_in;
};

// One trajectory row per tick (commands only: the same in replay).
struct TrajRow {
  exec::ExecCommand c;
  Pose2 trueTorso;            // live only
  Vec2 heldCentroid;          // live only (true)
  std::int32_t held = -1;
  Eigen::Vector3d handR = Eigen::Vector3d::Zero();  // live only (true)
  Eigen::Vector3d handL = Eigen::Vector3d::Zero();
};

class TrajectoryTap final : public firmware::SetpointSink {
 public:
  TrajectoryTap(firmware::SetpointSink* inner, firmware::SimPlant* plant) : m_inner(inner), m_plant(plant) {}
  void onCommand(const exec::ExecCommand& c) override {
    if (m_inner != nullptr) m_inner->onCommand(c);
    TrajRow r;
    r.c = c;
    if (m_plant != nullptr) {
      r.trueTorso = m_plant->trueTorso();
      r.held = m_plant->heldObject();
      r.handR = m_plant->hand(0);
      r.handL = m_plant->hand(1);
      if (r.held >= 0) r.heldCentroid = m_plant->objectCentroid(static_cast<std::size_t>(r.held));
    }
    rows.push_back(r);
  }
  std::vector<TrajRow> rows;

 private:
  firmware::SetpointSink* m_inner;
  firmware::SimPlant* m_plant;
};

void writeTrajectoryCsv(const std::string& path, const std::vector<TrajRow>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return;
  std::fprintf(f,
               "t,phase,step,torso_x,torso_y,torso_yaw,odom_x,odom_y,odom_yaw,com_x,com_y,zmp_ref_x,zmp_ref_y,"
               "zmp_model_x,zmp_model_y,zmp_meas_x,zmp_meas_y,bal_x,bal_y,lfoot_x,lfoot_y,rfoot_x,rfoot_y,"
               "hand_r_close,hand_l_close,held");
  for (int i = 0; i < 10; ++i) std::fprintf(f, ",qr%d", i);
  for (int i = 0; i < 7; ++i) std::fprintf(f, ",ql%d", i);
  std::fprintf(f, "\n");
  for (const TrajRow& r : rows) {
    const exec::ExecCommand& c = r.c;
    std::fprintf(f,
                 "%.3f,%s,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%."
                 "17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d",
                 1e-6 * static_cast<double>(c.timeUs), exec::toString(c.phase), static_cast<int>(c.step),
                 c.T_world_torso.x, c.T_world_torso.y, c.T_world_torso.yaw, c.T_odom_torso.x, c.T_odom_torso.y,
                 c.T_odom_torso.yaw, c.com_world.x, c.com_world.y, c.zmpReference_world.x, c.zmpReference_world.y,
                 c.zmpModel_world.x, c.zmpModel_world.y, c.zmpMeasured_world.x, c.zmpMeasured_world.y,
                 c.balancerOffset_world.x, c.balancerOffset_world.y, c.T_odom_foot[0].x, c.T_odom_foot[0].y,
                 c.T_odom_foot[1].x, c.T_odom_foot[1].y, c.handClose[0], c.handClose[1], static_cast<int>(c.heldObject));
    for (int i = 0; i < 10; ++i) std::fprintf(f, ",%.17g", c.qRight(i));
    for (int i = 0; i < 7; ++i) std::fprintf(f, ",%.17g", c.qLeft(i));
    std::fprintf(f, "\n");
  }
  std::fclose(f);
}

void writeTruthCsv(const std::string& path, const std::vector<TrajRow>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return;
  std::fprintf(f, "t,true_x,true_y,true_yaw,est_x,est_y,est_yaw,held,held_cx,held_cy,hand_r_x,hand_r_y,hand_r_z,"
                  "hand_l_x,hand_l_y,hand_l_z,close_r\n");
  for (std::size_t i = 0; i < rows.size(); i += 4) {
    const TrajRow& r = rows[i];
    std::fprintf(f, "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%.6f,%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f\n",
                 1e-6 * static_cast<double>(r.c.timeUs), r.trueTorso.x, r.trueTorso.y, r.trueTorso.yaw,
                 r.c.T_world_torso.x, r.c.T_world_torso.y, r.c.T_world_torso.yaw, r.held, r.heldCentroid.x,
                 r.heldCentroid.y, r.handR.x(), r.handR.y(), r.handR.z(), r.handL.x(), r.handL.y(), r.handL.z(),
                 r.c.handClose[0]);
  }
  std::fclose(f);
}

void writeEventsCsv(const std::string& path, const std::vector<exec::Event>& events, const planner::Scene& scene) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return;
  std::fprintf(f, "t,event,status,step,object,value,a,b,c\n");
  for (const exec::Event& e : events) {
    const char* obj = e.object >= 0 && static_cast<std::size_t>(e.object) < scene.objects.size()
                          ? scene.objects[static_cast<std::size_t>(e.object)].id.text
                          : "";
    std::fprintf(f, "%.3f,%s,%s,%d,%s,%d,%.17g,%.17g,%.17g\n", 1e-6 * static_cast<double>(e.timeUs),
                 exec::toString(e.type), common::toString(e.status), static_cast<int>(e.step), obj,
                 static_cast<int>(e.value), e.a, e.b, e.c);
  }
  std::fclose(f);
}

// --- pictures ----------------------------------------------------------------
// Only in builds with cairo (NAMO_HAVE_CAIRO, set by sim_host/CMakeLists.txt):
// cross builds (aarch64) write every other file and say they skip these.
constexpr bool kPicturesAvailable = NAMO_HAVE_CAIRO != 0;
#if NAMO_HAVE_CAIRO

void drawPolygon(cairo_t* cr, const std::vector<Vec2>& pts, const auto& X, const auto& Y) {
  if (pts.empty()) return;
  cairo_move_to(cr, X(pts[0].x), Y(pts[0].y));
  for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr, X(pts[i].x), Y(pts[i].y));
  cairo_close_path(cr);
}

// The scene with the plan(s) and the executed traces (paper Figure 4b).
void writeScenePicture(const std::string& path, const planner::Scene& scene, const planner::Plan& plan,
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
      const Pose2 p = pass == 0 ? rows[i].c.T_world_torso : rows[i].trueTorso;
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
                       ": plan (blue walk, red manipulate), executed torso estimate (green), true torso (black), "
                       "objects start (dashed) and end (filled)")
                          .c_str());
  cairo_surface_write_to_png(surf, path.c_str());
  cairo_destroy(cr);
  cairo_surface_destroy(surf);
}

// ZMP, COM and arm angles against time (paper Figure 6).
void writePlots(const std::string& path, const std::vector<TrajRow>& rows) {
  if (rows.empty()) return;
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
  panel(2, "arm angles [rad]",
        {{"R shoulder P", 0.8, 0.1, 0.1, [](const TrajRow& r) { return r.c.qRight(3); }},
         {"R elbow P", 0.9, 0.5, 0.1, [](const TrajRow& r) { return r.c.qRight(6); }},
         {"L shoulder P", 0.1, 0.3, 0.9, [](const TrajRow& r) { return r.c.qLeft(0); }},
         {"L elbow P", 0.1, 0.7, 0.7, [](const TrajRow& r) { return r.c.qLeft(3); }},
         {"waist P", 0.3, 0.3, 0.3, [](const TrajRow& r) { return r.c.qRight(1); }}});
  cairo_surface_write_to_png(surf, path.c_str());
  cairo_destroy(cr);
  cairo_surface_destroy(surf);
}
#endif  // NAMO_HAVE_CAIRO

bool readFile(const std::string& path, std::string* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  *out = ss.str();
  return true;
}

firmware::SimFault parseFault(const std::string& s) {
  if (s == "slip") return firmware::SimFault::kSlip;
  if (s == "occlude") return firmware::SimFault::kOcclude;
  if (s == "swap") return firmware::SimFault::kSwap;
  return firmware::SimFault::kNone;
}

std::string movedList(const planner::Scene& scene, std::uint64_t mask) {
  std::string s;
  for (std::size_t i = 0; i < scene.objects.size() && i < 64; ++i) {
    if ((mask >> i) & 1u) {
      if (!s.empty()) s += ",";
      s += scene.objects[i].id.text;
    }
  }
  return s.empty() ? "none" : s;
}

void progressLine(const exec::Executive& ex, std::int64_t nowUs, std::size_t steps) {
  std::fprintf(stderr, "\r[namo] t=%7.2f s  %-8s step %d/%zu  replans %d  ", 1e-6 * static_cast<double>(nowUs),
               exec::toString(ex.phase()), static_cast<int>(ex.result().stepsDone), steps,
               static_cast<int>(ex.result().replans));
  std::fflush(stderr);
}

}  // namespace

int runSimulation(const SimOptions& o, SimSummary* summary) {
  auto m = std::make_unique<Machine>();
  std::string error;
  if (!port::host::loadSceneFile(o.scenePath, m->scene, error)) {
    std::printf("unreadable input: %s\n", error.c_str());
    return kExitBadInput;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.runDir, ec);
  if (ec) {
    std::printf("cannot create %s: %s\n", o.runDir.c_str(), ec.message().c_str());
    return kExitBadInput;
  }
  const std::string dir = o.runDir + "/";
  std::filesystem::copy_file(o.scenePath, dir + "scene.json", std::filesystem::copy_options::overwrite_existing, ec);
  if (FILE* f = std::fopen((dir + "run.txt").c_str(), "w")) {
    std::fprintf(f, "seed %" PRIu64 "\nnoise %d\nfault %s\n", o.seed, o.noise ? 1 : 0, firmware::toString(o.fault));
    std::fclose(f);
  }
  if (firmware::generateTemplates(m->scene, o.seed, &m->templates) != Status::kOk) {
    std::printf("could not generate distinct marker templates for %zu objects\n", m->scene.objects.size());
    return kExitBadInput;
  }
  firmware::SimSettings ss;
  ss.seed = o.seed;
  ss.noise = o.noise;
  ss.fault = o.fault;
  if (m->plant.configure(m->scene, m->templates, ss) != Status::kOk) {
    std::printf("simulated plant: bad scene\n");
    return kExitBadInput;
  }
  // TRC recording.
  std::ofstream trc(dir + "run.trc", std::ios::binary);
  port::host::TrcWriter writer;
  port::host::TrcWriteSettings ws;
  ws.fileName = "run.trc";
  ws.units = "m";
  ws.decimals = 6;
  ws.numFrames = 0;
  for (std::size_t c = 0; c < m->plant.markerColumns(); ++c) {
    const std::int32_t b = m->plant.columnBody(c);
    std::string name = b == -2 ? "spurious" : (b == -1 ? "robot" : m->scene.objects[static_cast<std::size_t>(b)].id.text);
    name += "_" + std::to_string(c);
    ws.markerNames.push_back(name);
  }
  if (writer.begin(trc, ws) != Status::kOk) {
    std::printf("TRC writer refused the header\n");
    return kExitBadInput;
  }
  TrcHook hook;
  hook.writer = &writer;
  m->plant.setFrameHook(&hook);

  std::FILE* logFile = std::fopen((dir + "events.log").c_str(), "w");
  std::FILE* sensorFile = std::fopen((dir + "sensors.log").c_str(), "w");
  if (logFile == nullptr || sensorFile == nullptr) {
    std::printf("cannot write into %s\n", dir.c_str());
    return kExitBadInput;
  }
  FileLog log(logFile);
  Recorder recorder;
  firmware::LogEventSink events(log, &recorder);
  const exec::ExecSettings es;
  if (m->executive.configure(m->scene, m->templates, es, &m->ws, &events) != Status::kOk) {
    std::printf("executive: bad configuration\n");
    return kExitBadInput;
  }
  port::VirtualClock clock;
  RecordingRobotIo robot(m->plant, sensorFile);
  TrajectoryTap tap(&m->plant, &m->plant);
  firmware::LoopSettings ls;
  ls.maxTicks = static_cast<std::int64_t>(o.maxSimTime / 0.005);
  firmware::LoopPorts ports{clock, m->plant, robot, log, &m->executive, &tap};
  firmware::MainLoop loop(ls, ports);
  Status loopStatus = Status::kOk;
  std::int64_t lastProgress = -1;
  std::int64_t finishedTicks = 0;
  while (loop.stats().ticks < ls.maxTicks) {
    loopStatus = loop.tick();
    if (loopStatus != Status::kOk) break;
    if (o.progress && clock.nowUs() / 1000000 != lastProgress) {
      lastProgress = clock.nowUs() / 1000000;
      progressLine(m->executive, clock.nowUs(), m->executive.plan().steps.size());
    }
    if (m->executive.finished() && ++finishedTicks > ls.ticksAfterFinish) break;
  }
  if (o.progress) {
    progressLine(m->executive, clock.nowUs(), m->executive.plan().steps.size());
    std::fprintf(stderr, "\n");
  }
  std::fclose(sensorFile);
  std::fclose(logFile);
  trc.close();

  const exec::ExecResult& r = m->executive.result();
  std::string planError;
  // The last plan's outcome is its kPlanEnd event's status.
  Status planOutcome = Status::kNoSolution;
  for (const exec::Event& e : recorder.events) {
    if (e.type == exec::EventType::kPlanEnd) planOutcome = e.status;
  }
  (void)port::host::savePlanFile(dir + "plan.json", m->ws.planScene, m->executive.plan(), planOutcome, planError);
  writeTrajectoryCsv(dir + "trajectory.csv", tap.rows);
  writeTruthCsv(dir + "truth.csv", tap.rows);
  writeEventsCsv(dir + "events.csv", recorder.events, m->scene);
  const std::uint64_t hash = m->executive.hash();
  if (FILE* f = std::fopen((dir + "hash.txt").c_str(), "w")) {
    std::fprintf(f, "0x%016" PRIx64 "\n", hash);
    std::fclose(f);
  }
  const firmware::SimCollisions& col = m->plant.collisions();
  std::vector<Pose2> finalMotion;
  for (std::size_t i = 0; i < m->scene.objects.size(); ++i) finalMotion.push_back(m->plant.objectMotion(i));
  if (o.pictures) {
#if NAMO_HAVE_CAIRO
    writeScenePicture(dir + "scene.png", m->scene, m->executive.plan(), tap.rows, finalMotion, true);
    writePlots(dir + "plots.png", tap.rows);
#else
    std::printf("scene.png, plots.png not written: pictures are not available in this build (no cairo)\n");
#endif
  }
  const bool wrotePictures = o.pictures && kPicturesAvailable;
  SimSummary s;
  s.goalReached = r.phase == exec::Phase::kDone;
  // The goal in the true world, too.
  const double trueGoal = geometry::norm(m->plant.trueTorso().position() - m->scene.goal);
  if (trueGoal > m->scene.goalTolerance) s.goalReached = false;
  s.status = loopStatus != Status::kOk ? common::toString(loopStatus)
                                       : (r.phase == exec::Phase::kDone ? "done" : (r.phase == exec::Phase::kFailed
                                                                                        ? common::toString(r.status)
                                                                                        : "timeout"));
  s.moved = movedList(m->scene, r.movedMask);
  s.replans = r.replans;
  s.manipulations = r.manipulations;
  s.planTimeS = recorder.planS;
  s.navTimeS = recorder.navS;
  s.execTimeS = r.startUs >= 0 ? 1e-6 * static_cast<double>((r.endUs >= 0 ? r.endUs : clock.nowUs()) - r.startUs) : 0.0;
  s.robotCollisionTicks = col.robotTicks;
  s.objectCollisionTicks = col.objectTicks;
  s.minRobotClearance = col.minRobotClearance;
  s.hash = hash;
  if (o.fault != firmware::SimFault::kNone) {
    char buf[96];
    std::snprintf(buf, sizeof buf, " fault %s at %.2f s", firmware::toString(o.fault),
                  m->plant.faultUs() < 0 ? -1.0 : 1e-6 * static_cast<double>(m->plant.faultUs()));
    s.faultInfo = buf;
  }
  std::string firstHit;
  if (col.firstUs >= 0) {
    const char* what = col.firstObject >= 0 ? m->scene.objects[static_cast<std::size_t>(col.firstObject)].id.text
                                            : (col.firstObject == -1 ? "bounds" : "object-object");
    char buf[160];
    std::snprintf(buf, sizeof buf, " (first at %.2f s: %s, robot at %.2f, %.2f)",
                  1e-6 * static_cast<double>(col.firstUs), what, col.firstRobotX, col.firstRobotY);
    firstHit = buf;
  }
  char line[896];
  std::snprintf(line, sizeof line,
                "%s: goal %s (%s, true distance %.3f m); moved: %s; replans %d; planning %.3f s, navigation %.3f s, "
                "execution %.1f s; collisions robot %" PRId64 " object %" PRId64 " ticks%s%s",
                m->scene.name.text, s.goalReached ? "reached" : "NOT reached", s.status.c_str(), trueGoal,
                s.moved.c_str(), s.replans, s.planTimeS, s.navTimeS, s.execTimeS, col.robotTicks, col.objectTicks,
                firstHit.c_str(), s.faultInfo.c_str());
  if (FILE* f = std::fopen((dir + "result.txt").c_str(), "w")) {
    std::fprintf(f, "%s\n", line);
    std::fclose(f);
  }
  std::printf("wrote %s{plan.json,run.trc,events.log,events.csv,sensors.log,trajectory.csv,truth.csv,%shash.txt,"
              "result.txt}\n",
              dir.c_str(), wrotePictures ? "scene.png,plots.png," : "");
  std::printf("%s\n", line);
  if (summary != nullptr) *summary = s;
  return s.goalReached ? kExitOk : kExitFailure;
}

int runReplay(const std::string& runDir, bool progress, std::uint64_t* replayHash, std::uint64_t* liveHash) {
  const std::string dir = runDir + "/";
  auto m = std::make_unique<Machine>();
  std::string error;
  if (!port::host::loadSceneFile(dir + "scene.json", m->scene, error)) {
    std::printf("unreadable input: %s\n", error.c_str());
    return kExitBadInput;
  }
  std::string runText;
  std::string hashText;
  if (!readFile(dir + "run.txt", &runText) || !readFile(dir + "hash.txt", &hashText)) {
    std::printf("unreadable input: %s lacks run.txt or hash.txt\n", dir.c_str());
    return kExitBadInput;
  }
  std::uint64_t seed = 1;
  {
    std::istringstream is(runText);
    std::string key;
    while (is >> key) {
      if (key == "seed") is >> seed;
      else {
        std::string v;
        is >> v;
      }
    }
  }
  const std::uint64_t live = std::strtoull(hashText.c_str(), nullptr, 16);
  if (firmware::generateTemplates(m->scene, seed, &m->templates) != Status::kOk) {
    std::printf("templates: cannot regenerate\n");
    return kExitBadInput;
  }
  port::VirtualClock clock;
  FileLog log(nullptr);
  port::host::TrcReplaySource tracker;
  port::host::TrcReplaySettings rs;
  rs.log = &log;
  if (tracker.open(dir + "run.trc", rs) != Status::kOk) {
    std::printf("unreadable input: %srun.trc\n", dir.c_str());
    return kExitBadInput;
  }
  std::ifstream sensors(dir + "sensors.log");
  if (!sensors) {
    std::printf("unreadable input: %ssensors.log\n", dir.c_str());
    return kExitBadInput;
  }
  PlaybackRobotIo robot(sensors);
  Recorder recorder;
  const exec::ExecSettings es;
  if (m->executive.configure(m->scene, m->templates, es, &m->ws, &recorder) != Status::kOk) {
    std::printf("executive: bad configuration\n");
    return kExitBadInput;
  }
  TrajectoryTap tap(nullptr, nullptr);
  firmware::LoopSettings ls;
  firmware::LoopPorts ports{clock, tracker, robot, log, &m->executive, &tap};
  firmware::MainLoop loop(ls, ports);
  std::int64_t lastProgress = -1;
  for (;;) {
    const Status s = loop.tick();
    if (s == Status::kNotFound) break;  // the sensor log ended
    if (s != Status::kOk && !m->executive.finished()) {
      std::printf("replay stopped: %s\n", common::toString(s));
      break;
    }
    if (progress && clock.nowUs() / 1000000 != lastProgress) {
      lastProgress = clock.nowUs() / 1000000;
      progressLine(m->executive, clock.nowUs(), m->executive.plan().steps.size());
    }
  }
  if (progress) std::fprintf(stderr, "\n");
  std::filesystem::create_directories(dir + "replay");
  writeTrajectoryCsv(dir + "replay/trajectory.csv", tap.rows);
  writeEventsCsv(dir + "replay/events.csv", recorder.events, m->scene);
  const std::uint64_t h = m->executive.hash();
  if (replayHash != nullptr) *replayHash = h;
  if (liveHash != nullptr) *liveHash = live;
  const exec::ExecResult& r = m->executive.result();
  std::printf("replay of %s: %zu ticks, %zu events, phase %s, replans %d; hash 0x%016" PRIx64 " live 0x%016" PRIx64
              ": %s\n",
              runDir.c_str(), tap.rows.size(), recorder.events.size(), exec::toString(r.phase),
              static_cast<int>(r.replans), h, live, h == live ? "identical" : "DIFFERENT");
  return h == live ? kExitOk : kExitFailure;
}

firmware::SimFault parseFaultName(const std::string& s) { return parseFault(s); }

}  // namespace namo::sim_host
