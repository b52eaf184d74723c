// The planner's output: alternating navigate and manipulate steps
// (../shared/spec/scene-plan.md). Poses of all steps share one pool so the
// plan's size does not scale with steps x longest path. Whether there is a
// plan at all is planNamo's returned Status (kOk solved, kNoSolution none,
// else the error), never a field here; a plan file records it as its
// "status" (port/host/plan_io.hpp).
#pragma once

#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::planner {

enum class StepType : std::uint8_t { kNavigate = 0, kManipulate = 1 };

// A grasp point in the world frame at the moment of grasping [m].
struct Contact {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

struct PlanStep {
  StepType type = StepType::kNavigate;
  std::int32_t object = -1;        // index into Scene::objects; manipulate only
  std::uint8_t contactCount = 0;   // 1 small, 2 large
  Contact contacts[2];
  std::uint32_t firstPose = 0;     // path = Plan::poses[firstPose, firstPose + poseCount)
  std::uint32_t poseCount = 0;
};

struct PlanStats {
  std::int64_t planTimeUs = 0;   // the planner's own time, measured by the caller
  std::int64_t expansions = 0;   // search nodes expanded, all searches together
};

struct Plan {
  common::FixedVector<PlanStep, limits::kMaxPlanSteps> steps;
  common::FixedVector<geometry::Pose2, limits::kMaxPlanPoses> poses;  // T_world_torso
  PlanStats stats;
};

}  // namespace namo::planner
