// MANIP-SEARCH: the chair is pushed through the doorway and the table
// pulled, with grasps and motions inside the action space, and the answer
// is the least-work placement that opens the way.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "core/planner/manip_search.hpp"
#include "core/planner/namo_planner.hpp"
#include "tests/planner/test_scenes.hpp"

namespace namo::planner {
namespace {

using common::Status;

struct World {
  std::unique_ptr<NamoWorkspace25> ws = std::make_unique<NamoWorkspace25>();
  std::unique_ptr<Scene> scene = std::make_unique<Scene>();
  std::unique_ptr<HeuristicResult> h = std::make_unique<HeuristicResult>();
  NamoSettings settings;
  PlannerContext ctx;
  std::int32_t start = -1;

  Status heuristic() {
    NAMO_TRY(prepareWorld(*scene, settings, *ws, &ctx));
    const search::GridSpec& s = ctx.grid->spec();
    start = s.cellOf(scene->robot.start.position());
    const std::int32_t goal = s.cellOf(scene->goal);
    NAMO_TRY(search::staticDistanceField(goal, *ctx.grid, ctx.buffers.memory, ctx.budget, ctx.buffers.goalDistance));
    NAMO_TRY(search::crossingField(goal, *ctx.grid, ctx.buffers.memory, ctx.budget, ctx.buffers.crossings));
    AvoidList avoid;
    return findFirstObstacle({start, goal, ctx.buffers.labels[start], &avoid}, settings, ctx, *h);
  }
  ManipTarget target() const {
    ManipTarget t;
    t.robotCell = start;
    t.object = h->object;
    t.targetCell = h->entryCell;
    t.targetLabel = static_cast<std::uint16_t>(h->component);
    t.crossing = h->crossing.data();
    t.crossingCount = h->crossing.size();
    return t;
  }
};

// With the chair moved by `offset` (grid and labels rebuilt for it): can
// the torso, where the push leaves it, walk on to the goal?
bool goalReachableAfter(World& w, const Manipulation& m, Vec2 offset) {
  removeFromGrid(w.ctx, 2);
  w.ctx.offset[2] = offset;
  addToGrid(w.ctx, 2);
  EXPECT_EQ(relabelAll(w.ctx), Status::kOk);
  const std::int32_t goal = w.ctx.grid->spec().cellOf(w.scene->goal);
  const std::int32_t end = attachPoint(w.ctx, m.grasp.torso + offset, 0);
  const std::uint16_t* labels = w.ctx.buffers.labels;
  return end >= 0 && labels[end] == labels[goal];
}

// The index of m's grasp among the last call's grasps.
std::size_t graspIndex(const World& w, const Manipulation& m) {
  const ManipWorkspace& ws = *w.ctx.manip;
  for (std::size_t g = 0; g < ws.graspCount; ++g) {
    const Grasp& a = ws.grasps[g];
    if (a.torso.x == m.grasp.torso.x && a.torso.y == m.grasp.torso.y && a.yaw == m.grasp.yaw &&
        a.contacts[0].x == m.grasp.contacts[0].x && a.contacts[0].y == m.grasp.contacts[0].y) {
      return g;
    }
  }
  ADD_FAILURE() << "the answer's grasp is not among the grasps";
  return 0;
}

// Brute force over every grasp, direction and step of the object's search:
// no placement that opens the way costs less than the answer, the answer's
// work is walking plus mu m g |delta| with the scene's mass and friction,
// and one step less along its direction does not open the way.
void expectLeastWork(World& w, double mass, double friction) {
  Manipulation m;
  ASSERT_EQ(manipSearch(w.target(), w.settings, w.ctx, m), Status::kOk);
  const double d = norm(m.delta);
  EXPECT_NEAR(m.moveWork, friction * mass * 9.80665 * d, 1e-12 * m.moveWork);
  EXPECT_EQ(m.work, m.walkWork + m.moveWork);
  // Walking is at least the straight line from the robot's cell centre.
  const Vec2 from = w.ctx.grid->spec().centre(w.start);
  EXPECT_GE(m.walkWork, w.settings.walkWorkPerMetre * norm(m.grasp.torso - from) - 1e-9);
  const std::size_t answer = graspIndex(w, m);
  const bool answerPull = dot(m.delta, m.grasp.heading) < 0.0;
  const auto answerK = static_cast<std::int32_t>(std::lround(d / w.settings.manipStep));
  const auto steps = static_cast<std::int32_t>(std::floor(w.settings.maxManipDistance / w.settings.manipStep + 1e-9));
  const std::size_t grasps = w.ctx.manip->graspCount;
  std::int32_t opening = 0;
  std::int32_t checked = 0;
  for (std::size_t g = 0; g < grasps; ++g) {
    for (const bool pull : {false, true}) {
      for (std::int32_t k = 1; k <= steps; ++k) {
        PlacementCheck c;
        ASSERT_EQ(checkPlacement(w.target(), w.settings, w.ctx, g, pull, k, c), Status::kOk);
        if (!c.motionClear) break;  // blocked at k: every longer move too
        ++checked;
        if (g == answer && pull == answerPull && k == answerK) {
          EXPECT_TRUE(c.opens);
          EXPECT_EQ(c.work, m.work);
        }
        if (!c.opens) continue;
        ++opening;
        EXPECT_GE(c.work, m.work) << "grasp " << g << (pull ? " pull " : " push ") << k;
      }
    }
  }
  EXPECT_GT(opening, 1);  // the answer is not the only one: the order chose it
  EXPECT_GT(checked, opening);
  if (answerK > 1) {
    PlacementCheck less;
    ASSERT_EQ(checkPlacement(w.target(), w.settings, w.ctx, answer, answerPull, answerK - 1, less), Status::kOk);
    EXPECT_FALSE(less.opens);
  }
  std::printf("%s: %d placements clear, %d open the way; least work %.1f J (walk %.1f J, move %.3f m)\n",
              w.scene->name.text, checked, opening, m.work, m.walkWork, d);
}

TEST(ManipSearch, NoPlacementThatOpensTheWayCostsLess) {
  {
    World w;
    test::figure1(*w.scene);
    ASSERT_EQ(w.heuristic(), Status::kOk);
    expectLeastWork(w, 6.0, static_cast<double>(0.1F));  // the chair: 6 kg, the spec's default friction
  }
  {
    World w;
    test::figure4(*w.scene);
    w.scene->objects[2].friction = 0.5F;  // the table, 25 kg
    ASSERT_EQ(w.heuristic(), Status::kOk);
    ASSERT_EQ(w.h->object, 2);
    expectLeastWork(w, 25.0, 0.5);
  }
  {
    World w;
    test::figure4(*w.scene);
    w.scene->objects[2].mass = 0.0;  // none given: defaultMass
    ASSERT_EQ(w.heuristic(), Status::kOk);
    expectLeastWork(w, w.settings.defaultMass, static_cast<double>(0.1F));
  }
}

// Heavy or high-friction objects trade walking for displacement. Figure 1
// with a 1.4 m doorway: a 30 kg chair (mu 0.1) is pushed 0.9 m east from
// the grasp straight ahead; at 300 kg, or with mu 1, moving costs more
// than the 1.7 cm (17 J) of extra walk to a grasp that pushes it 0.4 m diagonally.
TEST(ManipSearch, MassAndFrictionTradeDisplacementForWalking) {
  auto solve = [](double mass, float friction, Manipulation* m) {
    World w;
    test::figure1(*w.scene);
    w.scene->objects[0].footprint[2].y = 1.8;  // wall_s: y 0 .. 1.8
    w.scene->objects[0].footprint[3].y = 1.8;
    w.scene->objects[1].footprint[0].y = 3.2;  // wall_n: y 3.2 .. 5
    w.scene->objects[1].footprint[1].y = 3.2;
    w.scene->objects[2].mass = mass;
    w.scene->objects[2].friction = friction;
    ASSERT_EQ(w.heuristic(), Status::kOk);
    ASSERT_EQ(w.h->object, 2);
    ASSERT_EQ(manipSearch(w.target(), w.settings, w.ctx, *m), Status::kOk);
  };
  Manipulation light;
  Manipulation heavy;
  Manipulation sticky;
  solve(30.0, 0.1F, &light);
  solve(300.0, 0.1F, &heavy);
  solve(30.0, 1.0F, &sticky);
  std::printf("30 kg mu 0.1: %.2f m, walk %.1f J; 300 kg: %.2f m, walk %.1f J; mu 1: %.2f m, walk %.1f J\n",
              norm(light.delta), light.walkWork, norm(heavy.delta), heavy.walkWork, norm(sticky.delta),
              sticky.walkWork);
  EXPECT_LT(norm(heavy.delta), norm(light.delta));
  EXPECT_GT(heavy.walkWork, light.walkWork);
  EXPECT_LT(norm(sticky.delta), norm(light.delta));
  EXPECT_GT(sticky.walkWork, light.walkWork);
}

TEST(ManipSearch, ChairIsPushedThroughTheDoorway) {
  World w;
  test::figure1(*w.scene);
  ASSERT_EQ(w.heuristic(), Status::kOk);
  ASSERT_EQ(w.h->object, 2);
  Manipulation m;
  ASSERT_EQ(manipSearch(w.target(), w.settings, w.ctx, m), Status::kOk);
  EXPECT_EQ(m.object, 2);
  EXPECT_EQ(m.grasp.contactCount, 1);
  // Small object: heading a multiple of 45 degrees, motion along it.
  const double k = m.grasp.yaw / (common::kPi / 4);
  EXPECT_NEAR(k, std::round(k), 1e-12);
  const double along = cross(m.grasp.heading, m.delta);
  EXPECT_NEAR(along, 0.0, 1e-12);
  // Through the doorway, east, by about a metre (1.1 m at 10 cm steps).
  const double d = norm(m.delta);
  EXPECT_GT(m.delta.x, 0.0);
  EXPECT_GE(d, 0.9);
  EXPECT_LE(d, 1.5);
  // The torso at the grasp is clear of the chair and within reach of the contact.
  const Vec2 c{m.grasp.contacts[0].x, m.grasp.contacts[0].y};
  EXPECT_LE(norm(c - m.grasp.torso), w.scene->robot.reach);
  EXPECT_GE(geometry::regionDistance(w.ctx.ref(2), m.grasp.torso), w.scene->robot.radius);
  EXPECT_LT(geometry::regionDistance(w.ctx.ref(2), c), 1e-9);
  // A push: the chair moves away from the torso, towards the contact.
  EXPECT_GT(dot(m.delta, c - m.grasp.torso), 0.0);
  // After the push the robot walks on to the goal; one manipStep less
  // (0.9 m) leaves no corridor walkMargin wider than the robot.
  const std::int32_t steps = static_cast<std::int32_t>(std::lround(d / w.settings.manipStep));
  PlacementCheck less;
  ASSERT_EQ(checkPlacement(w.target(), w.settings, w.ctx, graspIndex(w, m), false, steps - 1, less), Status::kOk);
  EXPECT_TRUE(less.motionClear);
  EXPECT_FALSE(less.opens);
  EXPECT_TRUE(goalReachableAfter(w, m, m.delta));
  EXPECT_GT(m.placementsTried, 0);
}

// The grasp poses' least distance [m] to any object but the chair, and how
// many of the last call's grasps come nearer than `near`.
std::int32_t graspsNearOthers(const World& w, double near, double* least) {
  std::int32_t count = 0;
  *least = 1e9;
  for (std::size_t g = 0; g < w.ctx.manip->graspCount; ++g) {
    double d = 1e9;
    for (std::size_t j = 0; j < w.ctx.objectCount; ++j) {
      if (j != 2) d = std::fmin(d, geometry::regionDistance(w.ctx.ref(j), w.ctx.manip->grasps[g].torso));
    }
    *least = std::fmin(*least, d);
    if (d < near) ++count;
  }
  return count;
}

// NamoSettings::graspRoom (physics): grasp poses keep that much more than a
// path's clearance from the walls beside the chair's doorway.
TEST(ManipSearch, GraspRoomKeepsGraspPosesOffTheOtherObjects) {
  World w;
  test::figure1(*w.scene);
  ASSERT_EQ(w.heuristic(), Status::kOk);
  Manipulation m;
  ASSERT_EQ(manipSearch(w.target(), w.settings, w.ctx, m), Status::kOk);
  const double need = w.ctx.pathNeed + 0.10;
  double least = 0.0;
  EXPECT_GT(graspsNearOthers(w, need, &least), 0) << "without it some grasp pose stands nearer a wall";
  w.settings.graspRoom = 0.10;
  ASSERT_EQ(manipSearch(w.target(), w.settings, w.ctx, m), Status::kOk);
  EXPECT_GT(w.ctx.manip->graspCount, 0u);
  EXPECT_EQ(graspsNearOthers(w, need, &least), 0) << "least " << least;
}

TEST(ManipSearch, TableIsPulledWithTwoHandsOnItsCentroidLine) {
  World w;
  test::figure4(*w.scene);
  ASSERT_EQ(w.heuristic(), Status::kOk);
  ASSERT_EQ(w.h->object, 2);
  Manipulation m;
  ASSERT_EQ(manipSearch(w.target(), w.settings, w.ctx, m), Status::kOk);
  ASSERT_EQ(m.grasp.contactCount, 2);
  const Vec2 c1{m.grasp.contacts[0].x, m.grasp.contacts[0].y};
  const Vec2 c2{m.grasp.contacts[1].x, m.grasp.contacts[1].y};
  // Motion perpendicular to the contact line, centroid on the line of action.
  EXPECT_NEAR(dot(c2 - c1, m.delta), 0.0, 1e-9);
  const Vec2 centroid = w.ctx.objects[2].centroid;
  const Vec2 dir = m.delta * (1.0 / norm(m.delta));
  EXPECT_LT(std::fabs(cross(dir, centroid - m.grasp.torso)), 0.05);
  EXPECT_LE(norm(c1 - m.grasp.torso), w.scene->robot.reach);
  EXPECT_LE(norm(c2 - m.grasp.torso), w.scene->robot.reach);
}

TEST(ManipSearch, StaticOrBoxedInObjectsGiveNothing) {
  World w;
  test::sealedRoom(*w.scene);
  w.scene->objects[2].movable = true;
  // Boxed in: walls right against the chair on both sides of the doorway.
  test::addBox(*w.scene, "block_w", 1.6, 2.0, 2.2, 3.0, false);
  test::addBox(*w.scene, "block_e", 2.8, 2.0, 3.4, 3.0, false);
  ASSERT_EQ(w.heuristic(), Status::kNoSolution);
  // The chair cannot move at all, and the walls behind it are static: P
  // has no path, and MANIP-SEARCH on the chair finds nothing.
  ManipTarget t;
  t.robotCell = w.start;
  t.object = 2;
  t.targetCell = w.ctx.grid->spec().cellOf(w.scene->goal);
  Manipulation m;
  EXPECT_EQ(manipSearch(t, w.settings, w.ctx, m), Status::kNoSolution);
  t.object = 0;  // a static wall
  EXPECT_EQ(manipSearch(t, w.settings, w.ctx, m), Status::kNoSolution);
}

}  // namespace
}  // namespace namo::planner
