#include "core/locomotion/nav_lattice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/common/dmath.hpp"
#include "tests/locomotion/nav_test_scenes.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::locomotion {
namespace {

using common::Status;
using test_scenes::TestScene;

NavWorkspace g_ws;  // 3.5 MiB: static, as on the target

// The action index whose application to `from` gives `to`, or -1.
int matchingAction(const geometry::Pose2& from, const geometry::Pose2& to) {
  for (std::size_t i = 0; i < kNavActionCount; ++i) {
    const geometry::Pose2 p = applyNavAction(from, navAction(i));
    if (std::fabs(p.x - to.x) < 1e-9 && std::fabs(p.y - to.y) < 1e-9 &&
        std::fabs(common::wrapAngle(p.yaw - to.yaw)) < 1e-9) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void expectLatticePath(const NavPath& path) {
  ASSERT_EQ(path.actions.size() + 1, path.poses_world.size());
  for (std::size_t i = 0; i + 1 < path.poses_world.size(); ++i) {
    const int a = matchingAction(path.poses_world[i], path.poses_world[i + 1]);
    ASSERT_GE(a, 0) << "transition " << i << " is none of the 41 actions";
    EXPECT_EQ(a, path.actions[i]);
  }
}

TEST(NavActions, FortyOneDistinctActionsAsDocumented) {
  std::set<std::pair<int, int>> seen;
  int backward = 0, rotate = 0, forward = 0;
  for (std::size_t i = 0; i < kNavActionCount; ++i) {
    const NavAction a = navAction(i);
    seen.insert({static_cast<int>(a.kind), a.turnBins});
    if (a.kind == NavActionKind::kBackward) ++backward;
    if (a.kind == NavActionKind::kRotate) {
      ++rotate;
      EXPECT_NE(a.turnBins, 0);
      EXPECT_LE(std::abs(a.turnBins), 10);  // within +-15 deg
    }
    if (a.kind == NavActionKind::kForward) {
      ++forward;
      EXPECT_GE(a.turnBins, -10);
      EXPECT_LE(a.turnBins, 9);
    }
  }
  EXPECT_EQ(seen.size(), 41u);
  EXPECT_EQ(backward, 1);
  EXPECT_EQ(rotate, 20);
  EXPECT_EQ(forward, 20);
  const geometry::Pose2 p = applyNavAction({1.0, 2.0, common::kHalfPi}, navAction(31));  // straight
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.2, 1e-12);
  const geometry::Pose2 b = applyNavAction({1.0, 2.0, 0.0}, navAction(0));
  EXPECT_NEAR(b.x, 0.9, 1e-12);
}

TEST(NavPlanner, FreeRoomPathReachesGoalWithLatticeActions) {
  TestScene scene;
  scene.bounds = {{0.0, 0.0}, {5.0, 5.0}};
  NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(scene, &obs), Status::kOk);
  NavQuery q;
  q.start_world = {0.8, 0.8, 0.3};
  q.goal_world = {4.0, 3.5};
  NavResult r;
  const Status rStatus = planNavigation({obs, q}, NavSettings{}, g_ws, r);
  ASSERT_EQ(rStatus, Status::kOk);
  expectLatticePath(r.path);
  const auto& last = r.path.poses_world.back();
  EXPECT_LE(std::hypot(last.x - 4.0, last.y - 3.5), q.goalTolerance);
  EXPECT_EQ(r.path.poses_world[0].x, 0.8);
  EXPECT_GT(test_scenes::minRule2Margin(scene, r.path, q.robotRadius), 0.0);
}

TEST(NavPlanner, Figure1SceneGoesThroughTheGapClearByRule2) {
  const TestScene scene = test_scenes::figure1Scene();
  NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(scene, &obs), Status::kOk);
  NavQuery q;
  q.start_world = {0.8, 1.2, 0.0};
  q.goal_world = {4.2, 3.8};
  NavResult r;
  const Status rStatus = planNavigation({obs, q}, NavSettings{}, g_ws, r);
  ASSERT_EQ(rStatus, Status::kOk) << common::toString(rStatus);
  expectLatticePath(r.path);
  EXPECT_GT(test_scenes::minRule2Margin(scene, r.path, q.robotRadius), 0.0);
  bool crossed = false;
  for (const auto& p : r.path.poses_world) crossed |= p.x > 2.4 && p.x < 2.6 && p.y > 2.1 && p.y < 2.9;
  EXPECT_TRUE(crossed);
}

// Seeded uniform draws (a 64-bit LCG); the seed is printed, for reruns.
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : m_state(seed) {
    std::printf("seed=%llu\n", static_cast<unsigned long long>(seed));
  }
  double operator()(double lo, double hi) {
    m_state = m_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(m_state >> 11) / 9007199254740992.0;
  }

 private:
  std::uint64_t m_state;
};

// A start pose and a goal anywhere in the 5 m x 5 m room, drawn in order.
NavQuery randomRoomQuery(Uniform& uniform) {
  NavQuery q;
  q.start_world = {uniform(0.4, 4.6), uniform(0.4, 4.6), uniform(-3.0, 3.0)};
  q.goal_world = {uniform(0.4, 4.6), uniform(0.4, 4.6)};
  return q;
}

TEST(NavPlanner, ManyRandomQueriesAreClearAndOnTheLattice) {
  const TestScene scene = test_scenes::figure4Scene();
  NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(scene, &obs), Status::kOk);
  Uniform uniform(12345u);
  int solved = 0;
  for (int i = 0; i < 12; ++i) {
    NavQuery q = randomRoomQuery(uniform);
    NavResult r;
    const Status rStatus = planNavigation({obs, q}, NavSettings{}, g_ws, r);
    if (rStatus == Status::kCollision) continue;  // sampled start inside clutter
    EXPECT_TRUE(rStatus == Status::kOk || rStatus == Status::kNoSolution ||
                rStatus == Status::kBudgetExhausted) << common::toString(rStatus);
    if (rStatus != Status::kOk) continue;
    ++solved;
    expectLatticePath(r.path);
    EXPECT_GT(test_scenes::minRule2Margin(scene, r.path, q.robotRadius), 0.0) << "query " << i;
  }
  EXPECT_GE(solved, 5);
}

// A workspace that replays node positions (as the Cortex-M7 image's does)
// instead of keeping them gives the same bits: statuses, counts, costs and
// every pose, on random Figure 4 queries solved, failed and cut off by the
// budget.
NavWorkspaceN<limits::kMaxNavNodes, limits::kNavHashSlots, limits::kMaxNavOpen, limits::kNavHeuristicCells, false>
    g_replayWs;

TEST(NavPlanner, ReplayedPositionsGiveTheSameBitsAsKeptOnes) {
  EXPECT_EQ(g_replayWs.positions(), nullptr);
  EXPECT_NE(g_ws.positions(), nullptr);
  NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(test_scenes::figure4Scene(), &obs), Status::kOk);
  Uniform uniform(777u);
  int solved = 0;
  int budget = 0;
  for (int i = 0; i < 16; ++i) {
    NavQuery q = randomRoomQuery(uniform);
    q.goalHasYaw = i % 2 == 0;
    q.goalYaw = uniform(-3.0, 3.0);
    NavSettings s;
    s.expansionBudget = i % 4 == 3 ? 300 : 20000;  // some cut off mid-search
    NavResult kept;
    NavResult replayed;
    const Status keptStatus = planNavigation({obs, q}, s, g_ws, kept);
    const Status replayedStatus = planNavigation({obs, q}, s, g_replayWs, replayed);
    SCOPED_TRACE(i);
    EXPECT_EQ(replayedStatus, keptStatus);
    EXPECT_EQ(replayed.expansions, kept.expansions);
    EXPECT_EQ(replayed.nodes, kept.nodes);
    EXPECT_EQ(replayed.openPeak, kept.openPeak);
    EXPECT_EQ(replayed.cost, kept.cost);
    ASSERT_EQ(replayed.path.poses_world.size(), kept.path.poses_world.size());
    for (std::size_t k = 0; k < kept.path.poses_world.size(); ++k) {
      // Exact: the same arithmetic in the same order.
      EXPECT_EQ(replayed.path.poses_world[k].x, kept.path.poses_world[k].x);
      EXPECT_EQ(replayed.path.poses_world[k].y, kept.path.poses_world[k].y);
      EXPECT_EQ(replayed.path.poses_world[k].yaw, kept.path.poses_world[k].yaw);
      if (k + 1 < kept.path.poses_world.size()) {
        EXPECT_EQ(replayed.path.actions[k], kept.path.actions[k]);
      }
    }
    solved += keptStatus == Status::kOk ? 1 : 0;
    budget += keptStatus == Status::kBudgetExhausted ? 1 : 0;
  }
  EXPECT_GE(solved, 5);
  EXPECT_GE(budget, 1);
}

TEST(NavPlanner, GoalYawIsReached) {
  TestScene scene;
  scene.bounds = {{0.0, 0.0}, {4.0, 4.0}};
  NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(scene, &obs), Status::kOk);
  NavQuery q;
  q.start_world = {1.0, 1.0, 0.0};
  q.goal_world = {2.0, 1.0};
  q.goalHasYaw = true;
  q.goalYaw = common::kHalfPi;
  NavResult r;
  const Status rStatus = planNavigation({obs, q}, NavSettings{}, g_ws, r);
  ASSERT_EQ(rStatus, Status::kOk);
  EXPECT_LE(std::fabs(common::wrapAngle(r.path.poses_world.back().yaw - common::kHalfPi)), q.yawTolerance);
}

TEST(NavPlanner, EnclosedStartEndsWithNoSolutionWithinBudget) {
  // A pocket where the centre has a 0.2 m square to move in.
  TestScene scene;
  scene.bounds = {{0.0, 0.0}, {5.0, 5.0}};
  scene.boxes = {{0.5, 0.5, 1.0, 2.5}, {1.0, 0.5, 1.8, 0.9}, {1.0, 1.6, 1.8, 2.5},
                 {1.8, 0.5, 2.3, 2.5}};
  NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(scene, &obs), Status::kOk);
  NavQuery q;
  q.start_world = {1.4, 1.25, 0.0};
  q.goal_world = {4.0, 4.0};
  NavSettings s;
  NavResult r;
  Status rStatus = planNavigation({obs, q}, s, g_ws, r);
  EXPECT_EQ(rStatus, Status::kNoSolution) << common::toString(rStatus);
  EXPECT_EQ(r.expansions, 0u);  // the free-space grid proves it up front
  // Without the grid the lattice search itself exhausts the pocket.
  s.gridHeuristic = false;
  rStatus = planNavigation({obs, q}, s, g_ws, r);
  EXPECT_EQ(rStatus, Status::kNoSolution) << common::toString(rStatus);
  EXPECT_LE(r.expansions, s.expansionBudget);
  EXPECT_GT(r.expansions, 100u);
}

TEST(NavPlanner, EnclosedGoalInAnOpenRoomEndsWithinTheBudget) {
  // The goal sits in a closed box. The grid proves it unreachable at once;
  // the Euclidean-only search cannot (millions of lattice states) and must
  // stop at its budget.
  TestScene scene;
  scene.bounds = {{0.0, 0.0}, {5.0, 5.0}};
  scene.boxes = {{3.0, 3.0, 4.5, 3.1}, {3.0, 4.4, 4.5, 4.5}, {3.0, 3.1, 3.1, 4.4}, {4.4, 3.1, 4.5, 4.4}};
  NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(scene, &obs), Status::kOk);
  NavQuery q;
  q.start_world = {1.0, 1.0, 0.0};
  q.goal_world = {3.75, 3.75};
  NavSettings s;
  s.expansionBudget = 5000;
  NavResult r;
  Status rStatus = planNavigation({obs, q}, s, g_ws, r);
  EXPECT_EQ(rStatus, Status::kNoSolution) << common::toString(rStatus);
  s.gridHeuristic = false;
  rStatus = planNavigation({obs, q}, s, g_ws, r);
  EXPECT_EQ(rStatus, Status::kBudgetExhausted) << common::toString(rStatus);
  EXPECT_EQ(r.expansions, s.expansionBudget);
  EXPECT_TRUE(r.path.poses_world.empty());
}

// The heuristic's free-space bound is admissible: from every pose of a
// random action sequence it is at most what the rest of the sequence costs,
// with the goal placed (and its yaw, or not) anywhere that sequence ends
// inside. Sequences mix forward steps with turns, rotations and back steps;
// the settings include cheap back steps, cheap rotations and no turn cost,
// where the bound's relaxations are tightest.
TEST(NavFreeSpaceBound, NeverExceedsWhatAnActionSequenceToTheGoalCosts) {
  NavSettings cheapBack;
  cheapBack.backwardCost = 100;
  cheapBack.rotateCost = 10;
  cheapBack.turnCost = 20;
  NavSettings noTurn;
  noTurn.turnCost = 0;
  NavSettings dearForward;
  dearForward.forwardCost = 400;
  dearForward.backwardCost = 120;
  dearForward.rotateCost = 500;
  const NavSettings settingsSet[] = {NavSettings{}, cheapBack, noTurn, dearForward};
  Uniform uniform(20261217u);
  int checked = 0;
  int tight = 0;  // within 5 % of the sequence's cost: the bound is not trivially low
  for (int i = 0; i < 4000; ++i) {
    const NavSettings& settings = settingsSet[i % 4];
    geometry::Pose2 poses[26];
    std::int64_t costAfter[26];  // cost of the actions from pose k on
    const int n = 1 + static_cast<int>(uniform(0.0, 25.0));
    poses[0] = {uniform(-2.0, 2.0), uniform(-2.0, 2.0), uniform(-3.1, 3.1)};
    std::int32_t actionCosts[25];
    for (int k = 0; k < n; ++k) {
      const double pick = uniform(0.0, 1.0);
      // 60 % forward (a third of them straight), 25 % rotations, 15 % back.
      const std::size_t index = pick < 0.2 ? 31 : pick < 0.6 ? 21 + static_cast<std::size_t>(uniform(0.0, 20.0))
                                : pick < 0.85 ? 1 + static_cast<std::size_t>(uniform(0.0, 20.0)) : 0;
      const NavAction a = navAction(index);
      poses[k + 1] = applyNavAction(poses[k], a);
      const int turn = a.turnBins < 0 ? -a.turnBins : a.turnBins;
      actionCosts[k] = a.kind == NavActionKind::kBackward ? settings.backwardCost
                       : a.kind == NavActionKind::kRotate ? settings.rotateCost + settings.turnCost * turn
                                                          : settings.forwardCost + settings.turnCost * turn;
    }
    costAfter[n] = 0;
    for (int k = n - 1; k >= 0; --k) costAfter[k] = costAfter[k + 1] + actionCosts[k];
    NavQuery q;
    q.goalTolerance = uniform(0.0, 0.3);
    const double r = 0.999 * q.goalTolerance * uniform(0.0, 1.0);
    const double angle = uniform(-3.1, 3.1);
    q.goal_world = {poses[n].x + r * std::cos(angle), poses[n].y + r * std::sin(angle)};
    q.goalHasYaw = uniform(0.0, 1.0) < 0.6;
    q.yawTolerance = uniform(0.014, 0.2);
    // The goal yaw within its tolerance of where the sequence ends, and not
    // necessarily wrapped.
    q.goalYaw = poses[n].yaw + 0.999 * q.yawTolerance * uniform(-1.0, 1.0) + 2.0 * common::kPi * (i % 3 - 1);
    for (int k = 0; k <= n; ++k) {
      const std::int32_t h = navFreeSpaceBound(poses[k], q, settings);
      ASSERT_LE(h, costAfter[k]) << "sequence " << i << " pose " << k << " of " << n;
      ++checked;
      if (costAfter[k] > 0 && 20 * h >= 19 * costAfter[k]) ++tight;
    }
  }
  std::printf("%d bounds checked, %d within 5 %% of the sequence's cost\n", checked, tight);
  EXPECT_GT(tight, checked / 60);  // 2.1 % with this seed: a bound 5 % too high fails above
}

// The bound charges the turn a walk needs: facing away from a goal 1.3 m
// ahead costs at least half a turn more than facing it; facing it, the bound
// counts steps: more than the 1.25 m to walk, at most the 7 steps it takes.
TEST(NavFreeSpaceBound, ChargesTheTurnTowardsTheGoal) {
  NavQuery q;
  q.goal_world = {1.3, 0.0};
  q.goalTolerance = 0.05;
  const NavSettings s;
  const std::int32_t facing = navFreeSpaceBound({0.0, 0.0, 0.0}, q, s);
  const std::int32_t away = navFreeSpaceBound({0.0, 0.0, common::kPi}, q, s);
  EXPECT_GT(facing, 1250);
  EXPECT_LE(facing, 7 * s.forwardCost);
  // Half a turn is 120 bins, turnCost each.
  EXPECT_GE(away, facing + 120 * s.turnCost);
  q.goalHasYaw = true;
  q.goalYaw = common::kHalfPi;  // and a quarter turn at the goal, less the tolerance
  const std::int32_t withYaw = navFreeSpaceBound({0.0, 0.0, 0.0}, q, s);
  EXPECT_GE(withYaw, facing + (60 - 2) * s.turnCost);
}

TEST(NavPlanner, PlainAStarWithTheGridIsNoDearerThanWeighted) {
  // A small room (plain A* over 240 yaw bins is expensive). Weight 1
  // (admissible heuristic) must find a path at most as dear as weight 1.5.
  TestScene scene;
  scene.bounds = {{0.0, 0.0}, {1.8, 1.2}};
  NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(scene, &obs), Status::kOk);
  NavQuery q;
  q.start_world = {0.4, 0.6, 2.0};
  q.goal_world = {1.4, 0.5};
  q.goalTolerance = 0.05;
  NavSettings s;
  s.heuristicWeight = 1.0;
  NavResult optimal;
  const Status optimalStatus = planNavigation({obs, q}, s, g_ws, optimal);
  s.heuristicWeight = 1.5;
  NavResult weighted;
  const Status weightedStatus = planNavigation({obs, q}, s, g_ws, weighted);
  ASSERT_EQ(optimalStatus, Status::kOk) << common::toString(optimalStatus) << " after " << optimal.expansions;
  ASSERT_EQ(weightedStatus, Status::kOk);
  std::printf("A* %zu expansions cost %lld; weighted %zu expansions cost %lld\n", optimal.expansions,
              static_cast<long long>(optimal.cost), weighted.expansions, static_cast<long long>(weighted.cost));
  EXPECT_LE(optimal.cost, weighted.cost);
  expectLatticePath(optimal.path);
}

TEST(NavPlanner, GridHeuristicFindsDetoursBehindWalls) {
  // The robot behind a wall that is open only at the far end: the
  // Euclidean term alone floods the pocket; the grid term goes round.
  TestScene scene;
  scene.bounds = {{0.0, 0.0}, {5.0, 4.0}};
  scene.boxes = {{2.0, 0.0, 2.1, 3.0}};
  NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(scene, &obs), Status::kOk);
  NavQuery q;
  q.start_world = {1.2, 1.0, 0.0};
  q.goal_world = {3.0, 1.0};
  NavSettings s;
  NavResult withGrid;
  const Status withGridStatus = planNavigation({obs, q}, s, g_ws, withGrid);
  s.gridHeuristic = false;
  NavResult euclid;
  const Status euclidStatus = planNavigation({obs, q}, s, g_ws, euclid);
  ASSERT_EQ(withGridStatus, Status::kOk);
  std::printf("detour: grid %zu expansions, Euclidean %zu expansions (%s)\n", withGrid.expansions,
              euclid.expansions, common::toString(euclidStatus));
  EXPECT_TRUE(euclidStatus == Status::kBudgetExhausted || euclid.expansions > 2 * withGrid.expansions);
  EXPECT_GT(test_scenes::minRule2Margin(scene, withGrid.path, q.robotRadius), 0.0);
}

TEST(NavPlanner, BudgetExhaustedIsItsOwnStatus) {
  const TestScene scene = test_scenes::figure1Scene();
  NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(scene, &obs), Status::kOk);
  NavQuery q;
  q.start_world = {0.8, 1.2, 0.0};
  q.goal_world = {4.2, 3.8};
  NavSettings s;
  s.expansionBudget = 50;
  NavResult r;
  const Status rStatus = planNavigation({obs, q}, s, g_ws, r);
  EXPECT_EQ(rStatus, Status::kBudgetExhausted);
  EXPECT_EQ(r.expansions, 50u);
}

TEST(NavPlanner, BadInputGivesClearStatus) {
  const TestScene scene = test_scenes::figure1Scene();
  NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(scene, &obs), Status::kOk);
  NavQuery q;
  q.start_world = {NAN, 1.0, 0.0};
  NavResult r;
  Status rStatus = planNavigation({obs, q}, NavSettings{}, g_ws, r);
  EXPECT_EQ(rStatus, Status::kInvalidArgument);
  q.start_world = {2.5, 1.0, 0.0};  // inside the wall
  rStatus = planNavigation({obs, q}, NavSettings{}, g_ws, r);
  EXPECT_EQ(rStatus, Status::kCollision);
  q.start_world = {0.8, 1.0, 0.0};
  NavSettings s;
  s.heuristicWeight = 0.5;
  rStatus = planNavigation({obs, q}, s, g_ws, r);
  EXPECT_EQ(rStatus, Status::kInvalidArgument);
  // A tapered extra needs a slope in (0, 1] and an extra in [0, 1] m.
  NavQuery tapered = q;
  tapered.taperedExtra_m = 0.1;
  tapered.taperSlope = 0.0;
  EXPECT_EQ(planNavigation({obs, tapered}, NavSettings{}, g_ws, r), Status::kInvalidArgument);
  tapered.taperSlope = 0.5;
  tapered.taperedExtra_m = -0.1;
  EXPECT_EQ(planNavigation({obs, tapered}, NavSettings{}, g_ws, r), Status::kInvalidArgument);
  tapered.taperedExtra_m = NAN;
  EXPECT_EQ(planNavigation({obs, tapered}, NavSettings{}, g_ws, r), Status::kInvalidArgument);
  geometry::Polygon line;
  (void)line.pushBack({0, 0});
  (void)line.pushBack({1, 1});
  (void)line.pushBack({2, 2});
  EXPECT_EQ(addConvexObstacle(&obs, line), Status::kDegenerate);
}

TEST(NavPlanner, PlanningAllocatesNothing) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  const TestScene scene = test_scenes::figure1Scene();
  static NavObstacles obs;
  ASSERT_EQ(test_scenes::toObstacles(scene, &obs), Status::kOk);
  NavQuery q;
  q.start_world = {0.8, 1.2, 0.0};
  q.goal_world = {4.2, 3.8};
  static NavResult r;
  test::AllocationCounter counter;
  const Status rStatus = planNavigation({obs, q}, NavSettings{}, g_ws, r);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(rStatus, Status::kOk);
}

}  // namespace
}  // namespace namo::locomotion
