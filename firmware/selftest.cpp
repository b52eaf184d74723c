#include "firmware/selftest.hpp"

#include <ccd/ccd.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>

#include "core/common/dmath.hpp"
#include "core/common/hash.hpp"

namespace namo::firmware {
namespace {

// Deterministic pseudo-random doubles in [-1, 1): a 64-bit LCG (Knuth's MMIX
// constants), top 53 bits. Integer arithmetic: identical everywhere.
struct Lcg {
  std::uint64_t state;
  double next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * (2.0 / 9007199254740992.0) - 1.0;
  }
};

struct Box {
  double center[3];
  double half[3];
  double yaw;  // [rad] about z
};

void boxSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const Box* b = static_cast<const Box*>(obj);
  double s = 0.0;
  double c = 0.0;
  common::dsincos(b->yaw, &s, &c);
  // Direction in the box frame, pick the corner, back to world.
  const double lx = c * dir->v[0] + s * dir->v[1];
  const double ly = -s * dir->v[0] + c * dir->v[1];
  const double px = lx >= 0.0 ? b->half[0] : -b->half[0];
  const double py = ly >= 0.0 ? b->half[1] : -b->half[1];
  const double pz = dir->v[2] >= 0.0 ? b->half[2] : -b->half[2];
  out->v[0] = b->center[0] + c * px - s * py;
  out->v[1] = b->center[1] + s * px + c * py;
  out->v[2] = b->center[2] + pz;
}

void boxCenter(const void* obj, ccd_vec3_t* out) {
  const Box* b = static_cast<const Box*>(obj);
  out->v[0] = b->center[0];
  out->v[1] = b->center[1];
  out->v[2] = b->center[2];
}

}  // namespace

std::uint64_t selfTestHash() {
  common::Hash64 hash;
  Lcg rng{0x4e414d4fULL};  // "NAMO"

  // Eigen: a 6x6 SPD solve and a 3x3 SVD (the Kabsch core).
  Eigen::Matrix<double, 6, 6> a;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) a(r, c) = rng.next();
  const Eigen::Matrix<double, 6, 6> spd = a * a.transpose() + Eigen::Matrix<double, 6, 6>::Identity();
  Eigen::Matrix<double, 6, 1> b;
  for (int i = 0; i < 6; ++i) b(i) = rng.next();
  const Eigen::Matrix<double, 6, 1> x = spd.ldlt().solve(b);
  for (int i = 0; i < 6; ++i) hash.add(x(i));

  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = rng.next();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  for (int i = 0; i < 3; ++i) hash.add(svd.singularValues()(i));
  for (int i = 0; i < 9; ++i) hash.add(svd.matrixU().data()[i]);

  // Deterministic trig.
  for (int i = 0; i < 16; ++i) {
    const double t = 10.0 * rng.next();
    hash.add(common::dsin(t));
    hash.add(common::dcos(t));
    const double y = rng.next();  // draws sequenced: argument order is unspecified
    const double xr = rng.next();
    hash.add(common::datan2(y, xr));
  }

  // libccd: GJK intersection and MPR penetration of box pairs.
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = &boxSupport;
  ccd.support2 = &boxSupport;
  ccd.center1 = &boxCenter;
  ccd.center2 = &boxCenter;
  ccd.max_iterations = 100;
  ccd.mpr_tolerance = 1e-9;
  for (int i = 0; i < 16; ++i) {
    Box p{{0.0, 0.0, 0.0}, {0.5, 0.3, 0.4}, rng.next()};
    Box q{{0.8 * rng.next(), 0.8 * rng.next(), 0.1 * rng.next()}, {0.4, 0.4, 0.4}, rng.next()};
    hash.addU64(static_cast<std::uint64_t>(ccdGJKIntersect(&p, &q, &ccd)));
    ccd_real_t depth = 0.0;
    ccd_vec3_t dir;
    ccd_vec3_t pos;
    const int hit = ccdMPRPenetration(&p, &q, &ccd, &depth, &dir, &pos);
    hash.addU64(static_cast<std::uint64_t>(hit + 1));
    if (hit == 0) {
      hash.add(static_cast<double>(depth));
      for (int k = 0; k < 3; ++k) hash.add(static_cast<double>(dir.v[k]));
    }
  }
  return hash.value();
}

}  // namespace namo::firmware
