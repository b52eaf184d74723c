// What a simulated run did, tick by tick, and the files that hold it:
// trajectory.csv (the executive's commands and what they mean), joints.csv
// (every joint target, named as in the URDF), truth.csv (the plant's true
// world, live runs only), walks.csv (every walk's planned path), events.csv; and the check that the commanded
// joints put the feet, the pelvis and the COM where they were asked.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/control/robot_model.hpp"
#include "core/exec/event.hpp"
#include "core/exec/executive.hpp"
#include "core/geometry/vec2.hpp"
#include "core/planner/scene.hpp"

namespace namo::sim_host {

// One control tick.
struct TrajRow {
  exec::ExecCommand c;
  bool live = false;                 // the plant's truth below is known
  geometry::Pose2 trueRobot;         // the reference: whole-body COM with the pelvis heading
  geometry::Pose2 truePelvis;
  geometry::Pose2 estimate;          // the executive's estimate of the reference (live and replayed)
  geometry::Vec2 heldCentroid;       // true
  std::int32_t held = -1;
  Eigen::Vector3d hand[common::kSideCount] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // true
  Eigen::Vector3d trueCom = Eigen::Vector3d::Zero();
  double truePelvisZ = 0.0;          // [m]
  double trueTilt = 0.0;             // [rad] pelvis from upright
  // What the robot's sensors said this tick (live and replayed).
  double footLoad_N[common::kSideCount] = {};    // vertical force of each foot's sensor
  double wristForce_N[common::kSideCount] = {};  // magnitude of each wrist sensor's force
  double gripForce_N[common::kSideCount] = {};

  // The commanded reference: the COM the commanded joints achieve, with the
  // commanded torso heading, in the executive's world frame. Not the
  // localiser's estimate, which follows the true pelvis within 2 cm in
  // physics; the command drifts from it (feet land short of asked turns).
  [[nodiscard]] geometry::Pose2 commandedRobot() const {
    return {c.comAchieved_world.x, c.comAchieved_world.y, c.T_world_torso.yaw};
  }
};

// How far the commanded joints are from what the executive asked: forward
// kinematics of every tick's joint targets against its asked pelvis and
// feet (the soles relative to the pelvis), and while walking the
// whole-body COM of the targets against the COM asked for (the pattern's
// plus the balancer's) and against the pattern's alone. The worst of each.
struct PostureCheck {
  std::int64_t ticks = 0;
  std::int64_t walkingTicks = 0;
  double footPosition_m = 0.0;
  double footAngle_rad = 0.0;
  double comAsked_m = 0.0;           // walking
  double comPattern_m = 0.0;         // walking
};

// Adds one tick to the check (poses: scratch).
void checkPosture(const control::RobotModel& model, const exec::ExecCommand& command, control::LinkPoses& poses,
                  PostureCheck* check);
[[nodiscard]] std::string describe(const PostureCheck& check);

// The path of one walk, as the executive planned it (world estimate).
struct WalkRecord {
  std::int64_t timeUs = 0;
  std::int32_t step = -1;
  std::vector<geometry::Pose2> path_world;
};

// Each writes its file (inside the staged run directory, which appears only
// when complete); false when a write failed.
[[nodiscard]] bool writeTrajectoryCsv(const std::string& path, const std::vector<TrajRow>& rows);
[[nodiscard]] bool writeJointsCsv(const std::string& path, const control::RobotModel& model,
                                  const std::vector<TrajRow>& rows);
[[nodiscard]] bool writeTruthCsv(const std::string& path, const std::vector<TrajRow>& rows);
[[nodiscard]] bool writeWalksCsv(const std::string& path, const std::vector<WalkRecord>& walks);
[[nodiscard]] bool writeEventsCsv(const std::string& path, const std::vector<exec::Event>& events,
                                  const planner::Scene& scene);

}  // namespace namo::sim_host
