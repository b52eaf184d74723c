#include "core/search/components.hpp"

#include "core/common/limits.hpp"

namespace namo::search {

using common::Status;

Status labelFreeComponents(const OccupancyGridBase& grid, CellMask ignore, std::uint16_t* labels,
                           std::int32_t* queue, std::uint16_t* componentCount) {
  const GridSpec& s = grid.spec();
  const std::int32_t n = s.cellCount();
  const std::int32_t w = s.width;
  const std::int32_t h = s.height;
  for (std::int32_t i = 0; i < n; ++i) labels[i] = kNoComponent;
  std::uint32_t next = 1;
  for (std::int32_t seed = 0; seed < n; ++seed) {
    if (labels[seed] != kNoComponent || !grid.isFree(seed, ignore)) continue;
    if (next > limits::kMaxComponents) return Status::kCapacityExceeded;
    const auto label = static_cast<std::uint16_t>(next++);
    std::int32_t head = 0;
    std::int32_t tail = 0;
    queue[tail++] = seed;
    labels[seed] = label;
    while (head < tail) {
      const std::int32_t c = queue[head++];
      const std::int32_t cx = c % w;
      const std::int32_t cy = c / w;
      for (std::int32_t dy = -1; dy <= 1; ++dy) {
        const std::int32_t y = cy + dy;
        if (y < 0 || y >= h) continue;
        for (std::int32_t dx = -1; dx <= 1; ++dx) {
          const std::int32_t x = cx + dx;
          if ((dx == 0 && dy == 0) || x < 0 || x >= w) continue;
          const std::int32_t nb = y * w + x;
          if (labels[nb] != kNoComponent || !grid.isFree(nb, ignore)) continue;
          labels[nb] = label;
          queue[tail++] = nb;
        }
      }
    }
  }
  *componentCount = static_cast<std::uint16_t>(next - 1);
  return Status::kOk;
}

}  // namespace namo::search
