// Gating: the first-order detection likelihood against a hand computation,
// its refusals, and the tracker with and without the gate on a cluttered
// bearings scenario (the gate may only spare updates whose children the
// hypothesis ratio drops anyway, so the hypotheses must not change).

#include "infosched/tracking/association_gate.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/sensing/measurement.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"
#include "support/bearing_sensor.hpp"

namespace infosched {
namespace {

GaussianComponent component(double weight, double x, double y, double position_var) {
  GaussianComponent c;
  c.weight = weight;
  c.mean << x, 1.0, y, -2.0;
  c.covariance = StateMatrix::Identity() * 4.0;
  c.covariance(kX, kX) = position_var;
  c.covariance(kY, kY) = 2.0 * position_var;
  c.covariance(kX, kY) = c.covariance(kY, kX) = 0.3 * position_var;
  return c;
}

TEST(AssociationGate, EqualsTheMixtureLikelihoodOfALinearSensor) {
  const double sigma = 10.0, pd = 0.8;
  const conformance::LinearPositionSensor sensor(sigma, pd);
  const GaussianMixture mixture({component(0.3, 100, -40, 50), component(0.7, 130, -10, 80)});
  MeasurementVector z(2);
  z << 112, -31;
  const auto gated = linearised_log_detection(mixture, z, sensor, PlatformPose{}, SensorSetting{}, 1e9);
  ASSERT_TRUE(gated.has_value());
  double expected = 0.0;
  for (const auto& c : mixture.components()) {
    const Eigen::Matrix2d s =
        c.covariance(Eigen::seqN(0, 2, 2), Eigen::seqN(0, 2, 2)) + Eigen::Matrix2d::Identity() * sigma * sigma;
    const Eigen::Vector2d nu(z[0] - c.mean[kX], z[1] - c.mean[kY]);
    expected += c.weight * pd * std::exp(-0.5 * nu.dot(s.inverse() * nu)) / (2 * kPi * std::sqrt(s.determinant()));
  }
  EXPECT_NEAR(*gated, std::log(expected), 1e-12);
}

TEST(AssociationGate, RefusesAComponentTooWideToLinearise) {
  const conformance::LinearPositionSensor sensor(10.0);
  // Spread tr(R^-1 H P H') = (50 + 100) / 100 = 1.5 for the first component,
  // (4000 + 8000) / 100 = 120 for the second.
  const GaussianMixture narrow({component(1.0, 0, 0, 50)});
  const GaussianMixture mixed({component(0.5, 0, 0, 50), component(0.5, 0, 0, 4000)});
  const MeasurementVector z = MeasurementVector::Zero(2);
  EXPECT_TRUE(linearised_log_detection(narrow, z, sensor, PlatformPose{}, SensorSetting{}, 3.0).has_value());
  EXPECT_FALSE(linearised_log_detection(mixed, z, sensor, PlatformPose{}, SensorSetting{}, 3.0).has_value());
}

TEST(AssociationGate, TheTrackerKeepsTheSameHypothesesWithFewerUpdates) {
  // Two known targets far apart in bearing, two bearings receivers, and false
  // alarms at 0.5 per second per receiver.
  const double sigma = 1.0 * kPi / 180.0, clutter_rate = 0.5;
  const test::BearingSensor sensor(sigma, 0.9);
  const std::array<StateVector, 2> targets = {StateVector(1500, 3, 2500, -2), StateVector(-1800, -4, 1200, 5)};
  const std::array<Vector2, 2> receivers = {Vector2(0, 0), Vector2(600, -900)};
  TrackerOptions options;
  options.model.birth_rate_hz = 0.0;
  options.budgets.max_hypotheses = 30;
  for (const auto& x : targets) {
    GaussianComponent c;
    c.weight = 1.0;
    c.mean = x + StateVector(30, 0, -20, 0);
    c.covariance = StateMatrix::Identity() * 25.0;
    c.covariance(kX, kX) = c.covariance(kY, kY) = 900.0;
    options.model.initial_tracks.push_back(GaussianMixture({c}));
  }
  TrackerOptions ungated_options = options;
  ungated_options.association.gate_margin = 0.0;
  MultiBernoulliMixtureTracker gated(options), ungated(ungated_options);
  RandomGenerator rng(17);
  std::uniform_real_distribution<double> uniform(-kPi, kPi);
  for (int k = 1; k <= 120; ++k) {
    Measurement m;
    m.time_s = 0.5 * k;
    m.platform = k % 2;
    m.pose.position = receivers[static_cast<std::size_t>(m.platform)];
    m.pose.time_s = m.time_s;
    const int origin = k % 5;  // 0, 1: a target; otherwise a false alarm
    if (origin < 2) {
      const StateVector& x0 = targets[static_cast<std::size_t>(origin)];
      const StateVector x(x0[kX] + x0[kVx] * m.time_s, x0[kVx], x0[kY] + x0[kVy] * m.time_s, x0[kVy]);
      m.value = sensor.sample(x, m.pose, SensorSetting{}, rng);
    } else {
      m.value = MeasurementVector::Constant(1, uniform(rng));
    }
    gated.update(m, sensor, clutter_rate);
    ungated.update(m, sensor, clutter_rate);
  }
  EXPECT_GT(gated.counts().gated_updates, 100);
  EXPECT_EQ(ungated.counts().gated_updates, 0);
  ASSERT_EQ(gated.hypotheses().size(), ungated.hypotheses().size());
  for (std::size_t h = 0; h < gated.hypotheses().size(); ++h) {
    const Hypothesis& a = gated.hypotheses()[h];
    const Hypothesis& b = ungated.hypotheses()[h];
    EXPECT_NEAR(a.log_weight, b.log_weight, 1e-9) << "hypothesis " << h;
    ASSERT_EQ(a.tracks.size(), b.tracks.size());
    for (std::size_t i = 0; i < a.tracks.size(); ++i) {
      EXPECT_NEAR(a.tracks[i]->existence, b.tracks[i]->existence, 1e-9);
      EXPECT_LT((a.tracks[i]->density.mean() - b.tracks[i]->density.mean()).norm(), 1e-6);
    }
  }
  const auto estimates = gated.estimates(60.0);
  EXPECT_EQ(estimates.size(), 2u);
}

}  // namespace
}  // namespace infosched
