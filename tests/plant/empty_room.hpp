// The plants' tests' room: 6 m x 4 m, nothing in it, the robot (0.3 m
// radius) at the origin facing +x, the goal 3 m ahead.
#pragma once

#include "core/planner/scene.hpp"

namespace namo::sim_host::test {

inline void emptyRoom(planner::Scene* scene) {
  *scene = planner::Scene{};
  scene->bounds = {{-2.0, -2.0}, {4.0, 2.0}};
  scene->robot.start = {0.0, 0.0, 0.0};
  scene->robot.radius = 0.3;
  scene->goal = {3.0, 0.0};
}

}  // namespace namo::sim_host::test
