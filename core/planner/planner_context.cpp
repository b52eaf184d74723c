#include "core/planner/planner_context.hpp"

#include <cmath>

#include "core/search/components.hpp"

namespace namo::planner {

namespace {

bool insideBounds(const PlannerContext& ctx, Vec2 p, double need) {
  const geometry::Box2& b = ctx.scene->bounds;
  return geometry::insideDistance(b, p) >= need;
}

}  // namespace

bool pointClear(const PlannerContext& ctx, Vec2 p, int skip, double need) {
  if (!isFinite(p) || !insideBounds(ctx, p, need)) return false;
  const geometry::Box2 pb{p, p};
  for (std::size_t i = 0; i < ctx.objectCount; ++i) {
    if (static_cast<int>(i) == skip) continue;
    if (!geometry::overlaps(pb, ctx.box(i), need)) continue;
    if (geometry::regionDistance(ctx.ref(i), p) < need) return false;
  }
  return true;
}

bool segmentClear(const PlannerContext& ctx, Vec2 a, Vec2 b, int skip, double need) {
  if (!isFinite(a) || !isFinite(b)) return false;
  if (!insideBounds(ctx, a, need) || !insideBounds(ctx, b, need)) return false;
  const geometry::Box2 sb{{a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y},
                          {a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y}};
  for (std::size_t i = 0; i < ctx.objectCount; ++i) {
    if (static_cast<int>(i) == skip) continue;
    if (!geometry::overlaps(sb, ctx.box(i), need)) continue;
    if (geometry::segmentRegionDistance(ctx.ref(i), a, b) < need) return false;
  }
  return true;
}

double clearanceAt(const PlannerContext& ctx, Vec2 p) {
  double best = geometry::insideDistance(ctx.scene->bounds, p);
  for (std::size_t i = 0; i < ctx.objectCount; ++i) {
    const double d = geometry::regionDistance(ctx.ref(i), p);
    if (d < best) best = d;
  }
  return best;
}

bool moveOutToClearance(const PlannerContext& ctx, Vec2 start, double keep, double maxMove, Vec2* out) {
  // 0.1 mm beyond pathNeed: the gradient step is linear, the distance not quite.
  const double target = ctx.pathNeed + 1.0e-4;
  constexpr double kH = 1.0e-5;  // central-difference step [m]
  Vec2 p = start;
  for (int it = 0; it < 8; ++it) {
    const double c = clearanceAt(ctx, p);
    if (c >= target) break;
    const Vec2 g{clearanceAt(ctx, {p.x + kH, p.y}) - clearanceAt(ctx, {p.x - kH, p.y}),
                 clearanceAt(ctx, {p.x, p.y + kH}) - clearanceAt(ctx, {p.x, p.y - kH})};
    const double len = norm(g);
    // A flat gradient: equally close to opposite sides, no way out.
    if (!(len > 1.0e-3 * kH)) return false;
    p = p + g * ((target - c) / len);
  }
  if (!(clearanceAt(ctx, p) >= target) || norm(p - start) > maxMove) return false;
  if (!segmentClear(ctx, start, p, -1, keep)) return false;
  *out = p;
  return true;
}

std::int32_t attachPoint(const PlannerContext& ctx, Vec2 p, std::uint16_t requiredLabel) {
  constexpr std::int32_t kMaxRadius = 7;
  constexpr std::int32_t kMaxCandidates = (2 * kMaxRadius + 1) * (2 * kMaxRadius + 1);
  const search::GridSpec& s = ctx.grid->spec();
  if (!isFinite(p)) return -1;
  std::int32_t radius = ctx.attachCells;
  if (radius < 0) radius = 0;
  if (radius > kMaxRadius) radius = kMaxRadius;
  const double fx = std::floor((p.x - s.origin.x) / s.resolution);
  const double fy = std::floor((p.y - s.origin.y) / s.resolution);
  if (!(fx > -radius - 1 && fy > -radius - 1 && fx < s.width + radius && fy < s.height + radius)) {
    return -1;
  }
  const auto cx = static_cast<std::int32_t>(fx);
  const auto cy = static_cast<std::int32_t>(fy);
  std::int32_t cells[kMaxCandidates];
  double dist2[kMaxCandidates];
  std::int32_t count = 0;
  for (std::int32_t y = cy - radius; y <= cy + radius; ++y) {
    if (y < 0 || y >= s.height) continue;
    for (std::int32_t x = cx - radius; x <= cx + radius; ++x) {
      if (x < 0 || x >= s.width) continue;
      const std::int32_t c = y * s.width + x;
      if (!ctx.grid->isFree(c)) continue;
      if (requiredLabel != 0 && ctx.buffers.labels[c] != requiredLabel) continue;
      const Vec2 d = s.centre(c) - p;
      const double d2 = dot(d, d);
      // Insertion by (distance, cell index): cells arrive in index order.
      std::int32_t k = count++;
      while (k > 0 && dist2[k - 1] > d2) {
        cells[k] = cells[k - 1];
        dist2[k] = dist2[k - 1];
        --k;
      }
      cells[k] = c;
      dist2[k] = d2;
    }
  }
  for (std::int32_t k = 0; k < count; ++k) {
    if (segmentClear(ctx, p, s.centre(cells[k]), -1, ctx.pathNeed)) return cells[k];
  }
  return -1;
}

void addToGrid(PlannerContext& ctx, std::size_t i) {
  ctx.grid->addMovable(ctx.ref(i), ctx.cellInflate, static_cast<std::int32_t>(i));
}

void removeFromGrid(PlannerContext& ctx, std::size_t i) {
  ctx.grid->removeMovable(ctx.ref(i), ctx.cellInflate, static_cast<std::int32_t>(i));
}

search::CellRange regionCells(const PlannerContext& ctx, std::size_t i) {
  const double grow = ctx.cellInflate + ctx.grid->spec().resolution;
  return search::cellRange(ctx.grid->spec(), ctx.box(i), grow);
}

std::int32_t lowestCover(const PlannerContext& ctx, std::int32_t cell) {
  const std::int32_t sole = ctx.grid->soleMovable(cell);
  if (sole >= 0 || ctx.grid->movableCount(cell) == 0) return sole;
  const search::GridSpec& s = ctx.grid->spec();
  const Vec2 c = s.centre(cell);
  const geometry::Box2 pb{c, c};
  for (std::size_t i = 0; i < ctx.objectCount; ++i) {
    if (!ctx.objects[i].movable || !geometry::overlaps(pb, ctx.box(i), ctx.cellInflate)) continue;
    if (search::coversCell(s, ctx.ref(i), ctx.cellInflate, cell)) return static_cast<std::int32_t>(i);
  }
  return -1;
}

common::Status relabelAround(PlannerContext& ctx, const search::CellRange& range) {
  const common::Status s =
      search::relabelRegion(*ctx.grid, range, ctx.buffers.memory, ctx.buffers.labels, &ctx.nextLabel);
  if (s != common::Status::kCapacityExceeded) return s;
  return relabelAll(ctx);
}

common::Status relabelAll(PlannerContext& ctx) {
  std::uint16_t count = 0;
  NAMO_TRY(search::labelFreeComponents(*ctx.grid, ctx.buffers.memory, ctx.buffers.labels, &count));
  ctx.nextLabel = static_cast<std::uint32_t>(count) + 1;
  return common::Status::kOk;
}

}  // namespace namo::planner
