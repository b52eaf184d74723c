// Free-space components: a wall splits a room in two, a doorway joins it,
// and relabelling around a change gives the partition a full relabelling
// gives.
#include <gtest/gtest.h>

#include <memory>

#include "core/geometry/hull.hpp"
#include "core/search/components.hpp"

namespace namo::search {
namespace {

using Poly = common::FixedVector<Vec2, 64>;
constexpr std::size_t kCells = 10404;

struct Room {
  std::unique_ptr<OccupancyGrid<kCells>> grid = std::make_unique<OccupancyGrid<kCells>>();
  std::uint16_t labels[kCells];
  std::uint16_t full[kCells];
  std::uint32_t words[kCells];
  std::int32_t heap[3 * kCells];
  SearchMemory memory{words, nullptr, kCells, heap, kCells};  // one state a cell
  GridSpec spec;
  Poly wall;
  Room() {
    EXPECT_EQ(makeGridSpec({{0, 0}, {5, 5}}, 0.05, kCells, &spec), common::Status::kOk);
    EXPECT_EQ(grid->reset(spec), common::Status::kOk);
    grid->rasterizeBounds({{0, 0}, {5, 5}}, 0.3);
    const Vec2 w[] = {{2.4, 0.0}, {2.6, 0.0}, {2.6, 5.0}, {2.4, 5.0}};
    EXPECT_EQ(geometry::convexHull(w, 4, wall), common::Status::kOk);
  }
  std::uint16_t label(Vec2 p) const { return labels[spec.cellOf(p)]; }
};

// Same partition: two cells share a label in a exactly when they do in b.
bool samePartition(const std::uint16_t* a, const std::uint16_t* b, std::int32_t n) {
  std::uint16_t aToB[65536] = {};
  std::uint16_t bToA[65536] = {};
  for (std::int32_t c = 0; c < n; ++c) {
    if ((a[c] == kNoComponent) != (b[c] == kNoComponent)) return false;
    if (a[c] == kNoComponent) continue;
    if (aToB[a[c]] == 0) aToB[a[c]] = b[c];
    if (bToA[b[c]] == 0) bToA[b[c]] = a[c];
    if (aToB[a[c]] != b[c] || bToA[b[c]] != a[c]) return false;
  }
  return true;
}

TEST(Components, WallSplitsRoomAndTakingItOffJoins) {
  auto room = std::make_unique<Room>();
  const geometry::ConvexView wall{room->wall.data(), room->wall.size(), {}};
  room->grid->addMovable(wall, 0.3, 0);
  std::uint16_t count = 0;
  ASSERT_EQ(labelFreeComponents(*room->grid, room->memory, room->labels, &count), common::Status::kOk);
  EXPECT_EQ(count, 2);
  EXPECT_EQ(room->label({1.0, 2.5}), 1);
  EXPECT_EQ(room->label({4.0, 2.5}), 2);
  EXPECT_EQ(room->label({2.5, 2.5}), kNoComponent);
  room->grid->removeMovable(wall, 0.3, 0);
  ASSERT_EQ(labelFreeComponents(*room->grid, room->memory, room->labels, &count), common::Status::kOk);
  EXPECT_EQ(count, 1);
  EXPECT_EQ(room->label({1.0, 2.5}), room->label({4.0, 2.5}));
}

TEST(Components, DoorwayNarrowerThanTheRobotStaysClosed) {
  for (double door : {0.55, 0.75}) {
    auto room = std::make_unique<Room>();
    const Vec2 s[] = {{2.4, 0.0}, {2.6, 0.0}, {2.6, 2.5 - door / 2}, {2.4, 2.5 - door / 2}};
    const Vec2 n[] = {{2.4, 2.5 + door / 2}, {2.6, 2.5 + door / 2}, {2.6, 5.0}, {2.4, 5.0}};
    Poly ps;
    Poly pn;
    ASSERT_EQ(geometry::convexHull(s, 4, ps), common::Status::kOk);
    ASSERT_EQ(geometry::convexHull(n, 4, pn), common::Status::kOk);
    room->grid->addStatic({ps.data(), ps.size(), {}}, 0.305);
    room->grid->addStatic({pn.data(), pn.size(), {}}, 0.305);
    std::uint16_t count = 0;
    ASSERT_EQ(labelFreeComponents(*room->grid, room->memory, room->labels, &count), common::Status::kOk);
    EXPECT_EQ(count, door < 0.61 ? 2 : 1) << "door " << door;
  }
}

// A box moved in and out of a doorway, with pillars around: relabelling
// only around each move keeps the partition of a full relabelling.
TEST(Components, RelabellingAroundAMoveMatchesAFullRelabelling) {
  auto room = std::make_unique<Room>();
  const Vec2 s[] = {{2.4, 0.0}, {2.6, 0.0}, {2.6, 2.0}, {2.4, 2.0}};
  const Vec2 n[] = {{2.4, 3.0}, {2.6, 3.0}, {2.6, 5.0}, {2.4, 5.0}};
  const Vec2 b[] = {{2.3, 2.2}, {2.7, 2.2}, {2.7, 2.8}, {2.3, 2.8}};
  Poly ps, pn, box;
  ASSERT_EQ(geometry::convexHull(s, 4, ps), common::Status::kOk);
  ASSERT_EQ(geometry::convexHull(n, 4, pn), common::Status::kOk);
  ASSERT_EQ(geometry::convexHull(b, 4, box), common::Status::kOk);
  room->grid->addStatic({ps.data(), ps.size(), {}}, 0.3);
  room->grid->addStatic({pn.data(), pn.size(), {}}, 0.3);
  geometry::ConvexView ref{box.data(), box.size(), {}};
  room->grid->addMovable(ref, 0.3, 1);
  std::uint16_t count = 0;
  ASSERT_EQ(labelFreeComponents(*room->grid, room->memory, room->labels, &count), common::Status::kOk);
  ASSERT_EQ(count, 2);
  std::uint32_t next = count + 1U;
  const Vec2 moves[] = {{0.0, 1.2}, {0.0, 0.0}, {-1.0, 0.0}, {0.9, -1.5}, {0.0, 0.0}};
  for (const Vec2 to : moves) {
    CellRange r = cellRange(room->spec, geometry::boundingBox(ref), 0.35);
    room->grid->removeMovable(ref, 0.3, 1);
    ref.offset = to;
    room->grid->addMovable(ref, 0.3, 1);
    const CellRange r2 = cellRange(room->spec, geometry::boundingBox(ref), 0.35);
    r = {std::min(r.i0, r2.i0), std::max(r.i1, r2.i1), std::min(r.j0, r2.j0), std::max(r.j1, r2.j1)};
    ASSERT_EQ(relabelRegion(*room->grid, r, room->memory, room->labels, &next), common::Status::kOk);
    std::copy(room->labels, room->labels + kCells, room->full);
    ASSERT_EQ(labelFreeComponents(*room->grid, room->memory, room->full, &count), common::Status::kOk);
    EXPECT_TRUE(samePartition(room->labels, room->full, room->spec.cellCount())) << to.x << ", " << to.y;
    const bool open = to.y != 0.0 || to.x != 0.0;
    EXPECT_EQ(room->label({0.5, 4.5}) == room->label({4.5, 4.5}), open) << to.x << ", " << to.y;
  }
}

}  // namespace
}  // namespace namo::search
