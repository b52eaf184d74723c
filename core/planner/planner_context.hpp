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
#include "core/geometry/polygon.hpp"
#include "core/search/grid.hpp"
#include "core/search/grid_search.hpp"

namespace namo::planner {

using geometry::Vec2;

struct WorldObject {
  common::FixedVector<Vec2, limits::kMaxFootprintVertices> hull;  // CCW, at the start
  Vec2 centroid;           // area centroid of the hull at the start
  geometry::Box2 box;      // of the hull at the start
  bool movable = false;
  ObjectClass objectClass = ObjectClass::kSmall;
  double mass = 0.0;       // [kg]; 0 when the scene gives none
  double friction = 0.1;   // sliding friction with the floor (SceneObject::friction)
  double zMin = 0.0;
  double zMax = 0.8;
};

// Cell-indexed buffers (capacity-free pointers into the workspace).
struct CellBuffers {
  std::uint16_t* labels = nullptr;        // free-space component per cell
  std::uint16_t* firstObject = nullptr;   // heuristic: first obstacle entered (stage 0)
  std::int32_t* goalDistance = nullptr;   // static distance field to the goal (the heuristic's estimate)
  std::uint8_t* crossings = nullptr;      // regions a path to the goal must enter (the estimate's other part)
  std::size_t cells = 0;                  // capacity of each array above
  search::SearchMemory memory;            // 2 states per cell (layered heuristic)
};

struct ManipWorkspace;

struct PlannerContext {
  const Scene* scene = nullptr;
  ManipWorkspace* manip = nullptr;  // MANIP-SEARCH's grasps
  search::OccupancyGridBase* grid = nullptr;
  CellBuffers buffers;
  std::size_t objectCount = 0;
  WorldObject* objects = nullptr;  // [objectCount]
  Vec2* offset = nullptr;          // [objectCount], current translation
  std::uint32_t nextLabel = 1;     // next fresh component label (labels are identities only)
  search::Budget budget;
  bool depthLimited = false;       // some branch stopped at maxDepth
  double cellInflate = 0.0;        // radius + cellMargin: C-space growth of the grid [m]
  double pathNeed = 0.0;           // radius - pathSlack: exact clearance of paths [m]
  std::int32_t attachCells = 0;    // NamoSettings::attachCells

  [[nodiscard]] geometry::ConvexView ref(std::size_t i) const {
    return {objects[i].hull.data(), objects[i].hull.size(), offset[i]};
  }
  [[nodiscard]] geometry::Box2 box(std::size_t i) const {
    return {objects[i].box.min + offset[i], objects[i].box.max + offset[i]};
  }
};

// Exact clearance tests against the current world (objects at their
// offsets, except `skip`; -1 skips none) and the bounds.
[[nodiscard]] bool pointClear(const PlannerContext& ctx, Vec2 p, int skip, double need);
[[nodiscard]] bool segmentClear(const PlannerContext& ctx, Vec2 a, Vec2 b, int skip, double need);

// Distance [m] from p to the nearest footprint (objects at their offsets)
// or side of the bounds: the torso's clearance.
[[nodiscard]] double clearanceAt(const PlannerContext& ctx, Vec2 p);

// A start closer than ctx.pathNeed to a footprint or the bounds (the scene
// checker accepts radius - kClearanceSlack_m, and the executive replans from
// estimates a few mm inside) moved out along the clearance gradient until
// it keeps pathNeed. True with *out when that takes at most maxMove [m] and
// the straight move keeps `keep` [m] (the plan checker's rule 2) all the
// way; false when it does not (wedged between two footprints, say).
[[nodiscard]] bool moveOutToClearance(const PlannerContext& ctx, Vec2 start, double keep, double maxMove,
                                      Vec2* out);

// A free cell near p (within attachCells) whose centre p reaches by an
// exactly clear segment, nearest first (ties by cell index); -1 when none.
// requiredLabel != 0 restricts to that component.
[[nodiscard]] std::int32_t attachPoint(const PlannerContext& ctx, Vec2 p, std::uint16_t requiredLabel);

// Adds (removes) movable object i's C-space region at its current offset
// to (from) the grid; labels are left as they are.
void addToGrid(PlannerContext& ctx, std::size_t i);
void removeFromGrid(PlannerContext& ctx, std::size_t i);

// Cells whose free state may change when object i's region is added or
// removed at its current offset, grown by one cell (their neighbours).
[[nodiscard]] search::CellRange regionCells(const PlannerContext& ctx, std::size_t i);

// The lowest-index movable object whose region covers the cell, or -1.
[[nodiscard]] std::int32_t lowestCover(const PlannerContext& ctx, std::int32_t cell);

// Relabels the free components that meet `range` after the grid changed
// inside it (cells outside keep their labels); falls back to a full
// relabelling when the label space runs out.
[[nodiscard]] common::Status relabelAround(PlannerContext& ctx, const search::CellRange& range);
[[nodiscard]] common::Status relabelAll(PlannerContext& ctx);

}  // namespace namo::planner
