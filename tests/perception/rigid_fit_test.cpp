// Pose fit: exact recovery, noise against first-order theory, missing
// markers, the reflection fix, bad input, no heap.
#include "core/perception/rigid_fit.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <cstdio>

#include "tests/perception/test_rng.hpp"
#include "tests/support/alloc_counter.hpp"

namespace namo::perception {
namespace {

using common::Status;
using synth::Rng;

struct Case {
  std::size_t n = 0;
  Eigen::Vector3d model[limits::kMaxMarkersPerObject];
  Eigen::Vector3d observed[limits::kMaxMarkersPerObject];
  RigidTransform3 truth;
};

// No geometry gate: these tests check the arithmetic on any point set.
RigidFitSettings anyGeometry() {
  RigidFitSettings s;
  s.maxRotationSigma = INFINITY;
  return s;
}

Case randomCase(Rng& rng, std::size_t n, double noiseSigma) {
  Case c;
  c.n = n;
  c.truth.rotation = rng.rotation();
  c.truth.translation = rng.vector(5.0);
  for (std::size_t i = 0; i < n; ++i) c.model[i] = rng.vector(0.3);
  for (std::size_t i = 0; i < n; ++i) c.observed[i] = c.truth.apply(c.model[i]) + rng.noise(noiseSigma);
  return c;
}

TEST(RigidFit, RecoversRandomTransformsExactlyWithoutNoise) {
  const std::uint64_t seed = 20261213;
  std::printf("seed=%llu\n", static_cast<unsigned long long>(seed));
  Rng rng(seed);
  double worstRotation = 0.0;
  double worstTranslation = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t n = 3 + rng.index(6);
    const Case c = randomCase(rng, n, 0.0);
    RigidFitResult fit;
    ASSERT_EQ(solveRigidFit({c.model, c.observed, n}, anyGeometry(), fit), Status::kOk) << "trial " << trial;
    worstRotation = std::fmax(worstRotation, (fit.T_observed_model.rotation - c.truth.rotation).cwiseAbs().maxCoeff());
    worstTranslation = std::fmax(worstTranslation,
                                 (fit.T_observed_model.translation - c.truth.translation).cwiseAbs().maxCoeff());
    EXPECT_NEAR(fit.T_observed_model.rotation.determinant(), 1.0, 1e-12);
    EXPECT_LT(fit.rmsResidual, 1e-9);
  }
  std::printf("worst rotation entry error %.3g, translation error %.3g m\n", worstRotation, worstTranslation);
  EXPECT_LT(worstRotation, 1e-9);
  EXPECT_LT(worstTranslation, 1e-9);
}

// First-order theory for isotropic noise sigma on the observed points
// (model exact), n points with centred model coordinates q_i:
//   translation error per axis ~ sigma^2 / n  => E|dt|^2 = 3 sigma^2 / n
//   small rotation vector covariance = sigma^2 J^-1, J = sum(|q|^2 I - q q^T)
//                                      => E|dtheta|^2 = sigma^2 trace(J^-1)
//   residual sum of squares            => E[RSS] = sigma^2 (3n - 6)
// (translation measured at the centroid, where it decouples from rotation).
TEST(RigidFit, NoiseErrorMatchesFirstOrderTheory) {
  const std::uint64_t seed = 77;
  std::printf("seed=%llu\n", static_cast<unsigned long long>(seed));
  Rng rng(seed);
  const double sigma = 0.001;  // 1 mm per axis
  const std::size_t n = 6;
  Case base = randomCase(rng, n, 0.0);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) centroid += base.model[i];
  centroid /= static_cast<double>(n);
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d q = base.model[i] - centroid;
    inertia += q.squaredNorm() * Eigen::Matrix3d::Identity() - q * q.transpose();
  }
  const double predictedRotation2 = sigma * sigma * inertia.inverse().trace();
  const double predictedTranslation2 = 3.0 * sigma * sigma / static_cast<double>(n);
  const double predictedRss = sigma * sigma * static_cast<double>(3 * n - 6);

  const int trials = 4000;
  double sumRotation2 = 0.0, sumTranslation2 = 0.0, sumRss = 0.0;
  for (int t = 0; t < trials; ++t) {
    Case c = base;
    for (std::size_t i = 0; i < n; ++i) c.observed[i] = c.truth.apply(c.model[i]) + rng.noise(sigma);
    RigidFitResult fit;
    ASSERT_EQ(solveRigidFit({c.model, c.observed, n}, RigidFitSettings{}, fit), Status::kOk);
    const double angle = synth::rotationAngle(c.truth.rotation, fit.T_observed_model.rotation);
    sumRotation2 += angle * angle;
    const Eigen::Vector3d dt = fit.T_observed_model.apply(centroid) - c.truth.apply(centroid);
    sumTranslation2 += dt.squaredNorm();
    sumRss += fit.rmsResidual * fit.rmsResidual * static_cast<double>(n);
    EXPECT_NEAR(fit.rotationSigma, std::sqrt(predictedRotation2), 1e-3 * std::sqrt(predictedRotation2));
  }
  const double rotationRms = std::sqrt(sumRotation2 / trials);
  const double translationRms = std::sqrt(sumTranslation2 / trials);
  std::printf("rotation rms %.4f mrad (theory %.4f), centroid rms %.4f mm (theory %.4f), "
              "residual rss %.4g (theory %.4g)\n",
              1e3 * rotationRms, 1e3 * std::sqrt(predictedRotation2), 1e3 * translationRms,
              1e3 * std::sqrt(predictedTranslation2), sumRss / trials, predictedRss);
  // 4000 trials: the sample RMS is within a few percent of the truth.
  EXPECT_NEAR(rotationRms / std::sqrt(predictedRotation2), 1.0, 0.08);
  EXPECT_NEAR(translationRms / std::sqrt(predictedTranslation2), 1.0, 0.08);
  EXPECT_NEAR(sumRss / trials / predictedRss, 1.0, 0.08);
}

TEST(RigidFit, HandlesOneToThreeMissingMarkers) {
  Rng rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    const Case c = randomCase(rng, 6, 0.0);
    for (std::size_t missing = 1; missing <= 3; ++missing) {
      // Drop `missing` markers at random positions: fit the rest.
      bool drop[6] = {};
      for (std::size_t k = 0; k < missing;) {
        const std::size_t i = rng.index(6);
        if (!drop[i]) {
          drop[i] = true;
          ++k;
        }
      }
      Eigen::Vector3d model[6], observed[6];
      std::size_t m = 0;
      for (std::size_t i = 0; i < 6; ++i) {
        if (drop[i]) continue;
        model[m] = c.model[i];
        observed[m] = c.observed[i];
        ++m;
      }
      RigidFitResult fit;
      ASSERT_EQ(solveRigidFit({model, observed, m}, anyGeometry(), fit), Status::kOk);
      EXPECT_EQ(fit.count, 6 - missing);
      EXPECT_LT((fit.T_observed_model.rotation - c.truth.rotation).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_LT((fit.T_observed_model.translation - c.truth.translation).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

// Planar marker sets (3 markers always are) have a zero third singular
// value: V U^T is then a reflection about half the time, and only the
// diag(1, 1, -1) fix recovers the rotation.
TEST(RigidFit, ReflectionFixRecoversPlanarSets) {
  Rng rng(11);
  int fixedCount = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Case c;
    c.n = 3 + rng.index(4);
    c.truth.rotation = rng.rotation();
    c.truth.translation = rng.vector(2.0);
    for (std::size_t i = 0; i < c.n; ++i) {
      const double x = rng.uniform(-0.3, 0.3);
      const double y = rng.uniform(-0.3, 0.3);
      c.model[i] = Eigen::Vector3d(x, y, 0.1);
      c.observed[i] = c.truth.apply(c.model[i]);
    }
    RigidFitResult fit;
    ASSERT_EQ(solveRigidFit({c.model, c.observed, c.n}, anyGeometry(), fit), Status::kOk);
    fixedCount += fit.reflectionFixed ? 1 : 0;
    EXPECT_NEAR(fit.T_observed_model.rotation.determinant(), 1.0, 1e-12);
    EXPECT_LT((fit.T_observed_model.rotation - c.truth.rotation).cwiseAbs().maxCoeff(), 1e-9);
  }
  std::printf("reflection fix needed in %d of 500 planar fits\n", fixedCount);
  EXPECT_GT(fixedCount, 0);
}

// A mirrored observation cannot be matched by a rotation: the fit stays
// proper and its large residual rejects it.
TEST(RigidFit, MirroredObservationIsRejectedNotReflected) {
  Rng rng(13);
  Case c = randomCase(rng, 5, 0.0);
  for (std::size_t i = 0; i < c.n; ++i) c.observed[i] = c.truth.apply(Eigen::Vector3d(c.model[i].x(), c.model[i].y(), -c.model[i].z()));
  RigidFitResult fit;
  EXPECT_EQ(solveRigidFit({c.model, c.observed, c.n}, RigidFitSettings{}, fit), Status::kOutOfRange);
  EXPECT_TRUE(fit.reflectionFixed);
  EXPECT_NEAR(fit.T_observed_model.rotation.determinant(), 1.0, 1e-12);
  EXPECT_GT(fit.rmsResidual, 0.005);
}

TEST(RigidFit, RefusesBadInput) {
  Rng rng(17);
  Case c = randomCase(rng, 4, 0.0);
  RigidFitResult fit;
  EXPECT_EQ(solveRigidFit({c.model, c.observed, 2}, RigidFitSettings{}, fit), Status::kInvalidArgument);
  EXPECT_EQ(solveRigidFit({c.model, c.observed, limits::kMaxMarkersPerObject + 1}, RigidFitSettings{}, fit),
            Status::kInvalidArgument);
  Case bad = c;
  bad.observed[1].y() = std::nan("");
  EXPECT_EQ(solveRigidFit({bad.model, bad.observed, 4}, RigidFitSettings{}, fit), Status::kInvalidArgument);
  bad = c;
  bad.model[2].x() = INFINITY;
  EXPECT_EQ(solveRigidFit({bad.model, bad.observed, 4}, RigidFitSettings{}, fit), Status::kInvalidArgument);
  // Collinear and coincident model points leave a rotation unobservable.
  Case line = c;
  for (std::size_t i = 0; i < 4; ++i) {
    line.model[i] = Eigen::Vector3d(0.1 * static_cast<double>(i), 0.2 * static_cast<double>(i), 0.0);
    line.observed[i] = line.truth.apply(line.model[i]);
  }
  EXPECT_EQ(solveRigidFit({line.model, line.observed, 4}, RigidFitSettings{}, fit), Status::kDegenerate);
  Case same = c;
  for (std::size_t i = 0; i < 4; ++i) same.model[i] = same.model[0];
  EXPECT_EQ(solveRigidFit({same.model, same.observed, 4}, RigidFitSettings{}, fit), Status::kDegenerate);
  EXPECT_EQ(solveRigidFit({nullptr, c.observed, 4}, RigidFitSettings{}, fit), Status::kInvalidArgument);
  EXPECT_EQ(solveRigidFit({c.model, nullptr, 4}, RigidFitSettings{}, fit), Status::kInvalidArgument);
}

TEST(RigidFit, RejectsMarkersTooCloseToFixTheRotation) {
  Rng rng(21);
  Case c = randomCase(rng, 3, 0.0);
  // A 2 cm triangle: 1 mm noise gives about 0.07 rad of rotation error.
  c.model[0] = {0.0, 0.0, 0.0};
  c.model[1] = {0.02, 0.0, 0.0};
  c.model[2] = {0.0, 0.02, 0.0};
  for (std::size_t i = 0; i < 3; ++i) c.observed[i] = c.truth.apply(c.model[i]);
  RigidFitResult fit;
  EXPECT_EQ(solveRigidFit({c.model, c.observed, 3}, RigidFitSettings{}, fit), Status::kDegenerate);
  EXPECT_GT(fit.rotationSigma, 0.05);
  EXPECT_LT(fit.rmsResidual, 1e-12);  // the fit itself is still reported
  // Scaled up twenty times it is fine.
  for (std::size_t i = 0; i < 3; ++i) {
    c.model[i] *= 20.0;
    c.observed[i] = c.truth.apply(c.model[i]);
  }
  EXPECT_EQ(solveRigidFit({c.model, c.observed, 3}, RigidFitSettings{}, fit), Status::kOk);
  EXPECT_LT(fit.rotationSigma, 0.01);
}

TEST(RigidFit, NeverAllocates) {
  NAMO_REQUIRE_ALLOCATION_COUNTING();
  Rng rng(19);
  const Case c = randomCase(rng, 8, 0.001);
  RigidFitResult fit;
  ::namo::test::AllocationCounter counter;
  const Status s = solveRigidFit({c.model, c.observed, 8}, RigidFitSettings{}, fit);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(s, Status::kOk);
}

}  // namespace
}  // namespace namo::perception
