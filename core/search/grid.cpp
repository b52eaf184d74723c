#include "core/search/grid.hpp"

#include <cmath>

#include "core/common/assert.hpp"

namespace namo::search {

using common::Status;

std::int32_t GridSpec::cellOf(Vec2 p) const {
  if (!(width > 0 && height > 0)) return -1;
  const double fx = std::floor((p.x - origin.x) / resolution);
  const double fy = std::floor((p.y - origin.y) / resolution);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < width && fy < height)) return -1;
  return static_cast<std::int32_t>(fy) * width + static_cast<std::int32_t>(fx);
}

Status makeGridSpec(const geometry::Box2& bounds, double resolution, std::size_t capacity,
                    GridSpec* spec) {
  if (!isFinite(bounds.min) || !isFinite(bounds.max) || !std::isfinite(resolution) ||
      !(resolution > 0.0) || !(bounds.max.x > bounds.min.x) || !(bounds.max.y > bounds.min.y)) {
    return Status::kInvalidArgument;
  }
  const double w = std::ceil((bounds.max.x - bounds.min.x) / resolution);
  const double h = std::ceil((bounds.max.y - bounds.min.y) / resolution);
  if (!(w * h <= static_cast<double>(capacity))) return Status::kCapacityExceeded;
  spec->origin = bounds.min;
  spec->resolution = resolution;
  spec->width = static_cast<std::int32_t>(w);
  spec->height = static_cast<std::int32_t>(h);
  return Status::kOk;
}

Status OccupancyGridBase::reset(const GridSpec& spec) {
  if (spec.width <= 0 || spec.height <= 0) return Status::kInvalidArgument;
  if (static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) > m_capacity) {
    return Status::kCapacityExceeded;
  }
  m_spec = spec;
  const std::int32_t n = spec.cellCount();
  for (std::int32_t i = 0; i < n; ++i) m_cells[i] = 0;
  return Status::kOk;
}

CellRange cellRange(const GridSpec& spec, const geometry::Box2& box, double inflate) {
  CellRange r;
  const double res = spec.resolution;
  // Centre of cell i is origin + (i + 0.5) res.
  double i0 = std::ceil((box.min.x - inflate - spec.origin.x) / res - 0.5);
  double i1 = std::floor((box.max.x + inflate - spec.origin.x) / res - 0.5);
  double j0 = std::ceil((box.min.y - inflate - spec.origin.y) / res - 0.5);
  double j1 = std::floor((box.max.y + inflate - spec.origin.y) / res - 0.5);
  if (i0 < 0.0) i0 = 0.0;
  if (j0 < 0.0) j0 = 0.0;
  if (i1 > spec.width - 1) i1 = spec.width - 1;
  if (j1 > spec.height - 1) j1 = spec.height - 1;
  if (!(i0 <= i1) || !(j0 <= j1)) return r;
  r.i0 = static_cast<std::int32_t>(i0);
  r.i1 = static_cast<std::int32_t>(i1);
  r.j0 = static_cast<std::int32_t>(j0);
  r.j1 = static_cast<std::int32_t>(j1);
  return r;
}

bool coversCell(const GridSpec& spec, const geometry::ConvexView& poly, double inflate, std::int32_t cell) {
  return geometry::regionDistance(poly, spec.centre(cell)) <= inflate;
}

// Row by row: the inflated convex set meets each row in one interval, found
// by scanning in from both ends.
template <class F>
void OccupancyGridBase::forEachRun(const geometry::ConvexView& poly, double inflate, F&& f) {
  const CellRange r = cellRange(m_spec, geometry::boundingBox(poly), inflate);
  const double res = m_spec.resolution;
  for (std::int32_t j = r.j0; j <= r.j1; ++j) {
    const double y = m_spec.origin.y + (j + 0.5) * res;
    std::int32_t lo = r.i0;
    for (; lo <= r.i1; ++lo) {
      if (geometry::regionDistance(poly, {m_spec.origin.x + (lo + 0.5) * res, y}) <= inflate) break;
    }
    if (lo > r.i1) continue;
    std::int32_t hi = r.i1;
    for (; hi > lo; --hi) {
      if (geometry::regionDistance(poly, {m_spec.origin.x + (hi + 0.5) * res, y}) <= inflate) break;
    }
    f(m_cells + static_cast<std::size_t>(j) * static_cast<std::size_t>(m_spec.width), lo, hi);
  }
}

void OccupancyGridBase::addMovable(const geometry::ConvexView& poly, double inflate, std::int32_t object) {
  const auto tag = static_cast<CellWord>(object + 1) & kTagMask;
  forEachRun(poly, inflate, [tag](CellWord* row, std::int32_t lo, std::int32_t hi) {
    for (std::int32_t i = lo; i <= hi; ++i) row[i] = (row[i] + kCoverOne) ^ tag;
  });
}

void OccupancyGridBase::removeMovable(const geometry::ConvexView& poly, double inflate, std::int32_t object) {
  const auto tag = static_cast<CellWord>(object + 1) & kTagMask;
  forEachRun(poly, inflate, [tag](CellWord* row, std::int32_t lo, std::int32_t hi) {
    for (std::int32_t i = lo; i <= hi; ++i) {
      NAMO_ASSERT((row[i] & kCoverMask) != 0);
      row[i] = (row[i] - kCoverOne) ^ tag;
    }
  });
}

void OccupancyGridBase::addStatic(const geometry::ConvexView& poly, double inflate) {
  forEachRun(poly, inflate, [](CellWord* row, std::int32_t lo, std::int32_t hi) {
    for (std::int32_t i = lo; i <= hi; ++i) row[i] |= kStaticCell;
  });
}

void OccupancyGridBase::rasterizeBounds(const geometry::Box2& bounds, double inflate) {
  const double res = m_spec.resolution;
  for (std::int32_t j = 0; j < m_spec.height; ++j) {
    const double y = m_spec.origin.y + (j + 0.5) * res;
    const bool rowOut = (y - bounds.min.y) < inflate || (bounds.max.y - y) < inflate;
    CellWord* row = m_cells + static_cast<std::size_t>(j) * static_cast<std::size_t>(m_spec.width);
    for (std::int32_t i = 0; i < m_spec.width; ++i) {
      const double x = m_spec.origin.x + (i + 0.5) * res;
      if (rowOut || (x - bounds.min.x) < inflate || (bounds.max.x - x) < inflate) row[i] |= kStaticCell;
    }
  }
}

}  // namespace namo::search
