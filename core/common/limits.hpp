// Every compile-time capacity of core/, in one place, each with why it has
// its size. Input that exceeds one is refused with Status::kCapacityExceeded
// naming the capacity; nothing overflows. Modules keep their own section.
#pragma once

#include <cstddef>

namespace namo::limits {

// --- world -----------------------------------------------------------------
// Scenes in the suite have up to 30 movable objects in 100 m^2 plus walls;
// 48 leaves room for static walls and clutter.
inline constexpr std::size_t kMaxObjects = 48;
// Object footprints are given as polygons; real furniture outlines and
// namosim scenes need a few dozen points at most.
inline constexpr std::size_t kMaxFootprintVertices = 64;
// Exact hulls of projected meshes before BFP simplification: after the
// 0.5 m voxel reduction a piece of furniture keeps at most a few hundred
// vertices, of which the hull keeps far fewer.
inline constexpr std::size_t kMaxHullVertices = 128;
// Length of an object id, including the terminating NUL.
inline constexpr std::size_t kMaxIdLength = 32;

// --- geometry --------------------------------------------------------------

// --- perception ------------------------------------------------------------
// Marker templates: 3 to 8 markers per object (3 fix a rigid pose; more than
// 8 adds labelling cost for no accuracy the planner needs).
inline constexpr std::size_t kMinMarkersPerObject = 3;
inline constexpr std::size_t kMaxMarkersPerObject = 8;
// One tracker frame: every object's markers plus spurious reflections. The
// TRC recordings in the repo have 41 markers; 256 covers 48 objects of 5.
inline constexpr std::size_t kMaxMarkersPerFrame = 256;

// --- search / planner ------------------------------------------------------
// A plan moves at most 16 objects (the paper's scenes move 1 or 2; the
// suite's largest a handful): 16 manipulations, 17 navigations.
inline constexpr std::size_t kMaxPlanSteps = 33;
// All poses of a plan, shared by its steps. Paths are simplified polylines
// (a few dozen vertices each); 1024 poses are 24 KiB.
inline constexpr std::size_t kMaxPlanPoses = 1024;

// --- locomotion ------------------------------------------------------------

// --- control ---------------------------------------------------------------

// --- exec ------------------------------------------------------------------

}  // namespace namo::limits
