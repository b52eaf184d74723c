#include "sim_host/plant/builtin_run.hpp"

#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>

#include "tests/support/alloc_counter.hpp"

namespace namo::sim_host {
namespace {

// Static: the workspaces are large (as on the firmware).
EmbeddedBuiltinRunStorage g_embedded;
BuiltinRunStorage<exec::SeparatePlanningMemory<planner::NamoWorkspace25, locomotion::NavWorkspace>> g_hostSized;

void print(const char* what, const BuiltinRunResult& r) {
  std::printf("%s: goal %s, %s, phase %s, replans %d, exec %.3f s, ticks %" PRId64 ", max lattice nodes %zu, open %zu, "
              "exec hash 0x%016" PRIx64 ", run hash 0x%016" PRIx64 "\n",
              what, r.goalReached ? "reached" : "missed", common::toString(r.status), exec::toString(r.phase),
              static_cast<int>(r.replans), 1e-6 * static_cast<double>(r.execTimeUs), r.ticks, r.maxNavNodes, r.maxNavOpen,
              r.execHash, r.hash);
}

// The shared constant: the host and aarch64 firmware and the Cortex-M7 image
// under qemu check the same one. On an intended change of behaviour, paste
// the hash this prints into kBuiltinRunHash (sim_host/plant/builtin_run.hpp).
TEST(BuiltinRun, ReachesTheGoalWithoutCollisionsAndGivesTheSharedHash) {
  BuiltinRunResult r;
  test::AllocationCounter counter;
  ASSERT_EQ(runBuiltinScene(g_embedded.memory(), nullptr, &r), common::Status::kOk);
  const std::size_t allocations = counter.count();
  print("embedded capacities", r);
  EXPECT_TRUE(r.goalReached) << common::toString(r.status) << " " << exec::toString(r.phase);
  EXPECT_EQ(r.status, common::Status::kOk);
  EXPECT_EQ(r.phase, exec::Phase::kDone);
  EXPECT_LE(r.trueGoalDistance, 0.1);
  EXPECT_EQ(r.manipulations, 1);
  EXPECT_EQ(r.collisions.robotTicks, 0);
  EXPECT_EQ(r.collisions.objectTicks, 0);
  EXPECT_LT(r.maxNavNodes, limits::kEmbeddedNavNodes);
  EXPECT_LT(r.maxNavOpen, limits::kEmbeddedNavOpen);
  EXPECT_EQ(r.hash, kBuiltinRunHash) << "actual built-in run hash: 0x" << std::hex << r.hash;
  if (test::allocationCountingAvailable()) {
    EXPECT_EQ(allocations, 0u);
  }
}

// The embedded capacities suffice: the host's give the same bits.
TEST(BuiltinRun, EmbeddedCapacitiesGiveTheHostSizedResult) {
  BuiltinRunResult embedded;
  BuiltinRunResult host;
  ASSERT_EQ(runBuiltinScene(g_embedded.memory(), nullptr, &embedded), common::Status::kOk);
  ASSERT_EQ(runBuiltinScene(g_hostSized.memory(), nullptr, &host), common::Status::kOk);
  print("host capacities", host);
  EXPECT_EQ(embedded.hash, host.hash);
  EXPECT_EQ(embedded.execHash, host.execHash);
  EXPECT_EQ(embedded.ticks, host.ticks);
}

}  // namespace
}  // namespace namo::sim_host
