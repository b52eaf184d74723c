// The scene suites on disk (data/scenes/, tests/planner/scenes/): every
// scene whose name starts with "unsolvable_" must answer no_plan; every
// hand-made one (not "gen*", the seeded generator's, whose solvability is
// not known) must be solved; every solved plan must pass the core checker;
// every plan (whatever its status) must equal its golden file in
// tests/planner/golden/ (stats.plan_time_us written as 0), so a change of
// answer shows. NAMO_UPDATE_GOLDEN=1 rewrites the golden files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/planner/namo_planner.hpp"
#include "core/planner/plan_check.hpp"
#include "port/host/plan_io.hpp"
#include "port/host/scene_io.hpp"

namespace namo::planner {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> sceneFiles() {
  std::vector<std::string> out;
  for (const char* dir : {"data/scenes", "tests/planner/scenes"}) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string p = e.path().string();
      if (p.size() > 11 && p.substr(p.size() - 11) == ".scene.json") out.push_back(p);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(PlannerSuite, EverySceneGetsItsExpectedAnswerAndGoldenPlan) {
  const std::vector<std::string> files = sceneFiles();
  ASSERT_GE(files.size(), 8U) << "scene suites missing (run from the repository root)";
  const bool update = std::getenv("NAMO_UPDATE_GOLDEN") != nullptr;
  auto ws = std::make_unique<NamoWorkspace100>();
  auto check = std::make_unique<PlanCheckWorkspace>();
  int solved = 0;
  int noPlan = 0;
  int errors = 0;
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    auto scene = std::make_unique<Scene>();
    std::string error;
    std::vector<port::host::ObjectExtras> extras;
    ASSERT_TRUE(port::host::loadSceneFile(file, *scene, error, {}, &extras)) << error;
    const std::vector<MeshView> meshes = port::host::meshViews(extras);
    scene->meshes = meshes.data();  // contacts on mesh objects at their vertices
    auto plan = std::make_unique<Plan>();
    // As `namo plan` does: scenes beyond the 100 m^2 preset on a coarser grid.
    NamoSettings settings;
    settings.resolution = resolutionToFit(scene->bounds, settings.resolution, limits::kGridCells100);
    const common::Status status = planNamo(*scene, settings, *ws, *plan);
    // Only running out of the work budget may end a plan in error here.
    EXPECT_TRUE(status == common::Status::kOk || status == common::Status::kNoSolution ||
                status == common::Status::kBudgetExhausted)
        << common::toString(status);
    const std::string name = fs::path(file).filename().string();
    const bool unsolvable = name.rfind("unsolvable_", 0) == 0;
    const bool generated = name.rfind("gen", 0) == 0;
    if (unsolvable) {
      EXPECT_EQ(status, common::Status::kNoSolution);
    } else if (!generated) {
      EXPECT_EQ(status, common::Status::kOk);
    }
    if (status == common::Status::kOk) {
      const PlanCheckResult r = checkPlan(*scene, *plan, *check);
      EXPECT_TRUE(r.valid()) << port::host::describePlanCheck(*scene, *plan, r);
      ++solved;
    } else if (status == common::Status::kNoSolution) {
      ++noPlan;
    } else {
      ++errors;
      std::printf("%s: error %s after %lld expansions\n", name.c_str(), common::toString(status),
                  static_cast<long long>(plan->stats.expansions));
    }
    plan->stats.planTimeUs = 0;
    const std::string json = port::host::planToJson(*scene, *plan, status);
    const std::string golden =
        "tests/planner/golden/" + name.substr(0, name.size() - 11) + ".plan.json";
    if (update) {
      std::ofstream(golden) << json;
    } else {
      ASSERT_TRUE(fs::exists(golden)) << golden << " missing (NAMO_UPDATE_GOLDEN=1 writes it)";
      EXPECT_EQ(json, readFile(golden)) << golden;
    }
  }
  std::printf("suite: %zu scenes, %d solved (all valid), %d no_plan, %d budget exhausted\n", files.size(),
              solved, noPlan, errors);
}

// The acceptance scene: a 0.45 m stool (no mesh vertex 0.5 to 1.0 m
// high) in one door, a chair with a back in the other. The plan moves the
// chair, grasping it at vertices of its back, and never the stool.
TEST(PlannerSuite, StoolInOneDoorChairWithABackInTheOther) {
  auto scene = std::make_unique<Scene>();
  std::string error;
  std::vector<port::host::ObjectExtras> extras;
  ASSERT_TRUE(port::host::loadSceneFile("data/scenes/two_doors_stool_chair_mesh.scene.json", *scene, error, {},
                                        &extras))
      << error;
  const std::vector<MeshView> meshes = port::host::meshViews(extras);
  scene->meshes = meshes.data();
  const int stool = port::host::findObject(*scene, "stool");
  const int chair = port::host::findObject(*scene, "chair");
  ASSERT_TRUE(extras[static_cast<std::size_t>(stool)].leftFixed);
  auto ws = std::make_unique<NamoWorkspace100>();  // 30 m^2
  auto plan = std::make_unique<Plan>();
  ASSERT_EQ(planNamo(*scene, NamoSettings{}, *ws, *plan), common::Status::kOk);
  int moves = 0;
  for (const PlanStep& s : plan->steps) {
    if (s.type != StepType::kManipulate) continue;
    ++moves;
    EXPECT_EQ(s.object, chair);
    for (std::uint8_t c = 0; c < s.contactCount; ++c) {
      EXPECT_GE(s.contacts[c].z, 0.5);
      EXPECT_LE(s.contacts[c].z, 1.0);
    }
  }
  EXPECT_EQ(moves, 1);
  auto check = std::make_unique<PlanCheckWorkspace>();
  const PlanCheckResult r = checkPlan(*scene, *plan, *check);
  EXPECT_TRUE(r.valid()) << port::host::describePlanCheck(*scene, *plan, r);
  // The same plan with the chair's contact 13 mm off its mesh (a 5 cm
  // vertex grid) is refused.
  for (PlanStep& s : plan->steps) {
    if (s.type == StepType::kManipulate) s.contacts[0].x += 0.013;
  }
  EXPECT_EQ(checkPlan(*scene, *plan, *check).violation, PlanViolation::kContactOffMesh);
}

}  // namespace
}  // namespace namo::planner
