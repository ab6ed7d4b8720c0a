// Splitting before the update where one linearisation is poor: a wide
// component at short range, across which a bearing curves. The split-then-UKF
// posterior and the plain UKF posterior against a Monte Carlo posterior
// (importance sampling from the prior); the split's own moments exactly.

#include "infosched/tracking/component_split.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/math/gaussian.hpp"
#include "infosched/math/random.hpp"
#include "infosched/sensing/ukf_update.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"
#include "support/bearing_sensor.hpp"

namespace infosched {
namespace {

using test::BearingSensor;

GaussianComponent wide_close_component() {
  // 300 m from the receiver with 150 m position std: the bearing spans about
  // 60 degrees across it.
  GaussianComponent c;
  c.mean << 300.0, 0.0, 0.0, 0.0;
  c.covariance = StateMatrix::Zero();
  c.covariance(kX, kX) = c.covariance(kY, kY) = 150.0 * 150.0;
  c.covariance(kVx, kVx) = c.covariance(kVy, kVy) = 10.0 * 10.0;
  return c;
}

// Posterior position mean and covariance by self-normalised importance sampling.
std::pair<Vector2, Matrix2> monte_carlo_posterior(const GaussianComponent& prior, double z, double sigma,
                                                  std::size_t n) {
  auto rng = make_keyed_generator(42, 1, 2, 3, 4);
  const Eigen::LLT<StateMatrix> llt(prior.covariance);
  std::vector<Vector2> xs(n);
  std::vector<double> w(n);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    StateVector u;
    for (int k = 0; k < kStateDim; ++k) u[k] = standard_normal(rng);
    const StateVector x = prior.mean + llt.matrixL() * u;
    xs[i] = position_of(x);
    const double e = wrap_angle(z - std::atan2(x[kY], x[kX]));
    w[i] = std::exp(-0.5 * e * e / (sigma * sigma));
    total += w[i];
  }
  Vector2 mean = Vector2::Zero();
  for (std::size_t i = 0; i < n; ++i) mean += w[i] / total * xs[i];
  Matrix2 cov = Matrix2::Zero();
  for (std::size_t i = 0; i < n; ++i) cov += w[i] / total * (xs[i] - mean) * (xs[i] - mean).transpose();
  return {mean, cov};
}

// The posterior mixture of the pieces, each updated by the UKF.
GaussianMixture update_pieces(const std::vector<GaussianComponent>& pieces, double z, const SensorModel& sensor) {
  const UnscentedTransform ut(UnscentedParameters{});
  MeasurementVector zv(1);
  zv[0] = z;
  std::vector<GaussianComponent> out;
  std::vector<double> logs;
  for (const auto& p : pieces) {
    const UkfUpdate u = ukf_update(p, zv, sensor, PlatformPose{}, SensorSetting{}, ut);
    out.push_back(u.posterior);
    logs.push_back(std::log(p.weight) + u.log_likelihood);
  }
  const double top = *std::max_element(logs.begin(), logs.end());
  for (std::size_t i = 0; i < out.size(); ++i) out[i].weight = std::exp(logs[i] - top);
  GaussianMixture m(out);
  m.normalise();
  return m;
}

TEST(ComponentSplit, PreservesMeanAndCovariance) {
  const BearingSensor sensor(M_PI / 180.0);
  const GaussianComponent c = wide_close_component();
  const auto pieces = split_for_update(c, sensor, PlatformPose{}, SensorSetting{}, SplitOptions{1.0, 27});
  ASSERT_GT(pieces.size(), 1u);
  ASSERT_LE(pieces.size(), 27u);
  GaussianMixture m(pieces);
  EXPECT_NEAR(m.total_weight(), 1.0, 1e-12);
  EXPECT_LT((m.mean() - c.mean).norm(), 1e-9);
  EXPECT_LT((m.covariance() - c.covariance).norm(), 1e-6 * c.covariance.norm());
  // Far away the same component is nearly linear: not split.
  GaussianComponent far = c;
  far.mean[kX] = 30000.0;
  EXPECT_EQ(split_for_update(far, sensor, PlatformPose{}, SensorSetting{}, SplitOptions{1.0, 27}).size(), 1u);
}

TEST(ComponentSplit, ALightComponentGetsPiecesByItsShareOfTheTrack) {
  const SplitOptions options{3.0, 9};
  EXPECT_EQ(split_for_weight(options, 1.0).max_pieces, 9);
  EXPECT_EQ(split_for_weight(options, 0.5).max_pieces, 4);   // floor(4.5)
  EXPECT_EQ(split_for_weight(options, 0.01).max_pieces, 3);  // one split at least
  EXPECT_EQ(split_for_weight(options, 1.5).max_pieces, 9);   // never above max_pieces
  EXPECT_EQ(split_for_weight(options, 0.5).nonlinearity_threshold, 3.0);
  SplitOptions whole = options;
  whole.pieces_by_weight = false;
  EXPECT_EQ(split_for_weight(whole, 0.01).max_pieces, 9);
  SplitOptions never{3.0, 1};
  EXPECT_EQ(split_for_weight(never, 1.0).max_pieces, 1);  // no split stays no split
  // On the wide component, a share of a ninth gets one split only.
  const BearingSensor sensor(M_PI / 180.0);
  const GaussianComponent c = wide_close_component();
  EXPECT_EQ(split_for_update(c, sensor, PlatformPose{}, SensorSetting{}, split_for_weight(options, 1.0 / 9.0)).size(), 3u);
  EXPECT_EQ(split_for_update(c, sensor, PlatformPose{}, SensorSetting{}, split_for_weight(options, 1.0)).size(), 9u);
}

TEST(ComponentSplit, MatchesAMonteCarloPosteriorWhereOneUkfUpdateDoesNot) {
  const double sigma = M_PI / 180.0, z = 0.45;  // a 1-degree bearing cutting the component off-centre
  const BearingSensor sensor(sigma);
  const GaussianComponent prior = wide_close_component();
  // 400 000 samples: the effective sample size is about 400 000 * 2 sigma /
  // (60 degrees) > 10^4, so the MC mean is good to about 1% of its std.
  const auto [mc_mean, mc_cov] = monte_carlo_posterior(prior, z, sigma, 400000);
  const double mc_std = std::sqrt(mc_cov.trace());
  const auto error = [&](const GaussianMixture& m) { return (position_of(m.mean()) - mc_mean).norm() / mc_std; };
  const double plain = error(update_pieces({prior}, z, sensor));
  const double split = error(update_pieces(
      split_for_update(prior, sensor, PlatformPose{}, SensorSetting{}, SplitOptions{1.0, 81}), z, sensor));
  std::printf("posterior mean error in posterior std: one UKF %.3f, split %.3f\n", plain, split);
  EXPECT_GT(plain, 0.5);  // the single UKF update is visibly wrong
  EXPECT_LT(split, 0.2);
}

TEST(MultiBernoulliMixtureTracker, ARefusedComponentUpdateIsCountedAndTheOthersStillUpdate) {
  // A known track with one component at the receiver (no bearing there) and
  // one 1000 m away: the measurement updates the second and counts the first.
  const BearingSensor sensor(M_PI / 180.0);
  GaussianComponent at_receiver, away;
  at_receiver.weight = away.weight = 0.5;
  at_receiver.mean << 0.0, 0.0, 0.0, 0.0;
  away.mean << 1000.0, 0.0, 0.0, 0.0;
  at_receiver.covariance = away.covariance = StateMatrix::Identity() * 100.0;
  TrackerOptions o;
  o.model.birth_rate_hz = 0.0;
  o.model.initial_tracks = {GaussianMixture({at_receiver, away})};
  MultiBernoulliMixtureTracker tracker(o);
  Measurement m;
  m.value = MeasurementVector::Constant(1, 0.001);
  tracker.update(m, sensor, 0.0);
  EXPECT_EQ(tracker.counts().rejected_updates, 1);
  ASSERT_EQ(tracker.hypotheses().size(), 1u);
  const auto& density = tracker.hypotheses()[0].tracks[0]->density;
  ASSERT_EQ(density.size(), 1u);
  EXPECT_NEAR(density.components()[0].mean[kX], 1000.0, 1.0);
}

}  // namespace
}  // namespace infosched
