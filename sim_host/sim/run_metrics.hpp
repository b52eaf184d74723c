// The figures of a run a user reads in result.txt (issue 15's acceptance):
// how close the measured ZMP came to the support polygon's edge, how far it
// was from the reference, how far the torso tilted, and where each moved
// object ended against where the plan put it. Pure functions of the run's
// rows and the plan, testable on a constructed trajectory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/control/robot_model.hpp"
#include "core/geometry/polygon.hpp"
#include "core/planner/plan.hpp"
#include "core/planner/scene.hpp"
#include "sim_host/sim/trajectory.hpp"

namespace namo::sim_host {

struct RunMetrics {
  // Ticks whose measured ZMP counts: the feet carry the robot (zmpValid)
  // and at least one sole is on the floor.
  std::int64_t zmpTicks = 0;
  // Smallest distance [m] of the measured ZMP inside the support polygon
  // (the hull of the soles on the floor, as the command places them);
  // negative: outside by that much. At zmpMarginUs (-1: no tick counted).
  double minZmpMargin_m = 0.0;
  std::int64_t minZmpMarginUs = -1;
  std::int64_t zmpOutsideTicks = 0;  // of them, ticks with the measured ZMP outside (a lone spike or a roll)
  // The same margin of the reference ZMP over those ticks [m]: what the
  // walking pattern left, against which the measured one is read.
  double minReferenceMargin_m = 0.0;
  // Root mean square of |measured ZMP - reference ZMP| over those ticks [m].
  double rmsZmpError_m = 0.0;
  // Largest tilt of the true pelvis from upright [rad], at maxTiltUs; -1:
  // no live tick (a replay knows no truth).
  double maxTilt_rad = 0.0;
  std::int64_t maxTiltUs = -1;
};

// The support polygon of one tick in the world frame: the convex hull of
// the corners of the soles with no swing lift (footLift 0), from the
// commanded feet (odometry frame) moved by the command's world-from-odometry
// pose. Empty when no sole is on the floor.
[[nodiscard]] common::Status supportPolygon(const control::RobotModel& model, const exec::ExecCommand& command,
                                            geometry::Polygon* polygon_world);

// The metrics over every row.
[[nodiscard]] RunMetrics runMetrics(const control::RobotModel& model, const std::vector<TrajRow>& rows);

// Where the plan put a moved object: its motion since the start [world],
// from the plan of the last manipulation of it that began.
struct PlannedPlacement {
  std::int32_t object = -1;
  geometry::Pose2 motion_world;
  bool stepEnded = false;  // that manipulation step ended (false: the run stopped in it)
};

// The planned motions of every manipulated object of `plan`, in step
// order: each manipulation moves its object by the robot's motion over the
// step (last pose after the first's inverse, the plan file's rule), on top
// of the object's estimated motion when the plan was made
// (estimatedMotion_world, one per scene object). One entry per step
// (object -1 for a navigation step).
[[nodiscard]] std::vector<PlannedPlacement> planPlacements(const planner::Plan& plan,
                                                           const std::vector<geometry::Pose2>& estimatedMotion_world);

// An object's final pose, true and planned: x, y of its footprint's vertex
// mean moved by the motion [m, world], yaw the motion's rotation since the
// start [rad]; error: distance [m] and |yaw difference| [rad].
struct PlacementError {
  std::int32_t object = -1;
  geometry::Pose2 truth;
  geometry::Pose2 planned;
  double distance_m = 0.0;
  double yaw_rad = 0.0;
  bool stepEnded = false;
};
[[nodiscard]] PlacementError placementError(const planner::SceneObject& object, const PlannedPlacement& planned,
                                            const geometry::Pose2& trueMotion_world);

// result.txt's lines (README, "namo sim writes"): one for the ZMP, one for
// the tilt, one per moved object.
[[nodiscard]] std::string describeZmp(const RunMetrics& metrics);
[[nodiscard]] std::string describeTilt(const RunMetrics& metrics);
[[nodiscard]] std::string describePlacement(const planner::Scene& scene, const PlacementError& error);

}  // namespace namo::sim_host
