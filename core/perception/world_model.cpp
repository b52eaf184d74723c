#include "core/perception/world_model.hpp"

#include <cmath>

#include "core/common/dmath.hpp"

namespace namo::perception {

using common::Status;

geometry::Pose2 planarPose(const RigidTransform3& T) {
  geometry::Pose2 p;
  p.x = T.translation.x();
  p.y = T.translation.y();
  p.yaw = common::datan2(T.rotation(1, 0), T.rotation(0, 0));
  return p;
}

geometry::Pose3 toPose3(const RigidTransform3& T) {
  geometry::Pose3 p;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p.r[r][c] = T.rotation(r, c);
  }
  p.t = {T.translation.x(), T.translation.y(), T.translation.z()};
  return p;
}

namespace {

bool finiteTransform(const RigidTransform3& T) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(T.rotation(r, c))) return false;
    }
    if (!std::isfinite(T.translation(r))) return false;
  }
  // A rotation: orthonormal within rounding.
  const Eigen::Matrix3d e = T.rotation.transpose() * T.rotation - Eigen::Matrix3d::Identity();
  return e.cwiseAbs().maxCoeff() < 1e-9;
}

}  // namespace

Status WorldModelUpdater::configure(const ObjectModel* objects, std::size_t count, const RobotModel& robot,
                                    const WorldModelSettings& settings, WorldModelWorkspace& workspace) {
  m_count = 0;
  m_columnIds.clear();
  m_columns.clear();
  if (count + 1 > limits::kMaxTrackedObjects) return Status::kCapacityExceeded;  // the robot is one more
  if (count > 0 && objects == nullptr) return Status::kInvalidArgument;
  if (!finiteTransform(settings.T_world_tracker) || !finiteTransform(robot.T_model_torso)) {
    return Status::kInvalidArgument;
  }
  for (double v : {settings.regeometryDistance, settings.regeometryAngle, settings.uprightTolerance}) {
    if (!(v >= 0.0) || !std::isfinite(v)) return Status::kInvalidArgument;
  }
  MarkerTemplate templates[limits::kMaxTrackedObjects];
  for (std::size_t k = 0; k < count; ++k) {
    const ObjectModel& o = objects[k];
    if (o.mesh == nullptr || o.meshCount < 3 || o.meshCount > limits::kMaxMeshVertices) {
      return Status::kInvalidArgument;
    }
    for (std::size_t i = 0; i < o.meshCount; ++i) {
      if (!geometry::isFinite(o.mesh[i])) return Status::kInvalidArgument;
    }
    templates[k] = o.markers;
    m_objects[k] = o;
    m_objects[k].id[limits::kMaxIdLength - 1] = '\0';
  }
  templates[count] = robot.markers;
  NAMO_TRY(m_labeler.configure(templates, count + 1, settings.label));
  m_robot = robot;
  m_settings = settings;
  for (std::size_t k = 0; k < count; ++k) prepareUpright(k, workspace);
  m_count = count;
  return Status::kOk;
}

void WorldModelUpdater::prepareUpright(std::size_t k, WorldModelWorkspace& ws) {
  UprightCache& cache = m_upright[k];
  cache.ready = false;
  cache.firstColumn = m_columns.size();
  cache.columnCount = 0;
  const ObjectModel& o = m_objects[k];
  if (geometry::prepareUprightHull(o.mesh, o.meshCount, m_settings.projection, ws.mesh, cache.hull) != Status::kOk) {
    return;  // the direct path reports the failure per frame
  }
  if (o.movable && geometry::buildMeshColumns(o.mesh, o.meshCount, m_columnIds, m_columns) != Status::kOk) return;
  cache.columnCount = m_columns.size() - cache.firstColumn;
  cache.ready = true;
}

void WorldModelUpdater::reset(WorldModel& world) const {
  world.frameNumber = 0;
  world.time = 0.0;
  world.started = false;
  world.robot = RobotEstimate{};
  world.objectCount = m_count;
  for (std::size_t k = 0; k < m_count; ++k) {
    WorldObject& o = world.objects[k];
    o.everSeen = false;
    o.seenThisFrame = false;
    o.lastOutcome = LabelOutcome::kTooFewMarkers;
    o.rmsResidual = 0.0;
    o.T_world_model = RigidTransform3{};
    o.pose = geometry::Pose2{};
    o.z = 0.0;
    o.lastSeenTime = 0.0;
    o.age = 0.0;
    o.framesSinceSeen = 0;
    o.geometryStatus = Status::kNotSeen;
    o.geometryPose = geometry::Pose2{};
    o.uprightGeometry = false;
    o.hull.clear();
    o.hullBound = 0.0;
    o.cspace.clear();
    o.contacts.clear();
  }
}

namespace {

// How far [m] (x-y) the full pose can put a mesh vertex from where the
// planar pose puts it: the top two rows of (R - R_planar) p, split into the
// x-y block (Frobenius norm times the largest |(x, y)|; second order in the
// tilt) and the z column (times the largest |z|; first order).
double uprightError(const RigidTransform3& T, const geometry::Pose3& planar, const geometry::UprightHull& hull) {
  double xy = 0.0;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) {
      const double d = T.rotation(r, c) - planar.r[r][c];
      xy += d * d;
    }
  }
  const double z = T.rotation(0, 2) * T.rotation(0, 2) + T.rotation(1, 2) * T.rotation(1, 2);
  return std::sqrt(xy) * hull.radiusXy + std::sqrt(z) * hull.maxAbsZ;
}

}  // namespace

void WorldModelUpdater::computeGeometry(std::size_t k, WorldModelWorkspace& ws, WorldObject& object) const {
  const ObjectModel& model = m_objects[k];
  const UprightCache& cache = m_upright[k];
  object.hull.clear();
  object.cspace.clear();
  object.contacts.clear();
  object.geometryPose = object.pose;
  const geometry::Pose3 T = toPose3(object.T_world_model);
  const double tilt = cache.ready ? uprightError(object.T_world_model, geometry::Pose3::fromPose2(object.pose, 0.0),
                                                 cache.hull)
                                  : 0.0;
  const bool upright = cache.ready && tilt <= m_settings.uprightTolerance;
  object.uprightGeometry = upright;
  double bound = 0.0;
  if (upright) {
    object.geometryStatus = geometry::placeUprightHull(cache.hull.hull_model, object.pose, object.hull);
    bound = cache.hull.projection.bound + tilt;
  } else {
    geometry::MeshProjectionResult projection;
    object.geometryStatus = geometry::projectMeshHull(model.mesh, model.meshCount, T, m_settings.projection,
                                                      ws.mesh, object.hull, projection);
    bound = projection.bound;
  }
  if (object.geometryStatus != Status::kOk) return;
  object.hullBound = bound;
  // The hull may lie up to `bound` inside the projected mesh: grow the
  // robot disc by it so the C-space polygon still contains the exact one.
  geometry::MinkowskiSettings cspace = m_settings.cspace;
  cspace.robotRadius += bound;
  geometry::MinkowskiResult minkowski;
  object.geometryStatus = geometry::minkowskiDisc(object.hull, cspace, object.cspace, minkowski);
  if (object.geometryStatus != Status::kOk || !model.movable) return;
  if (upright) {
    object.geometryStatus = geometry::contactPointsUpright(
        object.hull, model.mesh, m_columns.data() + cache.firstColumn, cache.columnCount, m_columnIds.data(),
        object.pose, object.z, m_settings.contacts, ws.mesh, object.contacts);
  } else {
    object.geometryStatus = geometry::contactPoints(object.hull, model.mesh, model.meshCount, T,
                                                    m_settings.contacts, ws.mesh, object.contacts);
  }
  // An object without graspable vertices is still an obstacle.
  if (object.geometryStatus == Status::kNotFound) object.geometryStatus = Status::kOk;
}

Status WorldModelUpdater::update(const MarkerFrame& frame, WorldModelWorkspace& workspace, WorldModel& world) const {
  if (!std::isfinite(frame.time)) return Status::kInvalidArgument;
  if (world.started && frame.time < world.time) return Status::kInvalidArgument;
  if (world.objectCount != m_count) reset(world);
  NAMO_TRY(m_labeler.label(frame, workspace.label, workspace.labels));
  world.started = true;
  world.frameNumber = frame.frameNumber;
  world.time = frame.time;

  for (std::size_t k = 0; k < m_count; ++k) {
    const ObjectObservation& seen = workspace.labels.objects[k];
    WorldObject& o = world.objects[k];
    o.seenThisFrame = seen.seen();
    o.lastOutcome = seen.outcome;
    if (!seen.seen()) {
      ++o.framesSinceSeen;
      o.age = o.everSeen ? frame.time - o.lastSeenTime : 0.0;
      continue;
    }
    o.T_world_model = m_settings.T_world_tracker.compose(seen.T_tracker_model);
    o.pose = planarPose(o.T_world_model);
    o.z = o.T_world_model.translation.z();
    o.rmsResidual = seen.rmsResidual;
    o.lastSeenTime = frame.time;
    o.age = 0.0;
    o.framesSinceSeen = 0;
    const bool first = !o.everSeen;
    o.everSeen = true;
    const double dx = o.pose.x - o.geometryPose.x;
    const double dy = o.pose.y - o.geometryPose.y;
    const double dyaw = std::fabs(common::wrapAngle(o.pose.yaw - o.geometryPose.yaw));
    if (first || o.geometryStatus != Status::kOk || std::sqrt(dx * dx + dy * dy) > m_settings.regeometryDistance ||
        dyaw > m_settings.regeometryAngle) {
      computeGeometry(k, workspace, o);
    }
  }

  const ObjectObservation& r = workspace.labels.objects[m_count];
  RobotEstimate& robot = world.robot;
  robot.seenThisFrame = r.seen();
  robot.lastOutcome = r.outcome;
  if (r.seen()) {
    const RigidTransform3 T_world_model = m_settings.T_world_tracker.compose(r.T_tracker_model);
    robot.T_world_torso = T_world_model.compose(m_robot.T_model_torso);
    robot.pose = planarPose(robot.T_world_torso);
    robot.everSeen = true;
    robot.lastSeenTime = frame.time;
    robot.age = 0.0;
    robot.framesSinceSeen = 0;
  } else {
    ++robot.framesSinceSeen;
    robot.age = robot.everSeen ? frame.time - robot.lastSeenTime : 0.0;
  }
  return Status::kOk;
}

}  // namespace namo::perception
