// Scenes built in code for the planner's tests and benchmarks (no file IO):
// the paper's Figure 1 (a chair blocks the doorway), Figure 4 (a table to
// pull with two hands, then a chair to push 0.2 m diagonally out of the
// second doorway, as the paper does), unsolvable variants and
// seeded clutter around a blocked doorway.
#pragma once

#include <cstdint>
#include <cstring>

#include "core/planner/scene.hpp"

namespace namo::test {

inline void setName(planner::Name& n, const char* text) {
  std::size_t i = 0;
  for (; text[i] != '\0' && i + 1 < sizeof n.text; ++i) n.text[i] = text[i];
  n.text[i] = '\0';
}

inline void addBox(planner::Scene& s, const char* id, double x0, double y0, double x1, double y1,
                   bool movable, planner::ObjectClass cls = planner::ObjectClass::kSmall,
                   double mass = 0.0) {
  planner::SceneObject o;
  setName(o.id, id);
  o.movable = movable;
  o.objectClass = cls;
  o.mass = mass;
  (void)o.footprint.pushBack({x0, y0});
  (void)o.footprint.pushBack({x1, y0});
  (void)o.footprint.pushBack({x1, y1});
  (void)o.footprint.pushBack({x0, y1});
  (void)s.objects.pushBack(o);
}

inline void baseScene(planner::Scene& s, const char* name, double w, double h) {
  s = planner::Scene{};
  setName(s.name, name);
  s.bounds = {{0.0, 0.0}, {w, h}};
  s.robot.radius = 0.3;
  s.robot.reach = 0.8;
  s.goalTolerance = 0.1;
}

// Figure 1: a 5 m x 5 m room split by a wall at x = 2.5 with a 1 m doorway
// that a chair blocks; the goal is in the other half.
inline void figure1(planner::Scene& s) {
  baseScene(s, "figure1_chair", 5.0, 5.0);
  s.robot.start = {0.8, 2.5, 0.0};
  s.goal = {4.2, 2.5};
  addBox(s, "wall_s", 2.4, 0.0, 2.6, 2.0, false);
  addBox(s, "wall_n", 2.4, 3.0, 2.6, 5.0, false);
  addBox(s, "chair", 2.25, 2.25, 2.75, 2.75, true, planner::ObjectClass::kSmall, 6.0);
}

// Figure 4: a large table fills the first doorway (pulled with two hands),
// a chair fills the second.
inline void figure4(planner::Scene& s) {
  baseScene(s, "figure4_table_chair", 6.0, 4.0);
  s.robot.start = {0.8, 2.0, 0.0};
  s.goal = {5.3, 1.0};
  addBox(s, "wall1_s", 2.0, 0.0, 2.2, 1.2, false);
  addBox(s, "wall1_n", 2.0, 2.8, 2.2, 4.0, false);
  addBox(s, "table", 1.75, 1.3, 2.45, 2.7, true, planner::ObjectClass::kLarge, 25.0);
  addBox(s, "wall2_s", 4.0, 0.0, 4.2, 2.6, false);
  addBox(s, "wall2_n", 4.0, 3.4, 4.2, 4.0, false);
  addBox(s, "chair", 3.85, 2.75, 4.35, 3.25, true, planner::ObjectClass::kSmall, 6.0);
}

// Figure 1 with a static chair: the doorway cannot be opened, no plan.
inline void sealedRoom(planner::Scene& s) {
  figure1(s);
  setName(s.name, "sealed_room");
  s.objects[2].movable = false;
}

// The goal sits inside a static pillar: no plan.
inline void goalInPillar(planner::Scene& s) {
  baseScene(s, "goal_in_pillar", 5.0, 5.0);
  s.robot.start = {0.8, 2.5, 0.0};
  s.goal = {3.5, 2.5};
  addBox(s, "pillar", 3.2, 2.2, 3.8, 2.8, false);
  addBox(s, "box", 1.8, 1.0, 2.2, 1.4, true);
}

// Deterministic generator for seeded scenes (xorshift64*, the same on every
// target: integer arithmetic, then an exact scaling to [0, 1)).
class SceneRng {
 public:
  explicit SceneRng(std::uint64_t seed) : m_state(seed * 0x9E3779B97F4A7C15ULL + 1) {}
  double uniform() {
    m_state ^= m_state >> 12;
    m_state ^= m_state << 25;
    m_state ^= m_state >> 27;
    const std::uint64_t v = m_state * 0x2545F4914F6CDD1DULL;
    return static_cast<double>(v >> 11) * (1.0 / 9007199254740992.0);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t m_state;
};

// Figure 1's room scaled to side x side metres with `objects` movable
// objects: the doorway chair plus objects - 1 boxes (0.3 - 0.6 m) placed at
// random without overlap, away from the start, the goal and the doorway
// (1 m around its centre), so that the scene stays solvable.
inline void clutterScene(planner::Scene& s, int objects, double side, std::uint64_t seed) {
  baseScene(s, "clutter", side, side);
  const double mid = side / 2.0;
  s.robot.start = {0.8, mid, 0.0};
  s.goal = {side - 0.8, mid};
  addBox(s, "wall_s", mid - 0.1, 0.0, mid + 0.1, mid - 0.5, false);
  addBox(s, "wall_n", mid - 0.1, mid + 0.5, mid + 0.1, side, false);
  addBox(s, "chair", mid - 0.25, mid - 0.25, mid + 0.25, mid + 0.25, true, planner::ObjectClass::kSmall, 6.0);
  SceneRng rng(seed);
  int placed = 1;
  for (int attempt = 0; attempt < 5000 && placed < objects; ++attempt) {
    const double w = rng.uniform(0.3, 0.6);
    const double h = rng.uniform(0.3, 0.6);
    const double x = rng.uniform(0.1, side - 0.1 - w);
    const double y = rng.uniform(0.1, side - 0.1 - h);
    bool ok = true;
    // Keep 0.15 m from every other object so footprints never touch.
    for (const planner::SceneObject& o : s.objects) {
      double ox0 = 1e9, oy0 = 1e9, ox1 = -1e9, oy1 = -1e9;
      for (const auto& v : o.footprint) {
        ox0 = v.x < ox0 ? v.x : ox0;
        oy0 = v.y < oy0 ? v.y : oy0;
        ox1 = v.x > ox1 ? v.x : ox1;
        oy1 = v.y > oy1 ? v.y : oy1;
      }
      if (x < ox1 + 0.15 && ox0 < x + w + 0.15 && y < oy1 + 0.15 && oy0 < y + h + 0.15) ok = false;
    }
    auto far = [&](double px, double py) {
      const double cx = px < x ? x : (px > x + w ? x + w : px);
      const double cy = py < y ? y : (py > y + h ? y + h : py);
      return (cx - px) * (cx - px) + (cy - py) * (cy - py) > 0.6 * 0.6;
    };
    if (!far(s.robot.start.x, s.robot.start.y) || !far(s.goal.x, s.goal.y)) ok = false;
    // Keep the doorway's surroundings clear so that moving the chair can
    // open it: the scene stays solvable, the clutter only costs time.
    {
      const double cx = mid < x ? x : (mid > x + w ? x + w : mid);
      const double cy = mid < y ? y : (mid > y + h ? y + h : mid);
      if ((cx - mid) * (cx - mid) + (cy - mid) * (cy - mid) < 1.0 * 1.0) ok = false;
    }
    if (!ok) continue;
    char id[16] = "box00";
    id[3] = static_cast<char>('0' + placed / 10);
    id[4] = static_cast<char>('0' + placed % 10);
    addBox(s, id, x, y, x + w, y + h, true, planner::ObjectClass::kSmall, 3.0);
    ++placed;
  }
}

}  // namespace namo::test
