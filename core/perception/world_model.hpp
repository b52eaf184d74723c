// World model (paper sections 4.3 and 4.4): the robot and every object as
// the planner needs them, updated from each 30 Hz tracker frame.
//
// Per frame: label markers and fit poses (marker_labeler.hpp), map them to
// the world frame, and for each object seen that moved since its geometry
// was last computed: ground hull of its mesh (BFP), C-space obstacle for the
// robot disc (Minkowski sum) and, for movable objects, contact points. For
// an upright object the hull and the contact columns come from configure
// (geometry::UprightHull, MeshColumn), placed by its planar pose.
// An object not seen keeps its last pose and geometry; its age grows.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/mesh.hpp"
#include "core/geometry/minkowski.hpp"
#include "core/geometry/polygon.hpp"
#include "core/geometry/vec2.hpp"
#include "core/geometry/vec3.hpp"
#include "core/perception/marker_frame.hpp"
#include "core/perception/marker_labeler.hpp"
#include "core/perception/marker_template.hpp"
#include "core/perception/rigid_fit.hpp"

namespace namo::perception {

// What the world model knows about one object before it sees it. Model
// frame: the frame of the marker template and mesh [m].
struct ObjectModel {
  char id[limits::kMaxIdLength] = {};
  bool movable = false;
  bool large = false;  // two-handed ("large" class of the scene format)
  MarkerTemplate markers;
  // Mesh vertices in the model frame [m]: caller-owned (static tables on the
  // firmware), must outlive the updater. 3 .. kMaxMeshVertices.
  const geometry::Vec3* mesh = nullptr;
  std::size_t meshCount = 0;
};

struct RobotModel {
  MarkerTemplate markers;          // torso markers, robot model frame [m]
  RigidTransform3 T_model_torso;   // torso centre frame in the robot model frame
};

struct WorldModelSettings {
  LabelSettings label;
  RigidTransform3 T_world_tracker;  // tracker frame in the world frame (z up)
  geometry::MeshProjectionSettings projection;
  geometry::MinkowskiSettings cspace;  // robotRadius: scene.robot.radius
  geometry::ContactSettings contacts;
  // Geometry is recomputed when the pose moved more than this since it was
  // last computed [m], [rad]: tracker noise alone does not redo hulls, and
  // a still object keeps bit-identical geometry.
  double regeometryDistance = 0.005;
  double regeometryAngle = 0.01;
  // Upright objects take the hull, BFP and vertex columns computed once at
  // configure, placed by the planar pose (x, y, yaw, z), when the full pose
  // puts no vertex more than uprightTolerance [m] (x-y) from where the
  // planar pose puts it: marker noise tilts a fit by a few mrad (5 to 10
  // mrad with 1 mm noise on 0.3 m templates: 5 to 9 mm at the top of a 0.9 m
  // chair), and the hull bound grows by this amount so the C-space obstacle
  // still contains the exact one. Contacts then are the mesh vertices in the
  // band at the planar pose. A more tilted object poses its whole mesh (the
  // direct path); 0: the direct path unless the planar pose is exact.
  double uprightTolerance = 0.01;
};

using CSpacePolygon = common::FixedVector<geometry::Vec2, limits::kMaxCSpaceVertices>;

struct WorldObject {
  bool everSeen = false;
  bool seenThisFrame = false;
  LabelOutcome lastOutcome = LabelOutcome::kTooFewMarkers;
  double rmsResidual = 0.0;        // [m] of the last accepted fit
  RigidTransform3 T_world_model;   // last accepted pose
  geometry::Pose2 pose;            // planar: x, y [m], yaw [rad] about +z
  double z = 0.0;                  // [m] model origin height
  double lastSeenTime = 0.0;       // [s] tracker time of the last accepted fit
  double age = 0.0;                // [s] now - lastSeenTime (0 when seen now)
  std::uint32_t framesSinceSeen = 0;
  // Geometry at geometryPose, world frame. geometryStatus != kOk: the last
  // computation failed (geometry then empty).
  common::Status geometryStatus = common::Status::kNotSeen;
  geometry::Pose2 geometryPose;
  bool uprightGeometry = false;    // placed from configure's cache (else the whole mesh posed)
  geometry::Polygon hull;          // ground hull, CCW
  double hullBound = 0.0;          // [m] every projected vertex within this of hull
  CSpacePolygon cspace;            // hull (+) robot disc, contains the exact sum
  geometry::ContactPoints contacts;  // movable objects only
};

struct RobotEstimate {
  bool everSeen = false;
  bool seenThisFrame = false;
  LabelOutcome lastOutcome = LabelOutcome::kTooFewMarkers;
  RigidTransform3 T_world_torso;
  geometry::Pose2 pose;  // planar T_world_torso
  double lastSeenTime = 0.0;
  double age = 0.0;
  std::uint32_t framesSinceSeen = 0;
};

struct WorldModel {
  std::int64_t frameNumber = 0;
  double time = 0.0;  // [s] of the last frame
  bool started = false;
  RobotEstimate robot;
  std::size_t objectCount = 0;
  WorldObject objects[limits::kMaxObjects];
};

// Scratch of one update (labelling and mesh buffers): caller-owned.
struct WorldModelWorkspace {
  LabelWorkspace label;
  LabelResult labels;
  geometry::MeshWorkspace mesh;
};

class WorldModelUpdater {
 public:
  // Copies the models (the mesh pointers stay the caller's). Object k of
  // the world model is objects[k]; the robot is labelled with them.
  // Does each mesh's pose-independent work once (workspace: scratch).
  //   kInvalidArgument   a bad template, mesh or setting
  //   kCapacityExceeded  more than kMaxTrackedObjects - 1 objects
  [[nodiscard]] common::Status configure(const ObjectModel* objects, std::size_t count, const RobotModel& robot,
                                         const WorldModelSettings& settings, WorldModelWorkspace& workspace);

  // Resets world to "nothing seen yet" for the configured objects.
  void reset(WorldModel& world) const;

  // One tracker frame (positions in the tracker frame [m], time [s]).
  //   kInvalidArgument  non-finite time, time before the previous frame, or
  //                     a frame the labeller refuses (world then unchanged)
  //   kCapacityExceeded the labeller's pair capacity (world unchanged)
  // Geometry failures of one object are recorded in its geometryStatus.
  [[nodiscard]] common::Status update(const MarkerFrame& frame, WorldModelWorkspace& workspace,
                                      WorldModel& world) const;

  [[nodiscard]] std::size_t objectCount() const { return m_count; }

 private:
  // An object's pose-independent geometry (configure); ready false: the
  // hull or columns did not fit, the object always takes the direct path.
  struct UprightCache {
    bool ready = false;
    geometry::UprightHull hull;
    std::size_t firstColumn = 0;  // in m_columns
    std::size_t columnCount = 0;
  };

  void prepareUpright(std::size_t k, WorldModelWorkspace& ws);
  void computeGeometry(std::size_t k, WorldModelWorkspace& ws, WorldObject& object) const;

  ObjectModel m_objects[limits::kMaxTrackedObjects];
  UprightCache m_upright[limits::kMaxTrackedObjects];
  common::FixedVector<std::uint16_t, limits::kMaxWorldColumnVertices> m_columnIds;
  common::FixedVector<geometry::MeshColumn, limits::kMaxWorldColumns> m_columns;
  std::size_t m_count = 0;
  RobotModel m_robot;
  WorldModelSettings m_settings;
  MarkerLabeler m_labeler;  // objects 0 .. count-1, then the robot
};

// Planar pose of a 3D pose: position xy, yaw of the model x axis about +z.
[[nodiscard]] geometry::Pose2 planarPose(const RigidTransform3& T_world_model);
[[nodiscard]] geometry::Pose3 toPose3(const RigidTransform3& T);

}  // namespace namo::perception
