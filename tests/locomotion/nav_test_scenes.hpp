// Test scenes for the lattice planner, built from axis-aligned boxes so the
// tests can check clearance independently of the planner's geometry.
#pragma once

#include <cmath>
#include <vector>

#include "core/locomotion/clearance.hpp"
#include "core/locomotion/nav_lattice.hpp"

namespace namo::locomotion::test_scenes {

struct Box {
  double x0, y0, x1, y1;
};

struct TestScene {
  geometry::Box2 bounds;
  std::vector<Box> boxes;
};

inline common::Status toObstacles(const TestScene& scene, NavObstacles* out) {
  out->obstacles.clear();
  out->hasBounds = true;
  out->bounds_world = scene.bounds;
  for (const Box& b : scene.boxes) {
    geometry::Polygon p;
    (void)p.pushBack({b.x0, b.y0});
    (void)p.pushBack({b.x1, b.y0});
    (void)p.pushBack({b.x1, b.y1});
    (void)p.pushBack({b.x0, b.y1});
    const common::Status s = addConvexObstacle(out, p);
    if (s != common::Status::kOk) return s;
  }
  return common::Status::kOk;
}

// Independent of the planner: distance from a point to a box, 0 inside.
inline double boxDistance(double x, double y, const Box& b) {
  const double dx = std::fmax(std::fmax(b.x0 - x, 0.0), x - b.x1);
  const double dy = std::fmax(std::fmax(b.y0 - y, 0.0), y - b.y1);
  return std::sqrt(dx * dx + dy * dy);
}

// Rule 2 of scene-plan.md: sampled every 1 cm, the centre keeps radius - 1 cm
// from every footprint and the bounds. Returns the smallest margin found.
inline double minRule2Margin(const TestScene& scene, const NavPath& path, double radius) {
  double worst = INFINITY;
  const auto check = [&](double x, double y) {
    for (const Box& b : scene.boxes) worst = std::fmin(worst, boxDistance(x, y, b) - (radius - 0.01));
    const double dBounds = std::fmin(std::fmin(x - scene.bounds.min.x, scene.bounds.max.x - x),
                                     std::fmin(y - scene.bounds.min.y, scene.bounds.max.y - y));
    worst = std::fmin(worst, dBounds - (radius - 0.01));
  };
  for (std::size_t i = 0; i + 1 < path.poses_world.size(); ++i) {
    const auto& a = path.poses_world[i];
    const auto& b = path.poses_world[i + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int n = static_cast<int>(std::ceil(len / 0.01));
    for (int k = 0; k <= n; ++k) {
      const double t = n == 0 ? 0.0 : static_cast<double>(k) / n;
      check(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
    }
  }
  if (path.poses_world.size() == 1) check(path.poses_world[0].x, path.poses_world[0].y);
  return worst;
}

// Figure 1 of the paper, simplified: a 5 m x 5 m room, the robot on the
// left, a wall across the room with a 0.8 m gap, the goal on the right.
inline TestScene figure1Scene() {
  TestScene s;
  s.bounds = {{0.0, 0.0}, {5.0, 5.0}};
  s.boxes = {{2.4, 0.0, 2.6, 2.1}, {2.4, 2.9, 2.6, 5.0}, {1.0, 3.6, 1.6, 4.2}, {3.4, 0.8, 4.0, 1.4}};
  return s;
}

// Figure 4-like: a cluttered room with several pieces of furniture.
inline TestScene figure4Scene() {
  TestScene s;
  s.bounds = {{0.0, 0.0}, {5.0, 5.0}};
  s.boxes = {{1.2, 1.0, 1.8, 1.6}, {2.2, 2.2, 3.0, 2.8}, {3.4, 3.4, 4.0, 4.4},
             {0.8, 3.0, 1.4, 3.5}, {3.6, 1.0, 4.4, 1.6}, {2.0, 4.0, 2.6, 5.0}};
  return s;
}

}  // namespace namo::locomotion::test_scenes
