// The 8-neighbourhood of a cell on a row-major grid (cell = y * width + x),
// in one fixed order that every search, flood and field of core/ expands:
// (dx, dy) for dy = -1, 0, 1 and dx = -1, 0, 1, the centre left out. Used
// by core/search (the planner's grid) and core/locomotion (the lattice's
// heuristic grid), so both walk neighbours the same way.
#pragma once

#include <cstdint>

namespace namo::common {

struct KingMove {
  std::int32_t dx = 0;
  std::int32_t dy = 0;
  bool diagonal = false;
};

inline constexpr KingMove kKingMoves[8] = {{-1, -1, true}, {0, -1, false}, {1, -1, true}, {-1, 0, false},
                                           {1, 0, false},  {-1, 1, true},  {0, 1, false}, {1, 1, true}};

// Calls visit(k, neighbour) for the moves k from cell c that stay inside the
// width x height grid, in kKingMoves order, while visit returns true; false
// when one stopped it.
template <class Visit>
bool forEachKingNeighbour(std::int32_t width, std::int32_t height, std::int32_t c, Visit&& visit) {
  const std::int32_t cx = c % width;
  const std::int32_t cy = c / width;
  for (std::int32_t k = 0; k < 8; ++k) {
    const std::int32_t x = cx + kKingMoves[k].dx;
    const std::int32_t y = cy + kKingMoves[k].dy;
    if (x < 0 || y < 0 || x >= width || y >= height) continue;
    if (!visit(k, y * width + x)) return false;
  }
  return true;
}

}  // namespace namo::common
