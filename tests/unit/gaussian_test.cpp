#include "infosched/math/gaussian.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <vector>

#include "infosched/errors.hpp"

#include "infosched/math/angles.hpp"
#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/math/log_sum_exp.hpp"
#include "infosched/math/random.hpp"

namespace infosched {
namespace {

TEST(Gaussian, LogDensityMatchesExplicitFormula) {
  Gaussian g;
  g.mean << 1, 2, 3, 4;
  g.covariance << 4, 1, 0, 0, 1, 3, 0.5, 0, 0, 0.5, 2, 0.1, 0, 0, 0.1, 1;
  StateVector x;
  x << 0.5, 2.5, 2, 4.2;
  const StateVector d = x - g.mean;
  const double expected = -0.5 * d.dot(g.covariance.inverse() * d) -
                          0.5 * std::log(g.covariance.determinant()) - 2.0 * std::log(2 * kPi);
  EXPECT_NEAR(g.log_density(x), expected, 1e-12);
}

TEST(Gaussian, OneDimensionalMeasurementDensity) {
  MeasurementVector r(1);
  r[0] = 0.3;
  MeasurementMatrix s = MeasurementMatrix::Constant(1, 1, 0.04);
  const double expected = -0.5 * 0.09 / 0.04 - 0.5 * std::log(2 * kPi * 0.04);
  EXPECT_NEAR(log_normal_density(r, s), expected, 1e-13);
}

GaussianMixture two_components() {
  GaussianComponent a, b;
  a.weight = 0.25;
  a.mean << 0, 0, 0, 0;
  a.covariance = StateMatrix::Identity();
  b.weight = 0.75;
  b.mean << 4, 1, -2, 0;
  b.covariance = StateMatrix::Identity() * 2.0;
  return GaussianMixture({a, b});
}

TEST(GaussianMixture, MomentsMatchMonteCarloSampling) {
  const GaussianMixture m = two_components();
  auto rng = make_keyed_generator(7);
  const int n = 200000;
  StateVector sum = StateVector::Zero();
  StateMatrix sq = StateMatrix::Zero();
  for (int i = 0; i < n; ++i) {
    const auto& c = m.components()[uniform01(rng) < 0.25 ? 0 : 1];
    const StateMatrix l = c.covariance.llt().matrixL();
    StateVector z;
    for (int k = 0; k < 4; ++k) z[k] = standard_normal(rng);
    const StateVector x = c.mean + l * z;
    sum += x;
    sq += x * x.transpose();
  }
  const StateVector mean = sum / n;
  const StateMatrix cov = sq / n - mean * mean.transpose();
  EXPECT_LT((m.mean() - mean).norm(), 0.03);
  EXPECT_LT((m.covariance() - cov).norm(), 0.1);
}

TEST(GaussianMixture, LogDensityIsLogOfWeightedSum) {
  const GaussianMixture m = two_components();
  StateVector x;
  x << 1, 0.2, -1, 0.1;
  const double expected =
      std::log(0.25 * std::exp(Gaussian{m.components()[0].mean, m.components()[0].covariance}.log_density(x)) +
               0.75 * std::exp(Gaussian{m.components()[1].mean, m.components()[1].covariance}.log_density(x)));
  EXPECT_NEAR(m.log_density(x), expected, 1e-12);
}

TEST(GaussianMixture, PruneKeepsHeavyComponentsAndRenormalises) {
  GaussianMixture m = two_components();
  GaussianComponent light;
  light.weight = 1e-6;
  m.add(light);
  m.prune(1e-3);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m.total_weight(), 1.0, 1e-15);
  m.prune(0.9);  // would remove everything: the heaviest stays
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(m.components()[0].weight, 1.0);
  EXPECT_DOUBLE_EQ(m.components()[0].mean[0], 4.0);
}

TEST(GaussianMixture, MergePreservesMoments) {
  GaussianMixture m;
  for (int i = 0; i < 3; ++i) {
    GaussianComponent c;
    c.weight = 1.0 + i;
    c.mean << 0.1 * i, 0, -0.1 * i, 0;
    m.add(c);
  }
  GaussianComponent far;
  far.weight = 1.0;
  far.mean << 100, 0, 0, 0;
  m.add(far);
  const StateVector mean = m.mean();
  const StateMatrix cov = m.covariance();
  m.merge(4.0);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_LT((m.mean() - mean).norm(), 1e-12);
  EXPECT_LT((m.covariance() - cov).norm(), 1e-9);
}

TEST(GaussianMixture, CapKeepsTheHeaviest) {
  GaussianMixture m;
  for (int i = 1; i <= 5; ++i) {
    GaussianComponent c;
    c.weight = i;
    c.mean[0] = i;
    m.add(c);
  }
  m.cap(2);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_DOUBLE_EQ(m.components()[0].mean[0], 5.0);
  EXPECT_DOUBLE_EQ(m.components()[1].mean[0], 4.0);
  EXPECT_NEAR(m.total_weight(), 1.0, 1e-15);
}

TEST(GaussianMixture, NormaliseRejectsBadWeights) {
  GaussianMixture empty;
  EXPECT_THROW(empty.normalise(), NumericalError);
  GaussianMixture m = two_components();
  m.components()[0].weight = std::nan("");
  EXPECT_THROW(m.normalise(), NumericalError);
}

}  // namespace
}  // namespace infosched

namespace infosched {
namespace {

TEST(GaussianMixtureReduce, KeepsWeightMeanAndCovarianceAndMergesNeighbours) {
  std::vector<GaussianComponent> cs;
  for (int k = 0; k < 12; ++k) {
    GaussianComponent c;
    c.weight = 0.05 + 0.01 * k;
    c.mean << 100.0 * k, 1.0, -50.0 * k, 0.5 * k;
    c.covariance = StateMatrix::Identity() * (25.0 + k);
    c.covariance(0, 2) = c.covariance(2, 0) = 3.0;
    cs.push_back(c);
  }
  GaussianMixture m(cs);
  const StateVector mean = m.mean();
  const StateMatrix cov = m.covariance();
  const double total = m.total_weight();
  m.reduce(4);
  EXPECT_EQ(m.size(), 4u);
  EXPECT_NEAR(m.total_weight(), total, 1e-12);
  EXPECT_LT((m.mean() - mean).norm(), 1e-9 * mean.norm());
  EXPECT_LT((m.covariance() - cov).norm(), 1e-9 * cov.norm());
  // Truncation (cap) loses the spread that reduce keeps.
  GaussianMixture capped(cs);
  capped.cap(4);
  EXPECT_LT(capped.covariance().trace(), 0.5 * cov.trace());
}

}  // namespace
}  // namespace infosched

namespace infosched {
namespace {

TEST(LogSumExp, MatchesTheDirectSumAndDoesNotOverflow) {
  const std::vector<double> small{-1.0, 0.5, 2.0};
  EXPECT_NEAR(log_sum_exp(small), std::log(std::exp(-1.0) + std::exp(0.5) + std::exp(2.0)), 1e-14);
  // exp(1000) overflows; factoring out the largest term does not.
  const std::vector<double> large{1000.0, 1000.0};
  EXPECT_NEAR(log_sum_exp(large), 1000.0 + std::log(2.0), 1e-12);
  const double minus_infinity = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(log_sum_exp(std::vector<double>{}), minus_infinity);
  EXPECT_EQ(log_sum_exp(std::vector<double>{minus_infinity, minus_infinity}), minus_infinity);
  EXPECT_NEAR(log_sum_exp(std::vector<double>{minus_infinity, 3.0}), 3.0, 1e-15);
}

}  // namespace
}  // namespace infosched
