#include "infosched/math/unscented_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "infosched/math/angles.hpp"
#include "infosched/math/random.hpp"

namespace infosched {
namespace {

StateMatrix test_covariance() {
  StateMatrix p;
  p << 400, 10, 30, 0, 10, 25, 0, 2, 30, 0, 900, 5, 0, 2, 5, 16;
  return p;
}

TEST(UnscentedTransform, IsExactForLinearMeasurements) {
  const UnscentedTransform ut;
  StateVector m;
  m << 100, 5, -50, 2;
  const StateMatrix p = test_covariance();
  MeasurementJacobian h(2, 4);
  h << 1, 0.5, 0, 0, 0, 0, 2, -1;
  const auto linear = [&](const StateVector& x) -> MeasurementVector { return h * x; };
  const auto minus = [](const MeasurementVector& a, const MeasurementVector& b) -> MeasurementVector {
    return a - b;
  };
  const UnscentedPrediction pred = ut.predict(m, p, linear, minus);
  EXPECT_LT((pred.mean - h * m).norm(), 1e-9);
  EXPECT_LT((pred.covariance - h * p * h.transpose()).norm(), 1e-8);
  EXPECT_LT((pred.cross_covariance - p * h.transpose()).norm(), 1e-8);
}

TEST(UnscentedTransform, BearingNearPiAveragesAcrossTheCut) {
  // A target straight along -x from the sensor: bearings straddle +-pi.
  const UnscentedTransform ut;
  StateVector m;
  m << -1000, 0, 0, 0;
  StateMatrix p = StateMatrix::Identity();
  p(2, 2) = 300.0 * 300.0;
  const auto bearing = [](const StateVector& x) -> MeasurementVector {
    MeasurementVector z(1);
    z[0] = std::atan2(x[2], x[0]);
    return z;
  };
  const auto wrapped = [](const MeasurementVector& a, const MeasurementVector& b) -> MeasurementVector {
    MeasurementVector r(1);
    r[0] = wrap_angle(a[0] - b[0]);
    return r;
  };
  const auto pred = ut.predict(m, p, bearing, wrapped);
  EXPECT_NEAR(std::abs(wrap_angle(pred.mean[0])), kPi, 1e-9);
  // Independent value: the variance of atan(y / 1000), y ~ N(0, 300^2), by
  // numeric integration (the x spread is negligible): 0.0776. The linearised
  // value 0.09 is 16% off; the UT (0.0698) must beat it clearly.
  double variance = 0.0;
  const double sigma = 300.0, step = 0.01;
  for (double y = -8 * sigma; y <= 8 * sigma; y += step) {
    const double density = std::exp(-0.5 * y * y / (sigma * sigma)) / (sigma * std::sqrt(2 * kPi));
    variance += std::pow(std::atan(y / 1000.0), 2) * density * step;
  }
  const double linearised = std::pow(sigma / 1000.0, 2);
  EXPECT_LT(std::abs(pred.covariance(0, 0) - variance), 0.75 * std::abs(linearised - variance))
      << "UT " << pred.covariance(0, 0) << ", exact " << variance << ", linearised " << linearised;
}

TEST(UnscentedTransform, MatchesMonteCarloForAModerateNonlinearity) {
  const UnscentedTransform ut(UnscentedParameters{1.0, 2.0, 0.0 + 1.0});
  StateVector m;
  m << 80, 0, 60, 0;  // 100 m away with 20-30 m position std: a curved range
  const StateMatrix p = test_covariance();
  const auto range = [](const StateVector& x) -> MeasurementVector {
    MeasurementVector z(1);
    z[0] = std::hypot(x[0], x[2]);
    return z;
  };
  const auto minus = [](const MeasurementVector& a, const MeasurementVector& b) -> MeasurementVector {
    return a - b;
  };
  const auto pred = ut.predict(m, p, range, minus);
  auto rng = make_keyed_generator(3);
  const StateMatrix l = p.llt().matrixL();
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    StateVector z;
    for (int k = 0; k < 4; ++k) z[k] = standard_normal(rng);
    const double r = range(StateVector(m + l * z))[0];
    sum += r;
    sq += r * r;
  }
  const double mc_mean = sum / n, mc_var = sq / n - mc_mean * mc_mean;
  // The linearised mean is h(m) = 100; its variance H P H'. The UT must be
  // well inside their errors (Monte Carlo error: about 0.06 m on the mean).
  const Eigen::RowVector4d h(0.8, 0.0, 0.6, 0.0);
  const double linear_mean = 100.0, linear_var = h * p * h.transpose();
  EXPECT_LT(std::abs(pred.mean[0] - mc_mean), 0.2 * std::abs(linear_mean - mc_mean))
      << "UT " << pred.mean[0] << ", Monte Carlo " << mc_mean << ", linearised " << linear_mean;
  EXPECT_LT(std::abs(pred.covariance(0, 0) - mc_var), 0.5 * std::abs(linear_var - mc_var))
      << "UT " << pred.covariance(0, 0) << ", Monte Carlo " << mc_var << ", linearised " << linear_var;
}

TEST(UnscentedTransform, RejectsNonPositiveDefiniteCovariance) {
  const UnscentedTransform ut;
  StateMatrix p = StateMatrix::Identity();
  p(1, 1) = -1.0;
  EXPECT_THROW(ut.sigma_points(StateVector::Zero(), p), NotPositiveDefiniteError);
  EXPECT_THROW(UnscentedTransform(UnscentedParameters{0.0, 0.0, 0.0}), ParameterError);
}

}  // namespace
}  // namespace infosched
