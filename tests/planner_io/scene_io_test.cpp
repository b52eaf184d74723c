// Scene files: every malformed or impossible scene is refused with a message
// naming the field; valid scenes round-trip through sceneToJson.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/planner/scene.hpp"
#include "port/host/json_util.hpp"
#include "port/host/scene_io.hpp"

namespace namo::port::host {
namespace {

using planner::Scene;

struct BadCase {
  const char* file;
  const char* expect;  // substring of the message
};

// One fixture per error, tests/planner_io/scenes/bad/<file>.scene.json.
const BadCase kBad[] = {
    {"malformed_json", "line 7, column 18: malformed JSON (syntax error"},
    {"nan_literal", "malformed JSON"},
    {"number_overflow", "number overflow"},
    {"wrong_type_radius", "robot.radius: expected a number, got a string"},
    {"missing_goal", "goal: required field is missing"},
    {"missing_movable", "objects[0].movable: required field is missing"},
    {"bad_vertex", "objects[1].footprint[2]: expected [x, y] numbers"},
    {"short_vertex", "objects[1].footprint[1]: expected [x, y] numbers"},
    {"huge_value", "objects[0].footprint[0][0]: 1e+300 is out of range"},
    {"wrong_version", "namo_scene: expected format version 1"},
    {"duplicate_id", "objects[1].id: 'chair' is already used by objects[0]"},
    {"bad_class", "objects[0].class: expected \"small\" or \"large\""},
    {"too_few_points", "objects[0].footprint: needs at least 3 points"},
    {"degenerate_footprint", "objects[0].footprint: footprint has no area"},
    {"overlap", "objects[0] 'chair' and objects[1] 'table' overlap at the start"},
    {"robot_inside_object", "robot.pose: the robot (radius 0.3 m) starts inside objects[0] 'chair'"},
    {"robot_touching_object", "starts inside objects[0] 'chair'"},
    {"goal_outside_bounds", "goal: (5.5, 2.5) is outside the bounds"},
    {"empty_bounds", "bounds: expected xmin < xmax and ymin < ymax"},
    {"long_id", "objects[0].id: 'xxxxxxxx"},
    {"bad_height", "objects[0].height: zmin > zmax"},
    {"negative_radius", "robot.radius: must be positive"},
    {"top_level_array", "expected a JSON object at the top level, got an array"},
    {"too_many_objects", "objects: 1025 objects exceed the capacity of 1024 (limits::kMaxObjects)"},
    {"too_many_vertices", "objects[0].footprint: 65 points exceed the capacity of 64"},
};

TEST(SceneIo, LoadsTheValidFixture) {
  auto scene = std::make_unique<Scene>();
  std::string error;
  ASSERT_TRUE(loadSceneFile("tests/planner_io/scenes/io_room.scene.json", *scene, error)) << error;
  EXPECT_STREQ(scene->name.text, "io_room");
  EXPECT_DOUBLE_EQ(scene->bounds.max.x, 5.0);
  EXPECT_DOUBLE_EQ(scene->robot.start.x, 0.8);
  EXPECT_DOUBLE_EQ(scene->robot.reach, 0.8);
  EXPECT_DOUBLE_EQ(scene->goal.x, 4.2);
  EXPECT_FALSE(scene->goalHasYaw);
  ASSERT_EQ(scene->objects.size(), 3u);
  EXPECT_STREQ(scene->objects[0].id.text, "chair");
  EXPECT_TRUE(scene->objects[0].movable);
  EXPECT_EQ(scene->objects[0].objectClass, planner::ObjectClass::kSmall);
  EXPECT_DOUBLE_EQ(scene->objects[0].zMax, 0.9);
  EXPECT_DOUBLE_EQ(scene->objects[0].mass, 6.0);
  EXPECT_EQ(scene->objects[1].objectClass, planner::ObjectClass::kLarge);
  EXPECT_DOUBLE_EQ(scene->objects[1].zMax, 0.8);  // default
  EXPECT_FALSE(scene->objects[2].movable);
  EXPECT_EQ(scene->objects[2].footprint.size(), 4u);
  EXPECT_EQ(findObject(*scene, "table"), 1);
  EXPECT_EQ(findObject(*scene, "sofa"), -1);
}

TEST(SceneIo, DefaultsApplyWhenOptionalFieldsAreMissing) {
  const char* text = R"({"namo_scene": 1, "name": "d", "bounds": [0, 0, 3, 3],
    "robot": {"pose": [1, 1, 0]}, "goal": [2, 2, 0.5], "objects": []})";
  auto scene = std::make_unique<Scene>();
  std::string error;
  ASSERT_TRUE(parseScene(text, *scene, error)) << error;
  EXPECT_DOUBLE_EQ(scene->robot.radius, 0.3);
  EXPECT_DOUBLE_EQ(scene->robot.reach, 0.8);
  EXPECT_DOUBLE_EQ(scene->goalTolerance, 0.1);
  EXPECT_TRUE(scene->goalHasYaw);
  EXPECT_DOUBLE_EQ(scene->goalYaw, 0.5);
}

TEST(SceneIo, EveryBadFixtureIsRefusedNamingTheField) {
  for (const BadCase& c : kBad) {
    SCOPED_TRACE(c.file);
    auto scene = std::make_unique<Scene>();
    std::string error;
    const std::string path = std::string("tests/planner_io/scenes/bad/") + c.file + ".scene.json";
    EXPECT_FALSE(loadSceneFile(path, *scene, error));
    EXPECT_NE(error.find(c.expect), std::string::npos) << "message: " << error;
    EXPECT_EQ(error.rfind(path, 0), 0u) << "message should start with the file name: " << error;
  }
}

// Objects with a mesh (spec: mesh, pose, friction): the footprint is the
// hull of the posed mesh, the height its z range; a movable mesh object
// with no vertex 0.5 to 1.0 m high loads as fixed. Paths are relative to
// the scene file.
std::string meshScene(const std::string& object) {
  return R"({"namo_scene": 1, "name": "m", "bounds": [0, 0, 5, 5],
    "robot": {"pose": [0.8, 2.5, 0.0], "radius": 0.3, "reach": 0.8}, "goal": [4.2, 2.5],
    "objects": [)" + object + "]}";
}

TEST(SceneIo, MeshObjectsGetTheirFootprintHeightAndGraspability) {
  auto scene = std::make_unique<Scene>();
  std::string error;
  std::vector<ObjectExtras> extras;
  const std::string text = meshScene(
      R"({"id": "chair", "movable": true, "mesh": "../meshes/chair.obj", "pose": [2.55, 2.5, 0.0], "friction": 0.3},
         {"id": "stool", "movable": true, "mesh": "../meshes/stool.obj", "pose": [1.0, 1.0, 0.7853981633974483]},
         {"id": "box", "movable": true, "footprint": [[3.5, 3.5], [4.0, 3.5], [4.0, 4.0], [3.5, 4.0]]})");
  ASSERT_TRUE(parseScene(text, *scene, error, {}, "data/scenes/m.scene.json", &extras)) << error;
  ASSERT_EQ(extras.size(), 3U);
  const planner::SceneObject& chair = scene->objects[0];
  ASSERT_EQ(chair.footprint.size(), 4U);  // the hull of a box-parts chair: its 0.5 m square
  for (const geometry::Vec2& p : chair.footprint) {
    EXPECT_NEAR(std::fabs(p.x - 2.55), 0.25, 1e-12);
    EXPECT_NEAR(std::fabs(p.y - 2.5), 0.25, 1e-12);
  }
  EXPECT_EQ(chair.zMin, 0.0);
  EXPECT_NEAR(chair.zMax, 0.9, 1e-12);
  EXPECT_TRUE(chair.movable);
  EXPECT_TRUE(extras[0].graspable);
  EXPECT_EQ(extras[0].friction, 0.3);
  EXPECT_FALSE(extras[0].vertices_model.empty());
  // The stool is 0.45 m high: no contact by the paper's rule, so fixed.
  EXPECT_FALSE(scene->objects[1].movable);
  EXPECT_FALSE(extras[1].graspable);
  EXPECT_TRUE(extras[1].leftFixed);
  EXPECT_NEAR(scene->objects[1].zMax, 0.45, 1e-12);
  EXPECT_TRUE(scene->objects[2].movable);
  EXPECT_TRUE(extras[2].mesh.empty());
  EXPECT_EQ(extras[2].friction, 0.1);
  const std::vector<planner::MeshView> views = meshViews(extras);
  EXPECT_EQ(views[0].count, extras[0].vertices_model.size());
  EXPECT_EQ(views[2].count, 0U);
}

TEST(SceneIo, BadMeshObjectsAreRefusedNamingTheFieldAndFile) {
  const struct {
    const char* object;
    const char* expect;
  } cases[] = {
      {R"({"id": "c", "movable": true, "mesh": "../meshes/chair.obj"})", "objects[0].pose: required with a mesh"},
      {R"({"id": "c", "movable": true, "mesh": "../meshes/none.obj", "pose": [2, 2, 0]})",
       "objects[0].mesh: data/scenes/../meshes/none.obj"},
      {R"({"id": "c", "movable": true, "mesh": "../../tests/planner_io/scenes/bad/broken_vertex.obj", "pose": [2, 2, 0]})",
       "broken_vertex.obj:4:"},
      {R"({"id": "c", "movable": true, "mesh": "../meshes/chair.obj", "pose": [2.55, 2.5, 0],
           "footprint": [[2.3, 2.25], [2.8, 2.25], [2.8, 2.8], [2.3, 2.8]]})",
       "objects[0].footprint: differs from the hull of the posed mesh by 0.05"},
      {R"({"id": "c", "movable": true, "mesh": 3, "pose": [2, 2, 0]})", "objects[0].mesh: expected a string"},
      {R"({"id": "c", "movable": true, "mesh": "../meshes/chair.obj", "pose": [2.55, 2.5, 0], "friction": -1})",
       "objects[0].friction: must not be negative"},
      {R"({"id": "c", "movable": true})", "objects[0].footprint: required field is missing"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.expect);
    auto scene = std::make_unique<Scene>();
    std::string error;
    EXPECT_FALSE(parseScene(meshScene(c.object), *scene, error, {}, "data/scenes/m.scene.json"));
    EXPECT_NE(error.find(c.expect), std::string::npos) << "message: " << error;
  }
}

TEST(SceneIo, MissingFileIsAnError) {
  auto scene = std::make_unique<Scene>();
  std::string error;
  EXPECT_FALSE(loadSceneFile("tests/planner_io/scenes/does_not_exist.scene.json", *scene, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

TEST(SceneIo, TruncatedInputNeverCrashes) {
  std::string text;
  std::string error;
  ASSERT_TRUE(json_util::readFile("tests/planner_io/scenes/io_room.scene.json", text, error)) << error;
  auto scene = std::make_unique<Scene>();
  for (std::size_t n = 0; n + 2 < text.size(); n += 7) {
    EXPECT_FALSE(parseScene(std::string_view(text).substr(0, n), *scene, error)) << n;
    EXPECT_FALSE(error.empty());
  }
}

TEST(SceneIo, RoundTripThroughJsonKeepsEveryField) {
  auto a = std::make_unique<Scene>();
  auto b = std::make_unique<Scene>();
  std::string error;
  ASSERT_TRUE(loadSceneFile("tests/planner_io/scenes/io_room.scene.json", *a, error)) << error;
  const std::string text = sceneToJson(*a);
  ASSERT_TRUE(parseScene(text, *b, error)) << error << "\n" << text;
  EXPECT_STREQ(a->name.text, b->name.text);
  EXPECT_EQ(a->robot.start.x, b->robot.start.x);
  EXPECT_EQ(a->robot.radius, b->robot.radius);
  EXPECT_EQ(a->goalTolerance, b->goalTolerance);
  ASSERT_EQ(a->objects.size(), b->objects.size());
  for (std::size_t i = 0; i < a->objects.size(); ++i) {
    const auto& oa = a->objects[i];
    const auto& ob = b->objects[i];
    EXPECT_STREQ(oa.id.text, ob.id.text);
    EXPECT_EQ(oa.movable, ob.movable);
    EXPECT_EQ(oa.objectClass, ob.objectClass);
    EXPECT_EQ(oa.zMin, ob.zMin);
    EXPECT_EQ(oa.zMax, ob.zMax);
    EXPECT_EQ(oa.mass, ob.mass);
    ASSERT_EQ(oa.footprint.size(), ob.footprint.size());
    for (std::size_t k = 0; k < oa.footprint.size(); ++k) EXPECT_EQ(oa.footprint[k], ob.footprint[k]);
  }
  // Writing again gives the same text: the format is stable.
  EXPECT_EQ(text, sceneToJson(*b));
}

}  // namespace
}  // namespace namo::port::host
