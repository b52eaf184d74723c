// The scene suite in data/scenes: every file loads and passes validation,
// and the suite has the size and content the project relies on.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/planner/scene.hpp"
#include "port/host/scene_io.hpp"

namespace namo::port::host {
namespace {

std::vector<std::string> suiteFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator("data/scenes")) {
    const std::string p = e.path().string();
    if (p.size() > 11 && p.substr(p.size() - 11) == ".scene.json") files.push_back(p);
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(SceneSuite, EverySceneLoadsAndValidates) {
  const auto files = suiteFiles();
  ASSERT_GE(files.size(), 36u);
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    auto scene = std::make_unique<planner::Scene>();
    std::string error;
    EXPECT_TRUE(loadSceneFile(f, *scene, error)) << error;
    // The file name is the scene name.
    const std::string base = std::filesystem::path(f).filename().string();
    EXPECT_EQ(base, std::string(scene->name.text) + ".scene.json");
  }
}

TEST(SceneSuite, HasThePapersScenesAndUnsolvableOnes) {
  for (const char* name : {"figure1_chair", "figure4_table_chair", "trap_avoidlist", "unsolvable_wedged",
                           "unsolvable_goal_enclosed", "unsolvable_big_blocker"}) {
    auto scene = std::make_unique<planner::Scene>();
    std::string error;
    EXPECT_TRUE(loadSceneFile(std::string("data/scenes/") + name + ".scene.json", *scene, error)) << error;
  }
  // Figure 4 needs both classes.
  auto scene = std::make_unique<planner::Scene>();
  std::string error;
  ASSERT_TRUE(loadSceneFile("data/scenes/figure4_table_chair.scene.json", *scene, error)) << error;
  bool large = false;
  bool small = false;
  for (const auto& o : scene->objects) {
    large = large || (o.movable && o.objectClass == planner::ObjectClass::kLarge);
    small = small || (o.movable && o.objectClass == planner::ObjectClass::kSmall);
  }
  EXPECT_TRUE(large && small);
}

}  // namespace
}  // namespace namo::port::host
