#include "sim_host/plant/templates.hpp"

#include <cmath>

#include "core/perception/rigid_fit.hpp"
#include "sim_host/plant/sim_random.hpp"

namespace namo::sim_host {

using common::Status;
using geometry::Vec2;

namespace {

double dist3(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm(); }

// Three side lengths, sorted.
void triangleSides(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double s[3]) {
  s[0] = dist3(a, b);
  s[1] = dist3(b, c);
  s[2] = dist3(a, c);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2 - i; ++j)
      if (s[j] > s[j + 1]) {
        const double t = s[j];
        s[j] = s[j + 1];
        s[j + 1] = t;
      }
}

// Some four markers of `a` match some four of `b` in all six distances
// within tol. Shared triangles are allowed: the labeller refuses a match of
// exactly three markers whose triangle another template also has, so two
// templates are only confusable through four or more markers.
bool congruentQuad(const perception::MarkerTemplate& a, const perception::MarkerTemplate& b, double tol) {
  if (a.count < 4 || b.count < 4) return false;
  const std::size_t na = a.count;
  const std::size_t nb = b.count;
  double da[limits::kMaxMarkersPerObject][limits::kMaxMarkersPerObject];
  double db[limits::kMaxMarkersPerObject][limits::kMaxMarkersPerObject];
  for (std::size_t i = 0; i < na; ++i)
    for (std::size_t j = 0; j < na; ++j) da[i][j] = dist3(a.p_model[i], a.p_model[j]);
  for (std::size_t i = 0; i < nb; ++i)
    for (std::size_t j = 0; j < nb; ++j) db[i][j] = dist3(b.p_model[i], b.p_model[j]);
  const auto near = [tol](double x, double y) { return std::fabs(x - y) < tol; };
  // Every ordered 4-tuple (p, q, r, t) of b against every 4-subset
  // i < j < k < l of a, pruned pair by pair.
  for (std::size_t i = 0; i < na; ++i)
    for (std::size_t j = i + 1; j < na; ++j)
      for (std::size_t k = j + 1; k < na; ++k)
        for (std::size_t l = k + 1; l < na; ++l)
          for (std::size_t p = 0; p < nb; ++p)
            for (std::size_t q = 0; q < nb; ++q) {
              if (q == p || !near(da[i][j], db[p][q])) continue;
              for (std::size_t r = 0; r < nb; ++r) {
                if (r == p || r == q || !near(da[i][k], db[p][r]) || !near(da[j][k], db[q][r])) continue;
                for (std::size_t t = 0; t < nb; ++t) {
                  if (t == p || t == q || t == r) continue;
                  if (near(da[i][l], db[p][t]) && near(da[j][l], db[q][t]) && near(da[k][l], db[r][t])) return true;
                }
              }
            }
  return false;
}

// Own triangles must differ too, or a template is ambiguous with itself.
bool selfAmbiguous(const perception::MarkerTemplate& a, double tol) {
  double s[16][3];
  int n = 0;
  for (std::size_t i = 0; i < a.count; ++i)
    for (std::size_t j = i + 1; j < a.count; ++j)
      for (std::size_t k = j + 1; k < a.count && n < 16; ++k) triangleSides(a.p_model[i], a.p_model[j], a.p_model[k], s[n++]);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (std::fabs(s[i][0] - s[j][0]) < tol && std::fabs(s[i][1] - s[j][1]) < tol && std::fabs(s[i][2] - s[j][2]) < tol)
        return true;
  // Pairwise distances must differ as well.
  for (std::size_t i = 0; i < a.count; ++i)
    for (std::size_t j = i + 1; j < a.count; ++j) {
      const double d = dist3(a.p_model[i], a.p_model[j]);
      if (d < 0.06) return true;
      for (std::size_t k = 0; k < a.count; ++k)
        for (std::size_t l = k + 1; l < a.count; ++l) {
          if ((k == i && l == j) || (k * 16 + l) <= (i * 16 + j)) continue;
          if (std::fabs(d - dist3(a.p_model[k], a.p_model[l])) < 0.5 * tol) return true;
        }
    }
  return false;
}

// The labeler rejects fits whose predicted rotation error exceeds its gate
// (RigidFitSettings::maxRotationSigma): a template must pass that gate with
// all markers and with any one of them occluded, or the object is never (or
// rarely) seen.
bool headingObservable(const perception::MarkerTemplate& a) {
  const perception::RigidFitSettings gate;
  Eigen::Vector3d subset[limits::kMaxMarkersPerObject];
  for (std::size_t skip = 0; skip <= a.count; ++skip) {  // skip == count: all markers
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.count; ++i) {
      if (i != skip) subset[n++] = a.p_model[i];
    }
    perception::RigidFitResult fit;
    if (perception::solveRigidFit({subset, subset, n}, gate, fit) != Status::kOk) return false;
  }
  return true;
}

bool drawTemplate(SimRandom& rng, const Vec2& lo, const Vec2& hi, double z0, double z1,
                  const perception::MarkerTemplate* others, std::size_t otherCount, perception::MarkerTemplate* out) {
  constexpr double kTol = 0.015;
  for (int attempt = 0; attempt < 4000; ++attempt) {
    out->count = 5;
    for (std::size_t m = 0; m < out->count; ++m) {
      const double ux = rng.uniform();  // sequenced draws (argument order is unspecified)
      const double uy = rng.uniform();
      const double uz = rng.uniform();
      out->p_model[m] = Eigen::Vector3d(lo.x + ux * (hi.x - lo.x), lo.y + uy * (hi.y - lo.y), z0 + uz * (z1 - z0));
    }
    if (perception::validateTemplate(*out, 0.06) != Status::kOk) continue;
    if (!headingObservable(*out)) continue;
    if (selfAmbiguous(*out, kTol)) continue;
    bool clash = false;
    for (std::size_t o = 0; o < otherCount && !clash; ++o) {
      if (others[o].count > 0 && congruentQuad(*out, others[o], kTol)) clash = true;
    }
    if (!clash) return true;
  }
  return false;
}

}  // namespace

Status generateTemplates(const planner::Scene& scene, std::uint64_t seed, exec::TrackingTemplates* t) {
  if (scene.objects.size() > limits::kMaxObjects) return Status::kCapacityExceeded;
  SimRandom rng(seed * 0x9E3779B97F4A7C15ull + 0x51ED);
  t->objectCount = scene.objects.size();
  perception::MarkerTemplate done[limits::kMaxObjects + 1];
  std::size_t doneCount = 0;
  if (!drawTemplate(rng, {-0.15, -0.2}, {0.15, 0.2}, 1.1, 1.5, done, 0, &t->robot)) return Status::kNotFound;
  done[doneCount++] = t->robot;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    t->objects[i] = perception::MarkerTemplate{};
    t->objects[i].count = 0;
    const planner::SceneObject& o = scene.objects[i];
    if (!o.movable) continue;
    Vec2 lo{1e18, 1e18};
    Vec2 hi{-1e18, -1e18};
    for (std::size_t k = 0; k < o.footprint.size(); ++k) {
      lo.x = std::fmin(lo.x, o.footprint[k].x);
      lo.y = std::fmin(lo.y, o.footprint[k].y);
      hi.x = std::fmax(hi.x, o.footprint[k].x);
      hi.y = std::fmax(hi.y, o.footprint[k].y);
    }
    // Markers on top, inside the bounding box shrunk by 10 % on each side;
    // on a small object a marker frame at least kMinMarkerSpan wide (as
    // tracker rigid bodies are mounted), or five markers cannot be told
    // apart or fix the heading.
    constexpr double kMinMarkerSpan = 0.3;  // [m]
    Vec2 mlo = lo + (hi - lo) * 0.1;
    Vec2 mhi = hi - (hi - lo) * 0.1;
    const Vec2 mid = (lo + hi) * 0.5;
    if (mhi.x - mlo.x < kMinMarkerSpan) {
      mlo.x = mid.x - 0.5 * kMinMarkerSpan;
      mhi.x = mid.x + 0.5 * kMinMarkerSpan;
    }
    if (mhi.y - mlo.y < kMinMarkerSpan) {
      mlo.y = mid.y - 0.5 * kMinMarkerSpan;
      mhi.y = mid.y + 0.5 * kMinMarkerSpan;
    }
    if (!drawTemplate(rng, mlo, mhi, o.zMax, o.zMax + 0.15, done, doneCount, &t->objects[i])) {
      return Status::kNotFound;
    }
    done[doneCount++] = t->objects[i];
  }
  return Status::kOk;
}

}  // namespace namo::sim_host
