// The planner's input: a NAMO scene (../shared/spec/scene-plan.md, version 1)
// in fixed-capacity form. World frame, z up, lengths [m], angles [rad].
#pragma once

#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/geometry/polygon.hpp"
#include "core/geometry/vec2.hpp"
#include "core/geometry/vec3.hpp"

namespace namo::planner {

// A NUL-terminated name (object ids, scene names).
struct Name {
  char text[limits::kMaxIdLength] = {};
};

enum class ObjectClass : std::uint8_t {
  kSmall = 0,  // one hand, pushed or pulled along one of 8 world directions
  kLarge = 1,  // two hands, walked perpendicular to the contact line
};

struct SceneObject {
  Name id;
  bool movable = false;
  ObjectClass objectClass = ObjectClass::kSmall;
  // Coefficient of sliding friction with the floor (spec default 0.1): the
  // work of moving the object (MANIP-SEARCH). A float so that it sits in the
  // padding after the flags: no SceneObject grows (the M7 image holds three
  // scenes); 7 digits are far below any friction measurement.
  float friction = 0.1F;
  // Footprint polygon as given (any order); the planner uses its convex hull.
  common::FixedVector<geometry::Vec2, limits::kMaxFootprintVertices> footprint;
  double zMin = 0.0;  // [m]
  double zMax = 0.8;  // [m]
  double mass = 0.0;  // [kg]; 0 when the scene gives none
};

// An object's mesh (spec/scene-plan.md, objects with a mesh): vertices in
// the model frame, not owned, and the model's pose at the start. Contacts
// on it follow the paper: mesh vertices 0.5 to 1.0 m high.
struct MeshView {
  const geometry::Vec3* vertices_model = nullptr;
  std::uint32_t count = 0;  // 0: no mesh
  geometry::Pose2 T_world_model;
};

struct RobotSpec {
  geometry::Pose2 start;  // T_world_torso at the start
  double radius = 0.3;    // [m] vertical cylinder enclosing the torso
  double reach = 0.8;     // [m] torso centre to grasp point, horizontal
};

struct Scene {
  Name name;
  geometry::Box2 bounds;  // outside is blocked
  RobotSpec robot;
  geometry::Vec2 goal;    // torso centre target
  bool goalHasYaw = false;
  double goalYaw = 0.0;         // [rad], when goalHasYaw
  double goalTolerance = 0.1;   // [m], xy
  common::FixedVector<SceneObject, limits::kMaxObjects> objects;
  // One per object when set (the host's loader owns them), else none: every
  // contact then lies on the footprint at NamoSettings::handHeight.
  const MeshView* meshes = nullptr;
};

}  // namespace namo::planner
