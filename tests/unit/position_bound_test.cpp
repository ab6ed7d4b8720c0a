// The Cramer-Rao bound against independent computations: the Kalman
// covariance in the linear-Gaussian case (where the bound is attained), a
// covariance-form recursion with finite-difference Jacobians for bearings,
// P_D < 1 as the information reduction factor, and where the recursion starts
// (the tracker's initial tracks, else the birth density, else nowhere).

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <numbers>

#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/metrics/aggregate.hpp"
#include "infosched/metrics/origin_uncertainty.hpp"
#include "infosched/metrics/position_bound.hpp"
#include "infosched/metrics/score.hpp"
#include "infosched/model/constant_velocity.hpp"
#include "support/bearing_sensor.hpp"

namespace infosched {
namespace {

using conformance::LinearPositionSensor;

// Covariance-form recursion, written independently of the information form
// under test: Joseph update with the Jacobian by central differences of h.
class CovarianceRecursion {
 public:
  CovarianceRecursion(StateMatrix p0, double t0, double q) : p_(std::move(p0)), t_(t0), q_(q) {}

  StateMatrix predicted(double t) const {
    const StateMatrix f = cv_transition(t - t_);
    return f * p_ * f.transpose() + cv_process_noise(q_, t - t_);
  }
  void update(const SensorModel& sensor, const StateVector& x, const PlatformPose& pose, double t, double pd) {
    const StateMatrix pred = predicted(t);
    const int d = sensor.measurement_dimension();
    Eigen::MatrixXd h(d, 4);
    for (int c = 0; c < 4; ++c) {
      const double step = 1e-6 * std::max(1.0, std::abs(x[c]));
      StateVector up = x, down = x;
      up[c] += step;
      down[c] -= step;
      h.col(c) = sensor.residual(sensor.measure(up, pose, {}), sensor.measure(down, pose, {})) / (2.0 * step);
    }
    // P_D as the information reduction factor: the noise covariance over P_D.
    const Eigen::MatrixXd r = sensor.noise_covariance(x, pose, {}) / pd;
    const Eigen::MatrixXd s = h * pred * h.transpose() + r;
    const Eigen::MatrixXd k = pred * h.transpose() * s.inverse();
    const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(4, 4) - k * h;
    p_ = a * pred * a.transpose() + k * r * k.transpose();
    t_ = t;
  }
  double position_trace(double t) const {
    const StateMatrix p = predicted(t);
    return p(kX, kX) + p(kY, kY);
  }

 private:
  StateMatrix p_;
  double t_;
  double q_;
};

Scenario one_target(const StateVector& x0, double q, std::shared_ptr<const SensorModel> sensor) {
  Scenario s;
  s.duration_s = 10;
  TargetSpec t;
  t.initial_state = x0;
  t.process_noise_q = q;
  s.targets.push_back({"T", t});
  s.platforms.push_back({"P", PlatformMotion::fixed_at({0, 0}), {{"s", std::move(sensor), 0.0, {}}}});
  return s;
}

GaussianMixture gaussian_track(const StateVector& mean, const StateMatrix& covariance) {
  GaussianComponent c;
  c.weight = 1.0;
  c.mean = mean;
  c.covariance = covariance;
  return GaussianMixture({c});
}

// Checks the bound at each probe time against the independent recursion fed
// the same pulses, from `p0` at `t0`.
void expect_recursion(const Scenario& s, const Truth& truth, const std::vector<PulseRecord>& pulses,
                      const std::vector<double>& times, const std::vector<std::vector<double>>& bound,
                      CovarianceRecursion reference, double pd, double rel_tol) {
  std::size_t k = 0;
  for (const PulseRecord& pulse : pulses) {
    for (; k < times.size() && times[k] < pulse.time_s; ++k) {
      EXPECT_NEAR(bound[k][0], reference.position_trace(times[k]), rel_tol * reference.position_trace(times[k]))
          << "at t = " << times[k];
    }
    const StateVector x = truth.targets()[0].state(pulse.time_s);
    reference.update(*s.platforms[0].sensors[0].model, x, pulse.pose, pulse.time_s, pd);
  }
  for (; k < times.size(); ++k) {
    EXPECT_NEAR(bound[k][0], reference.position_trace(times[k]), rel_tol * reference.position_trace(times[k]))
        << "at t = " << times[k];
  }
}

TEST(PositionBound, EqualsTheKalmanCovarianceFromTheBirthDensityForALinearSensor) {
  StateVector x0;
  x0 << 0, 10, 0, -5;
  auto sensor = std::make_shared<LinearPositionSensor>(20.0);
  const Scenario s = one_target(x0, 0.5, sensor);
  const Truth truth(s, 1, 0);
  std::vector<PulseRecord> pulses;
  for (double time = 0.5; time < 10; time += 1.5) pulses.push_back({time, 0, 0, 0, {}, {}, true});
  TrackerOptions tracker;
  tracker.model.birth.velocity_std_mps = 30;
  const std::vector<double> times{0.0, 3.0, 6.2, 9.9};
  const auto bound = position_bound_mse(s, truth, pulses, times, tracker);
  EXPECT_TRUE(std::isnan(bound[0][0]));  // before the first pulse
  // The recursion starts at the first pulse from the birth density's covariance.
  MeasurementVector z0(2);
  z0 << truth.targets()[0].state(0.5)[kX], truth.targets()[0].state(0.5)[kY];
  const StateMatrix p0 = sensor->birth_density(z0, {}, {}, tracker.model.birth).covariance();
  const std::vector<PulseRecord> after_first(pulses.begin() + 1, pulses.end());
  const std::vector<double> later(times.begin() + 1, times.end());
  std::vector<std::vector<double>> later_bound(bound.begin() + 1, bound.end());
  expect_recursion(s, truth, after_first, later, later_bound, CovarianceRecursion(p0, 0.5, 0.5), 1.0, 1e-6);
}

TEST(PositionBound, StartsFromTheTrackersInitialTrackInAUnitScaleScenario) {
  // The reported defect: birth off, an initial track given, everything on a
  // unit scale. The bound must start from that track at t = 0, and the unused
  // birth ranges (metres to kilometres by default) must not move it.
  StateVector x0;
  x0 << 0.1, 0.01, 0.2, -0.02;
  const double pd = 0.8;
  auto sensor = std::make_shared<LinearPositionSensor>(0.05, pd);
  const Scenario s = one_target(x0, 1e-4, sensor);
  const Truth truth(s, 3, 0);
  std::vector<PulseRecord> pulses;
  for (double time = 0.7; time < 10; time += 0.9) pulses.push_back({time, 0, 0, 0, {}, {}, true});
  StateMatrix p0 = StateMatrix::Zero();
  p0.diagonal() << 0.01, 1e-4, 0.02, 1e-4;
  TrackerOptions tracker;
  tracker.model.birth_rate_hz = 0.0;
  tracker.model.initial_tracks.push_back(gaussian_track(x0 + StateVector(0.05, 0.0, -0.05, 0.0), p0));
  const std::vector<double> times{0.0, 0.5, 2.0, 5.05, 9.5};
  const auto bound = position_bound_mse(s, truth, pulses, times, tracker);
  EXPECT_NEAR(bound[0][0], 0.03, 1e-12);  // the prior itself at t = 0
  expect_recursion(s, truth, pulses, times, bound, CovarianceRecursion(p0, 0.0, 1e-4), pd, 1e-9);
  EXPECT_LT(bound.back()[0], 2 * 0.05 * 0.05 / pd);  // ten pulses: below what one pulse gives

  tracker.model.birth.min_range_m = 5.0;
  tracker.model.birth.max_range_m = 50000.0;
  tracker.model.birth.velocity_std_mps = 1.0;
  EXPECT_EQ(position_bound_mse(s, truth, pulses, times, tracker), bound);

  // Birth off and no initial track: the tracker can never start the target.
  tracker.model.initial_tracks.clear();
  for (const auto& row : position_bound_mse(s, truth, pulses, times, tracker)) EXPECT_TRUE(std::isnan(row[0]));
}

TEST(PositionBound, MatchesInitialTracksToTheNearestTargetsOneToOne) {
  Scenario s;
  for (double x : {0.0, 1000.0, 2000.0}) {
    TargetSpec t;
    t.initial_state << x, 0, 0, 0;
    t.process_noise_q = 0.0;
    s.targets.push_back({"T" + std::to_string(static_cast<int>(x)), t});
  }
  const Truth truth(s, 1, 0);
  TrackerOptions tracker;
  const StateMatrix p = StateMatrix::Identity() * 100.0;
  tracker.model.initial_tracks.push_back(gaussian_track(StateVector(1990, 0, 5, 0), p));
  tracker.model.initial_tracks.push_back(gaussian_track(StateVector(20, 0, 0, 0), p));
  tracker.model.initial_tracks.push_back(gaussian_track(StateVector(30, 0, 0, 0), p));     // second nearest to T0
  tracker.model.initial_tracks.push_back(gaussian_track(StateVector(-9000, 0, 0, 0), p));  // left over: none
  const std::vector<int> matched = match_initial_tracks(truth, tracker);
  EXPECT_EQ(matched, (std::vector<int>{2, 0, 1, -1}));
}

// Nine pulses to an observer that zigzags away from the origin.
std::vector<PulseRecord> zigzag_observer_pulses() {
  std::vector<PulseRecord> pulses;
  for (int i = 0; i < 9; ++i) {
    PulseRecord pulse{0.5 + 1.1 * i, 0, 0, 0, {}, {}, true};
    pulse.pose.position = {40.0 * i, -25.0 * i * (i % 2 ? 1 : -1)};
    pulse.pose.time_s = pulse.time_s;
    pulses.push_back(pulse);
  }
  return pulses;
}

// A tracker whose one initial track is N(x0, p0).
TrackerOptions tracker_starting_at(const StateVector& x0, const StateMatrix& p0) {
  TrackerOptions tracker;
  tracker.model.initial_tracks.push_back(gaussian_track(x0, p0));
  return tracker;
}

// 500 m in position, 10 m/s in velocity.
StateMatrix wide_prior() {
  StateMatrix p0 = StateMatrix::Zero();
  p0.diagonal() << 500.0 * 500.0, 100.0, 500.0 * 500.0, 100.0;
  return p0;
}

// The zigzag case: its pulses, prior and probe times, and the bound they give
// for a target starting at x0.
struct ZigzagCase {
  std::vector<PulseRecord> pulses = zigzag_observer_pulses();
  StateMatrix p0 = wide_prior();
  std::vector<double> times{0.0, 1.0, 4.0, 7.3, 10.0};
  std::vector<std::vector<double>> bound_for(const Scenario& s, const Truth& truth, const StateVector& x0) const {
    return position_bound_mse(s, truth, pulses, times, tracker_starting_at(x0, p0));
  }
};

TEST(PositionBound, BearingsOnlyMatchesACovarianceRecursionWithNumericJacobians) {
  // A moving observer (each pulse's own pose) and P_D < 1.
  StateVector x0;
  x0 << 3000, -5, 4000, 2;
  const double pd = 0.6;
  auto sensor = std::make_shared<test::BearingSensor>(0.01, pd);
  const Scenario s = one_target(x0, 0.05, sensor);
  const Truth truth(s, 5, 0);
  const ZigzagCase c;
  const auto bound = c.bound_for(s, truth, x0);
  // Central differences carry relative error ~1e-9 into the Jacobian; the
  // recursion over 9 updates keeps it well below 1e-5.
  expect_recursion(s, truth, c.pulses, c.times, bound, CovarianceRecursion(c.p0, 0.0, 0.05), pd, 1e-5);
  EXPECT_LT(bound.back()[0], 0.5 * bound.front()[0]);  // the bearings did inform
}

TEST(PositionBound, FalseAlarmsReduceEachDetectionsInformationByTheOriginFactor) {
  // The bearings case above with 0.4 false alarms per second at the
  // receiver: each pulse's information is P_D q, q the origin-uncertainty
  // factor for c = rate * sigma * period / (2 pi P_D).
  StateVector x0;
  x0 << 3000, -5, 4000, 2;
  const double pd = 0.7, sigma = 0.02, rate = 0.4;
  auto sensor = std::make_shared<test::BearingSensor>(sigma, pd);
  Scenario s = one_target(x0, 0.05, sensor);
  s.platforms[0].sensors[0].false_alarm_rate_hz = rate;
  const double period = s.targets[0].spec.scan_period_s;
  const Truth truth(s, 5, 0);
  const ZigzagCase c;
  const auto bound = c.bound_for(s, truth, x0);
  const double q = detection_information_fraction(rate * sigma * period / (2.0 * std::numbers::pi * pd), 1);
  EXPECT_LT(q, 0.99);
  expect_recursion(s, truth, c.pulses, c.times, bound, CovarianceRecursion(c.p0, 0.0, 0.05), pd * q, 1e-5);

  s.platforms[0].sensors[0].false_alarm_rate_hz = 0.0;
  const auto clear = c.bound_for(s, truth, x0);
  EXPECT_GT(bound.back()[0], clear.back()[0]);  // false alarms raise the bound

  // A fixed-rate receiver: the pulse period is the arrival model's.
  s.platforms[0].sensors[0].false_alarm_rate_hz = rate;
  s.platforms[0].sensors[0].arrival.fixed_rate = true;
  s.platforms[0].sensors[0].arrival.period_s = 0.5;
  const auto fixed = c.bound_for(s, truth, x0);
  const double q_fixed = detection_information_fraction(rate * sigma * 0.5 / (2.0 * std::numbers::pi * pd), 1);
  expect_recursion(s, truth, c.pulses, c.times, fixed, CovarianceRecursion(c.p0, 0.0, 0.05), pd * q_fixed, 1e-5);
}

TEST(PositionBound, ATrackerReadingPulseTimesSetsFalseAlarmsAsideAtBearingReceivers) {
  // The case above with a sensor that declares its bearing: with scan_timing
  // on, the tracker tells a pulse from false alarms at other times, and the
  // bound is the clutter-free one; with it off, the origin factor applies;
  // at a fixed-rate receiver (sampling times say nothing of the beam) it
  // applies whatever scan_timing says.
  StateVector x0;
  x0 << 3000, -5, 4000, 2;
  const double pd = 0.7, sigma = 0.02, rate = 0.4;
  auto sensor = std::make_shared<test::BearingSensor>(sigma, pd, /*declares_geometry=*/true);
  Scenario s = one_target(x0, 0.05, sensor);
  const double period = s.targets[0].spec.scan_period_s;
  const Truth truth(s, 5, 0);
  const ZigzagCase c;
  const auto with = [&](bool timing) {
    TrackerOptions tracker = tracker_starting_at(x0, c.p0);
    tracker.scan_timing.enabled = timing;
    return position_bound_mse(s, truth, c.pulses, c.times, tracker);
  };
  const auto clear = with(true);
  s.platforms[0].sensors[0].false_alarm_rate_hz = rate;
  EXPECT_EQ(with(true), clear);
  const double q = detection_information_fraction(rate * sigma * period / (2.0 * std::numbers::pi * pd), 1);
  expect_recursion(s, truth, c.pulses, c.times, with(false), CovarianceRecursion(c.p0, 0.0, 0.05), pd * q, 1e-5);
  s.platforms[0].sensors[0].arrival.fixed_rate = true;
  s.platforms[0].sensors[0].arrival.period_s = 0.5;
  const double q_fixed = detection_information_fraction(rate * sigma * 0.5 / (2.0 * std::numbers::pi * pd), 1);
  expect_recursion(s, truth, c.pulses, c.times, with(true), CovarianceRecursion(c.p0, 0.0, 0.05), pd * q_fixed, 1e-5);
}

TEST(PositionBound, PairedRatioUsesOnlyTargetsWithBothAnEstimateAndABound) {
  // Two targets: T0 tracked (error 4 m^2, bound 5 m^2); T1 just born, not yet
  // reported (bound 400 m^2, no estimate). Over present targets the bound is
  // inflated by T1; paired, RMS/bound is sqrt(4/5).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PolicyEvaluation run;
  BinMetrics b;
  b.target_squared_error_m2 = {4.0, nan};
  b.squared_error_m2 = 4.0;
  b.assigned = 1;
  run.bins.assign(2, b);
  add_position_bound({{5.0, 400.0}, {5.0, nan}}, run.bins);
  EXPECT_EQ(run.bins[0].bound_count, 2);
  EXPECT_EQ(run.bins[0].paired_count, 1);
  EXPECT_DOUBLE_EQ(run.bins[0].paired_bound_m2, 5.0);
  EXPECT_DOUBLE_EQ(run.bins[1].paired_squared_error_m2, 4.0);
  const PolicySummary s = summarise("p", {0.0, 1.0}, {&run});
  EXPECT_DOUBLE_EQ(s.rms_over_pcrlb_paired, std::sqrt(4.0 / 5.0));
  EXPECT_GT(s.pcrlb_position_m, std::sqrt(5.0));  // the unpaired bound sees T1
}

}  // namespace
}  // namespace infosched
