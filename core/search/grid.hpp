// Occupancy grid over the scene bounds. Each cell holds a bit mask of the
// C-space obstacles that cover its centre: bit i for object i (its convex
// hull grown by the robot radius plus a margin), kBoundsBit for cells whose
// centre is too close to the bounds. A cell is free when its mask is 0
// (optionally ignoring some bits). World frame [m]; cell (ix, iy) covers
// [origin + ix * resolution, origin + (ix + 1) * resolution) in x (same in y)
// and has index iy * width + ix.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/status.hpp"
#include "core/geometry/polygon.hpp"
#include "core/geometry/vec2.hpp"
#include "core/search/convex.hpp"

namespace namo::search {

using CellMask = std::uint64_t;
inline constexpr int kBoundsBit = 63;
inline constexpr CellMask kBoundsMask = CellMask{1} << kBoundsBit;
// Objects map to bits 0..62.
inline constexpr std::size_t kMaxMaskObjects = 63;

struct GridSpec {
  Vec2 origin;               // world [m], lower-left corner of cell 0
  double resolution = 0.05;  // [m] cell side
  std::int32_t width = 0;    // cells along x
  std::int32_t height = 0;   // cells along y

  [[nodiscard]] std::int32_t cellCount() const { return width * height; }
  [[nodiscard]] Vec2 centre(std::int32_t cell) const {
    const std::int32_t ix = cell % width;
    const std::int32_t iy = cell / width;
    return {origin.x + (ix + 0.5) * resolution, origin.y + (iy + 0.5) * resolution};
  }
  // Cell containing p, or -1 outside the grid.
  [[nodiscard]] std::int32_t cellOf(Vec2 p) const;
};

// Cells covering bounds at resolution [m]. kInvalidArgument for NaN, empty
// bounds or a resolution <= 0; kCapacityExceeded when more than capacity.
[[nodiscard]] common::Status makeGridSpec(const geometry::Box2& bounds, double resolution,
                                          std::size_t capacity, GridSpec* spec);

// Capacity-free grid: algorithms take OccupancyGridBase&.
class OccupancyGridBase {
 public:
  OccupancyGridBase(const OccupancyGridBase&) = delete;
  OccupancyGridBase& operator=(const OccupancyGridBase&) = delete;

  // Sets the spec and clears every cell. kCapacityExceeded when too small.
  [[nodiscard]] common::Status reset(const GridSpec& spec);

  [[nodiscard]] const GridSpec& spec() const { return m_spec; }
  [[nodiscard]] std::size_t capacity() const { return m_capacity; }
  [[nodiscard]] CellMask mask(std::int32_t cell) const { return m_mask[cell]; }
  [[nodiscard]] bool isFree(std::int32_t cell, CellMask ignore = 0) const {
    return (m_mask[cell] & ~ignore) == 0;
  }
  [[nodiscard]] const CellMask* data() const { return m_mask; }

  // Sets (or clears) bit in every cell whose centre is within inflate [m] of
  // the convex polygon. Row by row: the inflated convex set meets each row
  // in one interval, found by scanning in from both ends.
  void rasterizeConvex(const ConvexRef& poly, double inflate, int bit, bool set);
  // Sets kBoundsBit where the centre is closer than inflate [m] to the
  // boundary of bounds (or outside).
  void rasterizeBounds(const geometry::Box2& bounds, double inflate);

 protected:
  OccupancyGridBase(CellMask* storage, std::size_t capacity) : m_mask(storage), m_capacity(capacity) {}
  ~OccupancyGridBase() = default;

 private:
  CellMask* m_mask;
  std::size_t m_capacity;
  GridSpec m_spec;
};

template <std::size_t N>
class OccupancyGrid : public OccupancyGridBase {
 public:
  static constexpr std::size_t kCapacity = N;
  OccupancyGrid() : OccupancyGridBase(m_storage, N) {}

 private:
  CellMask m_storage[N] = {};
};

// Range of cells [i0, i1] x [j0, j1] (inclusive) whose centres may lie within
// inflate of the box; empty when i0 > i1 or j0 > j1.
struct CellRange {
  std::int32_t i0 = 0, i1 = -1, j0 = 0, j1 = -1;
};
[[nodiscard]] CellRange cellRange(const GridSpec& spec, const Aabb& box, double inflate);

}  // namespace namo::search
