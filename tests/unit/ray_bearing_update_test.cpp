// The ray bearing update against independent computations: the position
// posterior and p(z) by brute-force integration on a polar grid, the velocity
// by importance sampling of the whole 4-D prior, and the unscented update
// where the receiver is far and both must agree.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/math/gaussian.hpp"
#include "infosched/math/random.hpp"
#include "infosched/tracking/mht_tracker.hpp"
#include "infosched/tracking/ray_bearing_update.hpp"
#include "infosched/tracking/ukf_update.hpp"
#include "support/bearing_sensor.hpp"

namespace infosched {
namespace {

// A component 4 m from the receiver at (10, -5), position std about 4 m with
// a tilt, velocity correlated with position.
GaussianComponent close_component() {
  GaussianComponent c;
  c.mean << 13.0, 2.0, -2.5, -1.0;
  Eigen::Matrix4d a;
  a << 4.0, 0.0, 0.0, 0.0,  //
      0.8, 1.5, 0.0, 0.0,   //
      1.5, 0.3, 3.5, 0.0,   //
      -0.4, 0.2, 0.6, 1.2;
  c.covariance = a * a.transpose();
  return c;
}

struct GridPosterior {
  double likelihood;
  Vector2 mean;
  Matrix2 covariance;
};

// p(z), mean and covariance of the position posterior by the trapezoid rule
// on a polar grid about the receiver: theta over z +- 10 sigma, r over
// [0, r_max] (the prior's mass must end well inside).
GridPosterior grid_posterior(const GaussianComponent& c, double z, double sigma, const Vector2& s,
                             double r_max = 60.0) {
  const Vector2 m(c.mean[kX], c.mean[kY]);
  Matrix2 p;
  p << c.covariance(kX, kX), c.covariance(kX, kY), c.covariance(kY, kX), c.covariance(kY, kY);
  const Matrix2 info = p.inverse();
  const double norm = 1.0 / (2.0 * kPi * std::sqrt(p.determinant()));
  const int nt = 4001, nr = 6001;
  const double dt = 20.0 * sigma / (nt - 1), dr = r_max / (nr - 1);
  double mass = 0.0;
  Vector2 first = Vector2::Zero();
  Matrix2 second = Matrix2::Zero();
  for (int i = 0; i < nt; ++i) {
    const double theta = z - 10.0 * sigma + i * dt;
    const double wt = (i == 0 || i == nt - 1 ? 0.5 : 1.0) * dt * std::exp(-0.5 * std::pow((theta - z) / sigma, 2)) /
                      (std::sqrt(2.0 * kPi) * sigma);
    for (int j = 1; j < nr; ++j) {
      const double r = j * dr;
      const Vector2 x = s + r * Vector2(std::cos(theta), std::sin(theta));
      const Vector2 d = x - m;
      const double w = wt * (j == nr - 1 ? 0.5 : 1.0) * dr * r * norm * std::exp(-0.5 * d.dot(info * d));
      mass += w;
      first += w * x;
      second += w * x * x.transpose();
    }
  }
  const Vector2 mean = first / mass;
  return {mass, mean, second / mass - mean * mean.transpose()};
}

TEST(RayBearingUpdate, MatchesTheIntegratedPosteriorWithTheReceiverInsideTheComponent) {
  const GaussianComponent c = close_component();
  const Vector2 receiver(10.0, -5.0);
  const double sigma = deg_to_rad(1.0);
  for (const double z : {0.7, 2.9, -1.9}) {  // along the spread, across it, away from the mean
    const UkfUpdate u = ray_bearing_update(c, z, sigma, receiver);
    const GridPosterior g = grid_posterior(c, z, sigma, receiver);
    // The grid's own error is about 1e-6 relative; 16 Gauss-Hermite rays over
    // a prior that changes little across the bearing's few-degree spread are
    // closer than that.
    EXPECT_NEAR(std::exp(u.log_likelihood), g.likelihood, 1e-5 * g.likelihood) << "z " << z;
    EXPECT_NEAR(u.posterior.mean[kX], g.mean.x(), 1e-4) << "z " << z;
    EXPECT_NEAR(u.posterior.mean[kY], g.mean.y(), 1e-4) << "z " << z;
    EXPECT_NEAR(u.posterior.covariance(kX, kX), g.covariance(0, 0), 1e-4 * g.covariance.trace()) << "z " << z;
    EXPECT_NEAR(u.posterior.covariance(kX, kY), g.covariance(0, 1), 1e-4 * g.covariance.trace()) << "z " << z;
    EXPECT_NEAR(u.posterior.covariance(kY, kY), g.covariance(1, 1), 1e-4 * g.covariance.trace()) << "z " << z;
    EXPECT_EQ(u.posterior.weight, c.weight);
  }
}

TEST(RayBearingUpdate, ThePlainUnscentedUpdateIsVisiblyWrongWhereTheRaysAreRight) {
  // The case above, where the rays match the grid to 1e-4: one unscented
  // update misses the grid's posterior mean by more than the posterior's own
  // std for at least one bearing, and its position variance by more than
  // half, far beyond the grid's error.
  const GaussianComponent c = close_component();
  const Vector2 receiver(10.0, -5.0);
  const double sigma = deg_to_rad(1.0);
  const test::BearingSensor sensor(sigma);
  PlatformPose pose;
  pose.position = receiver;
  double worst_mean = 0.0, worst_variance = 0.0;
  for (const double z : {0.7, 2.9, -1.9}) {
    const GridPosterior g = grid_posterior(c, z, sigma, receiver);
    const UkfUpdate ukf = ukf_update(c, MeasurementVector::Constant(1, z), sensor, pose, {}, UnscentedTransform());
    const Vector2 miss(ukf.posterior.mean[kX] - g.mean.x(), ukf.posterior.mean[kY] - g.mean.y());
    worst_mean = std::max(worst_mean, miss.norm() / std::sqrt(g.covariance.trace()));
    const double variance = ukf.posterior.covariance(kX, kX) + ukf.posterior.covariance(kY, kY);
    worst_variance = std::max(worst_variance, std::abs(variance / g.covariance.trace() - 1.0));
  }
  EXPECT_GT(worst_mean, 1.0);
  EXPECT_GT(worst_variance, 0.5);
}

TEST(RayBearingUpdate, TheVelocityMatchesImportanceSamplingOfTheWholeState) {
  const GaussianComponent c = close_component();
  const Vector2 receiver(10.0, -5.0);
  const double sigma = deg_to_rad(3.0), z = 0.7;
  const UkfUpdate u = ray_bearing_update(c, z, sigma, receiver);
  // 4-D prior samples weighted by the bearing likelihood.
  auto rng = make_keyed_generator(61);
  const Eigen::Matrix4d l = c.covariance.llt().matrixL();
  double total = 0.0, total_sq = 0.0;
  StateVector first = StateVector::Zero();
  StateMatrix second = StateMatrix::Zero();
  const int n = 2000000;
  for (int k = 0; k < n; ++k) {
    StateVector e;
    for (int i = 0; i < 4; ++i) e[i] = standard_normal(rng);
    const StateVector x = c.mean + l * e;
    const double w = std::exp(-0.5 * std::pow(wrap_angle(std::atan2(x[kY] - receiver.y(), x[kX] - receiver.x()) - z) /
                                              sigma, 2));
    total += w;
    total_sq += w * w;
    first += w * x;
    second += w * x * x.transpose();
  }
  const StateVector mean = first / total;
  const StateMatrix cov = second / total - mean * mean.transpose();
  const double effective = total * total / total_sq;
  ASSERT_GT(effective, 1e4);
  // Monte Carlo error of a weighted mean: std / sqrt(effective samples); 5 of them.
  for (const int i : {kVx, kVy}) {
    EXPECT_NEAR(u.posterior.mean[i], mean[i], 5.0 * std::sqrt(cov(i, i) / effective)) << "state " << i;
    // A variance's relative error is about sqrt(2 / effective).
    EXPECT_NEAR(u.posterior.covariance(i, i), cov(i, i), 5.0 * std::sqrt(2.0 / effective) * cov(i, i)) << i;
  }
  EXPECT_NEAR(u.posterior.covariance(kVx, kX), cov(kVx, kX),
              5.0 * std::sqrt((cov(kVx, kVx) * cov(kX, kX)) / effective));
}

TEST(RayBearingUpdate, AgreesWithTheUnscentedUpdateWhereTheReceiverIsFar) {
  // 2 km away with a 20 m spread: the bearing is linear across the component.
  GaussianComponent c;
  c.mean << 2000.0, 5.0, 300.0, -3.0;
  c.covariance = StateMatrix::Identity() * 4.0;
  c.covariance(kX, kX) = c.covariance(kY, kY) = 400.0;
  c.covariance(kX, kVx) = c.covariance(kVx, kX) = 10.0;
  const double sigma = deg_to_rad(0.5);
  const test::BearingSensor sensor(sigma);
  PlatformPose pose;
  pose.position = {0.0, 0.0};
  MeasurementVector z(1);
  z[0] = std::atan2(300.0, 2000.0) + 0.004;
  const UkfUpdate ukf = ukf_update(c, z, sensor, pose, {}, UnscentedTransform());
  const UkfUpdate ray = ray_bearing_update(c, z[0], sigma, pose.position);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(ray.posterior.mean[i], ukf.posterior.mean[i], 0.01 * std::sqrt(ukf.posterior.covariance(i, i))) << i;
    EXPECT_NEAR(ray.posterior.covariance(i, i), ukf.posterior.covariance(i, i), 0.01 * ukf.posterior.covariance(i, i))
        << i;
  }
  EXPECT_NEAR(ray.log_likelihood, ukf.log_likelihood, 0.01);
}

TEST(RayBearingUpdate, RaysPointingAwayFromTheMassStaySmoothAcrossTheAsymptoticForm) {
  // A bearing straight away from a component D m east of the receiver: along
  // that ray the prior's mass is the tail of a Gaussian at alpha = -D / 4,
  // switching to the asymptotic form at alpha = -12 (D = 48 m). log p(z) is
  // smooth in D there: its second difference changes by a few 1e-6 from one
  // step to the next, and by about that much at the switch (the series' first
  // dropped term, 945 / alpha^8, is 2e-6 there).
  std::vector<double> log_l;
  for (double d = 40.0; d <= 56.0; d += 0.5) {
    GaussianComponent c;
    c.mean << d, 0.0, 0.0, 0.0;
    c.covariance = StateMatrix::Identity() * 16.0;
    const UkfUpdate u = ray_bearing_update(c, kPi, deg_to_rad(1.0), {0.0, 0.0});
    ASSERT_TRUE(std::isfinite(u.log_likelihood)) << d;
    ASSERT_TRUE(u.posterior.mean.allFinite()) << d;
    log_l.push_back(u.log_likelihood);
  }
  std::vector<double> second;
  for (std::size_t k = 1; k + 1 < log_l.size(); ++k) second.push_back(log_l[k + 1] - 2.0 * log_l[k] + log_l[k - 1]);
  for (std::size_t k = 1; k < second.size(); ++k) {
    EXPECT_NEAR(second[k], second[k - 1], 1.5e-5) << "between " << 40.0 + 0.5 * static_cast<double>(k) << " and "
                                                << 40.0 + 0.5 * static_cast<double>(k + 1) << " m";
  }
}

TEST(RayBearingUpdate, RefusesBadInput) {
  const GaussianComponent c = close_component();
  EXPECT_THROW(ray_bearing_update(c, 0.5, 0.01, {0.0, 0.0}, 1), ParameterError);
  EXPECT_THROW(ray_bearing_update(c, 0.5, 0.0, {0.0, 0.0}), ParameterError);
  EXPECT_THROW(ray_bearing_update(c, std::nan(""), 0.01, {0.0, 0.0}), ParameterError);
  GaussianComponent flat = c;
  flat.covariance(kX, kX) = -1.0;
  EXPECT_THROW(ray_bearing_update(flat, 0.5, 0.01, {0.0, 0.0}), NotPositiveDefiniteError);
  GaussianComponent lost = c;  // no ray carries mass: a clear error, not a NaN posterior
  lost.mean[kX] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ray_bearing_update(lost, 0.5, 0.01, {0.0, 0.0}), NumericalError);
}

TEST(RayBearingUpdate, TheTrackerUsesItWhereAComponentHoldsADeclaredReceiver) {
  // One known target, 20 m std, with the receiver 5 m from its mean: the
  // track's posterior is the ray update of its one component. A sensor that
  // declares no bearing geometry, a receiver beyond the default reach (10
  // sigma), and the option off all take the unscented path.
  GaussianComponent c;
  c.weight = 1.0;
  c.mean << 0.0, 1.0, 0.0, -1.0;
  c.covariance = StateMatrix::Identity() * 4.0;
  c.covariance(kX, kX) = c.covariance(kY, kY) = 400.0;
  const double sigma = deg_to_rad(1.0);
  const auto run = [&](bool declares, bool enabled, Vector2 receiver) {
    TrackerOptions o;
    o.birth_rate_hz = 0.0;
    o.initial_tracks = {GaussianMixture({c})};
    o.ray_update.enabled = enabled;
    MhtTracker tracker(o);
    Measurement m;
    m.pose.position = receiver;
    m.value = MeasurementVector::Constant(1, 0.7);
    tracker.update(m, test::BearingSensor(sigma, 1.0, declares), 0.0);
    return std::make_pair(tracker.ray_updates(), tracker.hypotheses()[0].tracks[0]->density);
  };
  const Vector2 inside(5.0, 0.0), outside(250.0, 0.0);
  const auto [rays, density] = run(true, true, inside);
  EXPECT_EQ(rays, 1);
  ASSERT_EQ(density.size(), 1u);
  const UkfUpdate expected = ray_bearing_update(c, 0.7, sigma, inside);
  EXPECT_LT((density.components()[0].mean - expected.posterior.mean).norm(), 1e-9);
  EXPECT_LT((density.components()[0].covariance - expected.posterior.covariance).norm(), 1e-9);
  EXPECT_EQ(run(false, true, inside).first, 0);
  EXPECT_EQ(run(true, false, inside).first, 0);
  EXPECT_EQ(run(true, true, outside).first, 0);
}

TEST(RayBearingUpdate, TheTrackersDefaultUpdateIsTheIntegratedPosteriorOutToTenStd) {
  // One known target, position std 4.4 m (as paper B's tracks near a
  // receiver), its receiver 3.5 to 9.5 std away along x, bearing noise 1 deg,
  // bearings across the component. With the default reach of the ray update
  // the track's posterior is the grid's, within 1e-4 of the posterior's std
  // in its mean and 1e-4 in its variance (16 rays and the grid both resolve
  // it to about 1e-8); with the earlier reach of 3 std the split unscented
  // update there misses by 25%
  // (scripts/close_range_update_study.py: position NEES 66 at 3 std, 6.6 at 5,
  // 2.5 at 10 against 2).
  GaussianComponent c;
  c.weight = 1.0;
  c.mean << 0.0, 1.0, 0.0, -1.0;
  c.covariance = StateMatrix::Identity();
  c.covariance(kX, kX) = c.covariance(kY, kY) = 4.4 * 4.4;
  const double sigma = deg_to_rad(1.0);
  struct Case {
    Vector2 receiver;
    double z;
    GridPosterior exact;
  };
  std::vector<Case> cases;
  for (const double distance_std : {3.5, 6.0, 9.5}) {
    const Vector2 receiver(-distance_std * 4.4, 0.0);
    for (const double across_std : {-1.5, 0.5}) {
      const double z = std::atan2(across_std * 4.4, -receiver.x());
      cases.push_back({receiver, z, grid_posterior(c, z, sigma, receiver, 100.0)});
    }
  }
  const auto worst_miss = [&](const TrackerOptions& base) {
    double worst = 0.0;
    for (const Case& k : cases) {
      TrackerOptions o = base;
      o.birth_rate_hz = 0.0;
      o.initial_tracks = {GaussianMixture({c})};
      MhtTracker tracker(o);
      Measurement m;
      m.pose.position = k.receiver;
      m.value = MeasurementVector::Constant(1, k.z);
      tracker.update(m, test::BearingSensor(sigma, 1.0, true), 0.0);
      const GaussianMixture& density = tracker.hypotheses()[0].tracks[0]->density;
      const StateVector mean = density.mean();
      const StateMatrix cov = density.covariance();
      const double std = std::sqrt(k.exact.covariance.trace());
      const double mean_miss = Vector2(mean[kX] - k.exact.mean.x(), mean[kY] - k.exact.mean.y()).norm() / std;
      const double variance_miss = std::abs((cov(kX, kX) + cov(kY, kY)) / k.exact.covariance.trace() - 1.0);
      worst = std::max({worst, mean_miss, variance_miss});
    }
    return worst;
  };
  EXPECT_LT(worst_miss(TrackerOptions{}), 1e-4);
  TrackerOptions earlier;
  earlier.ray_update.receiver_within_std = 3.0;
  EXPECT_GT(worst_miss(earlier), 0.1);
}

TEST(RayBearingUpdate, HoldsTheReceiverWithinTheGivenMahalanobisDistance) {
  GaussianComponent c;
  c.mean << 0.0, 0.0, 0.0, 0.0;
  c.covariance = StateMatrix::Identity();
  c.covariance(kX, kX) = 100.0;  // 10 m along x, 1 m along y
  EXPECT_TRUE(holds_receiver(c, Vector2(29.9, 0.0), 3.0));
  EXPECT_FALSE(holds_receiver(c, Vector2(30.1, 0.0), 3.0));
  EXPECT_TRUE(holds_receiver(c, Vector2(0.0, 2.99), 3.0));
  EXPECT_FALSE(holds_receiver(c, Vector2(0.0, 3.01), 3.0));
  c.covariance(kX, kX) = -1.0;  // not a covariance: holds nothing
  EXPECT_FALSE(holds_receiver(c, Vector2(0.0, 0.0), 3.0));
}

TEST(LogNormalDensity, FromAFactorisationIsTheSameBitsAsFromTheCovariance) {
  MeasurementMatrix s(2, 2);
  s << 2.5, 0.3, 0.3, 0.7;
  MeasurementVector r(2);
  r << 0.4, -1.1;
  const Eigen::LLT<MeasurementMatrix> factor(s);
  EXPECT_EQ(log_normal_density(r, factor), log_normal_density(r, s));
  // And the value itself, by hand: -(r' S^-1 r + log|S| + 2 log 2 pi) / 2.
  const double expected = -0.5 * (r.dot(s.inverse() * r) + std::log(s.determinant()) + 2.0 * std::log(2.0 * kPi));
  EXPECT_NEAR(log_normal_density(r, factor), expected, 1e-12);
}

}  // namespace
}  // namespace infosched
