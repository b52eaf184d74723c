// Occupancy grid over the scene bounds. Each cell records which C-space
// obstacles cover its centre (an object's convex hull grown by the robot
// radius plus a margin, or the strip along the bounds), in one 32-bit word:
// whether a static one does, how many movable ones do, and the XOR of
// (index + 1) of those movable objects, which names the object when only
// one covers the cell. A cell is free when nothing covers it. Moving an
// object is removing its region and adding it at the new place (the same
// cells, exactly); asking "free without object O" is removing O for the
// time of the question. World frame [m]; cell (ix, iy) covers
// [origin + ix * resolution, origin + (ix + 1) * resolution) in x (same in y)
// and has index iy * width + ix.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/polygon.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::search {

using geometry::Vec2;

using CellWord = std::uint32_t;
inline constexpr CellWord kStaticCell = CellWord{1} << 31;  // a static object or the bounds
inline constexpr int kCoverShift = 16;
inline constexpr CellWord kCoverOne = CellWord{1} << kCoverShift;  // one more movable region
inline constexpr CellWord kCoverMask = CellWord{0x7FFF} << kCoverShift;
inline constexpr CellWord kTagMask = 0xFFFF;  // XOR of (index + 1) of the movable regions
// The count field holds every object at once, and index + 1 fits the tag.
static_assert(limits::kMaxObjects < 0x7FFF && limits::kMaxObjects < 0xFFFF, "cell word fields");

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
  [[nodiscard]] CellWord word(std::int32_t cell) const { return m_cells[cell]; }
  [[nodiscard]] bool isFree(std::int32_t cell) const { return m_cells[cell] == 0; }
  [[nodiscard]] bool isStatic(std::int32_t cell) const { return (m_cells[cell] & kStaticCell) != 0; }
  [[nodiscard]] std::int32_t movableCount(std::int32_t cell) const {
    return static_cast<std::int32_t>((m_cells[cell] & kCoverMask) >> kCoverShift);
  }
  // The object whose region alone covers the cell (no static one, no other
  // movable one), or -1.
  [[nodiscard]] std::int32_t soleMovable(std::int32_t cell) const {
    const CellWord w = m_cells[cell];
    return (w & ~kTagMask) == kCoverOne ? static_cast<std::int32_t>(w & kTagMask) - 1 : -1;
  }

  // Adds (removes) the region of movable object `object` (its convex polygon
  // grown by inflate [m]: the cells whose centre lies within inflate of it).
  // Callers keep each object in the grid at most once; removing a region
  // that was not added is a caller bug (caught by the assert hook).
  void addMovable(const geometry::ConvexView& poly, double inflate, std::int32_t object);
  void removeMovable(const geometry::ConvexView& poly, double inflate, std::int32_t object);
  // Marks the region of a static object (never removed).
  void addStatic(const geometry::ConvexView& poly, double inflate);
  // Marks static the cells whose centre is closer than inflate [m] to the
  // boundary of bounds (or outside).
  void rasterizeBounds(const geometry::Box2& bounds, double inflate);

 protected:
  OccupancyGridBase(CellWord* storage, std::size_t capacity) : m_cells(storage), m_capacity(capacity) {}
  ~OccupancyGridBase() = default;

 private:
  // Calls f(row pointer, first, last) for each row's run of covered cells.
  template <class F>
  void forEachRun(const geometry::ConvexView& poly, double inflate, F&& f);
  CellWord* m_cells;
  std::size_t m_capacity;
  GridSpec m_spec;
};

template <std::size_t N>
class OccupancyGrid : public OccupancyGridBase {
 public:
  static constexpr std::size_t kCapacity = N;
  OccupancyGrid() : OccupancyGridBase(m_storage, N) {}

 private:
  CellWord m_storage[N] = {};
};

// Range of cells [i0, i1] x [j0, j1] (inclusive) whose centres may lie within
// inflate of the box; empty when i0 > i1 or j0 > j1.
struct CellRange {
  std::int32_t i0 = 0, i1 = -1, j0 = 0, j1 = -1;
};
[[nodiscard]] CellRange cellRange(const GridSpec& spec, const geometry::Box2& box, double inflate);

// Whether the cell's centre lies within inflate [m] of the polygon: the
// test every rasterisation above uses.
[[nodiscard]] bool coversCell(const GridSpec& spec, const geometry::ConvexView& poly, double inflate, std::int32_t cell);

}  // namespace namo::search
