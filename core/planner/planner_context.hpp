// The planner's working state (one planning call), shared by the heuristic
// planner, MANIP-SEARCH and NAMO-PLAN. Lives inside the caller's workspace.
// Objects are their start convex hulls plus a translation: manipulations
// only translate (constant yaw), so a branch of the search is one offset per
// object. World frame [m].
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/geometry/vec2.hpp"
#include "core/planner/namo_settings.hpp"
#include "core/planner/scene.hpp"
#include "core/search/convex.hpp"
#include "core/search/grid.hpp"
#include "core/search/grid_search.hpp"

namespace namo::planner {

using geometry::Vec2;

struct WorldObject {
  common::FixedVector<Vec2, limits::kMaxFootprintVertices> hull;  // CCW, at the start
  Vec2 centroid;           // area centroid of the hull at the start
  search::Aabb box;        // of the hull at the start
  bool movable = false;
  ObjectClass objectClass = ObjectClass::kSmall;
  double mass = 0.0;       // [kg]
  double zMin = 0.0;
  double zMax = 0.8;
};

// Cell-indexed buffers (capacity-free pointers into the workspace).
struct CellBuffers {
  std::uint16_t* labels = nullptr;       // free-space component per cell
  std::int32_t* queue = nullptr;         // BFS queue
  std::int32_t* path = nullptr;          // grid path of the last search
  std::uint8_t* firstObject = nullptr;   // heuristic: first obstacle entered (stage 0)
  std::uint8_t* marks = nullptr;         // connectivity floods: side of each cell
  std::size_t cells = 0;                 // capacity of each array above
  search::SearchArrays states;           // 2 states per cell (layered heuristic)
};

struct PlannerContext {
  const Scene* scene = nullptr;
  const NamoSettings* settings = nullptr;
  search::OccupancyGridBase* grid = nullptr;
  CellBuffers buffers;
  std::size_t objectCount = 0;
  WorldObject* objects = nullptr;  // [objectCount]
  Vec2* offset = nullptr;          // [objectCount], current translation
  search::CellMask staticMask = 0; // bounds and static objects
  std::uint16_t componentCount = 0;
  search::Budget budget;
  bool depthLimited = false;       // some branch stopped at maxDepth

  [[nodiscard]] search::ConvexRef ref(std::size_t i) const {
    return {objects[i].hull.data(), objects[i].hull.size(), offset[i]};
  }
  [[nodiscard]] double radius() const { return scene->robot.radius; }
  [[nodiscard]] double cellInflate() const { return scene->robot.radius + settings->cellMargin; }
  [[nodiscard]] double pathNeed() const { return scene->robot.radius - settings->pathSlack; }
};

// Exact clearance tests against the current world (objects at their
// offsets, except `skip`; -1 skips none) and the bounds.
[[nodiscard]] bool pointClear(const PlannerContext& ctx, Vec2 p, int skip, double need);
[[nodiscard]] bool segmentClear(const PlannerContext& ctx, Vec2 a, Vec2 b, int skip, double need);

// A free cell near p (within settings.attachCells) whose centre p reaches
// by an exactly clear segment, nearest first (ties by cell index); -1 when
// none. requiredLabel != 0 restricts to that component; ignore and extra
// modify which cells are free (see search::FreePathQuery).
[[nodiscard]] std::int32_t attachPoint(const PlannerContext& ctx, Vec2 p, std::uint16_t requiredLabel,
                                       search::CellMask ignore, const search::ExtraObstacle* extra);

}  // namespace namo::planner
