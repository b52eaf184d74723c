// GENERATED FILE: do not edit. Written by tools/firmware_tables from
//   data/scenes/figure1_chair.scene.json
// Regenerate: cmake --build <build dir> --target regen_firmware_tables
// The test firmware_tables_current fails when this file differs from what
// the tool generates now.
#pragma once

#include "core/common/status.hpp"
#include "core/planner/scene.hpp"

namespace namo::firmware::generated {

// Scene "figure1_chair": 6 objects.
[[nodiscard]] inline common::Status figure1Scene(planner::Scene* scene) {
  using common::Status;
  // Field by field: a Scene temporary would take its whole size (52 KiB) of stack.
  scene->name = planner::Name{};
  scene->robot = planner::RobotSpec{};
  scene->objects.clear();
  const char* sceneName = "figure1_chair";
  for (std::size_t i = 0; sceneName[i] != 0 && i + 1 < limits::kMaxIdLength; ++i) scene->name.text[i] = sceneName[i];
  scene->bounds = {{0.0, 0.0}, {5.0, 5.0}};
  scene->robot.start = {0.80000000000000004, 2.5, 0.0};
  scene->robot.radius = 0.29999999999999999;
  scene->robot.reach = 0.80000000000000004;
  scene->goal = {4.2000000000000002, 2.5};
  scene->goalHasYaw = false;
  scene->goalYaw = 0.0;
  scene->goalTolerance = 0.10000000000000001;
  {
    planner::SceneObject o;
    const char* id = "wall_door_s";
    for (std::size_t i = 0; id[i] != 0 && i + 1 < limits::kMaxIdLength; ++i) o.id.text[i] = id[i];
    o.movable = false;
    o.objectClass = planner::ObjectClass::kSmall;
    o.zMin = 0.0;
    o.zMax = 0.80000000000000004;
    o.mass = 0.0;
    const double v[][2] = {{2.5, 0.0}, {2.6000000000000001, 0.0}, {2.6000000000000001, 2.0}, {2.5, 2.0}};
    for (const auto& p : v) NAMO_TRY(o.footprint.pushBack({p[0], p[1]}));
    NAMO_TRY(scene->objects.pushBack(o));
  }
  {
    planner::SceneObject o;
    const char* id = "wall_door_n";
    for (std::size_t i = 0; id[i] != 0 && i + 1 < limits::kMaxIdLength; ++i) o.id.text[i] = id[i];
    o.movable = false;
    o.objectClass = planner::ObjectClass::kSmall;
    o.zMin = 0.0;
    o.zMax = 0.80000000000000004;
    o.mass = 0.0;
    const double v[][2] = {{2.5, 3.0}, {2.6000000000000001, 3.0}, {2.6000000000000001, 5.0}, {2.5, 5.0}};
    for (const auto& p : v) NAMO_TRY(o.footprint.pushBack({p[0], p[1]}));
    NAMO_TRY(scene->objects.pushBack(o));
  }
  {
    planner::SceneObject o;
    const char* id = "chair";
    for (std::size_t i = 0; id[i] != 0 && i + 1 < limits::kMaxIdLength; ++i) o.id.text[i] = id[i];
    o.movable = true;
    o.objectClass = planner::ObjectClass::kSmall;
    o.zMin = 0.0;
    o.zMax = 0.90000000000000002;
    o.mass = 6.0;
    const double v[][2] = {{2.2999999999999998, 2.25}, {2.7999999999999998, 2.25}, {2.7999999999999998, 2.75}, {2.2999999999999998, 2.75}};
    for (const auto& p : v) NAMO_TRY(o.footprint.pushBack({p[0], p[1]}));
    NAMO_TRY(scene->objects.pushBack(o));
  }
  {
    planner::SceneObject o;
    const char* id = "bed";
    for (std::size_t i = 0; id[i] != 0 && i + 1 < limits::kMaxIdLength; ++i) o.id.text[i] = id[i];
    o.movable = false;
    o.objectClass = planner::ObjectClass::kSmall;
    o.zMin = 0.0;
    o.zMax = 0.80000000000000004;
    o.mass = 0.0;
    const double v[][2] = {{0.10000000000000001, 3.6000000000000001}, {1.5, 3.6000000000000001}, {1.5, 4.9000000000000004}, {0.10000000000000001, 4.9000000000000004}};
    for (const auto& p : v) NAMO_TRY(o.footprint.pushBack({p[0], p[1]}));
    NAMO_TRY(scene->objects.pushBack(o));
  }
  {
    planner::SceneObject o;
    const char* id = "table";
    for (std::size_t i = 0; id[i] != 0 && i + 1 < limits::kMaxIdLength; ++i) o.id.text[i] = id[i];
    o.movable = true;
    o.objectClass = planner::ObjectClass::kLarge;
    o.zMin = 0.0;
    o.zMax = 0.75;
    o.mass = 25.0;
    const double v[][2] = {{3.3999999999999999, 3.6000000000000001}, {4.5999999999999996, 3.6000000000000001}, {4.5999999999999996, 4.4000000000000004}, {3.3999999999999999, 4.4000000000000004}};
    for (const auto& p : v) NAMO_TRY(o.footprint.pushBack({p[0], p[1]}));
    NAMO_TRY(scene->objects.pushBack(o));
  }
  {
    planner::SceneObject o;
    const char* id = "shelf";
    for (std::size_t i = 0; id[i] != 0 && i + 1 < limits::kMaxIdLength; ++i) o.id.text[i] = id[i];
    o.movable = false;
    o.objectClass = planner::ObjectClass::kSmall;
    o.zMin = 0.0;
    o.zMax = 0.80000000000000004;
    o.mass = 0.0;
    const double v[][2] = {{3.6000000000000001, 0.10000000000000001}, {4.7999999999999998, 0.10000000000000001}, {4.7999999999999998, 0.5}, {3.6000000000000001, 0.5}};
    for (const auto& p : v) NAMO_TRY(o.footprint.pushBack({p[0], p[1]}));
    NAMO_TRY(scene->objects.pushBack(o));
  }
  return Status::kOk;
}

}  // namespace namo::firmware::generated
