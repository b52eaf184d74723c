// What `namo sim` needs of a simulated plant, whichever moves the world: the
// robot port it drives, the truth the simulated tracker renders (SimTruth)
// and the truth the run's files and checks report. The kinematic plant
// (kinematic_plant.hpp, portable) and the MuJoCo plant (sim_host/mujoco,
// host only) implement it. No heap.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "core/common/side.hpp"
#include "core/geometry/polygon.hpp"
#include "core/geometry/vec2.hpp"
#include "core/planner/scene.hpp"
#include "port/robot_io.hpp"
#include "sim_host/plant/sim_tracker.hpp"

namespace namo::sim_host {

// Collision accounting of the true world.
struct SimCollisions {
  std::int64_t robotTicks = 0;      // ticks with the robot body (around the COM) in an object or out of bounds
  std::int64_t objectTicks = 0;     // ticks with two objects in contact (footprints overlapping)
  double minRobotClearance = 1e9;   // [m] torso centre to the nearest footprint minus radius
  std::int64_t firstUs = -1;        // first tick with a collision [us], -1 none
  std::int32_t firstObject = -1;    // what the robot hit first: object index, -1 bounds, -2 an object-object overlap
  double firstRobotX = 0.0;         // [m] true torso at the first collision (world)
  double firstRobotY = 0.0;
};

// A fall ends the run: the pelvis dropped, or a link other than the feet
// and hands touched the floor or an object.
struct SimFall {
  bool fell = false;
  std::int64_t timeUs = -1;
  char what[96] = {};               // "pelvis at 0.52 m", "R_KNEE_S touched table", ...
};

// A hull moved by a planar motion (out: its vertices moved).
void movedHull(const geometry::PolygonBase& hull, const geometry::Pose2& T, geometry::PolygonBase* out);

// The robot disc of the scene's radius around com_world against the
// scene's bounds and the objects' start hulls moved as truth says (object
// skip aside, -1 none): what it overlaps by more than margin_m first, an
// object index or -1 for the bounds, -2 nothing. *minClearance_m is lowered
// to the nearest footprint's distance less the radius.
[[nodiscard]] std::int32_t discHit(const planner::Scene& scene, const geometry::Polygon* hulls, const SimTruth& truth,
                                   std::int32_t skip, const geometry::Vec2& com_world, double margin_m,
                                   double* minClearance_m);

// A link's tilt from upright [rad] from the z-z entry of its rotation.
[[nodiscard]] double tiltFromVertical(double R22);

class SimPlant : public port::RobotIo, public SimTruth {
 public:
  // The robot's reference pose, as plans and the safety cylinder mean it:
  // the whole-body COM (x, y) with the pelvis heading.
  [[nodiscard]] virtual geometry::Pose2 trueRobot() const = 0;
  [[nodiscard]] virtual Eigen::Vector3d trueCom() const = 0;            // [m] world
  [[nodiscard]] virtual Eigen::Vector3d hand(common::Side side) const = 0;  // wrist point [m] world
  [[nodiscard]] virtual std::int32_t heldObject() const = 0;           // -1 none
  [[nodiscard]] virtual const SimCollisions& collisions() const = 0;
  [[nodiscard]] virtual std::int64_t faultUs() const = 0;              // the slip fault, -1 none
  [[nodiscard]] virtual const SimFall& fall() const = 0;
  [[nodiscard]] virtual double pelvisHeight() const = 0;   // [m] above the floor
  [[nodiscard]] virtual double pelvisTilt() const = 0;     // [rad] from upright

 protected:
  ~SimPlant() = default;
};

}  // namespace namo::sim_host
