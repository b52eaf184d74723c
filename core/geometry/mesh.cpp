#include "core/geometry/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace namo::geometry {
namespace {

using common::Status;

// Position of the point nearest ref (n >= 1); ties keep the lowest vertex
// id index[i] (the contact rule's tie-break).
std::size_t nearestPoint(const Vec2* points, const std::uint32_t* index, std::size_t n, const Vec2& ref) {
  std::size_t best = 0;
  Vec2 d = points[0] - ref;
  double bestD2 = dot(d, d);
  for (std::size_t i = 1; i < n; ++i) {
    d = points[i] - ref;
    const double d2 = dot(d, d);
    if (d2 < bestD2 || (d2 == bestD2 && index[i] < index[best])) {
      bestD2 = d2;
      best = i;
    }
  }
  return best;
}

inline bool isFinitePose(const Pose3& T) {
  for (const auto& row : T.r) {
    for (double x : row) {
      if (!std::isfinite(x)) return false;
    }
  }
  return isFinite(T.t);
}

}  // namespace

Status projectMeshHull(const Vec3* vertices_model, std::size_t count, const Pose3& T_world_model,
                       const MeshProjectionSettings& settings, MeshWorkspace& workspace,
                       PolygonBase& hull_world, MeshProjectionResult& result) {
  hull_world.clear();
  if (count > 0 && vertices_model == nullptr) return Status::kInvalidArgument;
  if (count > limits::kMaxMeshVertices) return Status::kCapacityExceeded;
  if (!isFinitePose(T_world_model)) return Status::kInvalidArgument;
  // Only the horizontal rows of the pose matter for the ground projection.
  const auto& r = T_world_model.r;
  const Vec3& t = T_world_model.t;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3& p = vertices_model[i];
    if (!isFinite(p)) return Status::kInvalidArgument;
    workspace.projected[i] = {r[0][0] * p.x + r[0][1] * p.y + r[0][2] * p.z + t.x,
                              r[1][0] * p.x + r[1][1] * p.y + r[1][2] * p.z + t.y};
  }
  const double tol = settings.simplifyTolerance;
  if (!std::isfinite(tol) || tol < 0.0) return Status::kInvalidArgument;
  MeshProjectionResult out;
  if (settings.approximate) {
    BfpResult bfp;
    NAMO_TRY(approximateHull(workspace.projected, count, settings.bfp, workspace.bfp, hull_world, bfp));
    out.bound = bfp.bound;
    out.strips = bfp.strips;
  } else {
    NAMO_TRY(convexHullInPlace(workspace.projected, count, hull_world));
  }
  if (tol > 0.0 && hull_world.size() <= workspace.scratch.capacity()) {
    workspace.scratch = hull_world;
    NAMO_TRY(simplifyConvex(workspace.scratch, tol, hull_world));
    out.bound += tol;
  }
  result = out;
  return Status::kOk;
}

Status projectMeshHull(const Vec3* vertices_model, std::size_t count, const Pose2& T_world_model,
                       double z, const MeshProjectionSettings& settings, MeshWorkspace& workspace,
                       PolygonBase& hull_world, MeshProjectionResult& result) {
  if (!std::isfinite(T_world_model.x) || !std::isfinite(T_world_model.y) ||
      !std::isfinite(T_world_model.yaw) || !std::isfinite(z)) {
    hull_world.clear();
    return Status::kInvalidArgument;
  }
  return projectMeshHull(vertices_model, count, Pose3::fromPose2(T_world_model, z), settings,
                         workspace, hull_world, result);
}

Status nearestBandVertex(const Vec3* vertices_model, std::size_t count, const Pose3& T_world_model, double minHeight,
                         double maxHeight, const Vec2& ref_world, Vec3* vertex_world) {
  if (count > 0 && vertices_model == nullptr) return Status::kInvalidArgument;
  bool found = false;
  double bestD2 = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    if (!isFinite(vertices_model[i])) return Status::kInvalidArgument;
    const Vec3 w = T_world_model.apply(vertices_model[i]);
    if (!(w.z >= minHeight && w.z <= maxHeight)) continue;
    const Vec2 d = w.xy() - ref_world;
    const double d2 = dot(d, d);
    if (!found || d2 < bestD2) {  // strict: ties keep the lowest index
      found = true;
      bestD2 = d2;
      *vertex_world = w;
    }
  }
  return found ? Status::kOk : Status::kNotFound;
}

double bandVertexDistance(const Vec3* vertices_model, std::size_t count, const Pose3& T_world_model, double minHeight,
                          double maxHeight, const Vec3& p_world) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < count && vertices_model != nullptr; ++i) {
    const Vec3 w = T_world_model.apply(vertices_model[i]);
    if (!(w.z >= minHeight && w.z <= maxHeight)) continue;
    const Vec3 d{w.x - p_world.x, w.y - p_world.y, w.z - p_world.z};
    best = std::fmin(best, std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z));
  }
  return best;
}

namespace {

Status checkContactInput(const PolygonBase& hull_world, const ContactSettings& settings) {
  const std::size_t nh = hull_world.size();
  if (nh < 2 || settings.startVertex >= nh) return Status::kInvalidArgument;
  if (!(settings.spacing > 0.0) || !std::isfinite(settings.spacing)) return Status::kInvalidArgument;
  if (!std::isfinite(settings.minHeight) || !std::isfinite(settings.maxHeight) ||
      settings.minHeight > settings.maxHeight) {
    return Status::kInvalidArgument;
  }
  for (std::size_t i = 0; i < nh; ++i) {
    if (!isFinite(hull_world[i])) return Status::kInvalidArgument;
  }
  return Status::kOk;
}

// The walk of contactPoints over band vertices already gathered into
// workspace.projected (world x-y) and workspace.index (their vertex ids).
Status walkReferencePoints(const PolygonBase& hull_world, const Vec3* vertices_model, std::size_t band,
                           const Pose3& T_world_model, const ContactSettings& settings,
                           const MeshWorkspace& workspace, common::VectorBase<Vec3>& contacts_world) {
  if (band == 0) return Status::kNotFound;
  const std::size_t nh = hull_world.size();
  double perimeter = 0.0;
  for (std::size_t i = 0; i < nh; ++i) perimeter += norm(hull_world[(i + 1) % nh] - hull_world[i]);
  // Reference points at s = j * spacing, 0 <= s < perimeter.
  const double refs = std::ceil(perimeter / settings.spacing);
  if (!(refs >= 1.0)) return Status::kInvalidArgument;  // zero perimeter
  if (refs > static_cast<double>(contacts_world.capacity())) return Status::kCapacityExceeded;
  const std::size_t nRefs = static_cast<std::size_t>(refs);
  std::size_t edge = 0;         // edges walked from startVertex
  double edgeStart = 0.0;       // arc length at the start of the current edge
  for (std::size_t j = 0; j < nRefs; ++j) {
    const double s = static_cast<double>(j) * settings.spacing;
    Vec2 a = hull_world[(settings.startVertex + edge) % nh];
    Vec2 b = hull_world[(settings.startVertex + edge + 1) % nh];
    double len = norm(b - a);
    while (s >= edgeStart + len && edge + 1 < nh) {
      edgeStart += len;
      ++edge;
      a = b;
      b = hull_world[(settings.startVertex + edge + 1) % nh];
      len = norm(b - a);
    }
    double u = len > 0.0 ? (s - edgeStart) / len : 0.0;
    u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    const Vec2 ref = a + (b - a) * u;
    const std::size_t best = nearestPoint(workspace.projected, workspace.index, band, ref);
    NAMO_TRY(contacts_world.pushBack(T_world_model.apply(vertices_model[workspace.index[best]])));
  }
  return Status::kOk;
}

}  // namespace

Status contactPoints(const PolygonBase& hull_world, const Vec3* vertices_model, std::size_t count,
                     const Pose3& T_world_model, const ContactSettings& settings,
                     MeshWorkspace& workspace, common::VectorBase<Vec3>& contacts_world) {
  contacts_world.clear();
  NAMO_TRY(checkContactInput(hull_world, settings));
  if (count > 0 && vertices_model == nullptr) return Status::kInvalidArgument;
  if (count > limits::kMaxMeshVertices) return Status::kCapacityExceeded;
  if (!isFinitePose(T_world_model)) return Status::kInvalidArgument;
  // Vertices in the height band, world x-y, with their mesh index.
  std::size_t band = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (!isFinite(vertices_model[i])) return Status::kInvalidArgument;
    const Vec3 w = T_world_model.apply(vertices_model[i]);
    if (w.z >= settings.minHeight && w.z <= settings.maxHeight) {
      workspace.projected[band] = w.xy();
      workspace.index[band] = static_cast<std::uint32_t>(i);
      ++band;
    }
  }
  return walkReferencePoints(hull_world, vertices_model, band, T_world_model, settings, workspace, contacts_world);
}

Status prepareUprightHull(const Vec3* vertices_model, std::size_t count, const MeshProjectionSettings& settings,
                          MeshWorkspace& workspace, UprightHull& hull) {
  NAMO_TRY(projectMeshHull(vertices_model, count, Pose3{}, settings, workspace, hull.hull_model, hull.projection));
  double r2 = 0.0;
  double z = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3& p = vertices_model[i];
    r2 = std::fmax(r2, p.x * p.x + p.y * p.y);
    z = std::fmax(z, std::fabs(p.z));
  }
  hull.radiusXy = std::sqrt(r2);
  hull.maxAbsZ = z;
  return Status::kOk;
}

Status placeUprightHull(const PolygonBase& hull_model, const Pose2& T_world_model, PolygonBase& hull_world) {
  hull_world.clear();
  const std::size_t n = hull_model.size();
  if (n > limits::kMaxSmallHullInput) return Status::kCapacityExceeded;
  // As projectMeshHull maps a vertex at the planar pose (bit for bit).
  const Pose3 T = Pose3::fromPose2(T_world_model, 0.0);
  Vec2 placed[limits::kMaxSmallHullInput];
  for (std::size_t i = 0; i < n; ++i) placed[i] = T.apply({hull_model[i].x, hull_model[i].y, 0.0}).xy();
  return convexHull(placed, n, hull_world);
}

Status uprightFootprint(const Vec3* vertices_model, std::size_t count, const Pose2& T_world_model,
                        MeshWorkspace& workspace, PolygonBase& hull_world) {
  hull_world.clear();
  MeshProjectionSettings exact;
  exact.approximate = false;
  exact.simplifyTolerance = 0.0;
  Polygon hull_model;
  MeshProjectionResult r;
  NAMO_TRY(projectMeshHull(vertices_model, count, Pose3{}, exact, workspace, hull_model, r));
  return placeUprightHull(hull_model, T_world_model, hull_world);
}

Status buildMeshColumns(const Vec3* vertices_model, std::size_t count, common::VectorBase<std::uint16_t>& ids,
                        common::VectorBase<MeshColumn>& columns) {
  static_assert(limits::kMaxMeshVertices <= 65536, "vertex ids are 16-bit");
  if (count > 0 && vertices_model == nullptr) return Status::kInvalidArgument;
  if (count > limits::kMaxMeshVertices) return Status::kCapacityExceeded;
  const std::size_t idStart = ids.size();
  const std::size_t columnStart = columns.size();
  const auto undo = [&](Status s) {
    while (ids.size() > idStart) ids.popBack();
    while (columns.size() > columnStart) columns.popBack();
    return s;
  };
  for (std::size_t i = 0; i < count; ++i) {
    if (!isFinite(vertices_model[i])) return undo(Status::kInvalidArgument);
    if (ids.pushBack(static_cast<std::uint16_t>(i)) != Status::kOk) return undo(Status::kCapacityExceeded);
  }
  // By x, then y, then id: a column's ids are contiguous and ascending.
  std::sort(ids.data() + idStart, ids.data() + ids.size(), [&](std::uint16_t a, std::uint16_t b) {
    const Vec3& p = vertices_model[a];
    const Vec3& q = vertices_model[b];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    return a < b;
  });
  for (std::size_t i = idStart; i < ids.size(); ++i) {
    const Vec3& p = vertices_model[ids[i]];
    if (columns.size() > columnStart) {
      MeshColumn& last = columns[columns.size() - 1];
      if (last.xy_model.x == p.x && last.xy_model.y == p.y) {
        ++last.count;
        continue;
      }
    }
    const MeshColumn c{{p.x, p.y}, static_cast<std::uint32_t>(i), 1};
    if (columns.pushBack(c) != Status::kOk) return undo(Status::kCapacityExceeded);
  }
  return Status::kOk;
}

Status contactPointsUpright(const PolygonBase& hull_world, const Vec3* vertices_model, const MeshColumn* columns,
                            std::size_t columnCount, const std::uint16_t* ids, const Pose2& T_world_model, double z,
                            const ContactSettings& settings, MeshWorkspace& workspace,
                            common::VectorBase<Vec3>& contacts_world) {
  contacts_world.clear();
  NAMO_TRY(checkContactInput(hull_world, settings));
  if (columnCount > limits::kMaxMeshVertices) return Status::kCapacityExceeded;
  if (columnCount > 0 && (vertices_model == nullptr || columns == nullptr || ids == nullptr)) {
    return Status::kInvalidArgument;
  }
  if (!std::isfinite(T_world_model.x) || !std::isfinite(T_world_model.y) || !std::isfinite(T_world_model.yaw) ||
      !std::isfinite(z)) {
    return Status::kInvalidArgument;
  }
  const Pose3 T = Pose3::fromPose2(T_world_model, z);
  // Per column its lowest in-band vertex: the one the direct rule keeps
  // among vertices at the same x-y. At a planar pose the world z is
  // 0 x + 0 y + 1 z_model + z: z_model + z up to the sign of a zero.
  std::size_t band = 0;
  for (std::size_t c = 0; c < columnCount; ++c) {
    for (std::uint32_t k = 0; k < columns[c].count; ++k) {
      const std::uint16_t id = ids[columns[c].first + k];
      const double wz = vertices_model[id].z + z;
      if (!(wz >= settings.minHeight && wz <= settings.maxHeight)) continue;
      workspace.projected[band] = T.apply(vertices_model[id]).xy();
      workspace.index[band] = id;
      ++band;
      break;
    }
  }
  return walkReferencePoints(hull_world, vertices_model, band, T, settings, workspace, contacts_world);
}

}  // namespace namo::geometry
