// Free-space components: a wall splits a room in two, a doorway joins it.
#include <gtest/gtest.h>

#include <memory>

#include "core/search/components.hpp"

namespace namo::search {
namespace {

using Poly = common::FixedVector<Vec2, 64>;

struct Room {
  std::unique_ptr<OccupancyGrid<10404>> grid = std::make_unique<OccupancyGrid<10404>>();
  std::uint16_t labels[10404];
  std::int32_t queue[10404];
  GridSpec spec;
  Poly wall;
  Room() {
    EXPECT_EQ(makeGridSpec({{0, 0}, {5, 5}}, 0.05, 10404, &spec), common::Status::kOk);
    EXPECT_EQ(grid->reset(spec), common::Status::kOk);
    grid->rasterizeBounds({{0, 0}, {5, 5}}, 0.3);
    const Vec2 w[] = {{2.4, 0.0}, {2.6, 0.0}, {2.6, 5.0}, {2.4, 5.0}};
    EXPECT_EQ(convexHull(w, 4, wall), common::Status::kOk);
  }
};

TEST(Components, WallSplitsRoomAndIgnoringItJoins) {
  auto room = std::make_unique<Room>();
  room->grid->rasterizeConvex({room->wall.data(), room->wall.size(), {}}, 0.3, 0, true);
  std::uint16_t count = 0;
  ASSERT_EQ(labelFreeComponents(*room->grid, 0, room->labels, room->queue, &count), common::Status::kOk);
  EXPECT_EQ(count, 2);
  const std::int32_t left = room->spec.cellOf({1.0, 2.5});
  const std::int32_t right = room->spec.cellOf({4.0, 2.5});
  EXPECT_EQ(room->labels[left], 1);
  EXPECT_EQ(room->labels[right], 2);
  EXPECT_EQ(room->labels[room->spec.cellOf({2.5, 2.5})], kNoComponent);
  ASSERT_EQ(labelFreeComponents(*room->grid, 1, room->labels, room->queue, &count), common::Status::kOk);
  EXPECT_EQ(count, 1);
  EXPECT_EQ(room->labels[left], room->labels[right]);
}

TEST(Components, DoorwayNarrowerThanTheRobotStaysClosed) {
  for (double door : {0.55, 0.75}) {
    auto room = std::make_unique<Room>();
    const Vec2 s[] = {{2.4, 0.0}, {2.6, 0.0}, {2.6, 2.5 - door / 2}, {2.4, 2.5 - door / 2}};
    const Vec2 n[] = {{2.4, 2.5 + door / 2}, {2.6, 2.5 + door / 2}, {2.6, 5.0}, {2.4, 5.0}};
    Poly ps;
    Poly pn;
    ASSERT_EQ(convexHull(s, 4, ps), common::Status::kOk);
    ASSERT_EQ(convexHull(n, 4, pn), common::Status::kOk);
    room->grid->rasterizeConvex({ps.data(), ps.size(), {}}, 0.305, 0, true);
    room->grid->rasterizeConvex({pn.data(), pn.size(), {}}, 0.305, 1, true);
    std::uint16_t count = 0;
    ASSERT_EQ(labelFreeComponents(*room->grid, 0, room->labels, room->queue, &count), common::Status::kOk);
    EXPECT_EQ(count, door < 0.61 ? 2 : 1) << "door " << door;
  }
}

}  // namespace
}  // namespace namo::search
