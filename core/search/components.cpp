#include "core/search/components.hpp"

#include "core/common/limits.hpp"

namespace namo::search {

using common::Status;

namespace {

// Gives `label` to every free cell 8-connected to seed whose label is below
// firstFresh (stale) or none.
void floodRelabel(const OccupancyGridBase& grid, std::int32_t seed, std::uint16_t label, std::uint32_t firstFresh,
                  std::uint16_t* labels, std::int32_t* queue) {
  std::int32_t head = 0;
  std::int32_t tail = 0;
  queue[tail++] = seed;
  labels[seed] = label;
  while (head < tail) {
    (void)forEachNeighbour(grid.spec(), queue[head++], [&](std::int32_t, std::int32_t nb) {
      if ((labels[nb] != kNoComponent && labels[nb] >= firstFresh) || !grid.isFree(nb)) return true;
      labels[nb] = label;
      queue[tail++] = nb;
      return true;
    });
  }
}

}  // namespace

Status labelFreeComponents(const OccupancyGridBase& grid, SearchMemory& memory, std::uint16_t* labels,
                           std::uint16_t* componentCount) {
  const std::int32_t n = grid.spec().cellCount();
  NAMO_TRY(memory.begin(static_cast<std::size_t>(n)));
  auto* queue = reinterpret_cast<std::int32_t*>(memory.words);
  for (std::int32_t i = 0; i < n; ++i) labels[i] = kNoComponent;
  std::uint32_t next = 1;
  for (std::int32_t seed = 0; seed < n; ++seed) {
    if (labels[seed] != kNoComponent || !grid.isFree(seed)) continue;
    if (next > limits::kMaxComponents) return Status::kCapacityExceeded;
    floodRelabel(grid, seed, static_cast<std::uint16_t>(next++), 1, labels, queue);
  }
  *componentCount = static_cast<std::uint16_t>(next - 1);
  return Status::kOk;
}

Status relabelRegion(const OccupancyGridBase& grid, const CellRange& range, SearchMemory& memory,
                     std::uint16_t* labels, std::uint32_t* nextLabel) {
  const GridSpec& s = grid.spec();
  NAMO_TRY(memory.begin(static_cast<std::size_t>(s.cellCount())));
  auto* queue = reinterpret_cast<std::int32_t*>(memory.words);
  const std::uint32_t firstFresh = *nextLabel;
  for (std::int32_t j = range.j0; j <= range.j1; ++j) {
    for (std::int32_t i = range.i0; i <= range.i1; ++i) {
      const std::int32_t c = j * s.width + i;
      if (!grid.isFree(c)) labels[c] = kNoComponent;
    }
  }
  for (std::int32_t j = range.j0; j <= range.j1; ++j) {
    for (std::int32_t i = range.i0; i <= range.i1; ++i) {
      const std::int32_t c = j * s.width + i;
      if (!grid.isFree(c) || (labels[c] != kNoComponent && labels[c] >= firstFresh)) continue;
      if (*nextLabel > limits::kMaxComponents) return Status::kCapacityExceeded;
      // The flood treats every label below firstFresh as unvisited.
      floodRelabel(grid, c, static_cast<std::uint16_t>((*nextLabel)++), firstFresh, labels, queue);
    }
  }
  return Status::kOk;
}

}  // namespace namo::search
