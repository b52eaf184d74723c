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
  // (the mean of their end points); the radius encloses the shape.
  EXPECT_NEAR(s->robot.radius, 0.6032, 1e-4);
  EXPECT_NEAR(s->robot.start.x, 1.66, 0.02);
  EXPECT_NEAR(s->robot.start.y, 13.5 - 2.042, 0.02);
  EXPECT_NEAR(s->goal.x, 13.51, 0.02);
  EXPECT_NEAR(s->goal.y, 13.5 - 11.60, 0.02);
  // namosim's goal is a pose: heading 0 without an orientation path.
  EXPECT_TRUE(s->goalHasYaw);
  EXPECT_EQ(s->goalYaw, 0.0);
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
  EXPECT_NEAR(s->robot.radius, 0.0738, 1e-4);  // the 16-gon robot's circumscribed radius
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

// Writes svg to a temporary file and imports it.
struct Imported {
  std::unique_ptr<Scene> scene = std::make_unique<Scene>();
  std::string error;
  std::vector<std::string> notes;
  bool ok = false;
  Imported(const std::string& svg, const NamosimImportOptions& options = {}) {
    const auto dir = std::filesystem::temp_directory_path() / ("namo_import_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto path = dir / "t.svg";
    std::ofstream(path) << svg;
    ok = importNamosim(path.string(), *scene, error, options, &notes);
    std::filesystem::remove_all(dir);
  }
  [[nodiscard]] bool noted(const std::string& what) const {
    for (const auto& n : notes) {
      if (n.find(what) != std::string::npos) return true;
    }
    return false;
  }
};

const char* kRobotAndGoal =
    "<circle id='robot_0' cx='100' cy='900' r='30'/><rect id='goal_0' x='880' y='80' width='40' height='40'/>";

TEST(NamosimImport, TransformsAreIgnoredAsNamosimDoes) {
  // namosim reads each path's own data: the box stays at 0..100 cm however
  // its group and itself are transformed (SVG would put it at 400..600 cm).
  const Imported im(std::string("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 1000 1000'>"
                                "<g transform='scale(2)'><path id='box' type='movable' transform='translate(200 100)'"
                                " d='m 0,0 h 100 v 100 H 0 Z'/></g>") +
                    kRobotAndGoal + "</svg>");
  ASSERT_TRUE(im.ok) << im.error;
  const int box = findObject(*im.scene, "box");
  ASSERT_GE(box, 0);
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const auto& p : im.scene->objects[static_cast<std::size_t>(box)].footprint) {
    xmin = std::fmin(xmin, p.x);
    xmax = std::fmax(xmax, p.x);
    ymin = std::fmin(ymin, p.y);
    ymax = std::fmax(ymax, p.y);
  }
  EXPECT_NEAR(xmin, 0.0, 1e-9);
  EXPECT_NEAR(xmax, 1.0, 1e-9);
  EXPECT_NEAR(ymin, 9.0, 1e-9);
  EXPECT_NEAR(ymax, 10.0, 1e-9);
  EXPECT_TRUE(im.noted("'box': transform ignored"));
  EXPECT_NEAR(im.scene->robot.start.x, 1.0, 1e-3);
  EXPECT_NEAR(im.scene->goal.x, 9.0, 1e-6);
}

TEST(NamosimImport, SeveralRobotsTheFirstOrTheChosenOneTheOthersStatic) {
  const std::string svg =
      "<svg viewBox='0 0 1000 1000'><namo_config>"
      "<agent agent_id='robot_0'><goal goal_id='goal_0'/></agent>"
      "<agent agent_id='robot_1'><goal goal_id='goal_1'/></agent></namo_config>"
      "<circle id='robot_0' cx='100' cy='900' r='30'/><rect id='goal_0' x='880' y='80' width='40' height='40'/>"
      "<g id='robot_1'><path type='shape' d='M 480 480 h 40 v 40 h -40 z'/>"
      "<path type='orientation' d='M 500 500 L 500 400'/></g>"
      "<g id='goal_1'><path type='shape' d='M 880 880 h 40 v 40 h -40 z'/>"
      "<path type='orientation' d='M 900 900 L 1000 900'/></g></svg>";
  const Imported first(svg);
  ASSERT_TRUE(first.ok) << first.error;
  EXPECT_TRUE(first.noted("2 robots: importing the first, 'robot_0'"));
  const int other = findObject(*first.scene, "robot_1");
  ASSERT_GE(other, 0);
  EXPECT_FALSE(first.scene->objects[static_cast<std::size_t>(other)].movable);
  NamosimImportOptions o;
  o.robot = "robot_1";
  const Imported second(svg, o);
  ASSERT_TRUE(second.ok) << second.error;
  EXPECT_NEAR(second.scene->robot.start.x, 5.0, 1e-6);
  // Headings from the orientation paths (SVG y down: "up" is +y in the world).
  EXPECT_NEAR(second.scene->robot.start.yaw, 1.5707963267948966, 1e-6);
  EXPECT_TRUE(second.scene->goalHasYaw);
  EXPECT_NEAR(second.scene->goalYaw, 0.0, 1e-9);
  EXPECT_NEAR(second.scene->robot.radius, std::sqrt(0.08), 1e-4);  // a 40 cm square's circumradius
  EXPECT_GE(findObject(*second.scene, "robot_0"), 0);
  o.robot = "robot_7";
  const Imported missing(svg, o);
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(missing.error.find("no agent 'robot_7'"), std::string::npos) << missing.error;
}

TEST(NamosimImport, OddIdsAndUnusableShapesAreNamedNeverDroppedSilently) {
  const std::string huge(1 << 20, 'x');
  const Imported im(std::string("<svg viewBox='0 0 1000 1000'>") + kRobotAndGoal +
                    "<path id='caf\xe9\xff' type='movable' d='M 400 400 h 50 v 50 h -50 z'/>"
                    "<path id='" + huge + "' type='movable' d='M 600 400 h 50 v 50 h -50 z'/>"
                    "<path id='flat' type='movable' d='M 100 100 L 200 100'/>"
                    "<path id='empty' type='movable' d=''/>"
                    "<path id='bow' type='movable' d='M 300 600 L 400 700 L 400 600 L 300 700 Z'/>"
                    "<path id='far' type='wall' d='M 5000 5000 h 50 v 50 h -50 z'/></svg>");
  ASSERT_TRUE(im.ok) << im.error;
  EXPECT_GE(findObject(*im.scene, "caf__"), 0);  // bytes made printable
  const int big = findObject(*im.scene, std::string(limits::kMaxIdLength - 1, 'x'));
  EXPECT_GE(big, 0);
  EXPECT_TRUE(im.noted("dropped 'flat': its path encloses no area"));
  EXPECT_TRUE(im.noted("dropped 'empty': its path encloses no area"));
  EXPECT_TRUE(im.noted("'bow': self-intersecting outline"));
  EXPECT_TRUE(im.noted("dropped 'far': wholly outside the map"));
  for (const auto& n : im.notes) EXPECT_LT(n.size(), 300U) << "a note echoes a 1 MB id whole";
  // The scene writes as JSON (the writer refuses invalid UTF-8).
  std::string error;
  auto again = std::make_unique<Scene>();
  EXPECT_TRUE(parseScene(sceneToJson(*im.scene), *again, error)) << error;
}

// Arcs whose radii square to infinity put the centre at NaN (found by the
// namosim fuzzer: the sample count was a NaN cast to int). They are straight
// segments then, and every point stays finite.
TEST(NamosimImport, ArcsWithOverflowingRadiiAreStraightSegments) {
  const Imported im(std::string("<svg viewBox='0 0 1000 1000'>") + kRobotAndGoal +
                    "<path id='arc' type='movable' d='M 400 400 A 1e200 1e200 0 0 1 450 450 L 400 450 Z'/>"
                    "<path id='arc2' type='movable' d='M 600 400 a 1e300 1 0 1 0 50 50 l -50 0 z'/></svg>");
  ASSERT_TRUE(im.ok) << im.error;
  for (const char* id : {"arc", "arc2"}) {
    const int i = findObject(*im.scene, id);
    ASSERT_GE(i, 0) << id;
    const auto& fp = im.scene->objects[static_cast<std::size_t>(i)].footprint;
    EXPECT_EQ(fp.size(), 3U) << id;
    for (const auto& p : fp) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << id;
  }
}

TEST(NamosimImport, NamosimsLargeScenesImportWithinTheCapacities) {
  for (const char* f : {"willow_garage_center_small", "intersections_base"}) {
    SCOPED_TRACE(f);
    auto s = std::make_unique<Scene>();
    std::string error;
    ASSERT_TRUE(importNamosim(std::string("data/namosim/") + f + ".svg", *s, error)) << error;
    EXPECT_GT(s->objects.size(), 40U);
  }
}

}  // namespace
}  // namespace namo::port::host
