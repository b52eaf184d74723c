// scene_gen: seeded random NAMO scenes for the suite (data/scenes/gen_*).
// Each scene: a rectangular room split by a static wall with one or two
// doorways, the first movable object placed in a doorway (so the direct
// route is blocked), the others scattered; small objects (chairs, boxes,
// possibly rotated) and large ones (tables). Every scene passes
// planner::checkScene. The same seed gives the same files on every host:
// the random numbers come from a fixed 64-bit generator (splitmix64), not
// from <random>'s distributions, whose output is implementation-defined.
//
//   scene_gen --seed 7 --count 20 --area 25 --max-objects 10 --out data/scenes
//   scene_gen --building --area 400 --max-objects 100 --blockers 6 --seed 3 --out DIR
// (a building floor: tools/scene_gen/building.hpp).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "core/geometry/hull.hpp"
#include "core/geometry/polygon.hpp"
#include "core/planner/scene.hpp"
#include "core/planner/scene_check.hpp"
#include "port/host/scene_io.hpp"
#include "tools/scene_gen/building.hpp"
#include "tools/scene_gen/rng.hpp"

namespace {

using namo::geometry::Vec2;
using namo::planner::ObjectClass;
using namo::planner::Scene;
using namo::planner::SceneObject;

using namo::tools::Rng;

// Millimetre grid: readable files, exact round trips.
double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

bool addRect(Scene& s, const std::string& id, bool movable, ObjectClass cls, Vec2 c, double w, double h, double yaw,
             double zMax, double mass) {
  SceneObject o;
  if (!namo::port::host::setName(o.id, id)) return false;
  o.movable = movable;
  o.objectClass = cls;
  o.zMax = zMax;
  o.mass = mass;
  const double cs = std::cos(yaw);
  const double sn = std::sin(yaw);
  const Vec2 corners[4] = {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
  for (const Vec2& p : corners) {
    if (o.footprint.pushBack({mm(c.x + cs * p.x - sn * p.y), mm(c.y + sn * p.x + cs * p.y)}) !=
        namo::common::Status::kOk) {
      return false;
    }
  }
  return s.objects.pushBack(o) == namo::common::Status::kOk;
}

// The last object keeps kGap from every other one and stays inside the
// bounds (the full scene is checked by checkScene once the robot is placed).
constexpr double kGap = 0.03;  // [m]

bool sceneOkObjectsOnly(const Scene& s) {
  const SceneObject& last = s.objects.back();
  namo::geometry::Polygon a;
  if (namo::geometry::convexHull(last.footprint.data(), last.footprint.size(), a) != namo::common::Status::kOk) {
    return false;
  }
  for (const Vec2& p : a) {
    if (p.x < s.bounds.min.x + kGap || p.x > s.bounds.max.x - kGap || p.y < s.bounds.min.y + kGap ||
        p.y > s.bounds.max.y - kGap) {
      return false;
    }
  }
  for (std::size_t i = 0; i + 1 < s.objects.size(); ++i) {
    namo::geometry::Polygon b;
    const auto& fp = s.objects[i].footprint;
    if (namo::geometry::convexHull(fp.data(), fp.size(), b) != namo::common::Status::kOk) return false;
    if (namo::geometry::convexDistance(a, b) < kGap) return false;
  }
  return true;
}

bool sceneOk(const Scene& s, namo::planner::SceneCheckWorkspace& ws) {
  namo::planner::SceneCheckSettings settings;
  settings.clearanceTolerance = -0.05;  // keep 5 cm more than the radius around the start
  return namo::planner::checkScene(s, ws, settings).ok();
}

bool goalClear(const Scene& s, double margin) {
  for (const SceneObject& o : s.objects) {
    if (o.movable) continue;
    double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
    for (const Vec2& p : o.footprint) {
      xmin = std::fmin(xmin, p.x);
      xmax = std::fmax(xmax, p.x);
      ymin = std::fmin(ymin, p.y);
      ymax = std::fmax(ymax, p.y);
    }
    if (s.goal.x > xmin - margin && s.goal.x < xmax + margin && s.goal.y > ymin - margin &&
        s.goal.y < ymax + margin) {
      return false;
    }
  }
  return true;
}

// One scene; false when the random draw could not be completed (retry).
bool generate(Rng& rng, const std::string& name, double side, int objects, Scene& s,
              namo::planner::SceneCheckWorkspace& ws) {
  s = Scene{};
  if (!namo::port::host::setName(s.name, name)) return false;
  const double w = mm(side * rng.uniform(0.9, 1.1));
  const double h = mm(side * side / w);
  s.bounds = {{0.0, 0.0}, {w, h}};
  s.robot.radius = 0.3;
  s.robot.reach = 0.8;
  s.goalTolerance = 0.1;

  // Dividing wall at x = wx, 0.15 m thick, with one or two 1.0-1.3 m doors.
  const double wx = mm(w * rng.uniform(0.4, 0.6));
  const int doors = side > 6.0 ? 2 : rng.integer(1, 2);
  double doorY[2] = {0.0, 0.0};
  double doorW[2] = {0.0, 0.0};
  for (int d = 0; d < doors; ++d) {
    doorW[d] = mm(rng.uniform(1.0, 1.3));
    const double lo = d == 0 ? 0.4 : doorY[0] + doorW[0] + 0.8;
    const double hi = (doors == 2 && d == 0) ? h / 2 - doorW[0] - 0.4 : h - doorW[d] - 0.4;
    if (hi <= lo) return false;
    doorY[d] = mm(rng.uniform(lo, hi));
  }
  double y0 = 0.0;
  for (int d = 0; d <= doors; ++d) {
    const double y1 = d < doors ? doorY[d] : h;
    if (y1 - y0 > 0.05 && !addRect(s, "wall_" + std::to_string(d), false, ObjectClass::kSmall,
                                   {wx, (y0 + y1) / 2}, 0.15, y1 - y0, 0.0, 2.0, 0.0)) {
      return false;
    }
    if (d < doors) y0 = doorY[d] + doorW[d];
  }
  // A few static obstacles (shelves, pillars).
  const int statics = rng.integer(0, side > 6.0 ? 4 : 2);
  for (int i = 0; i < statics; ++i) {
    for (int attempt = 0; attempt < 50; ++attempt) {
      const Vec2 c{rng.uniform(0.5, w - 0.5), rng.uniform(0.5, h - 0.5)};
      if (std::fabs(c.x - wx) < 1.2) continue;  // keep the doorways reachable
      if (!addRect(s, "static_" + std::to_string(i), false, ObjectClass::kSmall, c, mm(rng.uniform(0.3, 1.2)),
                   mm(rng.uniform(0.3, 0.6)), rng.integer(0, 1) * 1.5707963267948966, 1.8, 0.0)) {
        return false;
      }
      if (sceneOkObjectsOnly(s)) break;
      s.objects.popBack();
    }
  }
  // Movable objects: the first blocks a doorway.
  int placed = 0;
  for (int i = 0; i < objects; ++i) {
    const bool large = rng.uniform(0.0, 1.0) < 0.3;
    for (int attempt = 0; attempt < 200; ++attempt) {
      Vec2 c{rng.uniform(0.5, w - 0.5), rng.uniform(0.5, h - 0.5)};
      double ow = large ? rng.uniform(0.8, 1.4) : rng.uniform(0.35, 0.6);
      double oh = large ? rng.uniform(0.5, 0.8) : rng.uniform(0.35, 0.6);
      double yaw = large ? 0.0 : (rng.uniform(0.0, 1.0) < 0.3 ? rng.uniform(-0.6, 0.6) : 0.0);
      if (i == 0) {
        const int d = rng.integer(0, doors - 1);
        c = {wx + rng.uniform(-0.05, 0.05), doorY[d] + doorW[d] / 2};
        if (large) {
          ow = 0.6;
          oh = doorW[d] - 0.1;  // a table across the doorway
        } else {
          ow = 0.5;
          oh = std::fmax(0.5, doorW[d] - 0.55);
        }
        c.x = wx + (rng.uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0) * (0.075 + ow / 2 + 0.01);
        yaw = 0.0;
      }
      const std::string id = (large ? "table_" : "box_") + std::to_string(i);
      if (!addRect(s, id, true, large ? ObjectClass::kLarge : ObjectClass::kSmall, c, mm(ow), mm(oh), yaw,
                   large ? 0.75 : 0.9, mm(large ? rng.uniform(15, 40) : rng.uniform(3, 12)))) {
        return false;
      }
      if (sceneOkObjectsOnly(s)) {
        ++placed;
        break;
      }
      s.objects.popBack();
    }
  }
  if (placed == 0) return false;
  // Start on one side of the wall, goal on the other.
  const bool left = rng.uniform(0.0, 1.0) < 0.5;
  s.goal = {w / 2, h / 2};  // placeholder inside the bounds while placing the start
  for (int attempt = 0; attempt < 500; ++attempt) {
    const double sx = left ? rng.uniform(0.4, wx - 0.5) : rng.uniform(wx + 0.5, w - 0.4);
    s.robot.start = {mm(sx), mm(rng.uniform(0.4, h - 0.4)), mm(rng.integer(0, 7) * 0.7853981633974483)};
    if (sceneOk(s, ws)) break;
    s.robot.start = {-100, -100, 0};
  }
  if (s.robot.start.x < 0) return false;
  for (int attempt = 0; attempt < 500; ++attempt) {
    const double gx = left ? rng.uniform(wx + 0.5, w - 0.4) : rng.uniform(0.4, wx - 0.5);
    s.goal = {mm(gx), mm(rng.uniform(0.4, h - 0.4))};
    if (goalClear(s, 0.35) && sceneOk(s, ws)) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"seeded generator of random NAMO scenes"};
  std::uint64_t seed = 1;
  int count = 10;
  double area = 25.0;
  int minObjects = 1;
  int maxObjects = 10;
  std::string out = "data/scenes";
  std::string prefix = "gen";
  app.add_option("--seed", seed, "random seed (printed; same seed, same scenes)");
  app.add_option("--count", count, "number of scenes");
  app.add_option("--area", area, "room area [m^2]");
  app.add_option("--min-objects", minObjects, "fewest movable objects");
  app.add_option("--max-objects", maxObjects, "most movable objects");
  app.add_option("--out", out, "output folder");
  app.add_option("--prefix", prefix, "scene name prefix");
  bool building = false;
  int blockers = 4;
  app.add_flag("--building", building, "one building floor of --area m^2 with --max-objects movables");
  app.add_option("--blockers", blockers, "building: doorways blocked along the way");
  CLI11_PARSE(app, argc, argv);
  if (building) {
    auto scene = std::make_unique<Scene>();
    std::string why;
    if (!namo::tools::generateBuilding({area, maxObjects, blockers, seed}, *scene, why)) {
      std::fprintf(stderr, "scene_gen: %s\n", why.c_str());
      return 2;
    }
    const std::string path = out + "/" + scene->name.text + ".scene.json";
    if (!namo::port::host::saveSceneFile(path, *scene, why)) {
      std::fprintf(stderr, "scene_gen: %s\n", why.c_str());
      return 1;
    }
    std::printf("%s: %zu objects\n", path.c_str(), scene->objects.size());
    return 0;
  }
  if (count < 1 || area < 4.0 || minObjects < 1 || maxObjects < minObjects ||
      maxObjects > static_cast<int>(namo::limits::kMaxObjects) - 8) {
    std::fprintf(stderr, "scene_gen: bad arguments\n");
    return 2;
  }
  std::printf("scene_gen seed=%llu\n", static_cast<unsigned long long>(seed));
  Rng rng(seed);
  auto scene = std::make_unique<Scene>();
  auto ws = std::make_unique<namo::planner::SceneCheckWorkspace>();
  const double side = std::sqrt(area);
  for (int i = 0; i < count; ++i) {
    const int objects = count == 1 ? maxObjects : minObjects + (maxObjects - minObjects) * i / (count - 1);
    char name[32];
    std::snprintf(name, sizeof name, "%s_%03d_m%02d", prefix.c_str(), i, objects);
    bool ok = false;
    for (int attempt = 0; attempt < 100 && !ok; ++attempt) ok = generate(rng, name, side, objects, *scene, *ws);
    if (!ok) {
      std::fprintf(stderr, "scene_gen: could not generate %s\n", name);
      return 1;
    }
    std::string error;
    const std::string path = out + "/" + name + ".scene.json";
    if (!namo::port::host::saveSceneFile(path, *scene, error)) {
      std::fprintf(stderr, "scene_gen: %s\n", error.c_str());
      return 1;
    }
    // Re-read: what was written must load and validate.
    if (!namo::port::host::loadSceneFile(path, *scene, error)) {
      std::fprintf(stderr, "scene_gen: written scene does not load: %s\n", error.c_str());
      return 1;
    }
    std::size_t movable = 0;
    for (const auto& o : scene->objects) movable += o.movable ? 1 : 0;
    std::printf("%s: %zu objects (%zu movable)\n", path.c_str(), scene->objects.size(), movable);
  }
  return 0;
}
