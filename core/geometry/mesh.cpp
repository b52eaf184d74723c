#include "core/geometry/mesh.hpp"

#include <cmath>
#include <limits>

namespace namo::geometry {
namespace {

using common::Status;

// Index of the point nearest ref (n >= 1); strict comparison: ties keep the
// lowest index (the contact rule's tie-break).
std::size_t nearestPoint(const Vec2* points, std::size_t n, const Vec2& ref) {
  std::size_t best = 0;
  Vec2 d = points[0] - ref;
  double bestD2 = dot(d, d);
  for (std::size_t i = 1; i < n; ++i) {
    d = points[i] - ref;
    const double d2 = dot(d, d);
    if (d2 < bestD2) {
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

Status contactPoints(const PolygonBase& hull_world, const Vec3* vertices_model, std::size_t count,
                     const Pose3& T_world_model, const ContactSettings& settings,
                     MeshWorkspace& workspace, common::VectorBase<Vec3>& contacts_world) {
  contacts_world.clear();
  const std::size_t nh = hull_world.size();
  if (nh < 2 || settings.startVertex >= nh) return Status::kInvalidArgument;
  if (!(settings.spacing > 0.0) || !std::isfinite(settings.spacing)) return Status::kInvalidArgument;
  if (!std::isfinite(settings.minHeight) || !std::isfinite(settings.maxHeight) ||
      settings.minHeight > settings.maxHeight) {
    return Status::kInvalidArgument;
  }
  if (count > 0 && vertices_model == nullptr) return Status::kInvalidArgument;
  if (count > limits::kMaxMeshVertices) return Status::kCapacityExceeded;
  if (!isFinitePose(T_world_model)) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < nh; ++i) {
    if (!isFinite(hull_world[i])) return Status::kInvalidArgument;
  }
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
  if (band == 0) return Status::kNotFound;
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
    const std::size_t best = nearestPoint(workspace.projected, band, ref);
    NAMO_TRY(contacts_world.pushBack(T_world_model.apply(vertices_model[workspace.index[best]])));
  }
  return Status::kOk;
}

}  // namespace namo::geometry
