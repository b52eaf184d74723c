#include "core/control/ik.hpp"

#include <cmath>

#include "core/common/dmath.hpp"

namespace namo::control {

using common::Status;

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// In-place Cholesky A = L L^T of a symmetric 6x6 matrix (lower triangle
// used). Returns false when A is not positive definite. minPivot receives
// the smallest L_ii^2 over the first `rows` rows.
bool cholesky6(Mat6& L, int rows, double& minPivot) {
  double minP = INFINITY;
  for (int j = 0; j < 6; ++j) {
    double d = L(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > 0.0)) return false;
    if (j < rows && d < minP) minP = d;
    const double ljj = std::sqrt(d);
    L(j, j) = ljj;
    for (int i = j + 1; i < 6; ++i) {
      double s = L(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s / ljj;
    }
  }
  minPivot = minP;
  return true;
}

Vec6 choleskySolve6(const Mat6& L, const Vec6& b) {
  Vec6 y;
  for (int i = 0; i < 6; ++i) {
    double s = b(i);
    for (int k = 0; k < i; ++k) s -= L(i, k) * y(k);
    y(i) = s / L(i, i);
  }
  Vec6 x;
  for (int i = 5; i >= 0; --i) {
    double s = y(i);
    for (int k = i + 1; k < 6; ++k) s -= L(k, i) * x(k);
    x(i) = s / L(i, i);
  }
  return x;
}

// A += sign * J.col(k) J.col(k)^T on the upper triangle, mirrored.
void addOuter(const Jacobian& J, Eigen::Index k, double sign, Mat6& A) {
  for (int r = 0; r < 6; ++r) {
    const double a = sign * J(r, k);
    if (a == 0.0) continue;
    for (int c = r; c < 6; ++c) {
      A(r, c) += a * J(c, k);
      if (c != r) A(c, r) = A(r, c);
    }
  }
}

// splitmix64: a tiny deterministic generator for restart configurations.
struct Rng {
  std::uint64_t state;
  double uniform01() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }
};

bool validSettings(const IkSettings& s) {
  return s.maxIterations >= 0 && s.iterationsPerAttempt >= 1 && s.maxRestarts >= 0 &&
         s.stallIterations >= 1 && std::isfinite(s.positionTolerance_m) && s.positionTolerance_m > 0.0 &&
         std::isfinite(s.orientationTolerance_rad) && s.orientationTolerance_rad > 0.0 &&
         std::isfinite(s.orientationWeight_m) && s.orientationWeight_m > 0.0 &&
         std::isfinite(s.minDamping) && s.minDamping > 0.0 && std::isfinite(s.errorDamping) &&
         s.errorDamping >= 0.0 && std::isfinite(s.singularPivot) && s.singularPivot >= 0.0 &&
         std::isfinite(s.singularDamping) && s.singularDamping >= 0.0 && std::isfinite(s.maxJointStep) &&
         s.maxJointStep > 0.0 && std::isfinite(s.stallFactor) && s.stallFactor > 0.0 && s.stallFactor <= 1.0;
}

bool validInput(const IkInput& in, const IkSettings& settings) {
  const std::size_t n = in.chain.dof();
  const bool maskTooWide = n < 32 && (settings.heldMask >> n) != 0;
  return validSettings(settings) && !maskTooWide && in.target.T_base_tip.isFinite() &&
         in.seed.head(static_cast<Eigen::Index>(n)).allFinite() && n != 0;
}

// Progress of the current attempt and the best configuration over all.
struct SearchState {
  double bestErr = INFINITY;
  double bestPe = INFINITY;
  double bestOe = INFINITY;
  double attemptBest = INFINITY;
  int attemptBestIt = 0;
  int itInAttempt = 0;
};

// A new pseudo-random in-limit configuration (held joints at the seed).
void restart(const IkInput& in, const IkSettings& settings, Rng& rng, JointVector& q) {
  const Chain& chain = in.chain;
  for (std::size_t i = 0; i < chain.dof(); ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    if ((settings.heldMask >> i) & 1u) {
      q(c) = in.seed(c);
      continue;
    }
    double lo = chain.lower(i), hi = chain.upper(i);
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      lo = -common::kPi;
      hi = common::kPi;
    }
    q(c) = lo + (hi - lo) * rng.uniform01();
  }
  chain.clampToLimits(q);
}

// Factors J J^T + lambda^2 I (the orientation block padded in position
// mode), with extra damping near a singularity. kInternal when even the
// damped matrix does not factor.
Status factorDamped(const Mat6& JJt, double errNorm, bool pose, const IkSettings& settings, Mat6& L) {
  const int rows = pose ? 6 : 3;
  double lambda2 = settings.minDamping + settings.errorDamping * errNorm * errNorm;
  L = JJt;
  L.diagonal().array() += lambda2;
  if (!pose) L.bottomRightCorner<3, 3>().diagonal().array() += 1.0;
  double minPivot = 0.0;
  bool ok = cholesky6(L, rows, minPivot);
  const double rawPivot = ok ? minPivot - lambda2 : 0.0;
  if (ok && !(rawPivot < settings.singularPivot)) return Status::kOk;
  // Near a singularity: more damping, then factor again.
  const double r = settings.singularPivot > 0.0 ? 1.0 - std::fmax(rawPivot, 0.0) / settings.singularPivot : 1.0;
  lambda2 += settings.singularDamping * r * r + (ok ? 0.0 : 1e-6);
  L = JJt;
  L.diagonal().array() += lambda2;
  if (!pose) L.bottomRightCorner<3, 3>().diagonal().array() += 1.0;
  ok = cholesky6(L, rows, minPivot);
  return ok ? Status::kOk : Status::kInternal;
}

// One damped least-squares step dq for the weighted Jacobian J and error ew.
// The step is capped at maxJointStep; joints pinned at a limit and pushed
// outward leave the solve (rank-1 downdate of J J^T) and the step is
// recomputed, at most three times.
Status dampedStep(const Chain& chain, const Jacobian& J, const Vec6& ew, double errNorm, bool pose,
                  const JointVector& q, const IkSettings& settings, JointVector& dq) {
  const auto ni = static_cast<Eigen::Index>(chain.dof());
  std::uint32_t freeMask = ~settings.heldMask;
  Mat6 JJt = Mat6::Zero();
  for (Eigen::Index k = 0; k < ni; ++k) {
    if ((freeMask >> k) & 1u) addOuter(J, k, 1.0, JJt);
  }
  for (int pass = 0; pass < 3; ++pass) {
    Mat6 L;
    NAMO_TRY(factorDamped(JJt, errNorm, pose, settings, L));
    const Vec6 y = choleskySolve6(L, ew);
    double stepMax = 0.0;
    for (Eigen::Index k = 0; k < ni; ++k) {
      double sum = 0.0;
      if ((freeMask >> k) & 1u) {
        for (int r = 0; r < 6; ++r) sum += J(r, k) * y(r);
      }
      dq(k) = sum;
      const double a = sum < 0.0 ? -sum : sum;
      if (a > stepMax) stepMax = a;
    }
    if (stepMax > settings.maxJointStep) dq.head(ni) *= settings.maxJointStep / stepMax;
    bool changed = false;
    for (std::size_t i = 0; i < chain.dof(); ++i) {
      const auto c = static_cast<Eigen::Index>(i);
      if (!((freeMask >> i) & 1u)) continue;
      if ((q(c) <= chain.lower(i) && dq(c) < 0.0) || (q(c) >= chain.upper(i) && dq(c) > 0.0)) {
        freeMask &= ~(1u << i);
        addOuter(J, c, -1.0, JJt);
        dq(c) = 0.0;
        changed = true;
      }
    }
    if (!changed) break;
  }
  return Status::kOk;
}

}  // namespace

Eigen::Matrix<double, 6, 1> poseError(const Pose3& target, const Pose3& current) {
  Vec6 e;
  e.head<3>() = target.p - current.p;
  e.tail<3>() = rotationVector(target.R * current.R.transpose());
  return e;
}

Status solveIk(const IkInput& in, const IkSettings& settings, IkWorkspace& ws, IkResult& result) {
  result = IkResult{};
  if (!validInput(in, settings)) return Status::kInvalidArgument;
  const Chain& chain = in.chain;
  const auto ni = static_cast<Eigen::Index>(chain.dof());
  const bool pose = in.target.mode == IkMode::kPose;
  const double w = settings.orientationWeight_m;
  ws.q = in.seed;
  ws.q.tail(static_cast<Eigen::Index>(limits::kMaxChainDof) - ni).setZero();
  chain.clampToLimits(ws.q);
  ws.bestQ = ws.q;
  Rng rng{settings.restartSeed};
  SearchState st;
  Status status = Status::kNotConverged;
  while (true) {
    chain.jacobianUnchecked(ws.q, ws.T_base_tip, ws.J);
    const Vec6 e = poseError(in.target.T_base_tip, ws.T_base_tip);
    const double pe = e.head<3>().norm();
    const double oe = pose ? e.tail<3>().norm() : 0.0;
    Vec6 ew = e;
    if (pose) {
      ew.tail<3>() *= w;
    } else {
      ew.tail<3>().setZero();
    }
    const double errNorm = ew.norm();
    if (errNorm < st.bestErr) {
      st.bestErr = errNorm;
      st.bestPe = pe;
      st.bestOe = oe;
      ws.bestQ = ws.q;
    }
    if (pe <= settings.positionTolerance_m && oe <= settings.orientationTolerance_rad) {
      status = Status::kOk;
      break;
    }
    if (result.iterations >= settings.maxIterations) break;
    if (errNorm < st.attemptBest * settings.stallFactor) {
      st.attemptBest = errNorm;
      st.attemptBestIt = st.itInAttempt;
    }
    const bool stalled = st.itInAttempt - st.attemptBestIt >= settings.stallIterations ||
                         st.itInAttempt >= settings.iterationsPerAttempt;
    if (stalled && result.restarts < settings.maxRestarts) {
      restart(in, settings, rng, ws.q);
      ++result.restarts;
      st.itInAttempt = 0;
      st.attemptBest = INFINITY;
      st.attemptBestIt = 0;
      continue;
    }
    // Weighted Jacobian; orientation rows dropped in position mode.
    if (pose) {
      ws.J.bottomRows<3>() *= w;
    } else {
      ws.J.bottomRows<3>().setZero();
    }
    status = dampedStep(chain, ws.J, ew, errNorm, pose, ws.q, settings, ws.dq);
    if (status != Status::kOk) break;
    status = Status::kNotConverged;
    ws.q.head(ni) += ws.dq.head(ni);
    chain.clampToLimits(ws.q);
    ++result.iterations;
    ++st.itInAttempt;
  }
  result.q = ws.bestQ;
  result.positionError_m = st.bestPe;
  result.orientationError_rad = st.bestOe;
  return status;
}

}  // namespace namo::control
