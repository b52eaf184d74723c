// Allocation-free validation of a Scene (../shared/spec/scene-plan.md): what
// every consumer of a scene may assume after checkScene() returns kOk.
// World frame, lengths [m], angles [rad].
#pragma once

#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/clearance.hpp"
#include "core/geometry/vec2.hpp"
#include "core/planner/scene.hpp"

namespace namo::planner {

// What is wrong with a scene. Stable values (logged).
enum class SceneIssueKind : std::uint8_t {
  kNone = 0,
  kNonFinite = 1,             // NaN or infinite number in `field`
  kOutOfRange = 2,            // |value| beyond SceneCheckSettings::maxCoordinate, or a
                              // negative radius/reach/tolerance/mass
  kBadBounds = 3,             // bounds min >= max
  kRobotOutsideBounds = 4,    // robot disc not inside the bounds
  kGoalOutsideBounds = 5,     // goal xy outside the bounds, or so close to them that no torso
                              // position within goal_tolerance keeps the robot inside
  kTooFewVertices = 6,        // footprint with fewer than 3 points
  kDegenerateFootprint = 7,   // footprint hull without area
  kBadHeight = 8,             // zMin > zMax
  kEmptyId = 9,               // object id or scene name empty / not NUL-terminated
  kDuplicateId = 10,          // two objects share an id (`object`, `other`)
  kObjectsOverlap = 11,       // footprints of `object` and `other` overlap at the start
  kRobotInsideObject = 12,    // robot disc overlaps `object` at the start
  kCapacity = 13,             // a FixedVector's size beyond its capacity (corrupted input)
  kReachBelowRadius = 14,     // robot.reach < robot.radius: no grasp point is within reach
  kObjectOutsideBounds = 15,  // footprint of `object` wholly outside the bounds
  kGoalBlocked = 16,          // no torso position within goal_tolerance of the goal keeps
                              // the robot clear of static `object` (`value`: its distance)
};

[[nodiscard]] const char* toString(SceneIssueKind kind);

struct SceneCheckSettings {
  // No scene spans more than this [m] from the origin: rejects garbage such
  // as 1e300 that would overflow squared distances.
  double maxCoordinate = 1.0e4;
  // Heaviest object [kg]: above any furniture, far below where forces lose
  // precision.
  double maxMass = 1.0e6;
  // Footprints overlap when their hulls share more than this area [m^2]
  // (the plan checker's rule 4 tolerance: touching is allowed).
  double overlapArea = 1.0e-6;
  // The robot may start this much [m] closer than its radius to an object
  // or the bounds (the plan checker's rule 2 tolerance).
  double clearanceTolerance = geometry::kClearanceSlack_m;
  // Footprint hulls smaller than this [m^2] (1 mm^2) count as degenerate:
  // nearly collinear points give exact but meaningless slivers.
  double minFootprintArea = 1.0e-6;
};

// The first problem found, or kind == kNone and status == kOk.
struct SceneIssue {
  common::Status status = common::Status::kOk;
  SceneIssueKind kind = SceneIssueKind::kNone;
  const char* field = "";       // e.g. "robot.radius", "objects[].footprint"
  std::int32_t object = -1;     // index into Scene::objects, when it concerns one
  std::int32_t other = -1;      // second object (overlap, duplicate id)
  std::int32_t vertex = -1;     // footprint vertex, when it concerns one
  double value = 0.0;           // the offending number (overlap area, distance, ...)

  [[nodiscard]] bool ok() const { return kind == SceneIssueKind::kNone; }
};

// Caller-owned scratch space (about 50 KiB: firmware keeps one statically).
struct SceneCheckWorkspace {
  using Hull = common::FixedVector<geometry::Vec2, limits::kMaxFootprintVertices>;
  Hull hulls[limits::kMaxObjects];
  common::FixedVector<geometry::Vec2, 2 * limits::kMaxFootprintVertices + 2> clipA;
  common::FixedVector<geometry::Vec2, 2 * limits::kMaxFootprintVertices + 2> clipB;
};

// Checks numbers, bounds, ids, footprints (each at least partly inside the
// bounds), reach >= radius, the start (objects do not overlap, the robot is
// clear of every object and of the bounds) and the goal (the robot can stand
// within goal_tolerance of it inside the bounds, clear of static objects:
// a refused goal is unreachable for certain, so no plan could exist). Fills workspace.hulls[i] with the ccw convex
// hull of objects[i] as a side effect (valid when the result is ok).
[[nodiscard]] SceneIssue checkScene(const Scene& scene, SceneCheckWorkspace& workspace,
                                    const SceneCheckSettings& settings = {});

}  // namespace namo::planner
