// The density of first detections of targets not yet detected
// (tracking/first_detection.hpp): its integral over the bearings, its value
// against a Monte Carlo of targets uniform in a cell, the receiver inside a
// cell, and what it does to a tracker's births (with the AOA plugin, which
// can start a track).

#include "infosched/tracking/first_detection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "infosched/conformance/load_plugin.hpp"
#include "infosched/math/gaussian.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"
#include "support/bearing_sensor.hpp"

namespace infosched {
namespace {

constexpr double kSigma = 0.01745;  // 1 deg
constexpr double kPd = 0.8;

UndetectedOptions one_cell(double x_min, double y_min, double side, double expected) {
  UndetectedOptions o;
  o.x_min_m = x_min;
  o.x_max_m = x_min + side;
  o.y_min_m = y_min;
  o.y_max_m = y_min + side;
  o.cell_m = side;
  o.expected_targets = expected;
  return o;
}

MeasurementVector bearing(double z) {
  MeasurementVector v(1);
  v[0] = z;
  return v;
}

TEST(FirstDetection, IntegratesToTheExpectedDetectionsOverTheBearings) {
  // Two cells; the density's integral is sum lambda_c P_D whatever the
  // linearisation.
  UndetectedOptions o = one_cell(2000, -1000, 1000, 3.0);
  o.y_max_m = 1000;  // two cells of 1 km, 1.5 targets each
  const UndetectedDensity d(o, 100.0);
  ASSERT_EQ(d.cells(), 2u);
  const test::BearingSensor sensor(kSigma, kPd);
  double integral = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = -M_PI + (i + 0.5) * 2.0 * M_PI / n;
    integral += first_detection_density(d, 10.0, bearing(z), sensor, PlatformPose{}, SensorSetting{}) * 2.0 * M_PI / n;
  }
  EXPECT_NEAR(integral, 3.0 * kPd, 1e-6);
}

TEST(FirstDetection, MatchesTargetsUniformInASmallFarCell) {
  // A 200 m cell 5 km away spans 0.04 rad, about two noise deviations: the
  // Gaussian of the cell's spread is within a few percent of the uniform's
  // convolution with the noise (2% at the cell's centre line).
  const UndetectedDensity d(one_cell(4900, -100, 200, 0.6), 100.0);
  const test::BearingSensor sensor(kSigma, kPd);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(4900, 5100), y(-100, 100);
  for (const double z : {0.0, 0.015, -0.03}) {
    double sum = 0.0;
    const int n = 400000;
    for (int i = 0; i < n; ++i) {
      const double r = std::atan2(y(rng), x(rng)) - z;
      sum += std::exp(-0.5 * r * r / (kSigma * kSigma)) / (std::sqrt(2.0 * M_PI) * kSigma);
    }
    const double monte_carlo = 0.6 * kPd * sum / n;
    const double closed = first_detection_density(d, 10.0, bearing(z), sensor, PlatformPose{}, SensorSetting{});
    EXPECT_NEAR(closed / monte_carlo, 1.0, 0.05) << z;
  }
}

TEST(FirstDetection, AReceiverInsideACellSeesItUniformly) {
  const UndetectedDensity d(one_cell(-500, -500, 1000, 2.0), 100.0);  // the receiver at its centre
  const test::BearingSensor sensor(kSigma, kPd);
  EXPECT_NEAR(first_detection_density(d, 10.0, bearing(1.0), sensor, PlatformPose{}, SensorSetting{}),
              2.0 * kPd / (2.0 * M_PI), 1e-12);
}

// Two receivers 4 km apart; a target ahead of the first has a track along its
// bearing. A bearing from the second receiver crosses that track: with a
// small birth rate it is that track's, with a region full of targets not yet
// detected it is more likely a new target's.
TEST(FirstDetection, ARegionNotYetSearchedStartsTracksRatherThanFeedingOne) {
  const auto aoa = conformance::load_sensor_plugin(
      std::filesystem::path(INFOSCHED_BUILTIN_PLUGIN_DIR) / "infosched_sensor_aoa.so", "aoa");
  const SensorModel& sensor = *aoa;
  TrackerOptions o;
  o.model.birth_rate_hz = 0.002;
  o.model.birth.max_range_m = 6000;
  const auto new_tracks_after_second = [&](bool births) {
    TrackerOptions with = o;
    with.undetected = one_cell(-1000, 0, 6000, 20.0);
    with.undetected.cell_m = 500;
    with.undetected.births = births;
    MultiBernoulliMixtureTracker tracker(with);
    Measurement first;
    first.platform = 0;
    first.pose.position = Vector2(0, 0);
    first.value = bearing(M_PI / 2);  // north
    tracker.update(first, sensor, 0.0);
    Measurement second = first;
    second.platform = 1;
    second.time_s = 0.5;
    second.pose.position = Vector2(4000, 0);
    second.value = bearing(3 * M_PI / 4);  // north-west, across the first track at about 4 km
    tracker.update(second, sensor, 0.0);
    return tracker.hypotheses().front().tracks.size();
  };
  EXPECT_EQ(new_tracks_after_second(false), 1u);
  EXPECT_EQ(new_tracks_after_second(true), 2u);
}

}  // namespace
}  // namespace infosched
