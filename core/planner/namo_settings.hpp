// Settings of NAMO-PLAN and its parts (heuristic P, MANIP-SEARCH, paths).
// Lengths [m]. Defaults follow ../shared/spec/scene-plan.md's tolerances
// with a few millimetres of margin so plans pass the checker exactly.
#pragma once

#include <cstdint>

#include "core/common/limits.hpp"
#include "core/geometry/clearance.hpp"

namespace namo::planner {

inline constexpr std::int32_t kMaxPlacementsPerPair = 8;

struct NamoSettings {
  // --- grid ---
  double resolution = 0.05;  // [m] cell side
  // A cell is free when its centre keeps robot radius + cellMargin [m] from
  // every footprint and the bounds. The grid steps then keep more than
  // radius - pathSlack even across corners (a 7 cm diagonal dips < 2 mm).
  double cellMargin = 0.005;
  // Exact checks of simplified path segments and manipulation motions keep
  // the torso radius - pathSlack [m] from footprints and bounds: 6 mm inside
  // the checker's radius - kClearanceSlack_m (rule 2).
  double pathSlack = geometry::kClearanceSlack_m - 0.006;
  // A moved object keeps this gap [m] (separating-axis, conservative) to
  // every other footprint and inside the bounds.
  double objectClearance = 0.002;
  // Off-grid points (start, grasp poses, goal) connect to a free cell within
  // this many cells by an exactly checked straight segment.
  std::int32_t attachCells = 3;

  // --- heuristic planner P ---
  // Cost of entering one movable obstacle's C-space region, as metres of
  // path [m]; entering a static one is forbidden.
  double obstacleWeight = 2.0;

  // --- MANIP-SEARCH ---
  double contactSpacing = 0.2;   // [m] contacts along the hull outline (small objects)
  double handSeparation = 0.4;   // [m] between the two contacts (large objects)
  double handHeight = 0.7;       // [m] contact z, clamped to the object's height
  double standoffStep = 0.01;    // [m] grasp torso moved back from the contact until clear
  // Opt-in (0: off): a grasp pose keeps this much more [m] than a path's
  // clearance from everything but the object it grasps. Physics: JVRC-1's
  // shoulder, reaching, passes the 0.3 m disc (grasp poses 0.36-0.39 m from
  // a wall's corner: the shoulder touched it and the robot fell).
  double graspRoom = 0.0;
  double manipStep = 0.1;        // [m] placements are tried every manipStep
  double maxManipDistance = 3.0; // [m] longest push or pull
  // Work of walking [J/m], the first term of a placement's work: JVRC-1's
  // weight (62.4 kg in its URDF x 9.80665 m/s^2 = 612 N) times a humanoid's
  // mechanical cost of transport, 1.6 (Honda's ASIMO, Collins, Ruina,
  // Tedrake and Wisse, Science 307, 2005; its energetic one is 3.2): 979 J/m.
  double walkWorkPerMetre = 979.0;
  // Mass [kg] of an object whose scene gives none: a chair or a small table,
  // the middle of the suite's movable objects (4 to 60 kg).
  double defaultMass = 10.0;
  // A placement opens the way when the torso's end pose joins the target
  // with the moved object's C-space region grown by this much more [m]: one
  // 5 cm lattice cell of corridor beyond the bare radius, so that the least
  // work placement (only just far enough) still leaves the footstep lattice
  // room to walk through.
  double walkMargin = 0.05;

  // --- NAMO-PLAN ---
  // Manipulations per plan (<= kMaxPlanDepth): 16, what the generated
  // buildings need, or all the embedded profile's plans hold (8).
  std::int32_t maxDepth = limits::kMaxPlanDepth < 16 ? static_cast<std::int32_t>(limits::kMaxPlanDepth) : 16;
  // Placements of one (O_i, C_j) pair tried when the search below the
  // previous one fails, each in a motion direction not tried before.
  std::int32_t placementsPerPair = 3;  // 1 .. kMaxPlacementsPerPair
  std::int64_t maxExpansions = 4000000;  // work budget: search states expanded
                                         // plus placements evaluated
};

}  // namespace namo::planner
