// Every compile-time capacity of core/, in one place, each with why it has
// its size. Input that exceeds one is refused with Status::kCapacityExceeded
// naming the capacity; nothing overflows. Modules keep their own section.
#pragma once

#include <cstddef>

namespace namo::limits {

// --- profile ---------------------------------------------------------------
// Builds for a board with about 512 KiB of RAM (the Cortex-M7 image: cmake/
// NamoFlags.cmake defines NAMO_LIMITS_EMBEDDED there) size the capacities
// marked "embedded" below for one room with a handful of objects rather than
// the suite's largest scenes. Input beyond them is refused as anywhere else
// (kCapacityExceeded); results are the same wherever both profiles suffice.
#if defined(NAMO_LIMITS_EMBEDDED)
inline constexpr bool kEmbedded = true;
#else
inline constexpr bool kEmbedded = false;
#endif

// --- world -----------------------------------------------------------------
// Objects of one scene, wall pieces included: a building floor of 400 m^2
// with a few hundred movables, or namosim's willow_garage and citi_lab
// scenes, whose outline walls cut into several hundred convex pieces. Each
// object costs about 1.1 KiB in a Scene (id, 64-vertex footprint) and as
// much in the planner's NamoFixedState, so a Scene is about 1.1 MiB: keep
// Scenes in static or caller-owned storage, never on the stack. Embedded:
// one room, 16 objects walls included (the paper's scenes have 6 and 9).
inline constexpr std::size_t kMaxObjects = kEmbedded ? 16 : 1024;
// Object footprints are given as polygons; real furniture outlines and
// namosim scenes need a few dozen points at most. Embedded: 16 (tables,
// chairs and walls are boxes or hulls of a few corners).
inline constexpr std::size_t kMaxFootprintVertices = kEmbedded ? 16 : 64;
// Exact hulls of projected meshes before BFP simplification: after the
// 0.5 m voxel reduction a piece of furniture keeps at most a few hundred
// vertices, of which the hull keeps far fewer. Embedded: 32, twice the
// largest footprint.
inline constexpr std::size_t kMaxHullVertices = kEmbedded ? 32 : 128;
// Length of an object id, including the terminating NUL.
inline constexpr std::size_t kMaxIdLength = 32;

// --- geometry --------------------------------------------------------------
// Points one exact hull or one mesh projection takes (HullWorkspace,
// MeshWorkspace hold this many, 64 KiB each): raw object meshes before the
// 0.5 m voxel reduction of tools/mesh_prep have a few thousand vertices.
inline constexpr std::size_t kMaxHullInputPoints = 4096;
// The workspace-free convexHull overload copies its input into a stack
// buffer of this many points (4 KiB): enough for footprints (64) and hulls.
inline constexpr std::size_t kMaxSmallHullInput = 256;
// Vertices of an object mesh (model frame) that projection and contact
// search accept; same reasoning as kMaxHullInputPoints.
inline constexpr std::size_t kMaxMeshVertices = 4096;
// BFP strips: 1% tolerance needs 100; 256 allows 0.4% (the approximate hull
// has at most 2k + 4 vertices, so finer strips rarely fit a Polygon anyway).
inline constexpr std::size_t kMaxBfpStrips = 256;
// C-space obstacle (hull (+) robot disc): up to a few dozen hull vertices
// times a few segments per arc; 256 vertices are 4 KiB. Embedded: 128 for
// hulls of at most 32 vertices.
inline constexpr std::size_t kMaxCSpaceVertices = kEmbedded ? 128 : 256;
// Contact reference points along one hull: 0.2 m spacing on a perimeter of
// up to 12.8 m (a 4 m x 2.4 m table); walls get no contacts.
inline constexpr std::size_t kMaxContactPoints = 64;

// --- perception ------------------------------------------------------------
// Marker templates: 3 to 8 markers per object (3 fix a rigid pose; more than
// 8 adds labelling cost for no accuracy the planner needs).
inline constexpr std::size_t kMinMarkersPerObject = 3;
inline constexpr std::size_t kMaxMarkersPerObject = 8;
// One tracker frame: every object's markers plus spurious reflections. The
// TRC recordings in the repo have 41 markers; 256 covers 48 objects of 5.
// Embedded: 17 tracked bodies of up to 8 markers plus 24 spurious.
inline constexpr std::size_t kMaxMarkersPerFrame = kEmbedded ? 160 : 256;
// Objects with a marker template that one labelling pass handles: the 48
// objects of the largest tracked scene plus the robot (kept apart from
// kMaxObjects, which counts every wall piece of a building; embedded: every
// object plus the robot).
inline constexpr std::size_t kMaxTrackedObjects = kEmbedded ? kMaxObjects + 1 : 49;
// Mesh vertices the world model groups into x-y columns once, for all its
// movable objects together (geometry::buildMeshColumns; a generated chair
// has 986 vertices in 142 columns): host 48 objects of 1,024 vertices, 2 B
// an id and 24 B a column, 96 KiB + 192 KiB; embedded 4 chairs, 8 KiB +
// 12 KiB (the firmware does not instantiate the world model). An object
// whose columns do not fit takes the direct path every time (its whole mesh
// posed), never a refusal.
inline constexpr std::size_t kMaxWorldColumnVertices = kEmbedded ? 4096 : 49152;
inline constexpr std::size_t kMaxWorldColumns = kEmbedded ? 512 : 8192;
// Objects whose mesh the executive poses at a replan (ExecWorkspace::
// planMeshes, 40 B a view of the caller's vertices and its pose): host, one
// per object (40 KiB); embedded 1, since the firmware's scenes are
// footprints (posing a mesh takes a 115 KiB geometry::MeshWorkspace) and a
// scene with meshes is refused there (kCapacityExceeded).
inline constexpr std::size_t kMaxPlanMeshes = kEmbedded ? 1 : kMaxObjects;
// Marker pairs closer than the largest template diameter that the labeller
// keeps per frame. 48 objects of 8 markers give 48 * 28 = 1344 pairs inside
// objects; 8192 leaves room for clutter and spurious reflections (the
// labeller workspace holds 2 entries of 8 bytes per pair, 128 KiB).
// Embedded: 16 objects of 8 markers have 448 pairs inside objects; 2048
// (32 KiB) leaves the same room for clutter in proportion.
inline constexpr std::size_t kMaxLabelPairs = kEmbedded ? 2048 : 8192;
// Frame markers that may stand for one template marker given one anchor
// marker; more than this many is treated as ambiguity, never truncated.
inline constexpr std::size_t kMaxLabelCandidates = 16;
// Equally good assignments of one object the labeller verifies by rigid fit
// (a left-right symmetric marker layout gives 2: the labelling and its
// mirror image); more is ambiguity.
inline constexpr std::size_t kMaxLabelTies = 4;

// --- search / planner ------------------------------------------------------
// A plan moves at most 32 objects (the paper's scenes move 1 or 2, the
// generated buildings up to 16): 32 manipulations, 33 navigations, 80 B a
// step. Embedded: 8 manipulations, four times what the paper's scenes need.
inline constexpr std::size_t kMaxPlanSteps = kEmbedded ? 17 : 65;
// All poses of a plan, shared by its steps (24 B each): simplified
// polylines of a few dozen vertices, more across a building; 4096 poses are
// 96 KiB. Embedded: 256 (6 KiB) for at most 17 steps in one room.
inline constexpr std::size_t kMaxPlanPoses = kEmbedded ? 256 : 4096;
// Occupancy-grid presets (cells; a host NamoWorkspace costs 37 B a cell,
// open list included, plus its 1.5 MiB of fixed state, see
// core/planner/namo_planner.hpp). 25 m^2 at 5 cm is 10,000 cells; 102 x 102
// leaves a row and column of rounding on each side of a 5 m x 5 m room
// (376 KiB of cells).
inline constexpr std::size_t kGridCells25 = 102 * 102;
// At least 100 m^2 at 5 cm (10 m x 10 m = 40,000 cells), same rounding
// (1.4 MiB).
inline constexpr std::size_t kGridCells100 = 202 * 202;
// At least 400 m^2 at 5 cm (20 m x 20 m = 160,000 cells), same rounding
// (5.8 MiB): a building floor without coarsening.
inline constexpr std::size_t kGridCells400 = 404 * 404;
// Free-space components are labelled with 16 bits; more components than
// this in one grid only happens on pathological input and is refused.
inline constexpr std::size_t kMaxComponents = 65535;
// NAMO-PLAN recursion: one level per manipulation, as many as a plan holds.
inline constexpr std::size_t kMaxPlanDepth = (kMaxPlanSteps - 1) / 2;
// (object, component) pairs the heuristic avoids at one level (8 B each): in
// a building every movable against a few components; 1024 a level (8 KiB,
// 264 KiB for all levels). Embedded: 16 objects against 4 components each.
inline constexpr std::size_t kMaxAvoidEntries = kEmbedded ? 64 : 1024;
// Grasps of one object (96 B each): contacts every 0.2 m along the hull
// times up to three headings; a 6 m perimeter object gives 90. 512 covers
// long movable walls. Embedded: 128, a table of up to 8 m perimeter.
inline constexpr std::size_t kMaxGrasps = kEmbedded ? 128 : 512;
// Cells of the heuristic path between leaving Acc(r) and entering C_j: the
// crossing of one obstacle region (a few metres at 5 cm; 4 B a cell, one
// list per level). Only a hint for ordering placements, so a longer crossing
// is truncated, never refused.
inline constexpr std::size_t kMaxCrossingCells = 256;

// --- locomotion ------------------------------------------------------------
// Lattice navigation search nodes (24 B each, 1.5 MiB): a 5 m x 5 m room at
// 5 cm x 1.5 deg resolution has 2.4 M states, but weighted A* with the
// Euclidean heuristic creates about 3 nodes per expansion and the paper's
// scenes need a few thousand expansions; 65536 covers the default budget of
// 20000 expansions in most scenes (beyond: kCapacityExceeded, never UB).
inline constexpr std::size_t kMaxNavNodes = 65536;
// Closed/duplicate table of the lattice search: a power of two, twice the
// node count so linear probing stays short (load factor <= 0.5).
inline constexpr std::size_t kNavHashSlots = 131072;
// Open list entries (16 B): lazy deletion pushes a node again when its cost
// improves; improvements are rare (under 10 % of pushes in the benchmarks).
inline constexpr std::size_t kMaxNavOpen = 65536;
// Obstacles the lattice checks: every scene object (2.1 KiB each: hull and
// box; 2.1 MiB on the host, in the executive's workspace).
inline constexpr std::size_t kMaxNavObstacles = kMaxObjects;
// Poses of one lattice path: 0.2 m steps, a 100 m^2 room diagonal is about
// 70 steps; turns in place add some. 512 covers a long detour. Embedded:
// 128, a 5 m x 5 m room's diagonal (36 steps) with room for detours.
inline constexpr std::size_t kMaxNavPathPoses = kEmbedded ? 128 : 512;
// Footsteps of one walk: one per lattice pose, plus the two initial feet and
// the closing step.
inline constexpr std::size_t kMaxFootsteps = kMaxNavPathPoses + 3;
// Preview samples: 1.6 s horizon at 5 ms is 320; 512 allows 2.5 s at 5 ms or
// 1.6 s at 3.2 ms.
inline constexpr std::size_t kMaxPreviewSamples = 512;
// Knots of a fixed-hand cubic spline (one per 0.1 s of walk by default): 100
// s of walking. Embedded: 25 s, a carry across a 5 m room and back.
inline constexpr std::size_t kMaxHandKnots = kEmbedded ? 256 : 1024;
// Hands a fixed-hand trajectory carries (one for small objects, two for large).
inline constexpr std::size_t kMaxHands = 2;
// Cells of the lattice planner's free-space distance grid (its 2D
// heuristic; 8 B per cell): 10 m x 8 m at 5 cm. Larger bounds coarsen the
// cell so the grid always fits.
inline constexpr std::size_t kNavHeuristicCells = 32768;

// --- control ---------------------------------------------------------------
// Kinematic chain segments (URDF joints, fixed ones included) between two
// links: JVRC-1's longest useful chain, pelvis to wrist, has 3 waist + 7 arm
// joints plus fixed tip joints; 16 leaves room for hands or a neck.
inline constexpr std::size_t kMaxChainSegments = 16;
// Moving joints of one chain: 10 for waist + arm; 12 keeps the solver's
// fixed-size matrices small (6 x 12 Jacobian) yet allows a 12-DOF chain.
inline constexpr std::size_t kMaxChainDof = 12;
// Links of the whole-robot model (RobotModel): JVRC-1 has 60, of which 15
// are massless sensor or virtual frames; 64 leaves a few for tools. The model
// keeps 72 B per link (4.5 KiB); one set of link poses (LinkPoses) is 96 B
// per link, 6 KiB.
inline constexpr std::size_t kMaxModelLinks = 64;
// Joints of the model: a URDF tree has one joint per link but the root.
inline constexpr std::size_t kMaxModelJoints = kMaxModelLinks - 1;
// Moving joints of the model, i.e. the length of a whole-robot joint vector
// (ModelJointVector, 384 B) and of the port's joint command: JVRC-1 has 44
// (12 legs, 3 waist, 3 neck, 14 arms, 12 fingers); 48 leaves room for a few
// more without a second vector size.
inline constexpr std::size_t kMaxModelDof = 48;
// Levels of the model tree: JVRC-1's deepest link (a finger tip) is 13
// joints below the root. The stack-only COM keeps one pose per level
// (96 B each, 2.3 KiB).
inline constexpr std::size_t kMaxModelDepth = 24;
// Joint origins with a rotation (URDF rpy not zero), kept apart so the other
// links store no 3 x 3 matrix: JVRC-1 has 4 (cameras and range finder).
inline constexpr std::size_t kMaxModelRotatedOrigins = 16;
// Point masses added to the whole-body COM (PointLoads, 40 B each): a carried
// object split between the two hands is 2; 4 leaves room for tools.
inline constexpr std::size_t kMaxPointLoads = 4;

// --- exec ------------------------------------------------------------------
// Odometry samples the localiser keeps to look up the robot's odometry at a
// tracker frame's time: frames arrive up to a frame period (33 ms, 7 ticks
// at 200 Hz) after they were taken; 32 ticks (160 ms, 1 KiB) cover a late
// frame with room to spare. An older frame uses the oldest sample.
inline constexpr std::size_t kOdometryHistory = 32;

// --- embedded image --------------------------------------------------------
// Capacities of the workspaces the firmware images size for their built-in
// run (firmware/builtin_run.hpp: the paper's Figure 1 scene, a 5 m x 5 m
// room). Only the templated workspaces take them (NamoWorkspace<kCells>,
// NavWorkspaceN<...>); results equal the host's as long as they suffice,
// which tests/firmware/builtin_run_test.cpp checks against the host sizes.
// NAMO occupancy grid: 5 m x 5 m at the built-in run's 5 cm is exactly
// 100 x 100 cells, 21 B each without stamps (210 KiB; makeGridSpec refuses a
// grid that does not fit: kCapacityExceeded; the executive would coarsen the
// cell instead).
inline constexpr std::size_t kEmbeddedNamoGridCells = 100 * 100;
// NAMO open-list entries (12 B): the heuristic's and the grid paths' open
// lists stay below a thousand in one room; 1536 (18 KiB) leaves half again.
inline constexpr std::size_t kEmbeddedNamoHeapEntries = 1536;
// Lattice heuristic grid: the same room at the run's 10 cm; fewer cells
// would coarsen the grid further and change the paths the robot walks.
inline constexpr std::size_t kEmbeddedNavHeuristicCells = 50 * 50;
// Lattice search nodes (24 B each): the largest lattice query of the
// built-in run creates 5,805 nodes and holds at most 4,753 open entries
// (tests/firmware prints both); 6144 nodes and 5120 entries leave about
// 6 % to spare. A query needing more fails with kCapacityExceeded, and the
// test that compares the run with the host's capacities catches it.
inline constexpr std::size_t kEmbeddedNavNodes = 6144;
// Hash slots: a power of two above the nodes (load factor <= 0.69; linear
// probing stays short at that load, and the host's 0.5 would cost 32 KiB).
inline constexpr std::size_t kEmbeddedNavHashSlots = 8192;
// Open list entries (16 B): the open list peaks below the node count.
inline constexpr std::size_t kEmbeddedNavOpen = 5120;

}  // namespace namo::limits
