// Import of namosim scenes (Chroma-CITI/namosim, SVG, lengths in cm) into a
// NAMO scene. Conventions, from the scenes in data/namosim/:
//   - user units are centimetres; the viewBox is the world, y points down
//     (flipped here: world y up, origin at the viewBox's lower-left corner);
//   - <path type="wall"> is a static obstacle, <path type="movable"> a movable
//     one; element ids become object ids;
//   - <namo_config><agent agent_id="robot_0"><goal goal_id="goal_0"/> names the
//     robot and goal shapes (a path with that id, or the paths typed "shape"
//     and "orientation" in a group with it; circles drawn as arcs, Bezier
//     curves or a 16-gon): the robot's start is the shape's centre, its
//     heading the orientation path's, and its radius the shape's
//     circumscribed radius (namosim adds a margin of one map cell on top);
//     the goal is a pose: the goal shape's centre, heading 0 unless an
//     orientation path gives one, as namosim reads it;
//   - several agents: the first (or options.robot) is the robot, the others
//     stay as static obstacles;
//   - transform attributes are ignored, as namosim ignores them (each shape
//     stays where its path data puts it; noted); namespace prefixes
//     (svg:path) are ignored.
// Ids are made printable and cut to kMaxIdLength - 1 bytes. Every shape
// left out is named in a note with the reason.
// Non-convex walls (a U-shaped room) are cut into convex pieces, and wall
// pieces that overlap earlier ones are trimmed, so the scene passes
// validation. Host only (tinyxml2).
#pragma once

#include <string>
#include <vector>

#include "core/planner/scene.hpp"

namespace namo::port::host {

struct NamosimImportOptions {
  double metresPerUnit = 0.01;  // namosim: 1 user unit = 1 cm
  double reach = 0.0;           // [m]; 0: max(0.8, radius + 0.5)
  double goalTolerance = 0.1;   // [m]
  // Movable objects whose footprint is longer than this [m] on its longest
  // side are "large" (two hands); 0: every movable object is small.
  double largeAbove = 0.0;
  std::string name;             // scene name; empty: the file's base name
  std::string robot;            // agent id to import; empty: the first (the others become static obstacles)
};

// Returns false with `error` on unreadable SVG, a missing robot or goal, too
// many objects, or a scene that fails validation. `notes` (optional) lists
// what was approximated (curves sampled, walls split, overlaps trimmed).
[[nodiscard]] bool importNamosim(const std::string& svgPath, planner::Scene& scene, std::string& error,
                                 const NamosimImportOptions& options = {}, std::vector<std::string>* notes = nullptr);

}  // namespace namo::port::host
