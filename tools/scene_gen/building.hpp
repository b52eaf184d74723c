// Seeded building floors for the planner's scaling benchmarks and the
// scene_gen tool: rows of rooms and corridors joined in one serpentine chain
// of doorways (rooms in a row open into each other; the last room of a row
// opens into a corridor above it, whose far end opens into the next row),
// the robot in the chain's first room and the goal in its last segment.
// `blockers` doorways along the chain hold a box just narrower than the
// doorway, so every plan moves at least that many objects (the chain has no
// bypass); the other movables are chairs, boxes and tables scattered in the
// rooms and corridors away from the doorways. Walls are static boxes (one
// object per straight piece). Same spec, same scene, on every host
// (splitmix64, no <random> distributions). Host only.
#pragma once

#include <cstdint>
#include <string>

#include "core/planner/scene.hpp"

namespace namo::tools {

struct BuildingSpec {
  double area = 400.0;    // [m^2], a square floor
  int movables = 100;     // blockers included
  int blockers = 4;       // doorways blocked along the chain (1 .. doorways)
  std::uint64_t seed = 1;
};

// false with `why` when the floor cannot hold the spec (too many movables
// for the free floor, more blockers than doorways).
[[nodiscard]] bool generateBuilding(const BuildingSpec& spec, planner::Scene& scene, std::string& why);

}  // namespace namo::tools
