// The run's pictures (cairo): the scene with the plan and the executed
// traces (paper Figure 4b), and ZMP, COM and joint angles against time
// (paper Figure 6). Only in builds with cairo (NAMO_HAVE_CAIRO).
#pragma once

#include <string>
#include <vector>

#include "core/control/robot_model.hpp"
#include "core/geometry/vec2.hpp"
#include "core/planner/plan.hpp"
#include "core/planner/scene.hpp"
#include "sim_host/sim/trajectory.hpp"

namespace namo::sim_host {

// live: the true torso is drawn too. False when the PNG could not be written.
[[nodiscard]] bool writeScenePicture(const std::string& path, const planner::Scene& scene, const planner::Plan& plan,
                                     const std::vector<TrajRow>& rows, const std::vector<geometry::Pose2>& finalMotion,
                                     bool live);
// Figure 6's panels (sim_host/sim/plot_series.hpp); sceneName heads it.
[[nodiscard]] bool writePlots(const std::string& path, const std::string& sceneName,
                              const control::RobotModel& model, const std::vector<TrajRow>& rows);

}  // namespace namo::sim_host
