// The tracker's building blocks against independent computations: the UKF
// against the exact Kalman filter, the birth formulas, hypothesis
// probabilities by hand (the Cramer-Rao bound: position_bound_test).

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/math/gaussian.hpp"
#include "infosched/metrics/assignment.hpp"
#include "infosched/metrics/score.hpp"
#include "infosched/model/constant_velocity.hpp"
#include "infosched/sensing/range_parameterisation.hpp"
#include "infosched/sensing/ukf_update.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"
#include "infosched/tracking/silent_interval.hpp"

namespace infosched {
namespace {

using conformance::LinearPositionSensor;

GaussianComponent test_component() {
  GaussianComponent c;
  c.mean << 100, 5, -40, 2;
  c.covariance << 400, 20, 10, 0, 20, 25, 0, 1, 10, 0, 900, 15, 0, 1, 15, 16;
  return c;
}

TEST(UkfUpdate, EqualsTheKalmanFilterForALinearMeasurement) {
  const LinearPositionSensor sensor(12.0);
  const UnscentedTransform ut;
  const GaussianComponent prior = test_component();
  MeasurementVector z(2);
  z << 110, -20;
  const UkfUpdate u = ukf_update(prior, z, sensor, PlatformPose{}, SensorSetting{}, ut);
  // Exact Kalman filter.
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h(0, kX) = h(1, kY) = 1.0;
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * 144.0;
  const Eigen::Matrix2d s = h * prior.covariance * h.transpose() + r;
  const Eigen::Matrix<double, 4, 2> k = prior.covariance * h.transpose() * s.inverse();
  const Eigen::Vector2d innovation = z - h * prior.mean;
  const StateVector mean = prior.mean + k * innovation;
  const StateMatrix cov = (StateMatrix::Identity() - k * h) * prior.covariance;
  EXPECT_LT((u.posterior.mean - mean).norm(), 1e-9);
  EXPECT_LT((u.posterior.covariance - cov).norm(), 1e-8);
  const double log_likelihood = -0.5 * innovation.dot(s.inverse() * innovation) -
                                0.5 * std::log(s.determinant()) - std::log(2 * kPi);
  EXPECT_NEAR(u.log_likelihood, log_likelihood, 1e-10);
}

TEST(PredictComponent, UsesTheCvModel) {
  const GaussianComponent c = test_component();
  const GaussianComponent p = predict_component(c, 0.7, 2.5);
  const StateMatrix f = cv_transition(2.5);
  EXPECT_LT((p.mean - f * c.mean).norm(), 1e-12);
  EXPECT_LT((p.covariance - (f * c.covariance * f.transpose() + cv_process_noise(0.7, 2.5))).norm(), 1e-9);
}

TEST(RangeParameterisation, FollowsTheSpecFormulas) {
  BirthOptions o;
  o.components = 4;
  o.min_range_m = 100;
  o.max_range_m = 1600;
  const auto r = range_parameterisation(o);
  ASSERT_EQ(r.size(), 4u);
  // rho = 16^(1/4) = 2: centres 150, 300, 600, 1200; C_r = 2 (2-1) / (3 sqrt 12).
  const double cv = 2.0 / (3.0 * std::sqrt(12.0));
  const double centres[] = {150, 300, 600, 1200};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(r[i].range_m, centres[i], 1e-9);
    EXPECT_NEAR(r[i].range_std_m, cv * centres[i], 1e-9);
  }
  // Each component's std is that of a uniform spread over its interval
  // [r_min rho^(i-1), r_min rho^i]: width / sqrt(12).
  EXPECT_NEAR(r[1].range_std_m, (400.0 - 200.0) / std::sqrt(12.0), 1e-9);
}

TEST(MultiBernoulliMixtureTracker, HypothesisProbabilitiesAndExistenceMatchAHandComputation) {
  // Two measurements at t = 0 from a linear position sensor with false alarms.
  const double sigma = 10.0, beta = 0.01, lambda = 0.2, pulse_rate = 0.5;
  const LinearPositionSensor sensor(sigma);
  TrackerOptions o;
  o.model.birth_rate_hz = beta;
  o.model.pulse_rate_hz = pulse_rate;
  o.budgets.max_hypotheses = 100;
  o.budgets.hypothesis_ratio = 0.0;
  o.budgets.component_prune_weight = 0.0;
  // The first track is tentative (TentativeTrack tests "marginal").
  o.association.tentative = AssociationUpdate::kBranch;
  MultiBernoulliMixtureTracker tracker(o);
  Measurement m1;
  m1.value = MeasurementVector::Zero(2);
  tracker.update(m1, sensor, lambda);
  // One child: a new target or a false alarm, as a track of existence
  // beta / (beta + lambda).
  const double r1 = beta / (beta + lambda);
  ASSERT_EQ(tracker.hypotheses().size(), 1u);
  ASSERT_EQ(tracker.hypotheses()[0].tracks.size(), 1u);
  EXPECT_NEAR(tracker.hypotheses()[0].tracks[0]->existence, r1, 1e-15);
  EXPECT_TRUE(tracker.estimates(0.0).empty());  // below the report threshold

  Measurement m2 = m1;
  m2.value << 15.0, 0.0;
  tracker.update(m2, sensor, lambda);
  // Children: m2 from the first track, r1 x pulse rate x N(m2; m1, 2 sigma^2 I),
  // after which it exists; or m2 unexplained, (beta + lambda) / V, with a
  // second track of existence r1.
  const double volume = sensor.measurement_space(PlatformPose{}, SensorSetting{}).volume();
  const Matrix2 s = Matrix2::Identity() * 2.0 * sigma * sigma;
  const double from_track = r1 * pulse_rate * std::exp(log_normal_density(Vector2(15.0, 0.0), s));
  const double unexplained = (beta + lambda) / volume;
  ASSERT_EQ(tracker.hypotheses().size(), 2u);
  const double p_track = from_track / (from_track + unexplained);
  const auto& hyps = tracker.hypotheses();
  const Hypothesis& assoc = hyps[0].tracks.size() == 1 ? hyps[0] : hyps[1];
  const Hypothesis& other = hyps[0].tracks.size() == 1 ? hyps[1] : hyps[0];
  EXPECT_NEAR(std::exp(assoc.log_weight), p_track, 1e-12);
  EXPECT_NEAR(std::exp(other.log_weight), 1.0 - p_track, 1e-12);
  EXPECT_DOUBLE_EQ(assoc.tracks[0]->existence, 1.0);
  ASSERT_EQ(other.tracks.size(), 2u);
  EXPECT_NEAR(other.tracks[0]->existence, r1, 1e-15);
  EXPECT_NEAR(other.tracks[1]->existence, r1, 1e-15);
}

TEST(MultiBernoulliMixtureTracker, ASilentIntervalLowersExistenceAndWeighsHypotheses) {
  // A track detected at t = 0 by one receiver (P_D = 1, pulse rate 0.5) and
  // silent until t = 4: its existence follows silent_interval.
  const LinearPositionSensor sensor(10.0);
  // The hypothesis ratio drops the far measurement's association to the track.
  TrackerOptions o;
  o.model.birth_rate_hz = 1.0;
  o.model.pulse_rate_hz = 0.5;
  o.model.target_lifetime_s = 20.0;
  o.budgets.hypothesis_ratio = 1e-6;
  o.budgets.death_after_s = 100.0;
  MultiBernoulliMixtureTracker tracker(o);
  Measurement m;
  m.value = MeasurementVector::Zero(2);
  tracker.update(m, sensor, 0.0);  // no clutter: the track exists
  ASSERT_EQ(tracker.estimates(0.0).size(), 1u);
  EXPECT_DOUBLE_EQ(tracker.estimates(0.0)[0].existence, 1.0);
  const double r = std::exp(-(0.05 + 0.5) * 4.0) /
                   (std::exp(-(0.05 + 0.5) * 4.0) + 0.05 / 0.55 * (1.0 - std::exp(-0.55 * 4.0)));
  const auto later = tracker.estimates(4.0);
  ASSERT_EQ(later.size(), r >= 0.5 ? 1u : 0u);
  m.time_s = 4.0;
  m.value << 3000.0, 3000.0;  // far away: a new target
  tracker.update(m, sensor, 0.0);
  ASSERT_EQ(tracker.hypotheses().size(), 1u);
  ASSERT_EQ(tracker.hypotheses()[0].tracks.size(), 2u);
  EXPECT_NEAR(tracker.hypotheses()[0].tracks[0]->existence, r, 1e-12);
}

TEST(MultiBernoulliMixtureTracker, AReportedCovarianceCountsTheAssociationUncertainty) {
  // Two measurements d apart: the first track either took the second
  // (one hypothesis) or did not (another, with a second track). Its reported
  // mean is the best hypothesis'; its covariance is that mean's expected
  // squared error over both, sum_h w_h (P_h + d_h d_h') / sum_h w_h with
  // w_h = P(h) e_h and d_h the offset of hypothesis h's mean.
  const LinearPositionSensor sensor(10.0);
  TrackerOptions o;
  o.model.birth_rate_hz = 0.3;
  o.budgets.max_hypotheses = 10;
  o.budgets.hypothesis_ratio = 0.0;
  MultiBernoulliMixtureTracker tracker(o);
  Measurement m;
  m.value = MeasurementVector::Zero(2);
  tracker.update(m, sensor, 0.01);
  // At the distance d where the track explains the second as well as a new
  // target or false alarm does: r pulse_rate N(d; 0, 2 sigma^2) = (beta + lambda) / V.
  const double volume = sensor.measurement_space(PlatformPose{}, SensorSetting{}).volume();
  const double r = 0.3 / 0.31, variance = 2.0 * 100.0;
  const double d =
      std::sqrt(-2.0 * variance * std::log(0.31 / volume * 2.0 * kPi * variance / (r * o.model.pulse_rate_hz)));
  m.value << d, 0.0;
  tracker.update(m, sensor, 0.01);
  ASSERT_EQ(tracker.hypotheses().size(), 2u);
  ASSERT_NEAR(std::exp(tracker.hypotheses()[1].log_weight), 0.5, 1e-6);
  const Hypothesis& best = tracker.hypotheses()[0];
  const int id = best.tracks[0]->id;
  const StateVector mean = best.tracks[0]->density.mean();
  StateMatrix expected = StateMatrix::Zero();
  double total = 0.0;
  for (const Hypothesis& h : tracker.hypotheses()) {
    for (const auto& t : h.tracks) {
      if (t->id != id) continue;
      const double w = std::exp(h.log_weight) * t->existence;
      const StateVector d = t->density.mean() - mean;
      expected += w * (t->density.covariance() + d * d.transpose());
      total += w;
    }
  }
  expected /= total;
  const auto estimates = tracker.estimates(0.0);
  const auto reported = std::find_if(estimates.begin(), estimates.end(), [&](const auto& e) { return e.id == id; });
  ASSERT_NE(reported, estimates.end());
  EXPECT_LT((reported->mean - mean).norm(), 1e-12);
  EXPECT_LT((reported->covariance - expected).norm(), 1e-9 * expected.norm());
  // The two hypotheses' means differ by d / 2 in x, with probability 1/2
  // each: far more than the best hypothesis' own position spread says.
  EXPECT_GT(reported->covariance(kX, kX), best.tracks[0]->density.covariance()(kX, kX) + 0.2 * d * d / 4.0);
}

TEST(MultiBernoulliMixtureTracker, KeepsTheBestKAndDropsUnlikelyHypotheses) {
  const LinearPositionSensor sensor(10.0);
  TrackerOptions o;
  o.budgets.max_hypotheses = 3;
  o.budgets.hypothesis_ratio = 0.05;
  MultiBernoulliMixtureTracker tracker(o);
  Measurement m;
  m.value = MeasurementVector::Zero(2);
  for (int k = 0; k < 5; ++k) {
    m.time_s = k;
    tracker.update(m, sensor, 0.5);
    ASSERT_LE(tracker.hypotheses().size(), 3u);
    double total = 0;
    for (const auto& h : tracker.hypotheses()) {
      total += std::exp(h.log_weight);
      EXPECT_GE(h.log_weight, tracker.hypotheses().front().log_weight + std::log(0.05) - 1e-12);
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
  }
}

TEST(MultiBernoulliMixtureTracker, TracksDieWhenUnobserved) {
  const LinearPositionSensor sensor(10.0);
  TrackerOptions o;
  o.budgets.death_after_s = 5.0;
  MultiBernoulliMixtureTracker tracker(o);
  Measurement m;
  m.value = MeasurementVector::Zero(2);
  tracker.update(m, sensor, 0.0);
  EXPECT_EQ(tracker.estimates(1.0).size(), 1u);
  m.time_s = 10.0;
  m.value << 5000.0, 5000.0;  // far away: a new target; the first has died
  tracker.update(m, sensor, 0.0);
  ASSERT_EQ(tracker.estimates(10.0).size(), 1u);
  EXPECT_NEAR(tracker.estimates(10.0)[0].mean[kX], 5000.0, 1e-6);
}

TEST(TrackerOptions, ExistenceAndBeliefSettingsAreValidated) {
  const auto problem = [](auto change) {
    TrackerOptions o;
    change(o);
    return o.validate();
  };
  EXPECT_EQ(problem([](TrackerOptions&) {}), "");
  EXPECT_NE(problem([](TrackerOptions& o) { o.model.target_lifetime_s = 0.0; }).find("target_lifetime_s"),
            std::string::npos);
  EXPECT_NE(
      problem([](TrackerOptions& o) { o.budgets.existence_prune_threshold = 0.0; }).find("existence_prune_threshold"),
      std::string::npos);
  EXPECT_NE(problem([](TrackerOptions& o) { o.existence_report_threshold = 1e-4; }).find("existence_report_threshold"),
            std::string::npos);
  EXPECT_NE(problem([](TrackerOptions& o) { o.belief.max_components = 0; }).find("belief.max_components"),
            std::string::npos);
  EXPECT_NE(problem([](TrackerOptions& o) {
              o.model.receiver_pulse_rate_hz = {{0.5, -1.0}};
            }).find("receiver_pulse_rate_hz"),
            std::string::npos);
  EXPECT_THROW(MultiBernoulliMixtureTracker([] {
                 TrackerOptions o;
                 o.belief.min_existence = 1.0;
                 return o;
               }()),
               ParameterError);
}

// One confirmed track (a measurement without false alarms) and one tentative
// one (a far measurement with 0.2 false alarms/s and birth 0.05/s: existence 0.2).
BeliefView confirmed_and_tentative(TrackerOptions o) {
  const LinearPositionSensor sensor(10.0);
  o.model.birth_rate_hz = 0.05;
  o.budgets.hypothesis_ratio = 1e-6;
  MultiBernoulliMixtureTracker tracker(o);
  Measurement m;
  m.value = MeasurementVector::Zero(2);
  tracker.update(m, sensor, 0.0);
  m.value << 3000.0, 3000.0;
  tracker.update(m, sensor, 0.2);
  return tracker.belief(0.0);
}

TEST(MultiBernoulliMixtureTracker, TheBeliefIsBoundedAndWeighsTracksByExistence) {
  const double r = 0.05 / 0.25;
  TrackerOptions o;
  o.belief.min_existence = 0.0;
  o.model.process_noise_q = 0.37;
  const BeliefView view = confirmed_and_tentative(o);
  EXPECT_EQ(view.process_noise_q, 0.37);  // planners predict the belief further with it
  ASSERT_EQ(view.components.size(), 2u);
  EXPECT_NEAR(view.components[0].weight, 1.0 / (1.0 + r), 1e-12);
  EXPECT_NEAR(view.components[1].weight, r / (1.0 + r), 1e-12);
  EXPECT_NEAR(view.components[1].existence, r, 1e-15);
  // A cap below the number of targets still keeps each target, merged to one
  // component (belief_reduction_test.cpp tests the merge itself).
  o.belief.max_components = 1;
  const BeliefView one = confirmed_and_tentative(o);
  ASSERT_EQ(one.components.size(), 2u);
  EXPECT_NEAR(one.components[0].weight, 1.0 / (1.0 + r), 1e-12);
  EXPECT_NEAR(one.components[1].weight, r / (1.0 + r), 1e-12);
  o.belief.max_components = 96;
  o.belief.min_existence = 0.5;
  const BeliefView confirmed = confirmed_and_tentative(o);
  ASSERT_EQ(confirmed.components.size(), 1u);
  EXPECT_NEAR(confirmed.components[0].weight, 1.0, 1e-12);
}

TEST(MultiBernoulliMixtureTracker, RejectsOutOfOrderAndNonFiniteMeasurements) {
  const LinearPositionSensor sensor(10.0);
  MultiBernoulliMixtureTracker tracker(TrackerOptions{});
  Measurement m;
  m.time_s = 5.0;
  m.value = MeasurementVector::Zero(2);
  tracker.update(m, sensor, 0.0);
  m.time_s = 4.0;
  EXPECT_THROW(tracker.update(m, sensor, 0.0), ParameterError);
  m.time_s = 6.0;
  m.value[0] = std::nan("");
  EXPECT_THROW(tracker.update(m, sensor, 0.0), NumericalError);
}

TEST(SilentInterval, MatchesAFineStepDiscreteBernoulliFilter) {
  // The closed form against a discrete-time Bernoulli filter with tiny steps:
  // survive with exp(-mu dt), detected with probability Lambda_a dt, not detected.
  const double r0 = 0.7, mu = 0.1, tau = 3.0;
  const std::vector<double> w0{0.4, 0.6}, rates{0.3, 2.0};
  std::vector<double> posterior(2);
  const SilentIntervalResult closed = silent_interval(r0, mu, w0, rates, tau, posterior);
  const int steps = 300000;
  const double dt = tau / steps;
  double r = r0, log_l = 0.0;
  std::vector<double> w = w0;
  for (int k = 0; k < steps; ++k) {
    const double predicted = r * std::exp(-mu * dt);
    double pd = 0.0;
    for (int a = 0; a < 2; ++a) pd += w[a] * rates[a] * dt;
    const double no_detection = 1.0 - predicted * pd;
    log_l += std::log(no_detection);
    r = predicted * (1.0 - pd) / no_detection;
    double total = 0.0;
    for (int a = 0; a < 2; ++a) total += (w[a] *= 1.0 - rates[a] * dt);
    for (auto& x : w) x /= total;
  }
  // First-order discretisation: errors of order dt = 1e-5.
  EXPECT_NEAR(closed.existence, r, 1e-4);
  EXPECT_NEAR(closed.log_likelihood, log_l, 1e-4);
  EXPECT_NEAR(posterior[0], w[0], 1e-4);
  EXPECT_NEAR(posterior[1], w[1], 1e-4);
  // A certain, immortal target stays certain; the interval costs exp(-Lambda tau).
  const SilentIntervalResult sure = silent_interval(1.0, 0.0, std::vector<double>{1.0},
                                                    std::vector<double>{0.5}, 2.0, posterior);
  EXPECT_DOUBLE_EQ(sure.existence, 1.0);
  EXPECT_NEAR(sure.log_likelihood, -1.0, 1e-15);
}

TEST(Gospa, MatchesHandComputedValues) {
  const std::vector<Vector2> truth{{0, 0}, {100, 0}, {1000, 1000}};
  const std::vector<Vector2> est{{3, 4}, {100, 10}, {5000, 0}, {-3000, 0}};
  // Pairs (0,0)-(3,4): 5; (100,0)-(100,10): 10; truth 3 missed; 2 false.
  const Gospa g = gospa(truth, est, 50.0, 2.0);
  EXPECT_EQ(g.missed, 1);
  EXPECT_EQ(g.false_tracks, 2);
  EXPECT_NEAR(g.localisation, 25.0 + 100.0, 1e-9);
  EXPECT_NEAR(g.distance_m, std::sqrt(125.0 + 0.5 * 2500.0 * 3), 1e-9);
  const Gospa none = gospa({}, {}, 50.0, 2.0);
  EXPECT_DOUBLE_EQ(none.distance_m, 0.0);
  const Gospa only_false = gospa({}, est, 50.0, 1.0);
  EXPECT_NEAR(only_false.distance_m, 0.5 * 50.0 * 4, 1e-9);
}

TEST(Ospa, MatchesHandComputedValues) {
  const std::vector<Vector2> a{{0, 0}, {10, 0}};
  const std::vector<Vector2> b{{1, 0}, {10, 3}};
  // Optimal pairing (0-0: 1 m, 1-1: 3 m), p = 2: sqrt((1 + 9) / 2).
  EXPECT_NEAR(ospa_distance(a, b, 100.0, 2.0), std::sqrt(5.0), 1e-12);
  // A missed target costs the cut-off.
  const std::vector<Vector2> one{{1, 0}};
  EXPECT_NEAR(ospa_distance(a, one, 100.0, 2.0), std::sqrt((1.0 + 100.0 * 100.0) / 2.0), 1e-9);
  EXPECT_DOUBLE_EQ(ospa_distance({}, {}, 100.0, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(ospa_distance(a, {}, 100.0, 2.0), 100.0);
}

TEST(Assignment, IsOptimalNotGreedy) {
  // Greedy on truth 0 would take estimate 0 (distance 1) and leave truth 1 with 9.
  const std::vector<Vector2> truth{{0, 0}, {2, 0}};
  const std::vector<Vector2> estimates{{1, 0}, {-1.5, 0}};
  const auto a = assign_estimates(truth, estimates, 100.0);
  EXPECT_EQ(a[0], 1);
  EXPECT_EQ(a[1], 0);
  const auto gated = assign_estimates(truth, std::vector<Vector2>{{500, 0}}, 100.0);
  EXPECT_EQ(gated[0], -1);
  EXPECT_EQ(gated[1], -1);
}

TEST(Assignment, OnTheWholeStatePairsCrossingTracksByTheirVelocity) {
  // Two targets crossing: 5 m apart, one flying east and one north. Each track
  // carries the velocity of one but sits nearer the other, so the position
  // assignment pairs them the wrong way round.
  const StateVector east{0, 40, 0, 0}, north{5, 0, 0, 40};
  const StateMatrix p = Eigen::Vector4d(100, 25, 100, 25).asDiagonal();
  const std::vector<StateEstimate> tracks{{StateVector{6, 40, 0, 0}, p}, {StateVector{-1, 0, 0, 40}, p}};
  const std::vector<StateVector> truth{east, north};
  const std::vector<Vector2> truth_xy{position_of(east), position_of(north)};
  const std::vector<Vector2> track_xy{position_of(tracks[0].mean), position_of(tracks[1].mean)};
  const auto by_position = assign_estimates(truth_xy, track_xy, 500.0);
  ASSERT_EQ(by_position[0], 1);
  const auto by_state = assign_states(truth, tracks, 500.0);
  EXPECT_EQ(by_state[0], 0);
  EXPECT_EQ(by_state[1], 1);
}

TEST(Assignment, OnTheWholeStatePairsAsManyAsTheCutOffAllows) {
  // Track 0 (wide) is within the cut-off of both targets, track 1 (tight) only
  // of target A. The least-NEES single pair would be A with track 0, which
  // would leave B unpaired; both must be paired.
  const std::vector<StateVector> truth{StateVector{0, 0, 0, 0}, StateVector{90, 0, 0, 0}};
  const StateMatrix wide = Eigen::Vector4d(1e4, 1, 1e4, 1).asDiagonal();
  const StateMatrix tight = Eigen::Vector4d(100, 1, 100, 1).asDiagonal();
  const std::vector<StateEstimate> tracks{{StateVector{45, 0, 0, 0}, wide}, {StateVector{-40, 0, 0, 0}, tight}};
  const auto a = assign_states(truth, tracks, 50.0);
  EXPECT_EQ(a[0], 1);
  EXPECT_EQ(a[1], 0);
  // Beyond the cut-off nothing is paired, however small the NEES.
  const std::vector<StateEstimate> far{{StateVector{60, 0, 0, 0}, Eigen::Vector4d(1e8, 1, 1e8, 1).asDiagonal()}};
  EXPECT_EQ(assign_states(std::vector<StateVector>{truth[0]}, far, 50.0)[0], -1);
}

TEST(Score, RefusesTheNeesOfACovarianceThatIsNotPositiveDefinite) {
  // One target, one estimate 6 m off along x whose covariance has a negative
  // velocity variance: the quadratic form along the error is positive (0.36),
  // so a plain inverse would average it; the NEES refuses and counts it.
  Scenario s;
  s.duration_s = 10.0;
  TargetSpec east;
  east.initial_state = StateVector{0, 40, 0, 0};
  s.targets.push_back({"east", east});
  const Truth truth(s, 1, 0);
  MetricOptions metrics;
  metrics.ospa_cutoff_m = 500.0;
  const StateMatrix indefinite = Eigen::Vector4d(100, 25, 100, -25).asDiagonal();
  const BinMetrics bad = score_estimates(truth, 0.0, {{7, StateVector{6, 40, 0, 0}, indefinite, 1.0}}, metrics);
  EXPECT_EQ(bad.nees_count, 0);
  EXPECT_EQ(bad.nees_refused, 1);
  EXPECT_EQ(bad.nees, 0.0);
  const StateMatrix good = Eigen::Vector4d(100, 25, 100, 25).asDiagonal();
  const BinMetrics fine = score_estimates(truth, 0.0, {{7, StateVector{6, 40, 0, 0}, good, 1.0}}, metrics);
  EXPECT_EQ(fine.nees_count, 1);
  EXPECT_EQ(fine.nees_refused, 0);
  EXPECT_NEAR(fine.nees, 0.36, 1e-12);
}

TEST(Score, NeesAndTrackIdentityFollowTheWholeStateThroughACrossing) {
  // The crossing above, as one metric bin and then a second bin where the
  // targets are apart: a tracker that kept both identities shows a small NEES
  // and no label switch.
  Scenario s;
  s.duration_s = 10.0;
  TargetSpec east, north;
  east.initial_state = StateVector{0, 40, 0, 0};
  north.initial_state = StateVector{5, 0, 0, 40};
  s.targets.push_back({"east", east});
  s.targets.push_back({"north", north});
  const Truth truth(s, 1, 0);
  const StateMatrix p = Eigen::Vector4d(100, 25, 100, 25).asDiagonal();
  MetricOptions metrics;
  metrics.ospa_cutoff_m = 500.0;
  const std::vector<TrackEstimate> crossing{{7, StateVector{6, 40, 0, 0}, p, 1.0},
                                            {8, StateVector{-1, 0, 0, 40}, p, 1.0}};
  const BinMetrics b = score_estimates(truth, 0.0, crossing, metrics);
  ASSERT_EQ(b.nees_count, 2);
  EXPECT_NEAR(b.nees, 2 * 36.0 / 100.0, 1e-9);
  EXPECT_EQ(b.assigned_track[0], 7);
  EXPECT_EQ(b.assigned_track[1], 8);
  // The position error is still the position assignment's (1 m each), as GOSPA.
  EXPECT_NEAR(b.squared_error_m2, 2.0, 1e-9);
  const std::vector<TrackEstimate> apart{{7, StateVector{400, 40, 0, 0}, p, 1.0},
                                         {8, StateVector{5, 0, 400, 40}, p, 1.0}};
  PolicyEvaluation run;
  run.bins = {b, score_estimates(truth, 10.0, apart, metrics)};
  count_track_continuity(truth, {0.0, 10.0}, run);
  EXPECT_EQ(run.label_switches, 0);
  EXPECT_EQ(run.track_breaks, 0);
}

}  // namespace
}  // namespace infosched
