// The executive's replan input on mesh scenes (core/exec/plan_scene.hpp):
// at the start it is the scene `namo plan` loads, bit for bit, and plans the
// same plan; after an object moved, its hull and contacts are those of the
// mesh posed where it was tracked, as `namo plan` has them for a scene file
// with the object at that pose.
#include "core/exec/plan_scene.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "core/planner/namo_planner.hpp"
#include "port/host/json_util.hpp"
#include "port/host/plan_io.hpp"
#include "port/host/scene_io.hpp"

namespace namo::exec {
namespace {

using common::Status;
using geometry::Pose2;

struct Loaded {
  std::unique_ptr<planner::Scene> scene = std::make_unique<planner::Scene>();
  std::vector<port::host::ObjectExtras> extras;
  std::vector<planner::MeshView> meshes;
};

void load(const std::string& path, std::string_view text, Loaded* out) {
  std::string error;
  ASSERT_TRUE(port::host::parseScene(text, *out->scene, error, {}, path, &out->extras)) << error;
  out->meshes = port::host::meshViews(out->extras);
  out->scene->meshes = out->meshes.data();
}

std::string fileText(const std::string& path) {
  std::string text;
  std::string error;
  EXPECT_TRUE(port::host::json_util::readFile(path, text, error)) << error;
  return text;
}

// The plan file (`namo plan -o`) without its wall time.
std::string planText(const planner::Scene& scene, Status* status = nullptr) {
  auto ws = std::make_unique<planner::NamoWorkspace100>();
  auto plan = std::make_unique<planner::Plan>();
  const Status s = planner::planNamo(scene, planner::NamoSettings{}, *ws, *plan);
  if (status != nullptr) *status = s;
  plan->stats.planTimeUs = 0;
  return port::host::planToJson(scene, *plan, s);
}

struct Built {
  std::unique_ptr<planner::Scene> scene = std::make_unique<planner::Scene>();
  std::vector<planner::MeshView> meshes = std::vector<planner::MeshView>(limits::kMaxPlanMeshes);
  PlanSceneResult result;
};

Status build(const planner::Scene& scene, const std::vector<Pose2>& motion, Built* out) {
  auto mesh = std::make_unique<geometry::MeshWorkspace>();
  PlanSceneWorkspace ws{mesh.get()};
  out->result.scene = out->scene.get();
  out->result.meshes = out->meshes.data();
  return solvePlanScene({&scene, motion.data(), scene.robot.start}, ws, out->result);
}

void expectSameObjects(const planner::Scene& a, const planner::Scene& b) {
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    SCOPED_TRACE(a.objects[i].id.text);
    ASSERT_EQ(a.objects[i].footprint.size(), b.objects[i].footprint.size());
    for (std::size_t k = 0; k < a.objects[i].footprint.size(); ++k) {
      EXPECT_EQ(a.objects[i].footprint[k].x, b.objects[i].footprint[k].x);
      EXPECT_EQ(a.objects[i].footprint[k].y, b.objects[i].footprint[k].y);
    }
    ASSERT_EQ(a.meshes[i].count, b.meshes[i].count);
    for (std::uint32_t k = 0; k < a.meshes[i].count; ++k) {
      const geometry::Vec3& p = a.meshes[i].vertices_model[k];
      const geometry::Vec3& q = b.meshes[i].vertices_model[k];
      ASSERT_TRUE(p.x == q.x && p.y == q.y && p.z == q.z) << "vertex " << k;
    }
    EXPECT_EQ(a.meshes[i].T_world_model.x, b.meshes[i].T_world_model.x);
    EXPECT_EQ(a.meshes[i].T_world_model.y, b.meshes[i].T_world_model.y);
    EXPECT_EQ(a.meshes[i].T_world_model.yaw, b.meshes[i].T_world_model.yaw);
  }
}

TEST(PlanScene, AtTheStartTheExecutivePlansWhatNamoPlanPlans) {
  for (const char* name : {"figure1_chair_mesh", "figure4_table_chair_mesh", "two_doors_stool_chair_mesh"}) {
    SCOPED_TRACE(name);
    const std::string path = std::string("data/scenes/") + name + ".scene.json";
    Loaded in;
    ASSERT_NO_FATAL_FAILURE(load(path, fileText(path), &in));
    ASSERT_TRUE(hasMeshes(*in.scene));
    Built b;
    ASSERT_EQ(build(*in.scene, std::vector<Pose2>(in.scene->objects.size()), &b), Status::kOk);
    EXPECT_GE(b.result.meshesPosed, 1u);
    EXPECT_EQ(b.result.hullFallbacks, 0u);
    expectSameObjects(*b.scene, *in.scene);
    Status s = Status::kInternal;
    const std::string expected = planText(*in.scene, &s);
    EXPECT_EQ(s, Status::kOk);
    EXPECT_EQ(planText(*b.scene), expected);
  }
}

// Figure 1's chair turned 0.3 rad about its own centre and moved 0.3 m towards the robot.
TEST(PlanScene, AMovedMeshIsPlannedWhereItWasTracked) {
  const std::string path = "data/scenes/figure1_chair_mesh.scene.json";
  const std::string text = fileText(path);
  Loaded in;
  ASSERT_NO_FATAL_FAILURE(load(path, text, &in));
  const int chair = port::host::findObject(*in.scene, "chair");
  ASSERT_GE(chair, 0);
  const auto c = static_cast<std::size_t>(chair);
  const Pose2 start = in.extras[c].T_world_model;
  const Pose2 turn{0.0, 0.0, 0.3};
  const geometry::Vec2 r = turn.rotate(start.position());
  const Pose2 motion{start.x - 0.3 - r.x, start.y - r.y, 0.3};
  std::vector<Pose2> motions(in.scene->objects.size());
  motions[c] = motion;
  Built b;
  ASSERT_EQ(build(*in.scene, motions, &b), Status::kOk);
  // What `namo plan` loads with the chair's pose in the file moved so.
  const Pose2 now = motion.compose(start);
  nlohmann::json j = nlohmann::json::parse(text);
  for (auto& o : j["objects"]) {
    if (o["id"] == "chair") o["pose"] = {now.x, now.y, now.yaw};
  }
  Loaded moved;
  ASSERT_NO_FATAL_FAILURE(load(path, j.dump(), &moved));
  expectSameObjects(*b.scene, *moved.scene);
  EXPECT_EQ(planText(*b.scene), planText(*moved.scene));
  // The hull follows the pose: its centroid moved by the translation.
  const geometry::Vec2 before = geometry::centroid(in.scene->objects[c].footprint);
  const geometry::Vec2 after = geometry::centroid(b.scene->objects[c].footprint);
  EXPECT_NEAR(after.x - before.x, -0.3, 0.02);
  EXPECT_NEAR(after.y - before.y, 0.0, 0.02);
  EXPECT_EQ(b.result.hullFallbacks, 0u);
}

TEST(PlanScene, MeshScenesNeedAMeshWorkspace) {
  const std::string path = "data/scenes/figure1_chair_mesh.scene.json";
  Loaded in;
  ASSERT_NO_FATAL_FAILURE(load(path, fileText(path), &in));
  Built b;
  b.result.scene = b.scene.get();
  b.result.meshes = b.meshes.data();
  PlanSceneWorkspace none;
  const std::vector<Pose2> motion(in.scene->objects.size());
  EXPECT_EQ(solvePlanScene({in.scene.get(), motion.data(), in.scene->robot.start}, none, b.result),
            Status::kInvalidArgument);
}

}  // namespace
}  // namespace namo::exec
