// `namo walk SCENE.json PLAN.json -o DIR`: the walking layer of a plan.
// Every navigate step is re-planned on the 41-action lattice (from where the
// robot actually stands), manipulate steps walk their straight path at
// constant yaw; footsteps, ZMP reference and the preview-control COM follow.
// Writes into DIR:
//   lattice_paths.csv  step,index,x,y,yaw,action   (action: 0..40, -1 start,
//                      -2 the final adjustment onto the plan's next pose)
//   footsteps.csv      segment,step,index,foot,x,y,yaw,t_land
//   walk.csv           one row per 5 ms tick: t, ZMP reference, model ZMP,
//                      COM, torso pose, lateral values used by the plot
//   hands.csv          fixed-hand targets of manipulate steps (0.1 s knots, 5 ms rows)
//   lattice.plan.json  the plan with its navigate paths replaced by the lattice
//                      paths (check it with namo check / namo_check.py)
//   walk.png           lateral torso, ZMP and feet against time (paper Fig. 6a)
// DIR is built in a temporary sibling and appears whole (an existing one is
// replaced only with --force, and only if it holds a walk.csv). The plan is
// checked first (core/planner/plan_check): one its own check rejects is
// refused. Exit: 0 all steps walked, 2 unreadable input, an unsolved or
// invalid plan, or an unwritable DIR, 3 a lattice query found no path, 4 a
// lattice budget or a capacity ran out, 5 an internal step failed.
#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/common/dmath.hpp"
#include "core/common/status.hpp"
#include "core/exec/walk_policy.hpp"
#include "core/locomotion/clearance.hpp"
#include "core/locomotion/footsteps.hpp"
#include "core/locomotion/hand_trajectory.hpp"
#include "core/locomotion/nav_lattice.hpp"
#include "core/locomotion/walk_generator.hpp"
#include "core/planner/plan_check.hpp"
#include "port/host/plan_io.hpp"
#include "port/host/render.hpp"
#include "port/host/scene_io.hpp"
#include "port/host/staged_dir.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {
namespace {

using geometry::Pose2;
using geometry::Vec2;
namespace loco = locomotion;

struct Segment {
  int step = 0;
  bool manipulate = false;
  common::Status latticeStatus = common::Status::kOk;
  std::size_t expansions = 0;
  std::vector<Pose2> lattice;       // navigate: the lattice path
  std::vector<int> actions;         // per lattice pose (first: -1)
  std::vector<Pose2> walkPath;      // what the feet follow
  std::unique_ptr<loco::WalkPlan> plan;
  std::vector<loco::WalkSample> samples;
  double t0 = 0.0;                  // start on the global clock [s]
  double maxMidSsError = 0.0;       // [m]
  std::vector<loco::HandPoint> handStart;
  std::unique_ptr<loco::FixedHandTrajectory> hands;
};

Pose2 relative(const Pose2& to, const Pose2& from) {  // T_to * T_from^-1
  return to.compose(from.inverse());
}

double lateralIn(const Pose2& frame, const Vec2& p) { return frame.inverse().apply(p).y; }

bool writePlot(const std::string& path, const std::vector<Segment>& segs, double footOffset) {
  double tEnd = 0.0;
  double yMin = -0.15;
  double yMax = 0.15;
  for (const Segment& s : segs) {
    if (!s.samples.empty()) tEnd = std::max(tEnd, s.t0 + s.samples.back().t);
  }
  if (tEnd <= 0.0) tEnd = 1.0;
  const int w = 1400;
  const int h = 520;
  const double left = 70, right = 20, top = 40, bottom = 50;
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const auto X = [&](double t) { return left + (w - left - right) * t / tEnd; };
  const auto Y = [&](double y) { return top + (h - top - bottom) * (yMax - y) / (yMax - yMin); };
  cairo_set_font_size(cr, 12);
  // Grid and labels.
  cairo_set_line_width(cr, 0.5);
  for (double y = -0.15; y <= 0.1501; y += 0.05) {
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, left, Y(y));
    cairo_line_to(cr, w - right, Y(y));
    cairo_stroke(cr);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", y);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, 15, Y(y) + 4);
    cairo_show_text(cr, buf);
  }
  const double tick = tEnd > 40 ? 5.0 : 1.0;
  for (double t = 0.0; t <= tEnd + 1e-9; t += tick) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, X(t), top);
    cairo_line_to(cr, X(t), h - bottom);
    cairo_stroke(cr);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", t);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, X(t) - 6, h - bottom + 18);
    cairo_show_text(cr, buf);
  }
  cairo_move_to(cr, w / 2.0 - 40, h - 10);
  cairo_show_text(cr, "time [s]");
  cairo_move_to(cr, left, 20);
  cairo_show_text(cr,
                  "lateral position in each segment's start frame [m]: feet (black), ZMP reference "
                  "(green), model ZMP (red), torso/COM (blue)");
  for (const Segment& s : segs) {
    if (s.samples.empty() || !s.plan) continue;
    const Pose2 frame = s.walkPath.front();
    // Segment boundary.
    cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
    cairo_set_line_width(cr, 1.0);
    cairo_move_to(cr, X(s.t0), top);
    cairo_line_to(cr, X(s.t0), h - bottom);
    cairo_stroke(cr);
    // Feet: a bar from touch-down to lift-off (next step of that foot's swing start).
    const auto& fs = s.plan->footsteps;
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 4.0);
    for (std::size_t i = 0; i < fs.size(); ++i) {
      double tOff = s.plan->duration;
      for (std::size_t j = i + 1; j < fs.size(); ++j) {
        if (fs[j].foot == fs[i].foot) {
          tOff = fs[j].tLand - 0.7;  // lift-off: a single support before it lands
          break;
        }
      }
      const double y = lateralIn(frame, fs[i].T_world_foot.position());
      cairo_move_to(cr, X(s.t0 + fs[i].tLand), Y(y));
      cairo_line_to(cr, X(s.t0 + std::max(tOff, fs[i].tLand)), Y(y));
      cairo_stroke(cr);
    }
    const auto curve = [&](double r, double g, double b, double width, auto value) {
      cairo_set_source_rgb(cr, r, g, b);
      cairo_set_line_width(cr, width);
      bool firstPoint = true;
      for (const loco::WalkSample& smp : s.samples) {
        const double x = X(s.t0 + smp.t);
        const double y = Y(value(smp));
        if (firstPoint) {
          cairo_move_to(cr, x, y);
          firstPoint = false;
        } else {
          cairo_line_to(cr, x, y);
        }
      }
      cairo_stroke(cr);
    };
    curve(0.1, 0.6, 0.1, 1.5, [&](const loco::WalkSample& m) { return lateralIn(frame, m.zmpReference_world); });
    curve(0.85, 0.1, 0.1, 1.0, [&](const loco::WalkSample& m) { return lateralIn(frame, m.zmpModel_world); });
    curve(0.1, 0.2, 0.9, 2.0, [&](const loco::WalkSample& m) { return lateralIn(frame, m.com_world); });
  }
  (void)footOffset;
  std::string error;
  const bool ok = port::host::writePng(surf, path, error);
  cairo_destroy(cr);
  cairo_surface_destroy(surf);
  return ok;
}

bool closeOk(std::FILE* f) {
  const bool ok = std::ferror(f) == 0;
  return std::fclose(f) == 0 && ok;
}

}  // namespace

void registerCommand_walk(CLI::App& app) {
  struct Args {
    std::string scene;
    std::string plan;
    std::string out = "walk_out";
    bool force = false;
    bool quiet = false;
    double navTolerance = 0.05;
    std::size_t budget = kDefaultWalkBudget;
    double weight = loco::NavSettings{}.heuristicWeight;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("walk", "lattice paths, footsteps, ZMP and COM of a plan");
  cmd->add_option("scene", args->scene, "scene file (*.scene.json)")->required();
  cmd->add_option("plan", args->plan, "plan file (*.plan.json)")->required();
  cmd->add_option("-o,--output,--out", args->out, "output directory (created whole once every file is written)");
  cmd->add_flag("--force", args->force, "replace an existing output directory");
  cmd->add_flag("-q,--quiet", args->quiet, "no per-step lines on stdout");
  cmd->add_option("--nav-tolerance", args->navTolerance, "lattice goal tolerance before a manipulation [m]")
      ->check(finiteIn(0.001, 1.0));
  cmd->add_option("--budget", args->budget, "lattice expansion budget per query")
      ->check(integerIn(1, kMaxWalkBudget));
  cmd->add_option("--weight", args->weight, "heuristic weight (1: A*)")->check(finiteIn(1.0, 100.0));
  describeExitCodes(cmd);
  cmd->callback([args] {
    auto scene = std::make_unique<planner::Scene>();
    std::string error;
    if (!port::host::loadSceneFile(args->scene, *scene, error)) {
      fail("walk", kExitBadInput, error);
      return;
    }
    auto plan = std::make_unique<planner::Plan>();
    port::host::PlanReadInfo planInfo;
    if (!port::host::loadPlanFile(args->plan, *scene, *plan, error, &planInfo)) {
      fail("walk", kExitBadInput, error);
      return;
    }
    if (planInfo.outcome != common::Status::kOk) {
      fail("walk", kExitBadInput,
           args->plan + ": the plan's status is " + port::host::outcomeName(planInfo.outcome) + ": nothing to walk");
      return;
    }
    {
      auto cws = std::make_unique<planner::PlanCheckWorkspace>();
      const planner::PlanCheckResult r = planner::checkPlan(*scene, *plan, *cws);
      if (!r.valid()) {
        fail("walk", kExitBadInput,
             args->plan + ": the plan does not check against the scene (namo check): " +
                 port::host::describePlanCheck(*scene, *plan, r));
        return;
      }
    }
    port::host::StagedDirectory staged;
    if (!staged.open(args->out, args->force, "walk.csv", error)) {
      fail("walk", kExitBadInput, "-o: " + error);
      return;
    }
    const auto say = [&](const char* format, auto... values) {
      if (!args->quiet) std::printf(format, values...);
    };

    auto gains = std::make_unique<loco::PreviewGains>();
    if (loco::computePreviewGains(loco::PreviewSettings{}, gains.get()) != common::Status::kOk) {
      fail("walk", kExitExecutionFailed, "the default preview gains failed (internal error)");
      return;
    }
    const loco::FootstepSettings footSettings;
    auto navWs = std::make_unique<loco::NavWorkspace>();
    auto result = std::make_unique<loco::NavResult>();
    auto walk = std::make_unique<exec::WalkResult>();
    auto obs = std::make_unique<loco::NavObstacles>();
    // Motion of every object since the scene start, as the plan moves them.
    std::vector<Pose2> motion(scene->objects.size());

    // The plan rewritten with lattice navigation paths.
    auto latticePlan = std::make_unique<planner::Plan>();
    latticePlan->stats = plan->stats;

    std::vector<Segment> segs;
    Pose2 robot = scene->robot.start;
    int exit = kExitOk;
    double clock = 0.0;
    for (std::size_t si = 0; si < plan->steps.size(); ++si) {
      const planner::PlanStep& step = plan->steps[si];
      const Pose2* poses = plan->poses.data() + step.firstPose;
      Segment seg;
      seg.step = static_cast<int>(si);
      seg.manipulate = step.type == planner::StepType::kManipulate;
      planner::PlanStep outStep = step;
      outStep.firstPose = static_cast<std::uint32_t>(latticePlan->poses.size());
      if (!seg.manipulate) {
        const bool last = si + 1 == plan->steps.size();
        if (exec::buildNavObstacles(*scene, motion.data(), -1, *obs) != common::Status::kOk) {
          fail("walk", kExitBudget, "step " + std::to_string(si) + ": the lattice obstacles exceed their capacity");
          return;
        }
        exec::WalkInput in;
        in.obstacles = obs.get();
        in.start_world = robot;
        in.target_world = poses[step.poseCount - 1];
        if (last) in.target_world = {scene->goal.x, scene->goal.y, scene->goalHasYaw ? scene->goalYaw : 0.0};
        in.robotRadius_m = scene->robot.radius;
        in.goalTolerance_m = last ? scene->goalTolerance : args->navTolerance;
        in.goalHasYaw = last ? scene->goalHasYaw : true;
        in.yawTolerance_rad = loco::NavQuery{}.yawTolerance;
        in.exactTarget = !last;
        exec::WalkSettings ws;
        ws.nav.clearanceMargin = 0.0;  // the check is exact: rule 2's limit itself is allowed
        ws.nav.expansionBudget = args->budget;
        ws.nav.heuristicWeight = args->weight;
        ws.retreat_m = 0.0;
        ws.preferredExtraClearance_m = 0.0;
        ws.escapeShrink_m = 0.0;
        exec::WalkWorkspace walkWs{*navWs, *result};
        const common::Status walkStatus = exec::solveWalk(in, ws, walkWs, *walk);
        seg.latticeStatus = walkStatus;
        seg.expansions = result->expansions;
        if (walkStatus != common::Status::kOk) {
          std::fprintf(stderr, "namo walk: step %zu navigate: lattice %s after %zu expansions%s\n", si,
                       common::toString(walkStatus), result->expansions,
                       walkStatus == common::Status::kBudgetExhausted ? " (--budget)" : "");
          exit = walkStatus == common::Status::kNoSolution ? kExitNoPlan : kExitBudget;
          break;
        }
        const loco::NavPath& lattice = result->path;
        for (std::size_t i = 0; i < walk->path_world.size(); ++i) {
          seg.walkPath.push_back(walk->path_world[i]);
          // The last pose beyond the lattice path is the final adjustment onto the plan's next pose.
          seg.actions.push_back(i == 0 ? -1 : (i < lattice.poses_world.size() ? lattice.actions[i - 1] : -2));
        }
        seg.lattice = seg.walkPath;
        if (walk->path_world.size() > lattice.poses_world.size() &&
            !loco::segmentClear(*obs, lattice.poses_world[lattice.poses_world.size() - 1].position(),
                                in.target_world.position(), scene->robot.radius - loco::kClearanceSlack_m)) {
          std::fprintf(stderr, "namo walk: step %zu navigate: the adjustment onto the plan pose is not clear\n", si);
        }
      } else {
        const Pose2 a = poses[0];
        const Pose2 b = poses[step.poseCount - 1];
        exec::WalkPath straight;
        if (exec::straightWalk(a, b.position() - a.position(), straight) != common::Status::kOk) {
          std::fprintf(stderr, "namo walk: step %zu manipulate: the path is too long to walk\n", si);
          exit = kExitBudget;
          break;
        }
        seg.walkPath.assign(straight.begin(), straight.end());
        seg.lattice = seg.walkPath;
        for (int c = 0; c < step.contactCount; ++c) {
          seg.handStart.push_back({step.contacts[c].x, step.contacts[c].y, step.contacts[c].z});
        }
        if (step.object >= 0) motion[step.object] = relative(b, a).compose(motion[step.object]);
      }
      bool posesFit = true;
      for (const Pose2& p : seg.lattice) posesFit = posesFit && latticePlan->poses.pushBack(p) == common::Status::kOk;
      if (!posesFit || seg.walkPath.size() > limits::kMaxNavPathPoses) {
        std::fprintf(stderr, "namo walk: step %zu: %zu walking poses exceed a capacity (limits::kMaxPlanPoses %zu, "
                     "kMaxNavPathPoses %zu)\n", si, seg.walkPath.size(), limits::kMaxPlanPoses,
                     limits::kMaxNavPathPoses);
        exit = kExitBudget;
        break;
      }
      outStep.poseCount = static_cast<std::uint32_t>(latticePlan->poses.size() - outStep.firstPose);
      (void)latticePlan->steps.pushBack(outStep);
      robot = seg.walkPath.back();

      // Footsteps and the preview-control walk.
      common::FixedVector<Pose2, limits::kMaxNavPathPoses> path;
      for (const Pose2& p : seg.walkPath) (void)path.pushBack(p);
      seg.plan = std::make_unique<loco::WalkPlan>();
      const common::Status fs = loco::planFootsteps(path, footSettings, seg.plan.get());
      if (fs != common::Status::kOk) {
        std::fprintf(stderr, "namo walk: step %zu: footsteps failed (%s)\n", si, common::toString(fs));
        exit = fs == common::Status::kCapacityExceeded ? kExitBudget : kExitExecutionFailed;
        break;
      }
      loco::WalkGenerator gen;
      if (gen.start(seg.plan.get(), gains.get()) != common::Status::kOk) {
        std::fprintf(stderr, "namo walk: step %zu: the walk generator refused the footsteps\n", si);
        exit = kExitExecutionFailed;
        break;
      }
      loco::WalkSample smp;
      std::size_t phase = 1;
      while (!gen.done()) {
        if (gen.tick(&smp) != common::Status::kOk) break;
        seg.samples.push_back(smp);
        const auto& phases = seg.plan->phases;
        while (phase + 1 < phases.size() && smp.t > phases[phase].tHoldEnd) ++phase;
        const double qd = 0.25 * (phases[phase].tHoldEnd - phases[phase].tHoldStart);
        if (phase + 1 < phases.size() && smp.t >= phases[phase].tHoldStart + qd &&
            smp.t <= phases[phase].tHoldEnd - qd) {
          seg.maxMidSsError =
              std::max(seg.maxMidSsError, geometry::norm(smp.zmpModel_world - smp.zmpReference_world));
        }
      }
      if (seg.manipulate && !seg.handStart.empty()) {
        std::vector<double> kt;
        std::vector<Pose2> kp;
        for (std::size_t i = 0; i < seg.samples.size(); i += 20) {
          kt.push_back(seg.samples[i].t);
          kp.push_back(seg.samples[i].T_world_torso);
        }
        seg.hands = std::make_unique<loco::FixedHandTrajectory>();
        if (kt.size() > limits::kMaxHandKnots) {
          std::fprintf(stderr, "namo walk: step %zu: a %.0f s carry needs %zu hand knots, more than the capacity of "
                       "%zu (limits::kMaxHandKnots)\n", si, seg.samples.back().t, kt.size(), limits::kMaxHandKnots);
          exit = kExitBudget;
          break;
        }
        if (seg.hands->build(kt.data(), kp.data(), kt.size(), seg.handStart.data(), seg.handStart.size()) !=
            common::Status::kOk) {
          seg.hands.reset();
        }
      }
      seg.t0 = clock;
      clock += seg.samples.empty() ? 0.0 : seg.samples.back().t + gains->dt;
      say("step %zu %s: %zu poses%s, %zu footsteps, %zu ticks, max mid-SS ZMP error %.4f m\n",
                  si, seg.manipulate ? "manipulate" : "navigate", seg.walkPath.size(),
                  seg.manipulate ? "" : (" (lattice, " + std::to_string(seg.expansions) + " expansions)").c_str(),
                  seg.plan->footsteps.size(), seg.samples.size(), seg.maxMidSsError);
      segs.push_back(std::move(seg));
    }

    const std::string dir = staged.path();
    std::vector<std::string> failed;
    const auto open = [&](const char* name) { return std::fopen((dir + name).c_str(), "w"); };
    const auto closed = [&](std::FILE* f, const char* name) {
      if (f == nullptr || !closeOk(f)) failed.emplace_back(name);
    };
    if (FILE* f = open("lattice_paths.csv")) {
      std::fprintf(f, "step,index,x,y,yaw,action\n");
      for (const Segment& s : segs) {
        if (s.manipulate) continue;
        for (std::size_t i = 0; i < s.lattice.size(); ++i) {
          std::fprintf(f, "%d,%zu,%.9g,%.9g,%.9g,%d\n", s.step, i, s.lattice[i].x, s.lattice[i].y,
                       s.lattice[i].yaw, s.actions[i]);
        }
      }
      closed(f, "lattice_paths.csv");
    } else {
      failed.emplace_back("lattice_paths.csv");
    }
    if (FILE* f = open("footsteps.csv")) {
      std::fprintf(f, "segment,step,index,foot,x,y,yaw,t_land\n");
      for (std::size_t k = 0; k < segs.size(); ++k) {
        const auto& fs = segs[k].plan->footsteps;
        for (std::size_t i = 0; i < fs.size(); ++i) {
          std::fprintf(f, "%zu,%d,%zu,%s,%.9g,%.9g,%.9g,%.6f\n", k, segs[k].step, i,
                       fs[i].foot == loco::Foot::kLeft ? "left" : "right", fs[i].T_world_foot.x,
                       fs[i].T_world_foot.y, fs[i].T_world_foot.yaw, segs[k].t0 + fs[i].tLand);
        }
      }
      closed(f, "footsteps.csv");
    } else {
      failed.emplace_back("footsteps.csv");
    }
    if (FILE* f = open("walk.csv")) {
      std::fprintf(f,
                   "segment,step,t,zmp_ref_x,zmp_ref_y,zmp_x,zmp_y,com_x,com_y,torso_x,torso_y,torso_yaw,"
                   "lateral_zmp_ref,lateral_zmp,lateral_com\n");
      for (std::size_t k = 0; k < segs.size(); ++k) {
        const Pose2 frame = segs[k].walkPath.front();
        for (const loco::WalkSample& m : segs[k].samples) {
          std::fprintf(f, "%zu,%d,%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", k,
                       segs[k].step, segs[k].t0 + m.t, m.zmpReference_world.x, m.zmpReference_world.y,
                       m.zmpModel_world.x, m.zmpModel_world.y, m.com_world.x, m.com_world.y, m.T_world_torso.x,
                       m.T_world_torso.y, m.T_world_torso.yaw, lateralIn(frame, m.zmpReference_world),
                       lateralIn(frame, m.zmpModel_world), lateralIn(frame, m.com_world));
        }
      }
      closed(f, "walk.csv");
    } else {
      failed.emplace_back("walk.csv");
    }
    if (FILE* f = open("hands.csv")) {
      std::fprintf(f, "segment,step,t,hand,x,y,z\n");
      for (std::size_t k = 0; k < segs.size(); ++k) {
        if (!segs[k].hands) continue;
        for (const loco::WalkSample& m : segs[k].samples) {
          for (std::size_t hnd = 0; hnd < segs[k].hands->handCount(); ++hnd) {
            const loco::HandPoint p = segs[k].hands->position(hnd, m.t);
            std::fprintf(f, "%zu,%d,%.3f,%zu,%.6f,%.6f,%.6f\n", k, segs[k].step, segs[k].t0 + m.t, hnd, p.x, p.y,
                         p.z);
          }
        }
      }
      closed(f, "hands.csv");
    } else {
      failed.emplace_back("hands.csv");
    }
    if (!segs.empty() && !writePlot(dir + "walk.png", segs, footSettings.footOffset)) failed.emplace_back("walk.png");
    std::string latticeCheck;
    if (exit == kExitOk) {
      std::string err;
      if (!port::host::savePlanFile(dir + "lattice.plan.json", *scene, *latticePlan, common::Status::kOk, err)) {
        failed.emplace_back("lattice.plan.json");
      }
      auto cws = std::make_unique<planner::PlanCheckWorkspace>();
      const planner::PlanCheckResult r = planner::checkPlan(*scene, *latticePlan, *cws);
      latticeCheck = port::host::describePlanCheck(*scene, *latticePlan, r);
    }
    if (!failed.empty()) {
      std::string names;
      for (const std::string& n : failed) names += (names.empty() ? "" : ", ") + n;
      fail("walk", kExitBadInput, "could not write " + names + " (disk full or a file size limit?); " + args->out +
                                      " was left as it was");
      return;
    }
    if (!staged.commit(error)) {
      fail("walk", kExitBadInput, "-o: " + error);
      return;
    }
    const std::string shown = args->out + (args->out.back() == '/' ? "" : "/");
    if (!latticeCheck.empty()) say("lattice plan check: %s\n", latticeCheck.c_str());
    say("wrote %s{lattice_paths,footsteps,walk,hands}.csv, walk.png%s\n", shown.c_str(),
        exit == kExitOk ? ", lattice.plan.json" : "");
    setExitCode(exit);
  });
}

}  // namespace namo::sim_host
