// The ray bearing update against independent computations: the position
// posterior and p(z) by brute-force integration on a polar grid, the velocity
// by importance sampling of the whole 4-D prior, and the unscented update
// where the receiver is far and both must agree.

#include "infosched/tracking/ray_bearing_update.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/math/gaussian.hpp"
#include "infosched/math/random.hpp"
#include "infosched/math/spd.hpp"
#include "infosched/model/constant_velocity.hpp"
#include "infosched/sensing/ukf_update.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"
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
// on a polar grid about the receiver: theta over z +- half_width_sigmas, r over
// [0, r_max] (the prior's mass must end well inside) in radial_nodes steps.
// Plain scalars in the inner loop: the suite also runs unoptimised under the
// sanitizers, where fixed-size Eigen temporaries cost a hundredfold.
GridPosterior grid_posterior(const GaussianComponent& c, double z, double sigma, const Vector2& s,
                             double r_max = 60.0, int radial_nodes = 6001, double half_width_sigmas = 10.0) {
  const double mx = c.mean[kX] - s.x(), my = c.mean[kY] - s.y();
  Matrix2 p;
  p << c.covariance(kX, kX), c.covariance(kX, kY), c.covariance(kY, kX), c.covariance(kY, kY);
  const Matrix2 info = p.inverse();
  const double ixx = info(0, 0), ixy = info(0, 1), iyy = info(1, 1);
  const double norm = 1.0 / (2.0 * kPi * std::sqrt(p.determinant()));
  const int nt = 4001, nr = radial_nodes;
  const double dt = 2.0 * half_width_sigmas * sigma / (nt - 1), dr = r_max / (nr - 1);
  // Moments about the receiver, shifted back at the end.
  double mass = 0.0, fx = 0.0, fy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (int i = 0; i < nt; ++i) {
    const double theta = z - half_width_sigmas * sigma + i * dt;
    const double wt = (i == 0 || i == nt - 1 ? 0.5 : 1.0) * dt * std::exp(-0.5 * std::pow((theta - z) / sigma, 2)) /
                      (std::sqrt(2.0 * kPi) * sigma);
    const double ct = std::cos(theta), st = std::sin(theta);
    for (int j = 1; j < nr; ++j) {
      const double r = j * dr;
      const double x = r * ct, y = r * st, dx = x - mx, dy = y - my;
      const double w = wt * (j == nr - 1 ? 0.5 : 1.0) * dr * r * norm *
                       std::exp(-0.5 * (ixx * dx * dx + 2.0 * ixy * dx * dy + iyy * dy * dy));
      mass += w;
      fx += w * x;
      fy += w * y;
      sxx += w * x * x;
      sxy += w * x * y;
      syy += w * y * y;
    }
  }
  const double ex = fx / mass, ey = fy / mass;
  Matrix2 covariance;
  covariance << sxx / mass - ex * ex, sxy / mass - ex * ey, sxy / mass - ex * ey, syy / mass - ey * ey;
  return {mass, s + Vector2(ex, ey), covariance};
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
    o.model.birth_rate_hz = 0.0;
    o.model.initial_tracks = {GaussianMixture({c})};
    o.ray_update.enabled = enabled;
    MultiBernoulliMixtureTracker tracker(o);
    Measurement m;
    m.pose.position = receiver;
    m.value = MeasurementVector::Constant(1, 0.7);
    tracker.update(m, test::BearingSensor(sigma, 1.0, declares), 0.0);
    return std::make_pair(tracker.counts().ray_updates, tracker.hypotheses()[0].tracks[0]->density);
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

TEST(RayBearingUpdate, TheTrackersDefaultUpdateIsTheIntegratedPosteriorWhereTheBearingCurvesAcrossIt) {
  // One known target, position std 4.4 m (as paper B's tracks near a
  // receiver), its receiver 3.5 to 9.5 std away along x, bearing noise 1 deg,
  // bearings across the component. With the default reach of the ray update
  // (10 std at 1 deg) the track's posterior is the grid's, within 1e-4 of
  // the posterior's std in its mean and 1e-4 in its variance (16 rays and the
  // grid both resolve it to about 1e-8); with a reach of 3 std the split
  // unscented update there misses by 25% (its NEES at each distance:
  // docs/data/ray_update_reach.md).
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
      o.model.birth_rate_hz = 0.0;
      o.model.initial_tracks = {GaussianMixture({c})};
      MultiBernoulliMixtureTracker tracker(o);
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

TEST(RayBearingUpdate, ItsReachFollowsTheBearingsNoise) {
  // Alike curvature 1 / (d^2 sigma), alike error of the unscented update: the
  // reach is 1 / sqrt(curvature_at_least sigma), capped by
  // receiver_within_std, or receiver_within_std alone with curvature 0.
  RayUpdateOptions o;
  o.curvature_at_least = 0.573;
  o.receiver_within_std = 10.0;
  EXPECT_NEAR(ray_update_reach(o, deg_to_rad(1.0)), 1.0 / std::sqrt(0.573 * deg_to_rad(1.0)), 1e-12);
  EXPECT_NEAR(ray_update_reach(o, deg_to_rad(3.0)) / ray_update_reach(o, deg_to_rad(1.0)), 1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(ray_update_reach(o, deg_to_rad(0.1)), 10.0);
  o.curvature_at_least = 0.0;
  EXPECT_EQ(ray_update_reach(o, deg_to_rad(3.0)), 10.0);

  // In the tracker: a receiver 7 std from the component takes the ray update
  // when its bearings have 1 deg of noise, not with 3 deg (reach 5.8).
  GaussianComponent c;
  c.weight = 1.0;
  c.mean << 0.0, 1.0, 0.0, -1.0;
  c.covariance = StateMatrix::Identity();
  c.covariance(kX, kX) = c.covariance(kY, kY) = 4.4 * 4.4;
  const auto ray_updates = [&](double sigma_deg) {
    TrackerOptions options;
    options.model.birth_rate_hz = 0.0;
    options.model.initial_tracks = {GaussianMixture({c})};
    MultiBernoulliMixtureTracker tracker(options);
    Measurement m;
    m.pose.position = Vector2(-7.0 * 4.4, 0.0);
    m.value = MeasurementVector::Constant(1, 0.01);
    tracker.update(m, test::BearingSensor(deg_to_rad(sigma_deg), 1.0, true), 0.0);
    return tracker.counts().ray_updates;
  };
  EXPECT_EQ(ray_updates(1.0), 1);
  EXPECT_EQ(ray_updates(3.0), 0);
}

// A component of the EKF/UKF toolbox's bearings-only demo (receivers one to
// two units away, bearings of 0.05 rad): position std `along` on the ray from
// the receiver and `across` it, velocity std 3 correlated 0.9 with position.
GaussianComponent narrow_across_the_ray(const Vector2& receiver, double distance, double along, double across) {
  const double angle = 0.4;
  const Vector2 u(std::cos(angle), std::sin(angle)), v(-std::sin(angle), std::cos(angle));
  Matrix2 pos = along * along * u * u.transpose() + across * across * v * v.transpose();
  GaussianComponent c;
  c.weight = 1.0;
  const Vector2 mean = receiver + distance * u;
  c.mean << mean.x(), 1.0, mean.y(), -0.5;
  // Velocity = 0.9 * (3 / std) * position offset + independent rest: the
  // joint covariance is SPD with a position-velocity correlation of 0.9.
  StateMatrix p = StateMatrix::Zero();
  const int ip[2] = {kX, kY}, iv[2] = {kVx, kVy};
  const Matrix2 vel = 9.0 * Matrix2::Identity();
  const Eigen::LLT<Matrix2> lp(pos);
  const Matrix2 root_v = vel.llt().matrixL();
  const Matrix2 cross = 0.9 * root_v * Matrix2(lp.matrixL()).transpose();
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      p(ip[i], ip[j]) = pos(i, j);
      p(iv[i], iv[j]) = vel(i, j);
      p(iv[i], ip[j]) = p(ip[j], iv[i]) = cross(i, j);
    }
  }
  c.covariance = p;
  return c;
}

TEST(RayBearingUpdate, MatchesTheIntegratedPosteriorWhereTheComponentIsNarrowAcrossTheRay) {
  // The toolbox's regime: a receiver 1 to 2 units from a component whose
  // spread across the ray, seen from the receiver, is 0.3 to 6 bearing stds.
  // The likelihood's own rays step over a prior that narrow (errors of 1e-3
  // to 1e-1); rays placed on the posterior's angle resolve it as the grid
  // does: 1e-4 of the posterior's std in the mean and 1e-3 of its trace in
  // the covariance (the grid's own error is about 1e-5). A needle along the
  // ray (100 : 1, reaching half-way to the receiver) has a heavy-tailed
  // angle that one Gaussian proposal holds to about 1e-2.
  const Vector2 receiver(-1.0, -2.0);
  const double sigma = 0.05;
  struct Case {
    double distance, across, mean_tolerance, covariance_tolerance;
  };
  for (const Case& k : {Case{1.0, 0.03, 1e-3, 1e-3}, Case{1.0, 0.3, 1e-4, 1e-3}, Case{2.0, 0.03, 1e-4, 1e-3},
                        Case{2.0, 0.3, 1e-4, 1e-3}, Case{2.0, 0.003, 1e-4, 1e-3}, Case{1.0, 0.003, 2e-2, 4e-2}}) {
    const GaussianComponent c = narrow_across_the_ray(receiver, k.distance, 0.3, k.across);
    for (const double off : {-1.0, 0.0, 2.5}) {  // the bearing, in bearing stds from the mean's
      const double z = 0.4 + off * sigma;
      const UkfUpdate u = ray_bearing_update(c, z, sigma, receiver);
      const GridPosterior g = grid_posterior(c, z, sigma, receiver, k.distance + 3.0, 1501);
      const double std = std::sqrt(g.covariance.trace());
      const std::string at = "distance " + std::to_string(k.distance) + " across " + std::to_string(k.across) +
                             " off " + std::to_string(off);
      EXPECT_NEAR(std::exp(u.log_likelihood), g.likelihood, k.mean_tolerance * g.likelihood) << at;
      EXPECT_NEAR(u.posterior.mean[kX], g.mean.x(), k.mean_tolerance * std) << at;
      EXPECT_NEAR(u.posterior.mean[kY], g.mean.y(), k.mean_tolerance * std) << at;
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
          const int si = i == 0 ? kX : kY, sj = j == 0 ? kX : kY;
          EXPECT_NEAR(u.posterior.covariance(si, sj), g.covariance(i, j), k.covariance_tolerance * g.covariance.trace())
              << at;
        }
      }
      EXPECT_TRUE(is_symmetric_positive_definite(u.posterior.covariance)) << at;
    }
  }
}

TEST(RayBearingUpdate, ManyRaysAgreeWithSixteen) {
  // More rays refine the same integral: 64 and 200 agree with 16 to 1e-6 of
  // the posterior's std. The outer nodes' weights (1e-49 at 64, far below
  // 1e-16 at 200) must be right to their own size: the rays' importance
  // ratios are large there.
  const Vector2 receiver(-1.0, -2.0);
  for (const double across : {0.03, 0.3}) {
    const GaussianComponent c = narrow_across_the_ray(receiver, 1.5, 0.1, across);
    const UkfUpdate sixteen = ray_bearing_update(c, 0.42, 0.05, receiver, 16);
    const double std = std::sqrt(sixteen.posterior.covariance(kX, kX) + sixteen.posterior.covariance(kY, kY));
    for (const int n : {64, 200}) {
      const UkfUpdate many = ray_bearing_update(c, 0.42, 0.05, receiver, n);
      EXPECT_NEAR(many.log_likelihood, sixteen.log_likelihood, 1e-6) << n;
      EXPECT_LT((many.posterior.mean - sixteen.posterior.mean).norm(), 1e-6 * std) << n;
      EXPECT_LT((many.posterior.covariance - sixteen.posterior.covariance).norm(), 1e-6 * std * std) << n;
    }
  }
}

TEST(RayBearingUpdate, FindsThePosteriorWhenTheBearingIsFarOutInThePriorsAngle) {
  // After a manoeuvre the bearing lies many stds of its noise from where a
  // compact component points: the posterior sits at the prior's angle, far
  // from the likelihood's own nodes, and a linearised angle misplaces it
  // where the component is elongated. Against the grid (spanning both) to
  // 1e-2 of the posterior's std and 2e-2 of its trace; a needle along the
  // ray (10 : 1), whose angle is heavy-tailed, to 5e-2 and 15e-2.
  const Vector2 receiver(-1.0, -2.0);
  const double sigma = 0.05;
  struct Case {
    double distance, along, across, off, mean_tolerance, covariance_tolerance;
  };
  for (const Case& k : {Case{1.5, 0.07, 0.03, 8.0, 1e-2, 2e-2}, Case{2.0, 0.07, 0.03, 8.0, 1e-2, 2e-2},
                        Case{2.0, 0.07, 0.03, 12.0, 1e-2, 2e-2}, Case{1.5, 0.07, 0.07, 12.0, 1e-2, 2e-2},
                        Case{2.0, 0.07, 0.07, -12.0, 1e-2, 2e-2}, Case{2.0, 0.3, 0.03, 6.0, 5e-2, 15e-2}}) {
    const GaussianComponent c = narrow_across_the_ray(receiver, k.distance, k.along, k.across);
    const double z = 0.4 + k.off * sigma;
    const UkfUpdate u = ray_bearing_update(c, z, sigma, receiver);
    const GridPosterior g = grid_posterior(c, z, sigma, receiver, k.distance + 3.0, 1501, std::abs(k.off) + 6.0);
    const double std = std::sqrt(g.covariance.trace());
    const std::string at = "distance " + std::to_string(k.distance) + " along " + std::to_string(k.along) +
                           " across " + std::to_string(k.across) + " off " + std::to_string(k.off);
    EXPECT_NEAR(std::exp(u.log_likelihood), g.likelihood, k.mean_tolerance * g.likelihood) << at;
    EXPECT_LT((Vector2(u.posterior.mean[kX], u.posterior.mean[kY]) - g.mean).norm(), k.mean_tolerance * std) << at;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        const int si = i == 0 ? kX : kY, sj = j == 0 ? kX : kY;
        EXPECT_NEAR(u.posterior.covariance(si, sj), g.covariance(i, j), k.covariance_tolerance * g.covariance.trace())
            << at;
      }
    }
  }
}

TEST(RayBearingUpdate, ASequenceInTheToolboxRegimeIsConsistent) {
  // The toolbox demo's filter (two receivers at (-1, -2) and (1, 1), bearings
  // of 0.05 rad every 0.01 s, q = 0.1, prior diag(0.1, 10, 0.1, 10)) with
  // every update along the rays, over 300 targets drawn from the filter's own
  // model: after 100 steps the position NEES averages 2 (its Monte Carlo std
  // is 2 / sqrt(300) = 0.12; the bound is 4 of them), and the error is at
  // most the unscented filter's on the same data.
  const Vector2 receivers[2] = {{-1.0, -2.0}, {1.0, 1.0}};
  const double sigma = 0.05, q = 0.1, dt = 0.01;
  const int runs = 300, steps = 100;
  const test::BearingSensor sensor(sigma, 1.0, true);
  const UnscentedTransform ut;
  double nees = 0.0, ray_error = 0.0, ukf_error = 0.0;
  for (int run = 0; run < runs; ++run) {
    auto rng = make_keyed_generator(71, static_cast<std::uint64_t>(run));
    GaussianComponent prior;
    prior.weight = 1.0;
    prior.mean = StateVector::Zero();
    prior.covariance = StateVector(0.1, 10.0, 0.1, 10.0).asDiagonal();
    const Eigen::Matrix4d l0 = prior.covariance.llt().matrixL();
    StateVector e0;
    for (int i = 0; i < 4; ++i) e0[i] = standard_normal(rng);
    StateVector truth = prior.mean + l0 * e0;
    GaussianComponent ray = prior, ukf = prior;
    const Eigen::Matrix4d lq = cv_process_noise(q, dt).llt().matrixL();
    for (int k = 0; k < steps; ++k) {
      StateVector w;
      for (int i = 0; i < 4; ++i) w[i] = standard_normal(rng);
      truth = cv_transition(dt) * truth + lq * w;
      ray = predict_component(ray, q, dt);
      ukf = predict_component(ukf, q, dt);
      for (const Vector2& s : receivers) {
        const double z = wrap_angle(std::atan2(truth[kY] - s.y(), truth[kX] - s.x()) + sigma * standard_normal(rng));
        ray = ray_bearing_update(ray, z, sigma, s).posterior;
        PlatformPose pose;
        pose.position = s;
        ukf = ukf_update(ukf, MeasurementVector::Constant(1, z), sensor, pose, {}, ut).posterior;
      }
    }
    const Vector2 e(ray.mean[kX] - truth[kX], ray.mean[kY] - truth[kY]);
    Matrix2 p;
    p << ray.covariance(kX, kX), ray.covariance(kX, kY), ray.covariance(kY, kX), ray.covariance(kY, kY);
    nees += e.dot(p.inverse() * e) / runs;
    ray_error += e.squaredNorm() / runs;
    ukf_error += (Vector2(ukf.mean[kX] - truth[kX], ukf.mean[kY] - truth[kY])).squaredNorm() / runs;
  }
  EXPECT_NEAR(nees, 2.0, 4.0 * 2.0 / std::sqrt(static_cast<double>(runs)));
  EXPECT_LT(ray_error, ukf_error);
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
