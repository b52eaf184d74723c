// Grasp positioning (paper 6.5.1) in the executive: after the approach walk
// (step 1: the plan's grasp pose, moved by the object's measured offset) and
// a settle in which the tracker re-perceives the robot and the object, is
// the contact where the plan put it relative to the torso? The grasp region
// is the plan's own: the planned contact in the planned grasp pose's frame
// (the planner stands the torso straight back from a one-hand contact, or
// centred between two), widened by regionHalf_m each way. Outside it, or with
// the heading off by more than yawTolerance_rad, control::planSecondStep
// gives the pose that puts the contact at the region's centre (step 2), and
// this part gives the short straight walk there, checked against the
// obstacles as the executive's other walks are; at most maxSteps such walks
// per grasp. Pure function over caller-owned memory; no heap.
#pragma once

#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/common/status.hpp"
#include "core/control/torso_positioning.hpp"
#include "core/exec/walk_policy.hpp"
#include "core/geometry/vec2.hpp"
#include "core/locomotion/clearance.hpp"

namespace namo::exec {

struct GraspPositioningSettings {
  // [m] the contact within this of its planned spot (torso x and y) needs no
  // step: the grasp's approach travels 10 cm, the plant grips within 4 cm.
  double regionHalf_m = 0.015;
  double yawTolerance_rad = 0.05;  // [rad] the executive's navYawTolerance
  std::int32_t maxSteps = 2;       // adjusting walks per grasp (the paper's two steps)
  double maxStep_m = 0.15;         // [m] a longer correction is not a small adjustment: none
};

struct GraspPositioningInput {
  const locomotion::NavObstacles* obstacles = nullptr;  // the world now (the object to grasp included)
  geometry::Pose2 T_world_torsoPlanned;   // the plan's grasp pose
  geometry::Vec2 p_world_contactPlanned;  // the plan's contact (two hands: their midpoint)
  geometry::Pose2 T_world_torso;          // the torso estimate now
  geometry::Vec2 p_world_contact;         // the contact as perceived now
  double robotRadius_m = 0.3;
  double clearanceMargin_m = 0.015;       // the lattice's plain margin (ExecSettings::nav)
  std::int32_t stepsTaken = 0;            // adjusting walks already made for this grasp
};

enum class GraspAdjust : std::uint8_t {
  kInRegion = 0,  // grasp from here
  kStep = 1,      // walk path_world first, then look again
  kLimit = 2,     // still outside after maxSteps walks: grasp from here
  kBlocked = 3,   // the step is not clear (or too long): grasp from here
};

[[nodiscard]] const char* toString(GraspAdjust adjust);

struct GraspPositioningResult {
  GraspAdjust adjust = GraspAdjust::kInRegion;
  geometry::Vec2 error_torso;     // [m] the contact minus the region centre, torso frame
  double yawError_rad = 0.0;      // planned heading minus the heading now
  geometry::Pose2 T_world_target;  // step 2's pose (kStep, kBlocked, kLimit)
};

// Where the step's path goes (the executive's walk path: a path is 12 KiB,
// too big for a result on the stack).
struct GraspPositioningWorkspace {
  common::VectorBase<geometry::Pose2>& path_world;  // kStep: the torso now .. T_world_target; else empty
};

// kOk with the verdict; kInvalidArgument for non-finite input or bad
// settings, no obstacles; kCapacityExceeded as straightWalk.
[[nodiscard]] common::Status solveGraspPositioning(const GraspPositioningInput& input,
                                                   const GraspPositioningSettings& settings,
                                                   GraspPositioningWorkspace& workspace,
                                                   GraspPositioningResult& result);

}  // namespace namo::exec
