// Allocation-free validator of a plan against its scene: the six rules of
// ../shared/spec/scene-plan.md ("What makes a plan valid"), with the same
// tolerances, order of tests and sampling as the independent checker
// shared/tools/namo_check.py, so that both give the same verdict. World
// frame, lengths [m], angles [rad].
#pragma once

#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/geometry/clearance.hpp"
#include "core/geometry/vec2.hpp"
#include "core/planner/plan.hpp"
#include "core/planner/scene.hpp"

namespace namo::planner {

// The spec's rule numbers; kFormat for a plan that cannot be read as one.
enum class PlanRule : std::uint8_t {
  kNone = 0,
  kContinuity = 1,   // rule 1
  kClearance = 2,    // rule 2 (also the torso at the grasp, as namo_check.py)
  kContact = 3,      // rule 3
  kHeldObject = 4,   // rule 4
  kActionSpace = 5,  // rule 5
  kGoal = 6,         // rule 6
  kFormat = 7,
};

// What exactly failed. Stable values.
enum class PlanViolation : std::uint8_t {
  kNone = 0,
  kNoSteps,              // format: a solved plan without steps
  kEmptyPath,            // format: a step without poses
  kBadPoseRange,         // format: a step's poses lie outside Plan::poses
  kUnknownObject,        // format: manipulate names no scene object
  kDiscontinuous,        // rule 1
  kTooCloseToBounds,     // rule 2
  kTooCloseToObject,     // rule 2
  kContactOffOutline,    // rule 3
  kContactOutOfReach,    // rule 3
  kStaticObject,         // rule 4: manipulating a static object
  kObjectLeavesBounds,   // rule 4
  kObjectCollides,       // rule 4
  kYawChanges,           // rule 5
  kNoMotion,             // rule 5
  kNotStraight,          // rule 5
  kWrongContactCount,    // rule 5
  kSmallNotAlongHeading, // rule 5
  kSmallHeadingNotOf8,   // rule 5
  kLargeNotPerpendicular,// rule 5
  kLargeCentroidOffLine, // rule 5
  kGoalMissed,           // rule 6
  kContactOffMesh,       // rule 3: on a mesh object, not at a vertex 0.5 to 1.0 m high (last: codes are hashed)
};

[[nodiscard]] const char* toString(PlanViolation violation);
[[nodiscard]] PlanRule ruleOf(PlanViolation violation);

// Tolerances of the spec / namo_check.py.
struct PlanCheckSettings {
  double positionTolerance = 1.0e-3;   // rule 1 [m]
  double clearanceTolerance = geometry::kClearanceSlack_m;  // rule 2: allowed clearance shortfall [m]
  double sampleStep = 0.01;            // rules 2 and 4: sampling interval [m]
  double contactTolerance = 0.03;      // rule 3 [m]
  double vertexTolerance = 1.0e-3;     // rule 3 on mesh objects: contact to mesh vertex [m]
  double lineTolerance = 1.0e-3;       // rule 5 straightness [m]
  double yawTolerance = 1.0e-3;        // rule 5 constant yaw [rad]
  double angleTolerance = 0.017453292519943295;  // rule 5: 1 degree [rad]
  double centroidTolerance = 0.05;     // rule 5 large objects [m]
  double overlapArea = 1.0e-6;         // rule 4 [m^2]
  double boundsSlack = 1.0e-9;         // rule 4 [m]
};

struct PlanCheckResult {
  PlanViolation violation = PlanViolation::kNone;
  std::int32_t step = -1;       // index into Plan::steps
  std::int32_t object = -1;     // the object concerned (held, hit or too close)
  std::int32_t other = -1;      // rule 4 collision: the object run into
  std::int32_t contact = -1;    // rule 3 / 5: contact index
  bool atGrasp = false;         // rule 2 at the grasp pose of a manipulation
  bool boundsHit = false;       // rule 2: the bounds, not an object
  geometry::Vec2 where;         // torso xy [m] where it failed
  double value = 0.0;           // measured quantity (distance [m], angle [rad], count)
  double limit = 0.0;           // what it had to satisfy
  std::int32_t steps = 0;       // valid plans: steps checked
  std::int32_t moved = 0;       // valid plans: manipulations

  [[nodiscard]] bool valid() const { return violation == PlanViolation::kNone; }
  [[nodiscard]] PlanRule rule() const { return ruleOf(violation); }
};

// Caller-owned scratch space (~60 KiB): the objects' current footprints.
struct PlanCheckWorkspace {
  using Hull = common::FixedVector<geometry::Vec2, limits::kMaxFootprintVertices>;
  Hull hulls[limits::kMaxObjects];
  Hull placed;
  geometry::Pose2 moved[limits::kMaxObjects];  // T_now_start of each object (mesh contacts)
  common::FixedVector<geometry::Vec2, 2 * limits::kMaxFootprintVertices + 2> clipA;
  common::FixedVector<geometry::Vec2, 2 * limits::kMaxFootprintVertices + 2> clipB;
};

// The first broken rule, in namo_check.py's order, or a valid result, for a
// plan that claims to solve the scene (a plan without steps is kNoSteps).
// The scene must have passed checkScene (its footprints have hulls).
[[nodiscard]] PlanCheckResult checkPlan(const Scene& scene, const Plan& plan, PlanCheckWorkspace& workspace,
                                        const PlanCheckSettings& settings = {});

}  // namespace namo::planner
