#include "sim_host/sim/run.hpp"

#if NAMO_HAVE_CAIRO
#include "sim_host/sim/pictures.hpp"
#endif
#if NAMO_HAVE_MUJOCO
#include "sim_host/mujoco/filmstrip.hpp"
#include "sim_host/mujoco/mujoco_plant.hpp"
#endif

#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/exec/executive.hpp"
#include "firmware/main_loop.hpp"
#include "port/clock.hpp"
#include "port/host/atomic_file.hpp"
#include "port/host/plan_io.hpp"
#include "port/host/scene_io.hpp"
#include "port/host/staged_dir.hpp"
#include "port/host/trc_replay.hpp"
#include "port/host/trc_writer.hpp"
#include "sim_host/command.hpp"
#include "sim_host/plant/templates.hpp"
#include "sim_host/sim/run_dir.hpp"
#include "sim_host/sim/run_metrics.hpp"
#include "sim_host/sim/trajectory.hpp"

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
  KinematicPlant kinematic;
#if NAMO_HAVE_MUJOCO
  mujoco::MujocoPlant physics;
  mujoco::Filmstrip filmstrip;
#endif
  SimPlant* plant = &kinematic;
  SimTracker tracker;
  exec::TrackingTemplates templates;
  planner::Scene scene;
  // The scene's meshes (scene.meshes points at `meshes`, their vertices in
  // `extras`) and the executive's scratch for posing them.
  std::vector<port::host::ObjectExtras> extras;
  std::vector<planner::MeshView> meshes;
  std::unique_ptr<geometry::MeshWorkspace> meshWorkspace;
  control::LinkPoses checkPoses;  // scratch of the posture check
};

// Hands the loaded meshes to the scene and the executive's workspace.
void attachMeshes(Machine* m) {
  m->meshes = port::host::meshViews(m->extras);
  m->scene.meshes = m->meshes.data();
  if (exec::hasMeshes(m->scene)) {
    m->meshWorkspace = std::make_unique<geometry::MeshWorkspace>();
    m->ws.mesh = m->meshWorkspace.get();
  }
}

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
// Collects events and every walk's path (the workspace holds it when a
// walk begins), and times planning and navigation on the wall clock.
class Recorder final : public exec::EventSink {
 public:
  explicit Recorder(const exec::ExecWorkspace* ws = nullptr) : m_ws(ws) {}
  void onEvent(const exec::Event& e) override {
    events.push_back(e);
    if (e.type == exec::EventType::kPlanBegin || e.type == exec::EventType::kNavBegin) t0 = Clock::now();
    if (e.type == exec::EventType::kPlanEnd) planS += secondsSince(t0);
    if (e.type == exec::EventType::kNavEnd) navS += secondsSince(t0);
    if (e.type == exec::EventType::kWalkBegin && m_ws != nullptr) {
      const exec::WalkPath& p = m_ws->walkResult.path_world;
      walks.push_back({e.timeUs, e.step, std::vector<Pose2>(p.begin(), p.end())});
    }
    recordPlacements(e);
  }
  std::vector<exec::Event> events;
  std::vector<WalkRecord> walks;
  // Per scene object, where the plan of its last manipulation begun put it
  // (object -1: never manipulated). Needs `executive` (live runs).
  std::vector<PlannedPlacement> placements;
  const exec::Executive* executive = nullptr;
  double planS = 0.0;
  double navS = 0.0;
  Clock::time_point t0 = Clock::now();

 private:
  // A new plan's placements (from the estimates it was made on), taken up
  // step by step as its manipulations begin and end.
  void recordPlacements(const exec::Event& e) {
    if (executive == nullptr || m_ws == nullptr) return;
    const std::size_t n = executive->scene().objects.size();
    if (placements.size() != n) placements.assign(n, PlannedPlacement{});
    if (e.type == exec::EventType::kPlanEnd && e.status == Status::kOk) {
      std::vector<Pose2> estimates;
      for (std::size_t i = 0; i < n; ++i) estimates.push_back(executive->world().object(i).pose);
      m_planPlacements = planPlacements(m_ws->plan, estimates);
    }
    const bool stepEvent = e.type == exec::EventType::kStepBegin || e.type == exec::EventType::kStepEnd;
    if (!stepEvent || e.step < 0 || static_cast<std::size_t>(e.step) >= m_planPlacements.size()) return;
    const PlannedPlacement& p = m_planPlacements[static_cast<std::size_t>(e.step)];
    if (p.object < 0 || static_cast<std::size_t>(p.object) >= n) return;
    PlannedPlacement& q = placements[static_cast<std::size_t>(p.object)];
    if (e.type == exec::EventType::kStepBegin) q = p;
    if (e.type == exec::EventType::kStepEnd) q.stepEnded = true;
  }
  const exec::ExecWorkspace* m_ws;
  std::vector<PlannedPlacement> m_planPlacements;  // one per step of the current plan
};

double quantize6(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return std::strtod(buf, nullptr);
}

// Rounds frames as the TRC file holds them and writes the file.
class TrcHook final : public FrameHook {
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

// Sensors as the loop read them, one line per tick in hex floats (exact;
// format in run_dir.hpp).
class RecordingRobotIo final : public port::RobotIo {
 public:
  RecordingRobotIo(port::RobotIo& inner, std::FILE* out) : m_inner(inner), m_out(out) {}
  Status read(port::RobotSensors* s) override {
    NAMO_TRY(m_inner.read(s));
    const std::string line = formatSensorLine(*s);
    std::fwrite(line.data(), 1, line.size(), m_out);
    return Status::kOk;
  }
  Status write(const port::RobotCommand& c) override {
#if NAMO_HAVE_MUJOCO
    // The executive has ticked for this command: which object each hand is
    // in a grasp of, for the plant's collision count.
    if (m_physics != nullptr) {
      for (common::Side side : {common::Side::kLeft, common::Side::kRight}) {
        m_physics->setHandGrasp(side, m_executive->handGraspObject(side));
      }
    }
#endif
    const Status s = m_inner.write(c);
#if NAMO_HAVE_MUJOCO
    if (m_physics != nullptr) countFreeHand();
#endif
    return s;
  }
#if NAMO_HAVE_MUJOCO
  void tellGrasps(mujoco::MujocoPlant* physics, const exec::Executive* executive) {
    m_physics = physics;
    m_executive = executive;
  }
  // The free-hand ticks by the executive's phase; kPhases-1: a release past
  // its draw-back (the arms swinging to ready).
  static constexpr int kPhases = 9;
  [[nodiscard]] static const char* phaseName(int i) {
    return i == kPhases - 1 ? "release past the draw-back" : exec::toString(static_cast<exec::Phase>(i));
  }
  // "; by phase: walk N, ...; spans: T0-T1 s PHASE, ..." (the first kShownSpans
  // runs of consecutive ticks, with the phase each began in).
  [[nodiscard]] std::string freeHandByPhase() const {
    std::string out;
    for (int i = 0; i < kPhases; ++i) {
      if (m_freeByPhase[i] == 0) continue;
      out += (out.empty() ? "; by phase: " : ", ") + std::string(phaseName(i)) + " " + std::to_string(m_freeByPhase[i]);
    }
    char buf[96];
    for (std::size_t k = 0; k < m_spans.size() && k < kShownSpans; ++k) {
      std::snprintf(buf, sizeof buf, "%s%.2f-%.2f s %s", k == 0 ? "; spans: " : ", ", 1e-6 * m_spans[k].fromUs,
                    1e-6 * m_spans[k].toUs, phaseName(m_spans[k].phase));
      out += buf;
    }
    if (m_spans.size() > kShownSpans) out += ", " + std::to_string(m_spans.size() - kShownSpans) + " more";
    return out;
  }
#endif

 private:
  port::RobotIo& m_inner;
  std::FILE* m_out;
#if NAMO_HAVE_MUJOCO
  void countFreeHand() {
    const std::int64_t n = m_physics->freeHandContacts().ticks;
    if (n == m_freeSeen) return;
    m_freeSeen = n;
    const exec::Phase phase = m_executive->phase();
    const bool swinging = phase == exec::Phase::kRelease &&
                          m_executive->handGraspObject(common::Side::kLeft) < 0 &&
                          m_executive->handGraspObject(common::Side::kRight) < 0;
    const int bucket = swinging ? kPhases - 1 : static_cast<int>(phase);
    ++m_freeByPhase[bucket];
    const std::int64_t t = m_physics->freeHandContacts().lastUs;
    if (!m_spans.empty() && t - m_spans.back().toUs <= 5000) {
      m_spans.back().toUs = t;  // the next tick (5 ms) of the same run
    } else {
      m_spans.push_back({t, t, bucket});
    }
  }
  struct Span {
    std::int64_t fromUs = 0;
    std::int64_t toUs = 0;
    int phase = 0;
  };
  static constexpr std::size_t kShownSpans = 8;
  std::vector<Span> m_spans;
  mujoco::MujocoPlant* m_physics = nullptr;
  const exec::Executive* m_executive = nullptr;
  std::int64_t m_freeSeen = 0;
  std::int64_t m_freeByPhase[kPhases] = {};
#endif
};

class PlaybackRobotIo final : public port::RobotIo {
 public:
  explicit PlaybackRobotIo(std::ifstream& in) : m_in(in) {}
  Status read(port::RobotSensors* s) override {
    std::string line;
    if (!std::getline(m_in, line)) return Status::kNotFound;
    return parseSensorLine(line, s);
  }
  Status write(const port::RobotCommand&) override { return Status::kOk; }

 private:
  std::ifstream& m_in;
};

// Closes f; false when any write to it failed (a full disk, a size limit).
bool closeOk(std::FILE* f) {
  const bool ok = std::ferror(f) == 0;
  return std::fclose(f) == 0 && ok;
}

// Pictures need cairo (NAMO_HAVE_CAIRO, set by sim_host/CMakeLists.txt):
// cross builds (aarch64) write every other file and say they skip these.
constexpr bool kPicturesAvailable = NAMO_HAVE_CAIRO != 0;

PlantFault plantFault(SimFault f) {
  switch (f) {
    case SimFault::kSlip: return PlantFault::kSlip;
    case SimFault::kHeavy: return PlantFault::kHeavy;
    case SimFault::kGripSlip: return PlantFault::kGripSlip;
    case SimFault::kRegrip: return PlantFault::kGripSlip;
    case SimFault::kBump: return PlantFault::kBump;
    default: return PlantFault::kNone;
  }
}

// One tick's row: the command, the sensors and, live, the plant's truth.
TrajRow rowOf(const exec::ExecCommand& c, const port::RobotSensors& sensors, const exec::Executive& executive,
              const SimPlant* plant) {
  TrajRow r;
  r.c = c;
  r.estimate = executive.torsoEstimate();
  for (int h = 0; h < 2; ++h) {
    r.footLoad_N[h] = sensors.foot[h].force_N[2];
    const double* f = sensors.wrist[h].force_N;
    r.wristForce_N[h] = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    r.gripForce_N[h] = sensors.gripForce_N[h];
  }
  if (plant == nullptr) return r;
  r.truePelvisZ = plant->pelvisHeight();
  r.trueTilt = plant->pelvisTilt();
  r.live = true;
  r.trueRobot = plant->trueRobot();
  r.truePelvis = plant->trueTorso();
  r.held = plant->heldObject();
  r.hand[0] = plant->hand(common::Side::kLeft);
  r.hand[1] = plant->hand(common::Side::kRight);
  r.trueCom = plant->trueCom();
  if (r.held >= 0) r.heldCentroid = plant->objectCentroid(static_cast<std::size_t>(r.held));
  return r;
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

// The exit-code contract for a finished run (sim_host/command.hpp).
int simExitCode(const SimSummary& s, const exec::ExecResult& r, Status loopStatus,
                const std::vector<exec::Event>& events) {
  if (s.fell) return kExitExecutionFailed;
  if (s.goalReached) {
    return s.robotCollisionTicks == 0 && s.objectCollisionTicks == 0 ? kExitOk : kExitExecutionFailed;
  }
  const bool finished = r.phase == exec::Phase::kFailed || r.phase == exec::Phase::kDone;
  // The loop stops with the executive's failure; any other stop is the loop's.
  if (!finished) return loopStatus != Status::kOk ? kExitExecutionFailed : kExitBudget;  // else --max-time
  // The first plan, made from the first perception before any motion, is
  // the scene's answer: no plan (3) or a planner budget or capacity (4).
  // Everything after that is execution: replans, walks, the goal itself.
  for (const exec::Event& e : events) {
    if (e.type != exec::EventType::kPlanEnd) continue;
    if (e.status == Status::kNoSolution) return kExitNoPlan;
    if (e.status == Status::kBudgetExhausted || e.status == Status::kCapacityExceeded) return kExitBudget;
    break;
  }
  return kExitExecutionFailed;
}

}  // namespace

// The executive for a robot whose feet can roll over their edges and whose
// joints give under load (physics). Measured on Figure 1 and an empty room,
// seeds 1 to 3: JVRC-1's sole is 8.4 cm wide, and 2 cm inward of its centre
// the ZMP left 2.2 cm to the inner edge, over which the robot rolled (inward
// 0: later); its sole frame is under the ankle, 6 cm from the heel, over
// which it rolled back (3 cm forward: later; 5 cm no better). The soles
// slide back about 1.7 cm at each lift-off, so leg odometry's feet run away
// from the planned ones (10 cm after 17 steps) while the walk goes on
// against the planned ones: the ZMP and the COM the balancer compares with
// the pattern are taken against the planted feet. The COM-ZMP law (comGain
// 4 /s, zmpGain 1.5 /s) walks 28 footsteps with turns in an empty room,
// seeds 1 to 3 (the old ZMP-only law, 1 /s: falls at 4.8 s, on the first
// steps; without a balancer at 5.8 s); comGain 2-6 with zmpGain 1.5 all
// walked, zmpGain 1 or 3 fell for some comGain. Foot tilt control (gain 1,
// which had moved the first fall from 4.0 s to 12.9 s with the old law)
// now makes it fall at 6.4 s: off.
void forPhysics(exec::ExecSettings* es) {
  es->footsteps.zmpInward = 0.0;
  es->footsteps.zmpForward = 0.03;
  es->tiltGain = 0.0;
  es->zmpOnPlantedFeet = true;
  es->balancer.comGain = 4.0;
  es->balancer.zmpGain = 1.5;
  // The grasp follows the balancing pelvis over 0.2 s, not each tick: at once,
  // arm targets rang at 100 Hz from the first grasp tick (0.001 to 0.02 rad in
  // 0.06 s) and the robot fell 0.5 s in (Figure 1 seed 1).
  es->graspPelvisTime = 0.2;
  // Hand compliance 10x slower (time constants 1 s planar, 2 s vertical):
  // at 0.1 s the wrist forces of the held chair moved the hands, the waist
  // and the COM within a tick or two, and the feet's total load swung
  // -30 to 1,740 N over the carry's first 1.5 s (fall 4.5 s in); at 1 s,
  // 340 to 776 N and the carry goes on (Figure 1 seed 1).
  es->compliance.damping_Ns_per_m = Eigen::Vector3d(1000.0, 1000.0, 400.0);
  // The arms readier with the elbows at 0.3 rad, not 1.2: JVRC-1's
  // fingertips stand 13 to 16 cm past the wrist link, and with the forearms
  // forward they met the object's face at the end of the approach walk and
  // pushed it on its casters (Figure 1 seeds 1-12: 16 replans or stops for
  // an object moved before the first grasp; with 0.3 rad, none).
  // The left shoulder not rolled out (0, not 0.15 rad): the free left hand
  // touched wall_door_n as the one-hand carry of the chair went through the
  // 1 m door (Figure 1 seeds 1-12, robot at y 2.6-2.7: 12 falls, none at the
  // goal; with 0: 3 at the goal, 8 falls).
  // The right shoulder not rolled out either (0, not -0.15 rad): rolled out,
  // the free right hand stood 0.28 to 0.36 m beside the COM, 6 cm outside
  // the robot's 0.3 m disc the walks are planned with (the left, at 0,
  // 0.21 to 0.27 m), and after the first release the free hands pushed the
  // chair on the walks past it (Figure 1 seeds 1-12: all 11 runs that got
  // that far, up to 15 cm a touch; then walk_stopped, replans, and the knee
  // and hip falls on the chair of seeds 2, 3, 4).
  static const exec::JointValue ready[6] = {{"R_SHOULDER_P", 0.0}, {"R_SHOULDER_R", 0.0}, {"R_ELBOW_P", -0.3},
                                            {"L_SHOULDER_P", 0.0}, {"L_SHOULDER_R", 0.0}, {"L_ELBOW_P", -0.3}};
  es->armsReady = ready;
  // Between manipulations the free arms take the posture the plan's next
  // grasp wants (armsReadyByNextGrasp), moved at 1.5 rad/s: ready's before
  // a two-hand grasp and from a two-hand release to the next one-hand
  // release; before a one-hand grasp rolled in 0.08 rad with the elbows at
  // 0.5 (beforeOneHand); after a one-hand release with none to follow
  // rolled in 0.10 with the elbows at 0.8 (tucked, below). At ready Figure
  // 1's free right hand brushed the chair on the approach walk (seeds 1, 2,
  // 11 at 10-11 s); tucked at 0.8 it still did (seeds 1, 2, 11 at 11-13 s:
  // the hands further forward), at 0.5 not on 1 and 2. After the chair's
  // release the hand tucked at 0.5 (wrist 0.21 m beside the COM, fingertips
  // down to 0.566 m) passed 1.3 cm over the chair's 0.55 m rail on the walk
  // out (the walk keeps the COM 0.21-0.32 m from the chair's outline); at
  // 0.8 the meshes hang down to 0.630 m and reach 0.215 m beside the COM.
  // Physics seeds 1-12, goals / clean / falls (main: Figure 1 8/6/4,
  // Figure 4 9/1/2): this Figure 1 12/11/0, Figure 4 7/2/5 (seeds 3, 7, 9
  // fell at 97-99 s after the chair's release and a replan, the robot
  // between the chair and corridor_n; main: clean, goal, wedged). The 0.5
  // posture throughout (0.5 rad/s): 12/6/0 and 9/1/2 (main's outcomes);
  // the 0.8 throughout: 11/8/1 and 7/2/5. Tucked after the table too:
  // Figure 4 4/1/8 (hips on the chair at the end of the walk to it, elbows
  // on it in the push). Every grasp begun from ready: Figure 1 8/3/4.
  // Before: after a one-hand release both shoulders rolled in 0.08 rad
  // and the elbows bent to 0.5 rad: at main's ready the free
  // left hand (wrist 0.24 m beside the COM, its meshes 0.265 m, down to
  // 0.54 m) touched the placed chair's grasp rail (0.53-0.55 m high, 6 cm
  // out from its outline) on the walk out of the door past it (Figure 1
  // seeds 1-12: 10 runs, 27-126 ticks). Tucked, the meshes reach 0.220 m
  // beside the COM and hang down to 0.566 m, above the rail; the wrists rest
  // on the thighs (further in, the thighs push them back out). Figure 1
  // seeds 1-12: clean 0 -> 2 (seeds 3, 10), goals 10 -> 9 (seed 7 fell at
  // 44.5 s, the pelvis down after 72 free-hand ticks), falls 2 -> 3 (seeds
  // 1 and 9 fall before any release, as on main), robot ticks 834 -> 411.
  // Elbows at 0.3 rad (rolled in only): clean 1, goals 9, falls 3, 302 ticks.
  // Figure 4 has no one-hand release: unchanged (12 of 12 hashes main's).
  // Rolled in from the start (armsReady) too, Figure 1 went to 12 goals and
  // 292 ticks, but Figure 4's two-hand table grasp began from it and seed
  // 6's table slipped 15 cm in the pull, then a knee fell on it (26.3 s;
  // main: at the goal). 0.06 rad from the start: seed 5 fell and seeds 1-9
  // had 615 robot ticks (0.08: 224).
  static const exec::JointValue tucked[6] = {{"R_SHOULDER_P", 0.0}, {"R_SHOULDER_R", 0.10}, {"R_ELBOW_P", -0.8},
                                             {"L_SHOULDER_P", 0.0}, {"L_SHOULDER_R", -0.10}, {"L_ELBOW_P", -0.8}};
  es->armsReadyAfterOneHand = tucked;
  es->armsReadyByNextGrasp = true;
  es->armsReadyRate = 1.5;
  static const exec::JointValue beforeOneHand[6] = {{"R_SHOULDER_P", 0.0}, {"R_SHOULDER_R", 0.08}, {"R_ELBOW_P", -0.5},
                                                    {"L_SHOULDER_P", 0.0}, {"L_SHOULDER_R", -0.08}, {"L_ELBOW_P", -0.5}};
  es->armsReadyBeforeOneHand = beforeOneHand;
  // A one-hand grasp keeps the free left hand where it hung in the pelvis
  // frame: the right hand's reach to Figure 4's chair turned the waist 0.66
  // rad and rolled it 0.42, the free hand swung 0.28 m behind the COM and
  // up to 0.8 m, and its fingers struck corridor_n as the push began
  // (seed 9: 1,040 N at the left wrist at 77.1 s, the feet unloaded, fell).
  es->holdFreeHand = true;
  // Only for a contact 0.40 m or more from the pelvis: Figure 1's chair
  // contact, 0.32 m ahead, turns the waist little, and held there its free
  // hand touched the chair in 2 runs of 12 (seeds 7 and 9) that were clean.
  es->holdFreeHandFrom = 0.40;
  // The grasp's preshape 12 cm above the contact, not 5 (and its downward
  // approach allowed 17 cm, not 10): the ready fingertips hang at 0.54 m,
  // the grasp rail's top height, and with the right hand now in front of the
  // chair's face rather than beside it, the straight move to a preshape 5 cm
  // up caught the rail's top and shoved the chair 6 to 8 cm (Figure 1 seeds
  // 1-12: 12 of 12 first grasps timed out). Measured, seeds 1-12 with the
  // hand not rolled out: preshape 0.08 m 6 runs at the goal without contact,
  // 0.10 m 8, 0.11 m 6, 0.12 m 10.
  es->grasp.preshapeHeight_m = 0.12;
  es->grasp.approachMaxTravel_m = 0.17;
  // A landed foot is planted turned to the yaw leg odometry measures, eased in
  // over 0.8 s after touch-down (the other foot's swing), not in carries: the
  // feet land ~3 % short of each asked turn, and planted as asked the miss
  // carried into the later steps and the torso. Measured, seeds 1-12 of
  // Figures 1 and 4 (goals / falls; command-vs-true yaw RMS mean): off
  // 10+1 / 2+10 (0.021, 0.032 rad); this 8+9 / 4+3 (0.021, 0.017 rad); at
  // touch-down 9+5 / 3+7; eased in carries too 9+6 / 3+6; the position too
  // (eased) 1 goal of 12 on Figure 4, and at touch-down every run fell in 9 s.
  es->planting.yawShare = 1.0;
  es->planting.easeTime_s = 0.8;
  es->plantingInCarry = false;
  // Not for a two-hand grasp: with it, Figure 4's 15 kg table carry fell in
  // 8 of 12 seeds 22 to 28 s in (physfig1b's run; the defaults: 0 in the carry).
  es->twoHand.preshapeHeight = control::GraspSettings{}.preshapeHeight_m;
  es->twoHand.approachMaxTravel = control::GraspSettings{}.approachMaxTravel_m;
  // The holding hands reach 8 cm forward over the carry's first second:
  // the grasp leaves the object's face 0.3 m before the COM, and a knee
  // swinging forward touched the chair 2-3 s into the carry (Figure 1 with
  // the grasp rail: 11 of 12 such falls). The held-object check allows the
  // reach on top of its 7 cm (it compares with the grasp-time offset).
  es->carryReach = 0.08;
  // Grasp poses keep 10 cm more from everything but their object: the
  // reaching shoulder passed the 0.3 m disc and touched a wall's corner
  // 0.36-0.39 m from the COM (suite gen_007_m04, gen_002_m01: falls).
  es->namo.graspRoom = 0.10;
  // Two-hand carries only (Figure 4's table; Figure 1's one-hand chair
  // carries keep main's behaviour, which these cost goals there: 5 to 1 of 12).
  // The carry at the heading the robot grasped with (Figure 4 seed 2: the
  // plan's was 1.9 deg off; the first carry tick turned the pelvis by it and
  // jumped the left shoulder yaw 0.76 rad, the feet's load went 1,694 N then
  // 26 N in the next 20 ms; with this, 259 to 353 N a foot).
  es->twoHand.atGraspYaw = true;
  // No wrist loads in the COM: the planar grip leaves the object's weight on
  // its casters and the wrists' vertical force is contact chatter (Figure 4
  // seed 2's pull: -38 to +105 N at 50 Hz); as a load it moved the pelvis
  // every tick, waist and shoulder pitch rang +-0.04-0.07 rad a tick and the
  // robot fell 3 s into the pull. Without (and the damped IK below): the
  // pull of seed 2 ends upright.
  es->twoHand.wristLoads = false;
  // Fixed-hand IK damped (lambda^2 1e-3 m^2, not 1e-10): the two-hand grasp
  // of the table leaves the left elbow nearly straight, where shoulder,
  // elbow and wrist yaw nearly share an axis and the undamped solve moved
  // them +-0.03-0.09 rad a tick (Figure 4 seed 2, the pull's first 2.5 s:
  // 389 ticks with an arm joint step over 0.02 rad; damped 342; damped and
  // without wrist loads 79).
  es->twoHand.ikMinDamping = 1e-3;
  // The walk to a two-hand grasp straight when the target is straight ahead
  // on a clear segment: the lattice reached the table's grasp pose 0.95 m
  // ahead by zigzags with turns in place of up to 0.5 rad beside the table
  // (all 12 Figure 4 seeds; seed 3: 16 poses, and the right hand hit the
  // table's corner, 734 N at the wrist, and the robot fell at 12.2 s).
  es->twoHand.straightApproach = true;
  // The table's pull goes up to 40 cm past the plan's placement (where the
  // robot's and the table's extra travel is clear): the plan leaves the
  // walk round it 5 cm of corridor beyond the disc (the 0.7 m opening
  // between the table and wall_s, 0.6 m of robot), with the arms at the
  // disc's edge. Not NamoSettings::walkMargin 0.10: that also changes
  // Figure 1's one-hand plans (the chair pushed 1.1 m, not 1.0).
  es->twoHand.carryExtra = 0.40;
  // The hands close to at least 0.6 for a two-hand carry: the grasp ended
  // at the first 4 N of finger force (the left hand at closure 0.30, the
  // plant's grip threshold), the pull drew the fingers off the table's face
  // and the grip read 0 N: "grip lost" 0.05 s into the pull (Figure 4
  // seeds 8 and 11 twice each, then no_solution with the table fixed).
  es->twoHand.holdClosure = 0.6;
  // After the table's carry, walks to the next grasp go with the extra
  // clearance to the roomiest point 0.2 or 0.4 m from the grasp pose, then
  // onto it: the grasp pose beside the chair has no room for the preferred
  // clearance, so the whole lattice path round the table and through the
  // opening kept the plain margin (COM 0.296 m from the table's corner, the
  // hands 0.28 m beside the COM), the left hand pushed the table 0.28 m and
  // the robot fell (Figure 4 seed 2, 37.4 s). With it seed 2's walk keeps
  // 0.115 m of margin, not 0.015.
  es->twoHand.approachBackoff = 0.20;
  // ... with up to 20 cm of extra clearance, not 10: JVRC-1's hands hang
  // 0.26-0.31 m beside the COM with the fingers beyond, and at 10 cm the
  // right hand still passed 5 cm from the table's face (seed 4).
  es->twoHand.extraClearance = 0.20;
  es->heldSlipDistance = 0.07 + es->carryReach;
  // The release takes the reach back before the hands open (else the chair
  // stood 8 cm past the plan's pose) and draws the open hands 10 cm back
  // before the arms return: straight to ready, the fingers swept the chair's
  // face (50 N at the right wrist) and pushed it 3-15 cm further (Figure 1
  // seeds 1-12: the chair 9-18 cm past the plan after the first release,
  // every final walk then stopped or found no path).
  es->releaseRetract = 0.1;
  // Walks planned with up to 10 cm more clearance than the margin (not 5):
  // the free hands hung 0.25 (left) and 0.29-0.32 m (right, rolled out then) beside the COM,
  // their fingertips at the grasp rail's 0.55 m, and after each release the
  // fingers caught the chair's rail on the walk around it (Figure 1 seeds
  // 2-9, 12: the first touch after the release), moving the chair >5 cm.
  es->preferredExtraClearance = 0.10;
  // That extra tapers to the start's and the goal's room near them only
  // (0.15 m per m), not cut to it for the whole walk: gen_001_m01's goal
  // 0.336 m from box_0 left the walk along wall_1 1 cm of it, the torso
  // 0.33 m from the wall, and the left shoulder (0.297 m beside the chest
  // centre) touched the wall at 8.6 s; tapered, the plan keeps 0.409 m
  // there (seed 1: the first touch at 15.1 s, the hand at the wall's end).
  es->taperExtraClearance = true;
  // The walk to the goal aims up to 4 cm off it where the goal has less room
  // than the preferred clearance: Figure 1's goal is 0.32 m from where the
  // placed chair ends (4-10 cm past the plan), and the free left hand, 0.22
  // to 0.24 m beside the torso, brushed the chair's rail on the last steps
  // (seeds 5, 8, 10: 11-23 ticks at 45-46 s).
  es->goalRoomShift = 0.04;
  // The goal counts as reached 2 cm inside its tolerance by the estimate
  // (then a short walk more): the estimate runs 1-2 cm off the truth, and
  // Figure 4 seed 6 ended 0.09996 m off by it, 0.1003 m by the truth.
  es->goalAcceptMargin = 0.02;
  // turnWhereExtraFits stays off: on, it ended the hip touches on the turns
  // beside the next object (gen100_007_m19, gen_014_m07: falls 12.1 s and
  // 26.7 s -> 69.7 s and 54.5 s, neither a touch) but took Figure 1 seeds
  // 1-12 from 4 at the goal without a fall or collision (6, 7, 8, 10) to 2.
  // No adjusting walks before a grasp: in physics a 4-footstep adjusting
  // walk of 3 cm took 4.9 s and moved the robot 2-5 mm (the soles slide
  // as much as the step asks), so the contact error stayed (Figure 1 seed 1:
  // 30.5 mm before, 31.6 mm after two walks).
  es->graspPositioning.maxSteps = 0;
  // But a walk to a grasp that ended 7.5 cm or more off is walked again by
  // the lattice: long walks drift (suite seed 1: 7-18 cm after 40-55 s
  // walks, gen100_005_m16 and gen100_007_m19's grasps then timed out);
  // Figures 1 and 4 end within 6.9 cm.
  es->graspRewalkBeyond = 0.075;
  // Walks to a grasp aim 3 cm behind the plan's grasp pose: with zmpForward
  // 3 cm a walk's last COM, and the commanded torso with it, stands 3 cm
  // ahead of its target, the true torso 4.6 cm (Figure 4 seed 4's walk to
  // the chair). Beside the chair's corner that grasp pose is 0.305 m from
  // it, and the hips touched it with the torso 0.26-0.28 m off (seeds 4 and
  // 8 fell at 65.3 and 64.8 s); in Figure 1 the right hand on its way to
  // the preshape hit the chair (seed 3: 103 N, the chair pushed 3-4 cm, the
  // grip below the rail, held_slipped in the carry, a knee fall). Seeds
  // 1-12, clean / goals / falls: Figure 1 6/8/4 -> 7/9/3, Figure 4 1/9/2
  // (and one wedged) -> 0/9/3; at 5 cm Figure 1 had 7 falls, in the carry.
  es->graspStandBack = 0.03;
  // Walks re-aimed at each landing, up to 2 cm a landing, against the growth
  // of the estimated-minus-commanded COM (low-passed over 1.6 s): the soles
  // slide at each lift-off, and on gen100_009_m22's 61 s walk the commanded
  // torso ran 19 cm from the true one, which the estimate tracked within
  // 2 cm; a shoulder touched a wall. Only until the first grasp begins, in
  // plans that move nothing. Suite, seed 1: gen100_001_m11 and
  // gen100_009_m22 fell (shoulders on walls at 20.7, 42.1 s) -> clean goals,
  // gen100_012_m26 goal with 174 robot ticks -> clean.
  // On every walk: those two and gen_015_m08 to the goal, but Figure 1
  // seeds 1-12 clean 9 -> 6 and Figure 4 goals 8 -> 6, falls 3 -> 6 (seed 2
  // fell at the end of the walk to the chair); across the heading only
  // Figure 4 0 clean / 3 goals / 9 falls; beyond a 4 cm dead band Figure 4
  // 6 goals / 6 falls and gen100_001 fell (3 cm too); after a grasp that
  // timed out, gen100_013_m27's walk to the goal fell.
  es->walkReaimStep = 0.02;
  es->walkReaimFreePlansOnly = true;
}

namespace {

// The plant the options ask for, standing in the executive's first posture.
bool configurePlant(const SimOptions& o, Machine* m, std::string* error) {
  if (o.plant == PlantKind::kKinematic) {
    PlantSettings ps;
    ps.seed = o.seed;
    ps.noise = o.noise;
    ps.fault = plantFault(o.fault);
    ps.gripSlipOnce = o.fault == SimFault::kRegrip;
    m->plant = &m->kinematic;
    if (m->kinematic.configure(m->scene, m->executive.model(), m->executive.initialJoints(), ps) == Status::kOk) {
      return true;
    }
    *error = "the kinematic plant refused the scene";
    return false;
  }
#if NAMO_HAVE_MUJOCO
  mujoco::MujocoPlantSettings ps;
  ps.seed = o.seed;
  ps.noise = o.noise;
  ps.slipFault = o.fault == SimFault::kSlip;
  if (plantFault(o.fault) != PlantFault::kNone && o.fault != SimFault::kSlip) {
    *error = std::string("--fault ") + toString(o.fault) +
             ": not modelled by the mujoco plant (of the plant's faults it has slip; --plant kinematic has all)";
    return false;
  }
  ps.scene.robotDir = o.mjcfDir.empty() ? std::string(NAMO_SOURCE_DIR) + "/data/robots/jvrc1_mj" : o.mjcfDir;
  m->plant = &m->physics;
  return m->physics.configure(m->scene, m->executive.model(), m->executive.initialJoints(), ps, error);
#else
  *error = "this build has no MuJoCo (--plant kinematic)";
  return false;
#endif
}

// filmstrip.png's moments: the start, each grasp, each release, the goal.
void captureKeyFrames(const std::vector<exec::Event>& events, std::size_t* seen, Machine* m) {
#if NAMO_HAVE_MUJOCO
  if (m->plant != &m->physics) {
    *seen = events.size();
    return;
  }
  for (; *seen < events.size(); ++*seen) {
    const exec::Event& e = events[*seen];
    const char* what = nullptr;
    if (e.type == exec::EventType::kStart) what = "start";
    if (e.type == exec::EventType::kGraspEnd && e.status == Status::kOk) what = "grasped";
    if (e.type == exec::EventType::kReleaseEnd) what = "released";
    if (e.type == exec::EventType::kGoalReached) what = "goal";
    if (what == nullptr) continue;
    std::string caption = what;
    if (e.object >= 0 && e.type != exec::EventType::kGoalReached && e.type != exec::EventType::kStart) {
      caption += std::string(" ") + m->scene.objects[static_cast<std::size_t>(e.object)].id.text;
    }
    char t[32];
    std::snprintf(t, sizeof t, "  t = %.1f s", 1e-6 * static_cast<double>(e.timeUs));
    m->filmstrip.capture(m->physics.model(), m->physics.data(), caption + t);
  }
#else
  (void)m;
  *seen = events.size();
#endif
}

}  // namespace

int runSimulation(const SimOptions& o, SimSummary* summary) {
  auto m = std::make_unique<Machine>();
  std::string error;
  if (!port::host::loadSceneFile(o.scenePath, m->scene, error, {}, &m->extras)) {
    reportError("sim", error);
    return kExitBadInput;
  }
  attachMeshes(m.get());
  // Everything is written into a temporary sibling of RUN_DIR, which
  // becomes RUN_DIR only once the run and all its files are complete.
  port::host::StagedDirectory staged;
  if (!staged.open(o.runDir, o.force, "run.txt", error)) {
    reportError("sim", "-o: " + error);
    return kExitBadInput;
  }
  const std::string dir = staged.path();
  const std::string runDirShown = o.runDir + (o.runDir.empty() || o.runDir.back() == '/' ? "" : "/");
  if (!writeRunScene(dir, m->scene, m->extras, &error) ||
      !port::host::writeFileAtomically(dir + "run.txt", formatRunInfo({o.seed, o.noise, toString(o.fault), o.balancer, toString(o.plant)}),
                                       error)) {
    reportError("sim", "cannot write the run directory: " + error);
    return kExitBadInput;
  }
  if (generateTemplates(m->scene, o.seed, &m->templates) != Status::kOk) {
    reportError("sim", o.scenePath + ": could not generate distinct marker templates for " +
                           std::to_string(m->scene.objects.size()) + " objects");
    return kExitBadInput;
  }
  std::FILE* logFile = std::fopen((dir + "events.log").c_str(), "w");
  std::FILE* sensorFile = std::fopen((dir + "sensors.log").c_str(), "w");
  if (logFile == nullptr || sensorFile == nullptr) {
    reportError("sim", "cannot write into " + dir);
    if (logFile != nullptr) std::fclose(logFile);
    if (sensorFile != nullptr) std::fclose(sensorFile);
    return kExitBadInput;
  }
  FileLog log(logFile);
  Recorder recorder(&m->ws);
  recorder.executive = &m->executive;
  firmware::LogEventSink events(log, &recorder);
  exec::ExecSettings es;
  if (!o.balancer) es.balancer.enabled = false;
  if (o.plant == PlantKind::kMujoco) forPhysics(&es);
  if (m->executive.configure(m->scene, m->templates, es, &m->ws, &events) != Status::kOk) {
    reportError("sim", o.scenePath + ": the executive refused the scene or its settings");
    std::fclose(logFile);
    std::fclose(sensorFile);
    return kExitBadInput;
  }
  // The robot starts in the executive's first posture.
  TrackerSettings ts;
  ts.seed = o.seed;
  ts.noise = o.noise;
  ts.fault = o.fault == SimFault::kOcclude ? TrackerFault::kOcclude
                                           : (o.fault == SimFault::kSwap ? TrackerFault::kSwap : TrackerFault::kNone);
  if (!configurePlant(o, m.get(), &error) ||
      m->tracker.configure(m->scene, m->templates, ts, *m->plant) != Status::kOk) {
    reportError("sim", o.scenePath + ": " + (error.empty() ? "the simulated tracker refused the scene" : error));
    std::fclose(logFile);
    std::fclose(sensorFile);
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
  for (std::size_t c = 0; c < m->tracker.markerColumns(); ++c) {
    const std::int32_t b = m->tracker.columnBody(c);
    std::string name = b == -2 ? "spurious" : (b == -1 ? "robot" : m->scene.objects[static_cast<std::size_t>(b)].id.text);
    name += "_" + std::to_string(c);
    ws.markerNames.push_back(name);
  }
  if (writer.begin(trc, ws) != Status::kOk) {
    reportError("sim", "run.trc: the TRC writer refused the header (an object id with a tab or line break?)");
    std::fclose(logFile);
    std::fclose(sensorFile);
    return kExitBadInput;
  }
  TrcHook hook;
  hook.writer = &writer;
  m->tracker.setFrameHook(&hook);

  port::VirtualClock clock;
  RecordingRobotIo robot(*m->plant, sensorFile);
#if NAMO_HAVE_MUJOCO
  if (o.plant == PlantKind::kMujoco) robot.tellGrasps(&m->physics, &m->executive);
#endif
  std::vector<TrajRow> rows;
  PostureCheck posture;
  firmware::LoopSettings ls;
  ls.maxTicks = static_cast<std::int64_t>(o.maxSimTime / 0.005);
  firmware::LoopPorts ports{clock, m->tracker, robot, log, &m->executive};
  firmware::MainLoop loop(ls, ports);
  Status loopStatus = Status::kOk;
  std::int64_t lastProgress = -1;
  std::int64_t finishedTicks = 0;
  const Clock::time_point wall0 = Clock::now();
  std::size_t seenEvents = 0;
  while (loop.stats().ticks < ls.maxTicks) {
    loopStatus = loop.tick();
    rows.push_back(rowOf(loop.lastCommand(), loop.lastSensors(), m->executive, m->plant));
    checkPosture(m->executive.model(), loop.lastCommand(), m->checkPoses, &posture);
    captureKeyFrames(recorder.events, &seenEvents, m.get());
    if (loopStatus != Status::kOk || m->plant->fall().fell) break;
    if (o.progress && clock.nowUs() / 1000000 != lastProgress) {
      lastProgress = clock.nowUs() / 1000000;
      progressLine(m->executive, clock.nowUs(), m->executive.plan().steps.size());
    }
    if (m->executive.finished() && ++finishedTicks > ls.ticksAfterFinish) break;
  }
  const double wallS = secondsSince(wall0);
  if (o.progress) {
    progressLine(m->executive, clock.nowUs(), m->executive.plan().steps.size());
    std::fprintf(stderr, "\n");
  }
  // Every file must be whole for the run directory to appear.
  std::vector<std::string> failed;
  const auto wrote = [&](bool ok, const char* name) {
    if (!ok) failed.emplace_back(name);
  };
  wrote(closeOk(sensorFile), "sensors.log");
  wrote(closeOk(logFile), "events.log");
  trc.close();
  wrote(!trc.fail(), "run.trc");

  const exec::ExecResult& r = m->executive.result();
  std::string planError;
  // The last plan's outcome is its kPlanEnd event's status.
  Status planOutcome = Status::kNoSolution;
  for (const exec::Event& e : recorder.events) {
    if (e.type == exec::EventType::kPlanEnd) planOutcome = e.status;
  }
  wrote(port::host::savePlanFile(dir + "plan.json", m->ws.planScene, m->executive.plan(), planOutcome, planError),
        "plan.json");
  wrote(writeTrajectoryCsv(dir + "trajectory.csv", rows), "trajectory.csv");
  wrote(writeJointsCsv(dir + "joints.csv", m->executive.model(), rows), "joints.csv");
  wrote(writeTruthCsv(dir + "truth.csv", rows), "truth.csv");
  wrote(writeEventsCsv(dir + "events.csv", recorder.events, m->scene), "events.csv");
  wrote(writeWalksCsv(dir + "walks.csv", recorder.walks), "walks.csv");
  const std::uint64_t hash = m->executive.hash();
  wrote(port::host::writeFileAtomically(dir + "hash.txt", formatRunHash(hash), planError), "hash.txt");
  const SimCollisions& col = m->plant->collisions();
  const SimFall& fall = m->plant->fall();
  std::vector<Pose2> finalMotion;
  for (std::size_t i = 0; i < m->scene.objects.size(); ++i) finalMotion.push_back(m->plant->objectMotion(i));
  if (o.pictures) {
#if NAMO_HAVE_CAIRO
    wrote(writeScenePicture(dir + "scene.png", m->scene, m->executive.plan(), rows, finalMotion, true), "scene.png");
    wrote(writePlots(dir + "plots.png", m->scene.name.text, m->executive.model(), rows), "plots.png");
#if NAMO_HAVE_MUJOCO
    if (o.plant == PlantKind::kMujoco) {
      std::string filmError;
      if (fall.fell) m->filmstrip.capture(m->physics.model(), m->physics.data(), "fell: " + std::string(fall.what));
      if (!m->filmstrip.write(m->physics.model(), dir + "filmstrip.png", &filmError)) {
        std::fprintf(stderr, "namo sim: filmstrip.png not written: %s\n", filmError.c_str());
      }
    }
#endif
#else
    std::fprintf(stderr, "namo sim: scene.png, plots.png not written: pictures are not available in this build (no cairo)\n");
#endif
  }
  const bool wrotePictures = o.pictures && kPicturesAvailable;
  SimSummary s;
  s.goalReached = r.phase == exec::Phase::kDone;
  // The goal in the true world, too.
  const double trueGoal = geometry::norm(m->plant->trueRobot().position() - m->scene.goal);
  if (trueGoal > m->scene.goalTolerance) s.goalReached = false;
  s.fell = fall.fell;
  s.fallTimeS = 1e-6 * static_cast<double>(fall.timeUs);
  s.fallWhat = fall.what;
  s.wallTimeS = wallS;
  s.simTimeS = 1e-6 * static_cast<double>(clock.nowUs());
  if (s.fell) s.goalReached = false;
  s.status = s.fell ? "fell" : loopStatus != Status::kOk ? common::toString(loopStatus)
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
  s.posture = posture;
  if (o.fault != SimFault::kNone) {
    const std::int64_t faultUs = plantFault(o.fault) != PlantFault::kNone ? m->plant->faultUs() : m->tracker.faultUs();
    char buf[96];
    std::snprintf(buf, sizeof buf, " fault %s at %.2f s", toString(o.fault),
                  faultUs < 0 ? -1.0 : 1e-6 * static_cast<double>(faultUs));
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
  std::string fallText;
  if (s.fell) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "; fell at %.2f s: %s", s.fallTimeS, s.fallWhat.c_str());
    fallText = buf;
  }
  char speedLine[160];
  std::snprintf(speedLine, sizeof speedLine, "plant %s: %.1f s simulated in %.1f s wall (%.1fx real time)", toString(o.plant),
                s.simTimeS, s.wallTimeS, s.wallTimeS > 0.0 ? s.simTimeS / s.wallTimeS : 0.0);
  const std::string resultLine = std::string(line) + fallText;
  std::string speed = speedLine;  // and, in physics, the free hands' line
#if NAMO_HAVE_MUJOCO
  if (o.plant == PlantKind::kMujoco) {
    // Physics: of the robot's collision ticks, those of a free hand (not in
    // a grasp of what it touched) on a movable object.
    const mujoco::MujocoPlant::FreeHandContacts& fh = m->physics.freeHandContacts();
    char buf[192];
    if (fh.firstUs >= 0) {
      std::snprintf(buf, sizeof buf, "\nfree hands on movable objects: %" PRId64 " ticks (first at %.2f s: %s hand on %s)",
                    fh.ticks, 1e-6 * static_cast<double>(fh.firstUs), fh.firstHand == 0 ? "left" : "right",
                    m->scene.objects[static_cast<std::size_t>(fh.firstObject)].id.text);
    } else {
      std::snprintf(buf, sizeof buf, "\nfree hands on movable objects: 0 ticks");
    }
    speed += buf + robot.freeHandByPhase();
  }
#endif
  s.metrics = runMetrics(m->executive.model(), rows);
  std::string metricLines = describeZmp(s.metrics) + "\n" + describeTilt(s.metrics) + "\n";
  for (std::size_t i = 0; i < recorder.placements.size(); ++i) {
    if (recorder.placements[i].object < 0) continue;
    s.placements.push_back(placementError(m->scene.objects[i], recorder.placements[i], finalMotion[i]));
    metricLines += describePlacement(m->scene, s.placements.back()) + "\n";
  }
  wrote(port::host::writeFileAtomically(dir + "result.txt",
                                        resultLine + "\n" + describe(posture) + "\n" + speed + "\n" + metricLines,
                                        planError),
        "result.txt");
  if (summary != nullptr) *summary = s;
  if (!failed.empty()) {
    std::string names;
    for (const std::string& n : failed) names += (names.empty() ? "" : ", ") + n;
    reportError("sim", "could not write " + names + " (disk full or a file size limit?); " + o.runDir +
                           " was left as it was");
    return kExitBadInput;
  }
  if (!staged.commit(error)) {
    reportError("sim", "-o: " + error);
    return kExitBadInput;
  }
  std::printf("wrote %s{plan.json,run.trc,events.log,events.csv,walks.csv,sensors.log,trajectory.csv,joints.csv,truth.csv,"
              "%shash.txt,result.txt}\n",
              runDirShown.c_str(),
              !wrotePictures ? "" : (o.plant == PlantKind::kMujoco ? "scene.png,plots.png,filmstrip.png," : "scene.png,plots.png,"));
  std::printf("%s\n%s\n%s\n%s", resultLine.c_str(), describe(posture).c_str(), speed.c_str(), metricLines.c_str());
  return simExitCode(s, r, loopStatus, recorder.events);
}

int runReplay(const std::string& runDir, bool progress, std::uint64_t* replayHash, std::uint64_t* liveHash) {
  const std::string dir = runDir.empty() || runDir.back() == '/' ? runDir : runDir + "/";
  auto m = std::make_unique<Machine>();
  std::string error;
  // Every file is read and checked first: a malformed one is bad input
  // named with its line, not a replay that differs.
  RunDirectory run;
  if (!loadRunDirectory(runDir, &run, &error)) {
    reportError("replay", error);
    return kExitBadInput;
  }
  m->scene = *run.scene;
  m->extras = std::move(run.extras);
  attachMeshes(m.get());
  const std::uint64_t seed = run.info.seed;
  const std::uint64_t live = run.liveHash;
  if (generateTemplates(m->scene, seed, &m->templates) != Status::kOk) {
    reportError("replay", dir + "scene.json: could not regenerate the marker templates");
    return kExitBadInput;
  }
  port::VirtualClock clock;
  FileLog log(nullptr);
  port::host::TrcReplaySource tracker;
  port::host::TrcReplaySettings rs;
  rs.log = &log;
  if (tracker.open(dir + "run.trc", rs) != Status::kOk) {
    reportError("replay", dir + "run.trc: cannot open");
    return kExitBadInput;
  }
  std::ifstream sensors(dir + "sensors.log");
  if (!sensors) {
    reportError("replay", dir + "sensors.log: cannot open");
    return kExitBadInput;
  }
  PlaybackRobotIo robot(sensors);
  Recorder recorder;
  exec::ExecSettings es;
  es.balancer.enabled = run.info.balancer;
  if (run.info.plant == "mujoco") forPhysics(&es);
  if (m->executive.configure(m->scene, m->templates, es, &m->ws, &recorder) != Status::kOk) {
    reportError("replay", dir + "scene.json: the executive refused the scene");
    return kExitBadInput;
  }
  std::vector<TrajRow> rows;
  firmware::LoopSettings ls;
  firmware::LoopPorts ports{clock, tracker, robot, log, &m->executive};
  firmware::MainLoop loop(ls, ports);
  std::int64_t lastProgress = -1;
  for (;;) {
    const Status s = loop.tick();
    if (s == Status::kNotFound) break;  // the sensor log ended
    rows.push_back(rowOf(loop.lastCommand(), loop.lastSensors(), m->executive, nullptr));
    if (s != Status::kOk && !m->executive.finished()) {
      std::fprintf(stderr, "namo replay: the replay stopped at %.3f s: %s\n", 1e-6 * static_cast<double>(clock.nowUs()),
                   common::toString(s));
      break;
    }
    if (progress && clock.nowUs() / 1000000 != lastProgress) {
      lastProgress = clock.nowUs() / 1000000;
      progressLine(m->executive, clock.nowUs(), m->executive.plan().steps.size());
    }
  }
  if (progress) std::fprintf(stderr, "\n");
  port::host::StagedDirectory out;
  if (!out.open(dir + "replay", true, "trajectory.csv", error) ||
      !writeTrajectoryCsv(out.path() + "trajectory.csv", rows) ||
      !writeEventsCsv(out.path() + "events.csv", recorder.events, m->scene) || !out.commit(error)) {
    reportError("replay", dir + "replay/: cannot write" + (error.empty() ? "" : ": " + error));
    return kExitBadInput;
  }
  const std::uint64_t h = m->executive.hash();
  if (replayHash != nullptr) *replayHash = h;
  if (liveHash != nullptr) *liveHash = live;
  const exec::ExecResult& r = m->executive.result();
  std::printf("replay of %s: %zu ticks, %zu events, phase %s, replans %d; hash 0x%016" PRIx64 " live 0x%016" PRIx64
              ": %s\n",
              runDir.c_str(), rows.size(), recorder.events.size(), exec::toString(r.phase),
              static_cast<int>(r.replans), h, live, h == live ? "identical" : "DIFFERENT");
  return h == live ? kExitOk : kExitDiffers;
}

const char* toString(PlantKind plant) { return plant == PlantKind::kMujoco ? "mujoco" : "kinematic"; }

const char* toString(SimFault fault) {
  switch (fault) {
    case SimFault::kNone: return "none";
    case SimFault::kSlip: return "slip";
    case SimFault::kOcclude: return "occlude";
    case SimFault::kSwap: return "swap";
    case SimFault::kHeavy: return "heavy";
    case SimFault::kGripSlip: return "grip-slip";
    case SimFault::kBump: return "bump";
    case SimFault::kRegrip: return "regrip";
  }
  return "?";
}

SimFault parseFaultName(const std::string& s) {
  for (SimFault f : {SimFault::kSlip, SimFault::kOcclude, SimFault::kSwap, SimFault::kHeavy, SimFault::kGripSlip,
                     SimFault::kBump, SimFault::kRegrip}) {
    if (s == toString(f)) return f;
  }
  return SimFault::kNone;
}

}  // namespace namo::sim_host
