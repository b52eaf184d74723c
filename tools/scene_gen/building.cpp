#include "tools/scene_gen/building.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "tools/scene_gen/rng.hpp"

namespace namo::tools {

namespace {

using geometry::Vec2;
using planner::ObjectClass;
using planner::Scene;

constexpr double kWall = 0.15;      // wall thickness [m]
constexpr double kCorridor = 1.6;   // corridor width [m]
constexpr double kDoor = 1.1;       // doorway width [m]
constexpr double kGap = 0.05;       // between objects [m]

double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

struct Box {
  Vec2 lo;
  Vec2 hi;
};

struct Segment {  // a row of rooms or a corridor, [y0, y1]
  double y0 = 0.0;
  double y1 = 0.0;
  bool corridor = false;
};

struct Door {
  Vec2 centre;
  bool vertical = false;  // in a vertical wall (between rooms of a row)
};

struct Floor {
  double side = 0.0;
  int rows = 0;
  int rooms = 0;
  double roomWidth = 0.0;
  std::vector<Segment> segments;
  std::vector<Door> chain;     // doorways in walking order
  std::vector<Box> walls;
  Vec2 start;
  Vec2 goal;
};

bool addBox(Scene& s, const std::string& id, bool movable, ObjectClass cls, const Box& b, double zMax, double mass) {
  planner::SceneObject o;
  const std::size_t n = std::min(id.size(), limits::kMaxIdLength - 1);
  for (std::size_t i = 0; i < n; ++i) o.id.text[i] = id[i];
  o.movable = movable;
  o.objectClass = cls;
  o.zMax = zMax;
  o.mass = mass;
  const Vec2 c[4] = {{mm(b.lo.x), mm(b.lo.y)}, {mm(b.hi.x), mm(b.lo.y)}, {mm(b.hi.x), mm(b.hi.y)}, {mm(b.lo.x), mm(b.hi.y)}};
  for (const Vec2& p : c) {
    if (o.footprint.pushBack(p) != common::Status::kOk) return false;
  }
  return s.objects.pushBack(o) == common::Status::kOk;
}

bool overlaps(const Box& a, const Box& b, double margin) {
  return a.lo.x < b.hi.x + margin && b.lo.x < a.hi.x + margin && a.lo.y < b.hi.y + margin && b.lo.y < a.hi.y + margin;
}

double boxDistance(const Box& b, Vec2 p) {
  const double dx = std::max({b.lo.x - p.x, 0.0, p.x - b.hi.x});
  const double dy = std::max({b.lo.y - p.y, 0.0, p.y - b.hi.y});
  return std::sqrt(dx * dx + dy * dy);
}

// A horizontal wall at y from x0 to x1 with a doorway centred at doorX.
void horizontalWall(Floor& f, double y, double x0, double x1, double doorX) {
  f.walls.push_back({{x0, y - kWall / 2}, {doorX - kDoor / 2, y + kWall / 2}});
  f.walls.push_back({{doorX + kDoor / 2, y - kWall / 2}, {x1, y + kWall / 2}});
}

// Rows, corridors, walls and the chain of doorways.
void layOut(Floor& f, Rng& rng) {
  const double L = f.side;
  f.rows = std::max(1, static_cast<int>(std::lround(L / 6.0)));
  f.rooms = std::max(2, static_cast<int>(std::lround(L / 4.0)));
  f.roomWidth = L / f.rooms;
  const double rowHeight = (L - f.rows * kCorridor) / f.rows;
  double y = 0.0;
  for (int r = 0; r < f.rows; ++r) {
    f.segments.push_back({y, y + rowHeight, false});
    y += rowHeight;
    f.segments.push_back({y, y + kCorridor, true});
    y += kCorridor;
  }
  for (std::size_t k = 0; k < f.segments.size(); ++k) {
    const Segment& s = f.segments[k];
    const bool top = k + 1 == f.segments.size();
    const int row = static_cast<int>(k / 2);
    if (!s.corridor) {
      const double y0 = s.y0 + (k == 0 ? 0.0 : kWall / 2);
      const double y1 = s.y1 - kWall / 2;
      for (int j = 1; j < f.rooms; ++j) {
        const double x = j * f.roomWidth;
        const double dy = mm(rng.uniform(y0 + 0.5 + kDoor / 2, y1 - 0.5 - kDoor / 2));
        f.walls.push_back({{x - kWall / 2, y0}, {x + kWall / 2, dy - kDoor / 2}});
        f.walls.push_back({{x - kWall / 2, dy + kDoor / 2}, {x + kWall / 2, y1}});
        f.chain.push_back({{x, dy}, true});
      }
      // Up into the corridor from the last room.
      const double dx = mm(L - f.roomWidth / 2 + rng.uniform(-0.3, 0.3) * (f.roomWidth - kDoor - 0.6));
      horizontalWall(f, s.y1, 0.0, L, dx);
      f.chain.push_back({{dx, s.y1}, false});
    } else if (!top) {
      // Up into the next row's first room.
      const double dx = mm(f.roomWidth / 2 + rng.uniform(-0.3, 0.3) * (f.roomWidth - kDoor - 0.6));
      horizontalWall(f, s.y1, 0.0, L, dx);
      f.chain.push_back({{dx, s.y1}, false});
    }
    (void)row;
  }
  f.start = {mm(0.9), mm(f.segments[0].y0 + 0.5 * (f.segments[0].y1 - f.segments[0].y0))};
  const Segment& last = f.segments.back();
  f.goal = {mm(0.9), mm(0.5 * (last.y0 + last.y1))};
}

// Distance [m] from box b to the walk start - door 0 - ... - goal.
double laneDistance(const Floor& f, const Box& b) {
  double best = 1e9;
  Vec2 prev = f.start;
  for (std::size_t i = 0; i <= f.chain.size(); ++i) {
    const Vec2 next = i < f.chain.size() ? f.chain[i].centre : f.goal;
    const double len = geometry::norm(next - prev);
    const int n = std::max(1, static_cast<int>(len / 0.1));
    for (int k = 0; k <= n; ++k) best = std::min(best, boxDistance(b, prev + (next - prev) * (k / static_cast<double>(n))));
    prev = next;
  }
  return best;
}

// Blockers: a box just narrower than each chosen doorway, in its gap.
bool placeBlockers(const Floor& f, int blockers, Scene& s, std::vector<Box>& taken) {
  const int doors = static_cast<int>(f.chain.size());
  for (int b = 0; b < blockers; ++b) {
    const Door& d = f.chain[static_cast<std::size_t>((2 * b + 1) * doors / (2 * blockers))];
    const double w = (kDoor - 0.2) / 2;
    const double t = 0.25;
    const Box box = d.vertical ? Box{{d.centre.x - t, d.centre.y - w}, {d.centre.x + t, d.centre.y + w}}
                               : Box{{d.centre.x - w, d.centre.y - t}, {d.centre.x + w, d.centre.y + t}};
    if (!addBox(s, "block_" + std::to_string(b), true, ObjectClass::kSmall, box, 0.9, 10.0)) return false;
    taken.push_back(box);
  }
  return true;
}

// Clutter: chairs, boxes (small) and tables (large) in the rooms, clear of
// the walls, the doorways, the lane and each other.
bool placeClutter(const Floor& f, int count, Rng& rng, Scene& s, std::vector<Box>& taken) {
  for (int i = 0; i < count; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < 400 && !placed; ++attempt) {
      const bool table = rng.uniform(0.0, 1.0) < 0.2;
      const double w = table ? rng.uniform(0.9, 1.3) : rng.uniform(0.3, 0.55);
      const double h = table ? rng.uniform(0.5, 0.8) : rng.uniform(0.3, 0.55);
      const Vec2 c{rng.uniform(w / 2 + 0.05, f.side - w / 2 - 0.05), rng.uniform(h / 2 + 0.05, f.side - h / 2 - 0.05)};
      const Box b{{mm(c.x - w / 2), mm(c.y - h / 2)}, {mm(c.x + w / 2), mm(c.y + h / 2)}};
      bool ok = laneDistance(f, b) >= 0.75 && boxDistance(b, f.start) > 1.0 && boxDistance(b, f.goal) > 1.0;
      for (const Box& o : taken) ok = ok && !overlaps(b, o, kGap);
      for (const Box& wall : f.walls) ok = ok && !overlaps(b, wall, kGap);
      if (!ok) continue;
      const std::string id = (table ? "table_" : "box_") + std::to_string(i);
      if (!addBox(s, id, true, table ? ObjectClass::kLarge : ObjectClass::kSmall, b, table ? 0.75 : 0.9,
                  mm(table ? rng.uniform(15, 40) : rng.uniform(3, 12)))) {
        return false;
      }
      taken.push_back(b);
      placed = true;
    }
    if (!placed) return false;
  }
  return true;
}

}  // namespace

bool generateBuilding(const BuildingSpec& spec, Scene& s, std::string& why) {
  s = Scene{};
  if (!(spec.area >= 16.0 && spec.area <= 1.0e4) || spec.blockers < 1 || spec.movables < spec.blockers) {
    why = "area must be 16 .. 10000 m^2 and 1 <= blockers <= movables";
    return false;
  }
  Rng rng(spec.seed);
  Floor f;
  f.side = mm(std::sqrt(spec.area));
  layOut(f, rng);
  if (spec.blockers > static_cast<int>(f.chain.size())) {
    why = "only " + std::to_string(f.chain.size()) + " doorways on the way";
    return false;
  }
  char name[32];
  std::snprintf(name, sizeof name, "building%.0f_m%d_b%d_s%llu", spec.area, spec.movables, spec.blockers,
                static_cast<unsigned long long>(spec.seed));
  for (std::size_t i = 0; name[i] != '\0' && i + 1 < limits::kMaxIdLength; ++i) s.name.text[i] = name[i];
  s.bounds = {{0.0, 0.0}, {f.side, f.side}};
  s.robot.start = {f.start.x, f.start.y, 0.0};
  s.robot.radius = 0.3;
  s.robot.reach = 0.8;
  s.goal = f.goal;
  s.goalTolerance = 0.1;
  for (std::size_t i = 0; i < f.walls.size(); ++i) {
    if (!addBox(s, "wall_" + std::to_string(i), false, ObjectClass::kSmall, f.walls[i], 2.0, 0.0)) {
      why = "more than " + std::to_string(limits::kMaxObjects) + " objects";
      return false;
    }
  }
  std::vector<Box> taken;
  if (!placeBlockers(f, spec.blockers, s, taken) || !placeClutter(f, spec.movables - spec.blockers, rng, s, taken)) {
    why = "the floor cannot hold " + std::to_string(spec.movables) + " movables";
    return false;
  }
  return true;
}

}  // namespace namo::tools
