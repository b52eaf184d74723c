// Connected components of free space on the occupancy grid (8-connected,
// like the searches). Acc(r) is the component of the robot's cell.
#pragma once

#include <cstdint>

#include "core/common/status.hpp"
#include "core/search/grid.hpp"

namespace namo::search {

inline constexpr std::uint16_t kNoComponent = 0;  // label of blocked cells

// Labels every cell: kNoComponent when blocked ((mask & ~ignore) != 0),
// otherwise 1.. in order of the lowest cell index of each component (so the
// labelling is deterministic). labels and queue hold cellCount() entries.
// kCapacityExceeded when there are more than kMaxComponents components.
[[nodiscard]] common::Status labelFreeComponents(const OccupancyGridBase& grid, CellMask ignore,
                                                 std::uint16_t* labels, std::int32_t* queue,
                                                 std::uint16_t* componentCount);

}  // namespace namo::search
