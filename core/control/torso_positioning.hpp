// Torso positioning before a grasp (paper 6.5.1). The hand can only reach a
// small region in front of the torso with a good arm posture, so the robot
// places its torso relative to the contact point in two steps:
//   1. an approach pose that faces the contact along the approach direction
//      and keeps standoff_m of extra distance (safe to walk to with a coarse
//      estimate of the contact);
//   2. the final pose, computed from the torso pose actually reached (after
//      step 1 and a new measurement of the contact), that puts the contact
//      at the centre of the chosen grasp region.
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
  double standoff_m = 0.20;        // extra distance of the step-1 pose along -approach
  double yawTolerance_rad = 0.05;  // step 2 re-aligns when the heading error exceeds this
};

// A contact point and the approach direction (from the robot towards the
// object; normalised here) in the world.
struct TorsoPlacementInput {
  geometry::Vec2 p_world_contact;
  geometry::Vec2 approachDir_world;
};

struct TorsoPlacement {
  geometry::Pose2 T_world_approach;  // step 1 target
  geometry::Pose2 T_world_final;     // step 2 target (for the given contact)
};

// Step 1 and the nominal step 2. Closed form (no workspace). kDegenerate for
// a zero approach direction.
[[nodiscard]] common::Status planTorsoPlacement(const TorsoPlacementInput& input,
                                                const TorsoPositioningSettings& settings,
                                                TorsoPlacement& placement);

// Step 2 from the reached torso pose and the re-measured contact.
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

[[nodiscard]] common::Status planSecondStep(const SecondStepInput& input, const TorsoPositioningSettings& settings,
                                            SecondStep& step);

// True when the contact lies inside the region for this torso pose.
[[nodiscard]] bool contactInRegion(const geometry::Pose2& T_world_torso, const geometry::Vec2& p_world_contact,
                                   const GraspRegion& region);

}  // namespace namo::control
