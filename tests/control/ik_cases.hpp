// The IK acceptance run, shared by the portable subset (ik_test.cpp) and the
// HOST_ONLY 10,000-case run (ik_full_test.cpp): reachable targets are FK of
// random in-limit configurations (fixed, printed seed); each solve starts
// from the mid-range configuration (no knowledge of the answer). Success:
// status kOk, position error <= 1e-4 m, orientation error <= 1e-3 rad and
// all joints within limits.
#pragma once

#include <cstdio>

#include "core/control/ik.hpp"
#include "tests/control/test_chains.hpp"

namespace namo::control::test {

struct IkRunStats {
  int cases = 0;
  int successes = 0;
  int limitViolations = 0;  // solutions outside the joint limits (must be 0)
  int statusMismatch = 0;   // kOk reported but errors above the acceptance bounds
  long iterations = 0;
  long restarts = 0;
  [[nodiscard]] double successRate() const { return cases ? static_cast<double>(successes) / cases : 0.0; }
  [[nodiscard]] double meanIterations() const { return cases ? static_cast<double>(iterations) / cases : 0.0; }
};

enum class SeedKind { kMidRange, kPerturbed };

inline IkRunStats runIkCases(const ChainSpec& spec, IkMode mode, int cases, std::uint64_t seed,
                             SeedKind seedKind = SeedKind::kMidRange, double perturbation_rad = 0.2) {
  const Chain c = buildChain(spec);
  std::mt19937_64 rng = seededRng(seed, spec.name);
  std::uniform_real_distribution<double> u(-perturbation_rad, perturbation_rad);
  IkSettings settings;
  IkWorkspace ws;
  IkResult r;
  IkRunStats stats;
  for (int k = 0; k < cases; ++k) {
    const JointVector qTrue = randomConfig(c, rng);
    IkTarget target;
    target.mode = mode;
    EXPECT_EQ(c.forward(qTrue, target.T_base_tip), common::Status::kOk);
    JointVector seedQ = midConfig(c);
    if (seedKind == SeedKind::kPerturbed) {
      for (std::size_t i = 0; i < c.dof(); ++i) seedQ(static_cast<Eigen::Index>(i)) = qTrue(static_cast<Eigen::Index>(i)) + u(rng);
    }
    const common::Status st = solveIk({c, target, seedQ}, settings, ws, r);
    ++stats.cases;
    stats.iterations += r.iterations;
    stats.restarts += r.restarts;
    if (!c.withinLimits(r.q)) ++stats.limitViolations;
    // Errors re-measured independently of the solver's own report.
    Pose3 T;
    EXPECT_EQ(c.forward(r.q, T), common::Status::kOk);
    const double pe = (T.p - target.T_base_tip.p).norm();
    const double oe = mode == IkMode::kPose ? rotationVector(target.T_base_tip.R * T.R.transpose()).norm() : 0.0;
    const bool good = pe <= 1e-4 && oe <= 1e-3;
    if (st == common::Status::kOk && !good) ++stats.statusMismatch;
    if (st == common::Status::kOk && good && c.withinLimits(r.q)) ++stats.successes;
  }
  std::printf("[ik] %s %s: %d/%d succeeded (%.2f%%), mean iterations %.2f, mean restarts %.3f\n", spec.name,
              mode == IkMode::kPose ? "pose" : "position", stats.successes, stats.cases,
              100.0 * stats.successRate(), stats.meanIterations(),
              stats.cases ? static_cast<double>(stats.restarts) / stats.cases : 0.0);
  return stats;
}

}  // namespace namo::control::test
