#include "sim_host/plant/builtin_run.hpp"

#include <new>
#include <type_traits>

#include "core/common/hash.hpp"
#include "firmware/generated/figure1_scene.hpp"
#include "firmware/main_loop.hpp"
#include "port/clock.hpp"
#include "sim_host/plant/templates.hpp"

namespace namo::sim_host {
namespace {

using common::Status;

void hashPose(const geometry::Pose2& p, common::Hash64* h) {
  h->add(p.x);
  h->add(p.y);
  h->add(p.yaw);
}

void hashPlan(const planner::Plan& plan, common::Hash64* h) {
  h->addU64(static_cast<std::uint64_t>(plan.status));
  h->addU64(static_cast<std::uint64_t>(plan.error));
  h->addU64(plan.steps.size());
  for (const planner::PlanStep& s : plan.steps) {
    h->addU64(static_cast<std::uint64_t>(s.type));
    h->add(static_cast<std::int64_t>(s.object));
    h->addU64(s.contactCount);
    for (std::uint8_t k = 0; k < s.contactCount && k < 2; ++k) {
      h->add(s.contacts[k].x);
      h->add(s.contacts[k].y);
      h->add(s.contacts[k].z);
    }
    h->addU64(s.firstPose);
    h->addU64(s.poseCount);
  }
  h->addU64(plan.poses.size());
  for (const geometry::Pose2& p : plan.poses) hashPose(p, h);
}

// Hashes every plan when it is made and records the largest lattice search;
// forwards the events to the log when there is one.
class RunSink final : public exec::EventSink {
 public:
  RunSink(const BuiltinRunMemory& memory, common::Hash64& hash, exec::EventSink* next)
      : m_memory(memory), m_hash(hash), m_next(next) {}
  void onEvent(const exec::Event& e) override {
    if (e.type == exec::EventType::kPlanEnd) hashPlan(m_memory.workspace.plan, &m_hash);
    if (e.type == exec::EventType::kNavEnd) {
      const locomotion::NavResult& r = m_memory.workspace.navResult;
      if (r.nodes > maxNavNodes) maxNavNodes = r.nodes;
      if (r.openPeak > maxNavOpen) maxNavOpen = r.openPeak;
    }
    if (m_next != nullptr) m_next->onEvent(e);
  }
  std::size_t maxNavNodes = 0;
  std::size_t maxNavOpen = 0;

 private:
  const BuiltinRunMemory& m_memory;
  common::Hash64& m_hash;
  exec::EventSink* m_next;
};

}  // namespace

Status runBuiltinScene(const BuiltinRunMemory& memory, port::LogSink* log, BuiltinRunResult* result) {
  *result = BuiltinRunResult{};
  port::NullLogSink nullLog;
  port::LogSink& sinkLog = log != nullptr ? *log : nullLog;

  planner::Scene& scene = memory.scene;
  NAMO_TRY(firmware::generated::figure1Scene(&scene));
  NAMO_TRY(generateTemplates(scene, kBuiltinRunSeed, &memory.templates));

  common::Hash64 hash;
  firmware::LogEventSink logEvents(sinkLog);
  RunSink events(memory, hash, log != nullptr ? &logEvents : nullptr);
  exec::ExecSettings settings;
  settings.namo.resolution = kBuiltinPlannerResolution;
  settings.nav.gridCellSize = kBuiltinNavGridCell;
  NAMO_TRY(memory.executive.configure(scene, memory.templates, settings, &memory.workspace, &events));
  // `namo sim`'s defaults: drift and noise on, no fault.
  PlantSettings plant;
  plant.seed = kBuiltinRunSeed;
  NAMO_TRY(memory.plant.configure(scene, memory.executive.model(), memory.executive.initialJoints(), plant));
  TrackerSettings tracker;
  tracker.seed = kBuiltinRunSeed;
  NAMO_TRY(memory.tracker.configure(scene, memory.templates, tracker, memory.plant));

  port::VirtualClock clock;
  firmware::LoopSettings loopSettings;
  loopSettings.maxTicks = kBuiltinMaxTicks;
  // Placement into the caller's storage (no heap); trivially destructible.
  static_assert(std::is_trivially_destructible_v<firmware::MainLoop>);
  firmware::MainLoop& loop = *new (memory.loop.bytes)
      firmware::MainLoop(loopSettings, {clock, memory.tracker, memory.plant, sinkLog, &memory.executive});
  // As `namo sim`: tick until the executive has finished and held the robot
  // standing for ticksAfterFinish ticks, or the tick budget ends.
  Status loopStatus = Status::kOk;
  std::int64_t finishedTicks = 0;
  while (loop.stats().ticks < loopSettings.maxTicks) {
    loopStatus = loop.tick();
    if (loopStatus != Status::kOk) break;
    if (loop.stats().ticks % kBuiltinTorsoSampleTicks == 0) {
      hashPose(memory.plant.trueRobot(), &hash);
      hash.add(static_cast<std::int64_t>(memory.plant.heldObject()));
    }
    if (memory.executive.finished() && ++finishedTicks > loopSettings.ticksAfterFinish) break;
  }

  const exec::ExecResult& r = memory.executive.result();
  BuiltinRunResult& out = *result;
  out.phase = r.phase;
  out.status = loopStatus != Status::kOk ? loopStatus : r.status;
  out.replans = r.replans;
  out.plans = r.plans;
  out.manipulations = r.manipulations;
  out.ticks = loop.stats().ticks;
  out.execTimeUs = r.startUs >= 0 ? (r.endUs >= 0 ? r.endUs : clock.nowUs()) - r.startUs : 0;
  out.trueGoalDistance = geometry::norm(memory.plant.trueRobot().position() - scene.goal);
  out.goalReached = loopStatus == Status::kOk && r.phase == exec::Phase::kDone &&
                    out.trueGoalDistance <= scene.goalTolerance;
  out.collisions = memory.plant.collisions();
  out.postureWarnings = r.postureWarnings;
  out.maxNavNodes = events.maxNavNodes;
  out.maxNavOpen = events.maxNavOpen;
  out.execHash = memory.executive.hash();

  hash.addU64(out.execHash);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) hashPose(memory.plant.objectMotion(i), &hash);
  hash.addU64(static_cast<std::uint64_t>(out.phase));
  hash.addU64(static_cast<std::uint64_t>(out.status));
  hash.add(static_cast<std::int64_t>(out.replans));
  hash.add(static_cast<std::int64_t>(out.manipulations));
  hash.add(out.ticks);
  hash.add(out.execTimeUs);
  hash.add(out.collisions.robotTicks);
  hash.add(out.collisions.objectTicks);
  hash.add(out.collisions.minRobotClearance);
  out.hash = hash.value();
  return Status::kOk;
}

}  // namespace namo::sim_host
