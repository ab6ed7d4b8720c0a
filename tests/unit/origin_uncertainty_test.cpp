// The information reduction factor for measurement origin uncertainty
// against independent computations: a Cartesian quadrature of the same
// integral (not the radial form under test), and a Monte Carlo estimate of
// the Fisher information E[score^2] of the clutter-plus-target density it
// claims to be.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "infosched/errors.hpp"
#include "infosched/metrics/origin_uncertainty.hpp"

namespace infosched {
namespace {

double phi1(double u) { return std::exp(-0.5 * u * u) / std::sqrt(2.0 * std::numbers::pi); }

TEST(OriginUncertainty, IsExactlyOneWithoutFalseAlarms) {
  for (int d = 1; d <= 4; ++d) EXPECT_EQ(detection_information_fraction(0.0, d), 1.0);
}

TEST(OriginUncertainty, TendsToOneAsFalseAlarmsVanish) {
  // The radial quadrature itself at c -> 0 reproduces E|u|^2 / d = 1.
  for (int d = 1; d <= 4; ++d) EXPECT_NEAR(detection_information_fraction(1e-300, d), 1.0, 1e-9);
}

TEST(OriginUncertainty, MatchesACartesianQuadratureIn1DAnd2D) {
  for (double c : {1e-3, 0.02, 0.3, 5.0}) {
    // 1-D: trapezoid on a fine grid over [-14, 14].
    const double h = 1e-3;
    double one = 0.0;
    for (double u = -14.0; u <= 14.0; u += h) one += u * u * phi1(u) * phi1(u) / (phi1(u) + c) * h;
    EXPECT_NEAR(detection_information_fraction(c, 1), one, 1e-7) << "c = " << c;
    // 2-D: the u1^2 moment on a square grid (q is per coordinate).
    const double h2 = 0.02;
    double two = 0.0;
    for (double u1 = -12.0; u1 <= 12.0; u1 += h2) {
      for (double u2 = -12.0; u2 <= 12.0; u2 += h2) {
        const double phi = phi1(u1) * phi1(u2);
        two += u1 * u1 * phi * phi / (phi + c) * h2 * h2;
      }
    }
    EXPECT_NEAR(detection_information_fraction(c, 2), two, 1e-6) << "c = " << c;
  }
}

TEST(OriginUncertainty, IsTheFisherInformationOfTheClutterPlusTargetDensity) {
  // One measurement on [-W, W]: a false alarm (uniform) with probability
  // beta, else the target's N(theta, 1). The Fisher information about theta,
  // E[(d log p / d theta)^2], is (1 - beta) q(c) with
  // c = beta / ((1 - beta) 2W): per detection, the fraction q.
  const double w = 12.0;
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> uniform(-w, w);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::bernoulli_distribution is_clutter(0.0);
  for (double beta : {0.3, 0.8}) {
    is_clutter = std::bernoulli_distribution(beta);
    const int n = 400000;
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
      const double z = is_clutter(rng) ? uniform(rng) : normal(rng);
      const double p = beta / (2.0 * w) + (1.0 - beta) * phi1(z);
      const double score = (1.0 - beta) * z * phi1(z) / p;
      sum += score * score;
      sum2 += score * score * score * score;
    }
    const double mean = sum / n;
    const double se = std::sqrt((sum2 / n - mean * mean) / n);
    const double c = beta / ((1.0 - beta) * 2.0 * w);
    const double expected = (1.0 - beta) * detection_information_fraction(c, 1);
    EXPECT_NEAR(mean, expected, 4.5 * se) << "beta = " << beta;
    EXPECT_LT(expected, (1.0 - beta) * 0.97);  // the false alarms do cost information
  }
}

TEST(OriginUncertainty, FallsAsFalseAlarmsCrowdTheDetections) {
  double last = 1.0;
  for (double c : {1e-4, 1e-3, 1e-2, 0.1, 1.0, 10.0}) {
    const double q = detection_information_fraction(c, 1);
    EXPECT_LT(q, last);
    EXPECT_GT(q, 0.0);
    last = q;
  }
  EXPECT_LT(last, 0.05);
}

TEST(OriginUncertainty, RefusesBadInput) {
  EXPECT_THROW(detection_information_fraction(-1.0, 1), ParameterError);
  EXPECT_THROW(detection_information_fraction(std::nan(""), 1), ParameterError);
  EXPECT_THROW(detection_information_fraction(0.1, 0), ParameterError);
}

}  // namespace
}  // namespace infosched
