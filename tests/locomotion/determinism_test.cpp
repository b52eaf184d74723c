// Cross-target determinism: a hash of the locomotion outputs on fixed input
// must be the same on x86-64, aarch64 and Cortex-M7.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>

#include "core/common/hash.hpp"
#include "core/locomotion/nav_lattice.hpp"
#include "core/locomotion/walk_generator.hpp"
#include "tests/locomotion/nav_test_scenes.hpp"

namespace namo::locomotion {
namespace {

using common::Status;

// x86-64 value; the lead confirms it on aarch64 (qemu) and Cortex-M7.
constexpr std::uint64_t kGoldenHash = 0x64f6600ab5d9bee4ULL;

NavWorkspace g_ws;

TEST(LocomotionDeterminism, HashOfGainsPathAndWalkMatchesGolden) {
  common::Hash64 hash;
  static PreviewGains gains;
  ASSERT_EQ(computePreviewGains(PreviewSettings{}, &gains), Status::kOk);
  hash.add(gains.gi);
  for (double v : gains.gx) hash.add(v);
  for (std::size_t j = 0; j < gains.count; ++j) hash.add(gains.gp[j]);

  const test_scenes::TestScene scene = test_scenes::figure1Scene();
  NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(scene, &obs), Status::kOk);
  NavQuery q;
  q.start_world = {0.8, 1.2, 0.1};
  q.goal_world = {4.2, 3.8};
  static NavResult r;
  const Status rStatus = planNavigation({obs, q}, NavSettings{}, g_ws, r);
  ASSERT_EQ(rStatus, Status::kOk);
  hash.add(static_cast<std::int64_t>(r.expansions));
  hash.add(r.cost);
  for (const auto& p : r.path.poses_world) {
    hash.add(p.x);
    hash.add(p.y);
    hash.add(p.yaw);
  }

  static WalkPlan plan;
  ASSERT_EQ(planFootsteps(r.path.poses_world, FootstepSettings{}, &plan), Status::kOk);
  for (const Footstep& f : plan.footsteps) {
    hash.add(f.T_world_foot.x);
    hash.add(f.T_world_foot.y);
    hash.add(f.T_world_foot.yaw);
  }
  WalkGenerator gen;
  ASSERT_EQ(gen.start(&plan, &gains), Status::kOk);
  WalkSample s;
  while (!gen.done()) {
    ASSERT_EQ(gen.tick(&s), Status::kOk);
    hash.add(s.com_world.x);
    hash.add(s.com_world.y);
    hash.add(s.zmpModel_world.x);
    hash.add(s.zmpModel_world.y);
    hash.add(s.T_world_torso.yaw);
  }
  std::printf("locomotion hash=0x%016" PRIx64 " (path poses %zu, ticks %" PRId64 ")\n", hash.value(),
              r.path.poses_world.size(), gen.tickCount());
  EXPECT_EQ(hash.value(), kGoldenHash);
}

}  // namespace
}  // namespace namo::locomotion
