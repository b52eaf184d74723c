// Torso positioning before a grasp (paper 6.5.1). The hand can only reach a
// small region in front of the torso with a good arm posture, so the robot
// places its torso relative to the contact point in two steps:
//   1. an approach pose (in the executive: the plan's grasp pose, which the
//      planner stands back from the contact, manip_search.cpp);
//   2. the final pose, computed from the torso pose actually reached (after
//      step 1 and a new measurement of the contact), that puts the contact
//      at the centre of the chosen grasp region (core/exec/
//      grasp_positioning.hpp uses it before every grasp).
// Planar (ground plane, z up): torso poses T_world_torso as geometry::Pose2,
// the grasp region an axis-aligned box in the torso frame [m].
#pragma once

#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::control {

// Where the contact point should lie in the torso frame (x forward, y left).
struct GraspRegion {
  double xMin_m = 0.30;
  double xMax_m = 0.40;
  double yMin_m = -0.30;  // right hand by default
  double yMax_m = -0.20;
  [[nodiscard]] geometry::Vec2 centre() const { return {0.5 * (xMin_m + xMax_m), 0.5 * (yMin_m + yMax_m)}; }
};

struct TorsoPositioningSettings {
  GraspRegion region;
  double yawTolerance_rad = 0.05;  // step 2 re-aligns when the heading error exceeds this
};

// Step 2 from the reached torso pose and the re-measured contact; the
// approach direction goes from the robot towards the object (normalised here).
struct SecondStepInput {
  geometry::Pose2 T_world_torso;  // reached after step 1
  geometry::Vec2 p_world_contact;
  geometry::Vec2 approachDir_world;
};

// The pose that puts the contact at the region centre, facing along the
// approach direction when the heading error exceeds yawTolerance_rad, else
// keeping the reached heading; T_torso_step is that pose in the reached
// torso frame (the step to take).
struct SecondStep {
  geometry::Pose2 T_world_final;
  geometry::Pose2 T_torso_step;
};

// Closed form (no workspace). kDegenerate for a zero approach direction,
// kInvalidArgument for non-finite input or an empty region.
[[nodiscard]] common::Status planSecondStep(const SecondStepInput& input, const TorsoPositioningSettings& settings,
                                            SecondStep& step);

// True when the contact lies inside the region for this torso pose.
[[nodiscard]] bool contactInRegion(const geometry::Pose2& T_world_torso, const geometry::Vec2& p_world_contact,
                                   const GraspRegion& region);

}  // namespace namo::control
