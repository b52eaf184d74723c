// Connected components of free space on the occupancy grid (8-connected,
// like the searches). Acc(r) is the component of the robot's cell.
#pragma once

#include <cstdint>

#include "core/common/status.hpp"
#include "core/search/grid.hpp"
#include "core/search/grid_search.hpp"

namespace namo::search {

inline constexpr std::uint16_t kNoComponent = 0;  // label of blocked cells

// Labels every cell: kNoComponent when covered, otherwise 1.. in order of
// the lowest cell index of each component (so the labelling is
// deterministic). labels holds cellCount() entries; the flood's queue is
// the memory's words (cellCount() of them, else kCapacityExceeded; no search
// is valid after this).
// kCapacityExceeded also when there are more than kMaxComponents components.
[[nodiscard]] common::Status labelFreeComponents(const OccupancyGridBase& grid, SearchMemory& memory,
                                                 std::uint16_t* labels, std::uint16_t* componentCount);

// After the grid changed only inside `range` (cells outside kept their free
// state), relabels the components that meet range with fresh labels from
// *nextLabel on (blocked cells get kNoComponent); the others keep theirs. The
// partition equals a full relabelling's, not the numbers: labels are only
// identities. kCapacityExceeded when the fresh labels run out (the caller
// then relabels everything, which numbers from 1 again) or the queue is short.
[[nodiscard]] common::Status relabelRegion(const OccupancyGridBase& grid, const CellRange& range,
                                           SearchMemory& memory, std::uint16_t* labels,
                                           std::uint32_t* nextLabel);

}  // namespace namo::search
