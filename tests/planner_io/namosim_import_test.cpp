// namosim import: the three scenes of data/namosim convert into valid scenes
// with the robot, goal, walls and movable boxes where the SVGs put them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/planner/scene.hpp"
#include "port/host/namosim_import.hpp"
#include "port/host/scene_io.hpp"

namespace namo::port::host {
namespace {

using planner::Scene;

int countMovable(const Scene& s) {
  int n = 0;
  for (const auto& o : s.objects) n += o.movable ? 1 : 0;
  return n;
}

TEST(NamosimImport, TwoObstaclesScene) {
  auto s = std::make_unique<Scene>();
  std::string error;
  std::vector<std::string> notes;
  ASSERT_TRUE(importNamosim("data/namosim/1_robot_2_obstacles.svg", *s, error, {}, &notes)) << error;
  EXPECT_STREQ(s->name.text, "1_robot_2_obstacles");
  EXPECT_DOUBLE_EQ(s->bounds.max.x, 15.3);  // viewBox 1530 cm
  EXPECT_DOUBLE_EQ(s->bounds.max.y, 13.5);
  EXPECT_EQ(countMovable(*s), 2);
  // box_1: SVG x 454.66..614.66, y 576.34..736.34 (cm, y down).
  const int box = findObject(*s, "box_1");
  ASSERT_GE(box, 0);
  double xmin = 1e9, ymax = -1e9;
  for (const auto& p : s->objects[static_cast<std::size_t>(box)].footprint) {
    xmin = std::fmin(xmin, p.x);
    ymax = std::fmax(ymax, p.y);
  }
  EXPECT_NEAR(xmin, 4.5465579, 1e-6);
  EXPECT_NEAR(ymax, 13.5 - 5.7634399, 1e-6);
  // Robot: a 60 cm circle drawn as 16 Bezier segments around (166.3, 204.2)
  // (the mean of their end points).
  EXPECT_NEAR(s->robot.radius, 0.60, 0.01);
  EXPECT_NEAR(s->robot.start.x, 1.66, 0.02);
  EXPECT_NEAR(s->robot.start.y, 13.5 - 2.042, 0.02);
  EXPECT_NEAR(s->goal.x, 13.51, 0.02);
  EXPECT_NEAR(s->goal.y, 13.5 - 11.60, 0.02);
  // wall_3/wall_4 and wall_2/wall_1 overlap in the SVG: trimmed, noted.
  bool trimmed = false;
  for (const auto& n : notes) trimmed = trimmed || n.find("trimmed") != std::string::npos;
  EXPECT_TRUE(trimmed);
}

TEST(NamosimImport, TwoRoomsSceneWithArcRobot) {
  auto s = std::make_unique<Scene>();
  std::string error;
  ASSERT_TRUE(importNamosim("data/namosim/1_robot_2_rooms.svg", *s, error)) << error;
  EXPECT_EQ(countMovable(*s), 1);
  // robot_0: "a 60,60 ..." arcs around (366.26, 235.63).
  EXPECT_NEAR(s->robot.radius, 0.60, 0.005);
  EXPECT_NEAR(s->robot.start.x, 3.6626, 0.005);
  EXPECT_NEAR(s->robot.start.y, 7.5 - 2.3563, 0.005);
  EXPECT_GE(findObject(*s, "rect1009"), 0);
  EXPECT_GE(findObject(*s, "rect1009-6"), 0);
}

TEST(NamosimImport, NonConvexWallIsCutIntoConvexPieces) {
  auto s = std::make_unique<Scene>();
  std::string error;
  std::vector<std::string> notes;
  ASSERT_TRUE(importNamosim("data/namosim/minimal_stilman_2005.svg", *s, error, {}, &notes)) << error;
  int pieces = 0;
  double area = 0.0;
  for (const auto& o : s->objects) {
    if (std::string(o.id.text).rfind("wall_bottom_", 0) != 0) continue;
    ++pieces;
    const auto& f = o.footprint;
    for (std::size_t i = 0; i < f.size(); ++i) area += 0.5 * geometry::cross(f[i], f[(i + 1) % f.size()]);
  }
  EXPECT_GE(pieces, 3);
  // The U-shaped wall's area, from its outline in the SVG (cm^2 -> m^2).
  const double outer = (151.86303 - 0.2783074) * (147.25102 - 54.588197) + (57.96944 - 0.2783074) * 0.0;
  EXPECT_GT(area, 0.0);
  EXPECT_LT(area, outer * 1e-4);
  EXPECT_NEAR(s->robot.radius, 0.0725, 0.002);  // the 16-gon robot
  EXPECT_EQ(countMovable(*s), 1);
}

TEST(NamosimImport, ImportedScenesRoundTripThroughTheSceneFormat) {
  for (const char* f : {"1_robot_2_obstacles", "1_robot_2_rooms", "minimal_stilman_2005"}) {
    SCOPED_TRACE(f);
    auto s = std::make_unique<Scene>();
    auto t = std::make_unique<Scene>();
    std::string error;
    ASSERT_TRUE(importNamosim(std::string("data/namosim/") + f + ".svg", *s, error)) << error;
    ASSERT_TRUE(parseScene(sceneToJson(*s), *t, error)) << error;
    EXPECT_EQ(t->objects.size(), s->objects.size());
  }
}

TEST(NamosimImport, BadInputIsRefusedWithAMessage) {
  const auto dir = std::filesystem::temp_directory_path() / ("namo_import_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  struct Case {
    const char* svg;
    const char* expect;
  };
  const Case cases[] = {
      {"<svg viewBox='0 0 100 100'><path id='goal_0' d='M 1 1 h 2 v 2 z'/></svg>", "no robot shape"},
      {"<svg viewBox='0 0 100 100'><path id='robot_0' d='M 1 1 h 2 v 2 z'/></svg>", "no goal shape"},
      {"<svg viewBox='0 0 100 100'><path id='w' type='wall' d='M 1 1 X 2 2'/></svg>", "unsupported path command"},
      {"<svg viewBox='0 0 100 100'><g transform='frobnicate(2)'/></svg>", "unsupported transform"},
      {"<svg><unclosed></svg>", "not readable as XML"},
      {"<html/>", "root element is not <svg>"},
  };
  int i = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.svg);
    const auto path = dir / ("case" + std::to_string(i++) + ".svg");
    std::ofstream(path) << c.svg;
    auto s = std::make_unique<Scene>();
    std::string error;
    EXPECT_FALSE(importNamosim(path.string(), *s, error));
    EXPECT_NE(error.find(c.expect), std::string::npos) << error;
  }
  std::filesystem::remove_all(dir);
}

TEST(NamosimImport, GroupTransformsApply) {
  const auto dir = std::filesystem::temp_directory_path() / ("namo_import_tf_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "t.svg";
  // A 100 x 100 cm box translated by (200, 100) inside a group scaled by 2:
  // world x 400..600 cm, SVG y 200..400 -> world y (1000-400)..(1000-200) cm.
  std::ofstream(path) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 1000 1000'>"
                         "<g transform='scale(2)'><path id='box' type='movable' transform='translate(200 100)'"
                         " d='m 0,0 h 100 v 100 H 0 Z'/></g>"
                         "<circle id='robot_0' cx='100' cy='900' r='30'/>"
                         "<rect id='goal_0' x='880' y='80' width='40' height='40'/></svg>";
  auto s = std::make_unique<Scene>();
  std::string error;
  ASSERT_TRUE(importNamosim(path.string(), *s, error)) << error;
  const int box = findObject(*s, "box");
  ASSERT_GE(box, 0);
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const auto& p : s->objects[static_cast<std::size_t>(box)].footprint) {
    xmin = std::fmin(xmin, p.x);
    xmax = std::fmax(xmax, p.x);
    ymin = std::fmin(ymin, p.y);
    ymax = std::fmax(ymax, p.y);
  }
  EXPECT_NEAR(xmin, 4.0, 1e-9);
  EXPECT_NEAR(xmax, 6.0, 1e-9);
  EXPECT_NEAR(ymin, 6.0, 1e-9);
  EXPECT_NEAR(ymax, 8.0, 1e-9);
  EXPECT_NEAR(s->robot.start.x, 1.0, 1e-3);
  EXPECT_NEAR(s->robot.start.y, 1.0, 1e-3);
  EXPECT_NEAR(s->goal.x, 9.0, 1e-6);
  EXPECT_NEAR(s->goal.y, 9.0, 1e-6);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace namo::port::host
