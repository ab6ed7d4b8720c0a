// The closed-form rewards against an independent state-space computation of
// the expected divergence between Gaussian posterior and prior, the KL limit,
// and the Monte Carlo reference (linear-Gaussian, bearings and TDOA).

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

#include "infosched/conformance/gtest/conformance_suites.hpp"
#include "infosched/conformance/load_plugin.hpp"
#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/policy/reward_objective.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "support/bearing_sensor.hpp"

namespace infosched {
namespace {

const std::filesystem::path kBuiltins = INFOSCHED_BUILTIN_PLUGIN_DIR;

std::shared_ptr<const Reward> reward(const std::string& name, const std::map<std::string, ParameterValue>& p = {}) {
  return conformance::load_reward_plugin(kBuiltins / ("infosched_reward_" + name + ".so"), name, p);
}

// z = H x + v, v ~ N(0, R): any H and R, for the linear-Gaussian checks.
class MatrixSensor final : public SensorModel {
 public:
  MatrixSensor(MeasurementJacobian h, MeasurementMatrix r, double detection_probability = 1.0)
      : h_(std::move(h)), r_(std::move(r)), pd_(detection_probability) {}
  int measurement_dimension() const override { return static_cast<int>(h_.rows()); }
  std::span<const SettingSpec> settings() const override { return {}; }
  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    MeasurementSpace s;
    s.dimension = measurement_dimension();
    for (int i = 0; i < s.dimension; ++i) s.components[static_cast<std::size_t>(i)] = {false, -1e6, 1e6};
    return s;
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose&, const SensorSetting&) const override {
    return h_ * x;
  }
  MeasurementJacobian jacobian(const StateVector&, const PlatformPose&, const SensorSetting&) const override { return h_; }
  MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&, const SensorSetting&) const override {
    return r_;
  }
  MeasurementVector residual(const MeasurementVector& a, const MeasurementVector& b) const override { return a - b; }
  double detection_probability(const StateVector&, const PlatformPose&, const SensorSetting&) const override { return pd_; }
  MeasurementVector sample(const StateVector& x, const PlatformPose& p, const SensorSetting& s,
                           RandomGenerator& rng) const override {
    MeasurementVector w(h_.rows());
    for (int i = 0; i < w.size(); ++i) w[i] = standard_normal(rng);
    return measure(x, p, s) + MeasurementMatrix(r_.llt().matrixL()) * w;
  }
  GaussianMixture birth_density(const MeasurementVector&, const PlatformPose&, const SensorSetting&,
                                const BirthOptions&) const override {
    throw DegenerateGeometryError("not used");
  }

 private:
  MeasurementJacobian h_;
  MeasurementMatrix r_;
  double pd_;
};

StateMatrix random_covariance(RandomGenerator& rng) {
  StateMatrix a;
  for (int i = 0; i < 16; ++i) a(i) = 2.0 * uniform01(rng) - 1.0;
  return a * a.transpose() * 50.0 + StateMatrix::Identity() * 5.0;
}

MeasurementJacobian random_h(int rows, RandomGenerator& rng) {
  MeasurementJacobian h(rows, 4);
  for (int i = 0; i < rows * 4; ++i) h(i) = 2.0 * uniform01(rng) - 1.0;
  return h;
}

MeasurementMatrix random_r(int rows, RandomGenerator& rng) {
  MeasurementMatrix a(rows, rows);
  for (int i = 0; i < rows * rows; ++i) a(i) = uniform01(rng);
  return a * a.transpose() * 30.0 + MeasurementMatrix::Identity(rows, rows) * 10.0;
}

// Independent: expected Renyi (or KL, alpha = 1) divergence between the Kalman
// posterior and the prior, in state space (Gil, Alajaji and Linder 2013), with
// the expectation over the innovation taken analytically.
double state_space_expected_divergence(const StateMatrix& p, const Eigen::MatrixXd& h, const Eigen::MatrixXd& r,
                                       double alpha) {
  const Eigen::MatrixXd s = h * p * h.transpose() + r;
  const Eigen::MatrixXd k = p * h.transpose() * s.inverse();
  const StateMatrix post = p - k * s * k.transpose();
  const StateMatrix spread = k * s * k.transpose();  // E[Delta Delta']
  if (alpha == 1.0) {
    const StateMatrix pinv = p.inverse();
    return 0.5 * ((pinv * post).trace() + (pinv * spread).trace() - 4.0 + std::log(p.determinant() / post.determinant()));
  }
  const StateMatrix mix = alpha * p + (1.0 - alpha) * post;
  return 0.5 * alpha * (mix.inverse() * spread).trace() -
         std::log(mix.determinant() / (std::pow(post.determinant(), 1.0 - alpha) * std::pow(p.determinant(), alpha))) /
             (2.0 * (alpha - 1.0));
}

BeliefView single_component(const StateMatrix& p, const StateVector& mean = StateVector::Zero()) {
  BeliefView b;
  b.hypothesis_probabilities = {1.0};
  b.components.push_back(BeliefComponent{1.0, mean, p, 0, 0});
  return b;
}

// One component at `mean`, position std `position_std_m` on each axis and
// velocity std 5 m/s.
BeliefView target_at(const StateVector& mean, double position_std_m) {
  StateMatrix p = StateMatrix::Identity() * 25.0;
  p(kX, kX) = p(kY, kY) = position_std_m * position_std_m;
  return single_component(p, mean);
}

PlannedMeasurement planned(const SensorModel& s, Vector2 position = Vector2::Zero(), SensorSetting setting = {}) {
  PlannedMeasurement m;
  m.model = &s;
  m.pose.position = position;
  m.setting = setting;
  return m;
}

TEST(ClosedFormRewards, MatchTheStateSpaceComputationFor1DAnd2DMeasurements) {
  auto rng = make_keyed_generator(17);
  const auto renyi = reward("renyi", {{"alpha", 0.5}});
  const auto renyi_low = reward("renyi", {{"alpha", 0.2}});
  const auto kl = reward("kl");
  for (int trial = 0; trial < 20; ++trial) {
    for (int d : {1, 2}) {
      const StateMatrix p = random_covariance(rng);
      const MatrixSensor sensor(random_h(d, rng), random_r(d, rng));
      const BeliefView b = single_component(p);
      const std::vector<PlannedMeasurement> plan{planned(sensor)};
      const Eigen::MatrixXd h = sensor.jacobian({}, {}, {}), r = sensor.noise_covariance({}, {}, {});
      for (const auto& [rw, alpha] : {std::pair{renyi, 0.5}, std::pair{renyi_low, 0.2}, std::pair{kl, 1.0}}) {
        const double expected = state_space_expected_divergence(p, h, r, alpha);
        const double got = rw->evaluate(b, plan, rng).value;
        EXPECT_NEAR(got, expected, 1e-9 * std::abs(expected)) << "d = " << d << ", alpha = " << alpha;
      }
    }
  }
}

// `count` components of one target scattered over 3 km around the origin,
// each its own random covariance; component `at_sensor` sits at the origin,
// where the kernel tests put their sensors.
BeliefView scattered_components(int count, int at_sensor, RandomGenerator& rng) {
  BeliefView b;
  b.hypothesis_probabilities = {1.0};
  for (int i = 0; i < count; ++i) {
    StateVector mean;
    mean << 3000.0 * uniform01(rng) - 1500.0, 10.0, 3000.0 * uniform01(rng) - 1500.0, -5.0;
    if (i == at_sensor) mean << 0.0, 3.0, 0.0, -1.0;
    b.components.push_back(BeliefComponent{0.5 * uniform01(rng) + 0.01, mean, random_covariance(rng), 0, i});
  }
  return b;
}

std::shared_ptr<const SensorModel> aoa_with(const std::map<std::string, ParameterValue>& values) {
  return conformance::load_sensor_plugin(kBuiltins / "infosched_sensor_aoa.so", "aoa", values);
}

// The separable kernel (the belief gathered into arrays, each sensor's
// linearise_scalar, the divergence element by element) against the
// state-space computation component by component: many components (an odd
// count, for the vector loop's remainder), a bearing (no velocity terms; one
// component at the sensor, which contributes nothing) and a sensor with
// velocity terms, both through the sensors' default linearise_scalar and the
// aoa plugin's own.
TEST(ClosedFormRewards, TheSeparableKernelMatchesTheSumOverComponents) {
  auto rng = make_keyed_generator(23);
  const test::BearingSensor bearing(0.02, 0.8);
  const MatrixSensor linear(random_h(1, rng), random_r(1, rng), 0.7);
  const auto aoa = aoa_with({{"sigma_deg", 1.5}, {"detection_probability", 0.9}});
  const auto fading_aoa = aoa_with({{"detection_probability", 0.9}, {"detection_half_range_m", 1500.0}});
  BeliefView b = scattered_components(37, 11, rng);
  b.components[5].weight = 0.0;  // left out
  for (const auto& [name, alpha] : {std::pair{"renyi", 0.5}, std::pair{"renyi", 0.3}, std::pair{"kl", 1.0}}) {
    const auto rw = name == std::string("kl") ? reward("kl", {{"mode", std::string("separable")}})
                                              : reward("renyi", {{"alpha", alpha}, {"mode", std::string("separable")}});
    for (const SensorModel* sensor : {static_cast<const SensorModel*>(&bearing), static_cast<const SensorModel*>(&linear),
                                      static_cast<const SensorModel*>(aoa.get()), static_cast<const SensorModel*>(fading_aoa.get())}) {
      double expected = 0.0;
      for (const BeliefComponent& c : b.components) {
        if (c.weight <= 0.0) continue;
        try {
          const double pd = sensor->detection_probability(c.mean, {}, {});
          const Eigen::MatrixXd h = sensor->jacobian(c.mean, {}, {}), r = sensor->noise_covariance(c.mean, {}, {});
          expected += c.weight * pd * state_space_expected_divergence(c.covariance, h, r, alpha);
        } catch (const DegenerateGeometryError&) {
        }
      }
      const std::vector<PlannedMeasurement> plan{planned(*sensor)};
      const double got = rw->evaluate(b, plan, rng).value;
      EXPECT_NEAR(got, expected, 1e-9 * std::abs(expected)) << name << " alpha " << alpha;
    }
  }
}

// The kernel's scalar Renyi divergence against the formula in long double
// with its trace term as a / (1 + a), over psi from a measurement that
// barely informs to one that pins the state: relative error within 1e-14.
// The same for the joint kernel of two scalar measurements and for one 2-D
// measurement (the matrix form). Taking the trace
// term as 1 - 1 / (1 + a) loses digits at small psi (4% at 1e-14) and fails
// here.
TEST(ClosedFormRewards, TheScalarRenyiKernelKeepsItsDigitsAtEveryScale) {
  auto rng = make_keyed_generator(29);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(1, 4), r = Eigen::MatrixXd::Identity(1, 1);
  h(0, 0) = 1.0;
  const MatrixSensor sensor(h, r);
  const std::vector<PlannedMeasurement> plan{planned(sensor)};
  Eigen::MatrixXd hy = Eigen::MatrixXd::Zero(1, 4);
  hy(0, 2) = 1.0;
  const MatrixSensor sensor_y(hy, r);
  const std::vector<PlannedMeasurement> pair{planned(sensor), planned(sensor_y)};
  Eigen::MatrixXd hxy = Eigen::MatrixXd::Zero(2, 4);
  hxy(0, 0) = hxy(1, 2) = 1.0;
  const MatrixSensor sensor_xy(hxy, Eigen::MatrixXd::Identity(2, 2));
  const std::vector<PlannedMeasurement> plan_2d{planned(sensor_xy)};
  for (const double alpha : {0.5, 0.3}) {
    const auto renyi = reward("renyi", {{"alpha", alpha}, {"mode", std::string("separable")}});
    const auto joint = reward("renyi", {{"alpha", alpha}, {"mode", std::string("joint")}});
    for (const double psi : {1e-14, 1e-10, 3e-7, 1e-4, 0.03, 0.5, 1.0, 7.0, 1e3, 1e6, 1e12}) {
      StateMatrix p = StateMatrix::Identity();
      p(0, 0) = psi;  // psi = h P h' / r
      const long double u = psi, a = alpha * u, al = alpha;
      const long double expected = (std::log1p(a) - al * std::log1p(u)) / (2 * (1 - al)) + a / (1 + a) / 2;
      const double got = renyi->evaluate(single_component(p), plan, rng).value;
      EXPECT_NEAR(got, static_cast<double>(expected), 1e-14 * static_cast<double>(expected))
          << "alpha = " << alpha << ", psi = " << psi;
      // Joint, two sensors on independent coordinates (Psi = psi I): twice that.
      p(2, 2) = psi;
      const double both = joint->evaluate(single_component(p), pair, rng).value;
      EXPECT_NEAR(both, 2.0 * static_cast<double>(expected), 2e-14 * static_cast<double>(expected))
          << "joint, alpha = " << alpha << ", psi = " << psi;
      // One 2-D measurement of the same (the matrix form, over Psi's eigenvalues).
      const double stacked = renyi->evaluate(single_component(p), plan_2d, rng).value;
      EXPECT_NEAR(stacked, 2.0 * static_cast<double>(expected), 2e-14 * static_cast<double>(expected))
          << "2-D, alpha = " << alpha << ", psi = " << psi;
    }
  }
}

TEST(ClosedFormRewards, JointModeMatchesTheStackedStateSpaceComputation) {
  auto rng = make_keyed_generator(19);
  const auto renyi = reward("renyi", {{"alpha", 0.5}, {"mode", std::string("joint")}});
  const auto separable = reward("renyi", {{"alpha", 0.5}, {"mode", std::string("separable")}});
  for (int trial = 0; trial < 10; ++trial) {
    const StateMatrix p = random_covariance(rng);
    const MatrixSensor a(random_h(1, rng), random_r(1, rng)), b(random_h(2, rng), random_r(2, rng));
    Eigen::MatrixXd h(3, 4), r = Eigen::MatrixXd::Zero(3, 3);
    h << Eigen::MatrixXd(a.jacobian({}, {}, {})), Eigen::MatrixXd(b.jacobian({}, {}, {}));
    r.topLeftCorner(1, 1) = a.noise_covariance({}, {}, {});
    r.bottomRightCorner(2, 2) = b.noise_covariance({}, {}, {});
    const std::vector<PlannedMeasurement> plan{planned(a), planned(b)};
    const double expected = state_space_expected_divergence(p, h, r, 0.5);
    EXPECT_NEAR(renyi->evaluate(single_component(p), plan, rng).value, expected, 1e-9 * expected);
    // Diminishing returns: jointly less than the two alone added up (the
    // separable sum without its 1/m).
    const double alone = 2.0 * separable->evaluate(single_component(p), plan, rng).value;
    EXPECT_LT(expected, alone);
  }
}

// The joint kernel of two scalar measurements (the 2 x 2 Psi in arrays, the
// detection patterns in closed form) against the stacked state-space
// computation component by component: bearings with and without velocity
// terms, P_D below and at 1, one component at the bearing sensor (which then
// cannot detect it), Renyi at two orders and KL.
TEST(ClosedFormRewards, TheJointKernelOfTwoScalarSensorsMatchesTheStackedComputation) {
  auto rng = make_keyed_generator(29);
  const test::BearingSensor bearing(0.02, 0.8);
  const MatrixSensor linear(random_h(1, rng), random_r(1, rng), 0.7), certain(random_h(1, rng), random_r(1, rng));
  const auto aoa = aoa_with({{"sigma_deg", 1.5}, {"detection_probability", 0.9}});
  const auto fading_aoa = aoa_with({{"detection_probability", 0.9}, {"detection_half_range_m", 1500.0}});
  BeliefView b = scattered_components(29, 7, rng);
  const auto value_of = [](const SensorModel& s, const BeliefComponent& c, Vector2 at, double& pd, Eigen::MatrixXd& h,
                           Eigen::MatrixXd& r) {
    PlatformPose pose;
    pose.position = at;
    try {
      pd = s.detection_probability(c.mean, pose, {});
      h = s.jacobian(c.mean, pose, {});
      r = s.noise_covariance(c.mean, pose, {});
    } catch (const DegenerateGeometryError&) {
      pd = 0.0;
    }
  };
  const Vector2 second_position(400.0, -300.0);
  using Pair = std::pair<const SensorModel*, const SensorModel*>;
  for (const auto& [name, alpha] : {std::pair{"renyi", 0.5}, std::pair{"renyi", 0.3}, std::pair{"kl", 1.0}}) {
    std::map<std::string, ParameterValue> params{{"mode", std::string("joint")}};
    if (alpha < 1.0) params["alpha"] = alpha;
    const auto rw = reward(name, params);
    for (const auto& [s1, s2] : {Pair{&bearing, &linear}, Pair{aoa.get(), aoa.get()}, Pair{&certain, &certain},
                                  Pair{&linear, &bearing}}) {
      double expected = 0.0;
      for (const BeliefComponent& c : b.components) {
        double p1 = 0.0, p2 = 0.0;
        Eigen::MatrixXd h1, r1, h2, r2;
        value_of(*s1, c, Vector2::Zero(), p1, h1, r1);
        value_of(*s2, c, second_position, p2, h2, r2);
        double e = 0.0;
        if (p1 > 0.0) e += p1 * (1.0 - p2) * state_space_expected_divergence(c.covariance, h1, r1, alpha);
        if (p2 > 0.0) e += (1.0 - p1) * p2 * state_space_expected_divergence(c.covariance, h2, r2, alpha);
        if (p1 > 0.0 && p2 > 0.0) {
          Eigen::MatrixXd h(2, 4), r = Eigen::MatrixXd::Zero(2, 2);
          h << h1, h2;
          r(0, 0) = r1(0, 0);
          r(1, 1) = r2(0, 0);
          e += p1 * p2 * state_space_expected_divergence(c.covariance, h, r, alpha);
        }
        expected += c.weight * e;
      }
      const std::vector<PlannedMeasurement> plan{planned(*s1), planned(*s2, second_position)};
      const double got = rw->evaluate(b, plan, rng).value;
      EXPECT_NEAR(got, expected, 1e-9 * std::abs(expected)) << name << " alpha " << alpha;
    }
  }
}

// The same for 3 to 6 scalar measurements (the exact expectation over up to
// 64 detection patterns, detection_patterns.hpp) against the state-space
// computation of every pattern, component by component: bearings from the
// test sensor and the aoa plugin, linear sensors with velocity terms, P_D
// from 0.05 to 1, one component at the first sensor. The unscented
// linearisation (its own loop) with linear sensors, where it is exact.
TEST(ClosedFormRewards, TheJointRewardOfManyScalarSensorsIsTheExpectationOverEveryDetectionPattern) {
  auto rng = make_keyed_generator(37);
  const test::BearingSensor bearing(0.02, 0.8);
  const MatrixSensor rare(random_h(1, rng), random_r(1, rng), 0.05), likely(random_h(1, rng), random_r(1, rng), 0.7),
      certain(random_h(1, rng), random_r(1, rng));
  const auto aoa = aoa_with({{"sigma_deg", 1.5}, {"detection_probability", 0.85}});
  const BeliefView b = scattered_components(11, 4, rng);
  const std::vector<const SensorModel*> sensors{&bearing, &likely, aoa.get(), &rare, &certain, aoa.get()};
  const std::vector<Vector2> at{{0.0, 0.0}, {0.0, 0.0}, {400.0, -300.0}, {0.0, 0.0}, {0.0, 0.0}, {-900.0, 1200.0}};
  const std::vector<const SensorModel*> linear{&likely, &rare, &certain, &likely};
  for (const std::string linearisation : {"jacobian", "unscented"}) {
    const auto& used = linearisation == "jacobian" ? sensors : linear;
    for (const auto& [name, alpha] : {std::pair{"renyi", 0.5}, std::pair{"renyi", 0.2}, std::pair{"kl", 1.0}}) {
      std::map<std::string, ParameterValue> params{{"mode", std::string("joint")}, {"linearisation", linearisation}};
      if (alpha < 1.0) params["alpha"] = alpha;
      const auto rw = reward(name, params);
      for (std::size_t k = 3; k <= used.size(); ++k) {
        std::vector<PlannedMeasurement> plan;
        for (std::size_t i = 0; i < k; ++i) plan.push_back(planned(*used[i], at[i]));
        double expected = 0.0;
        for (const BeliefComponent& c : b.components) {
          std::vector<double> pd(k, 0.0);
          std::vector<Eigen::MatrixXd> h(k), r(k);
          for (std::size_t i = 0; i < k; ++i) {
            try {
              pd[i] = used[i]->detection_probability(c.mean, plan[i].pose, {});
              h[i] = used[i]->jacobian(c.mean, plan[i].pose, {});
              r[i] = used[i]->noise_covariance(c.mean, plan[i].pose, {});
            } catch (const DegenerateGeometryError&) {
              pd[i] = 0.0;
            }
          }
          for (unsigned s = 1; s < (1u << k); ++s) {
            double probability = 1.0;
            std::vector<std::size_t> in;
            for (std::size_t i = 0; i < k; ++i) {
              const bool detected = (s >> i) & 1u;
              probability *= detected ? pd[i] : 1.0 - pd[i];
              if (detected) in.push_back(i);
            }
            if (probability == 0.0) continue;
            const auto n = static_cast<Eigen::Index>(in.size());
            Eigen::MatrixXd hs(n, 4), rs = Eigen::MatrixXd::Zero(n, n);
            for (Eigen::Index j = 0; j < n; ++j) {
              hs.row(j) = h[in[static_cast<std::size_t>(j)]];
              rs(j, j) = r[in[static_cast<std::size_t>(j)]](0, 0);
            }
            expected += c.weight * probability * state_space_expected_divergence(c.covariance, hs, rs, alpha);
          }
        }
        EXPECT_NEAR(rw->evaluate(b, plan, rng).value, expected, 1e-9 * expected)
            << name << " alpha " << alpha << " " << linearisation << " k " << k;
      }
    }
  }
}

// A coordinate step's candidates through evaluate_alternatives (the
// unchanged entries' patterns once, each candidate's on top) against
// evaluate() of each whole plan: 1 to 6 scalar measurements, every entry
// changing in turn, candidates that cannot see some components.
TEST(ClosedFormRewards, TheJointRewardsAlternativesEqualEachWholePlan) {
  auto rng = make_keyed_generator(39);
  const test::BearingSensor bearing(0.02, 0.8);
  const MatrixSensor likely(random_h(1, rng), random_r(1, rng), 0.7), certain(random_h(1, rng), random_r(1, rng));
  const auto aoa = aoa_with({{"sigma_deg", 1.5}, {"detection_probability", 0.85}, {"detection_half_range_m", 900.0}});
  const BeliefView b = scattered_components(9, 2, rng);
  const std::vector<const SensorModel*> sensors{aoa.get(), &bearing, &likely, aoa.get(), &certain, &bearing};
  const std::vector<Vector2> at{{0.0, 0.0}, {700.0, 100.0}, {0.0, 0.0}, {-600.0, 800.0}, {0.0, 0.0}, {300.0, -900.0}};
  std::vector<PlannedMeasurement> candidates{planned(*aoa, {200.0, 200.0}), planned(bearing, {0.0, 0.0}),
                                             planned(certain), planned(*aoa, {-1400.0, 50.0})};
  for (const auto& [name, alpha] : {std::pair{"renyi", 0.5}, std::pair{"kl", 1.0}}) {
    std::map<std::string, ParameterValue> params{{"mode", std::string("joint")}};
    if (alpha < 1.0) params["alpha"] = alpha;
    const auto rw = reward(name, params);
    for (std::size_t k = 1; k <= sensors.size(); ++k) {
      std::vector<PlannedMeasurement> plan;
      for (std::size_t i = 0; i < k; ++i) plan.push_back(planned(*sensors[i], at[i]));
      for (std::size_t changing = 0; changing < k; ++changing) {
        std::vector<RewardEstimate> out(candidates.size());
        rw->evaluate_alternatives(b, plan, changing, candidates, rng, out);
        for (std::size_t i = 0; i < candidates.size(); ++i) {
          std::vector<PlannedMeasurement> trial = plan;
          trial[changing] = candidates[i];
          const double whole = rw->evaluate(b, trial, rng).value;
          EXPECT_NEAR(out[i].value, whole, 1e-12 * whole) << name << " k " << k << " entry " << changing << " candidate " << i;
        }
      }
    }
  }
}

TEST(ClosedFormRewards, AlternativesRefuseAnEntryOutsideThePlanAndAMismatchedOutput) {
  // The default (here a separable reward's) and the joint kernel alike.
  auto rng = make_keyed_generator(59);
  const test::BearingSensor bearing(0.02);
  const BeliefView b = target_at((StateVector() << 1000.0, 0.0, 800.0, 0.0).finished(), 200.0);
  const std::vector<PlannedMeasurement> plan{planned(bearing), planned(bearing, {1.0, 0.0})};
  const std::vector<PlannedMeasurement> candidates{planned(bearing, {0.0, 50.0})};
  for (const std::string mode : {"separable", "joint"}) {
    const auto rw = reward("renyi", {{"mode", mode}});
    std::vector<RewardEstimate> one(1), two(2);
    EXPECT_THROW(rw->evaluate_alternatives(b, plan, 2, candidates, rng, one), ParameterError) << mode;
    EXPECT_THROW(rw->evaluate_alternatives(b, plan, 0, candidates, rng, two), ParameterError) << mode;
    EXPECT_NO_THROW(rw->evaluate_alternatives(b, plan, 1, candidates, rng, one)) << mode;
  }
}

TEST(ClosedFormRewards, DetectionProbabilityIsTheExpectationOverWhichSensorsDetect) {
  // The reward contract (reward.hpp): a measurement arrives with its P_D and a
  // miss teaches nothing. Against the state-space computation per detection
  // pattern, for both modes, both linearisations, Renyi and KL.
  auto rng = make_keyed_generator(31);
  for (const std::string linearisation : {"jacobian", "unscented"}) {
    for (const double alpha : {0.5, 1.0}) {
      const std::string name = alpha == 1.0 ? "kl" : "renyi";
      std::map<std::string, ParameterValue> params{{"linearisation", linearisation}, {"mode", std::string("separable")}};
      if (alpha < 1.0) params["alpha"] = alpha;
      const auto separable = reward(name, params);
      params["mode"] = std::string("joint");
      const auto joint = reward(name, params);
      for (int trial = 0; trial < 5; ++trial) {
        const StateMatrix p = random_covariance(rng);
        const double pa = 0.7, pb = 0.4;
        const MatrixSensor a(random_h(1, rng), random_r(1, rng), pa), b(random_h(2, rng), random_r(2, rng), pb);
        const Eigen::MatrixXd ha = a.jacobian({}, {}, {}), hb = b.jacobian({}, {}, {});
        const Eigen::MatrixXd ra = a.noise_covariance({}, {}, {}), rb = b.noise_covariance({}, {}, {});
        Eigen::MatrixXd h(3, 4), r = Eigen::MatrixXd::Zero(3, 3);
        h << ha, hb;
        r.topLeftCorner(1, 1) = ra;
        r.bottomRightCorner(2, 2) = rb;
        const double only_a = state_space_expected_divergence(p, ha, ra, alpha);
        const double only_b = state_space_expected_divergence(p, hb, rb, alpha);
        const double both = state_space_expected_divergence(p, h, r, alpha);
        const std::vector<PlannedMeasurement> plan{planned(a), planned(b)};
        const double expected_joint = pa * pb * both + pa * (1 - pb) * only_a + (1 - pa) * pb * only_b;
        EXPECT_NEAR(joint->evaluate(single_component(p), plan, rng).value, expected_joint, 1e-9 * expected_joint)
            << name << " " << linearisation;
        const double expected_separable = 0.5 * (pa * only_a + pb * only_b);
        EXPECT_NEAR(separable->evaluate(single_component(p), plan, rng).value, expected_separable,
                    1e-9 * expected_separable)
            << name << " " << linearisation;
      }
    }
  }
}

TEST(RewardObjective, OnePlatformAtATimeEqualsTheWholePlanOnRandomBeliefs) {
  // The separable fast path (the other platforms' terms once, then one term
  // per candidate) against evaluate() of each whole joint action; and the
  // generic path for a joint reward.
  auto rng = make_keyed_generator(37);
  const test::BearingSensor sharp(0.01, 0.9), coarse(0.05);
  std::vector<PlatformAtDecision> platforms(3);
  for (std::size_t j = 0; j < platforms.size(); ++j) {
    platforms[j].now.position = {1000.0 * j, -800.0 + 300.0 * j};
    platforms[j].scripted_future = platforms[j].now;
    platforms[j].controlled = j != 1;
    platforms[j].sensors = {&sharp, &coarse};
  }
  for (const std::string mode : {"separable", "joint"}) {
    const auto r = reward("renyi", {{"mode", mode}});
    for (int trial = 0; trial < 20; ++trial) {
      BeliefView belief;
      belief.hypothesis_probabilities = {1.0};
      const int components = 1 + trial % 4;
      for (int a = 0; a < components; ++a) {
        StateVector mean;
        mean << 3000 * uniform01(rng), 10, 3000 * uniform01(rng) + 500, -5;
        belief.components.push_back({1.0 / components, mean, random_covariance(rng) * 100.0, 0, a % 2});
      }
      const RewardObjective objective(*r, belief, platforms, 2.0, rng);
      std::vector<PlatformAction> base(3);
      for (auto& a : base) {
        a.sensor = uniform01(rng) < 0.5 ? 0 : 1;
        a.velocity = {40 * uniform01(rng) - 20, 40 * uniform01(rng) - 20};
      }
      for (int p = 0; p < 3; ++p) {
        std::vector<PlatformAction> candidates(5);
        for (auto& c : candidates) {
          c.sensor = uniform01(rng) < 0.5 ? 0 : 1;
          if (platforms[static_cast<std::size_t>(p)].controlled) c.velocity = {50 * uniform01(rng) - 25, 50 * uniform01(rng) - 25};
        }
        std::vector<double> fast(candidates.size());
        objective.evaluate_platform(p, base, candidates, fast);
        for (std::size_t i = 0; i < candidates.size(); ++i) {
          std::vector<PlatformAction> joint = base;
          joint[static_cast<std::size_t>(p)] = candidates[i];
          // The reward of the whole plan, computed here rather than by the
          // objective (which remembers separable terms).
          std::vector<PlannedMeasurement> plan;
          for (std::size_t j = 0; j < joint.size(); ++j) {
            PlannedMeasurement m;
            m.platform = static_cast<int>(j);
            m.sensor = joint[j].sensor;
            m.model = platforms[j].sensors[static_cast<std::size_t>(joint[j].sensor)];
            m.pose = platforms[j].now;
            if (platforms[j].controlled) {
              m.pose.position += 2.0 * joint[j].velocity;
              m.pose.velocity = joint[j].velocity;
            }
            m.pose.time_s += 2.0;
            plan.push_back(m);
          }
          const double whole = r->evaluate(belief, plan, rng).value;
          EXPECT_NEAR(fast[i], whole, 1e-12 * whole) << mode << " platform " << p << " candidate " << i;
          EXPECT_NEAR(objective.evaluate(joint), whole, 1e-12 * whole) << mode << " platform " << p;
        }
      }
    }
  }
}

// Counts the evaluations of the reward it wraps.
class CountingReward final : public Reward {
 public:
  explicit CountingReward(std::shared_ptr<const Reward> inner) : inner_(std::move(inner)) {}
  RewardProperties properties() const override { return inner_->properties(); }
  RewardEstimate evaluate(const BeliefView& belief, std::span<const PlannedMeasurement> plan,
                          RandomGenerator& rng) const override {
    ++calls;
    return inner_->evaluate(belief, plan, rng);
  }
  mutable int calls = 0;

 private:
  std::shared_ptr<const Reward> inner_;
};

TEST(RewardObjective, ASeparableRewardIsEvaluatedOncePerPlatformAction) {
  // Every joint action of 3 platforms x 4 actions (64) and every coordinate
  // step: 12 distinct (platform, action) terms, each computed once.
  auto rng = make_keyed_generator(41);
  const test::BearingSensor sensor(0.02, 0.8);
  std::vector<PlatformAtDecision> platforms(3);
  for (std::size_t j = 0; j < platforms.size(); ++j) {
    platforms[j].now.position = {900.0 * j, -500.0 + 200.0 * j};
    platforms[j].scripted_future = platforms[j].now;
    platforms[j].controlled = true;
    platforms[j].sensors = {&sensor};
  }
  BeliefView belief;
  belief.hypothesis_probabilities = {1.0};
  belief.components.push_back({1.0, StateVector(2000, 3, 2500, -1), random_covariance(rng) * 100.0, 0, 0});
  std::vector<PlatformAction> actions(4);
  for (std::size_t i = 0; i < actions.size(); ++i) actions[i].velocity = {10.0 * i, -5.0 * i};
  for (const std::string mode : {"separable", "joint"}) {
    const CountingReward counting(reward("renyi", {{"mode", mode}}));
    const RewardObjective objective(counting, belief, platforms, 2.0, rng);
    std::vector<double> values;
    for (const auto& a0 : actions)
      for (const auto& a1 : actions)
        for (const auto& a2 : actions) values.push_back(objective.evaluate(std::vector{a0, a1, a2}));
    std::vector<double> step(actions.size());
    for (int p = 0; p < 3; ++p) objective.evaluate_platform(p, std::vector{actions[1], actions[2], actions[3]}, actions, step);
    EXPECT_EQ(counting.calls, mode == "separable" ? 12 : 64 + 12) << mode;
    // A remembered term gives the value computed afresh.
    const RewardObjective fresh(counting, belief, platforms, 2.0, rng);
    EXPECT_EQ(fresh.evaluate(std::vector{actions[3], actions[0], actions[2]}), values[3 * 16 + 0 * 4 + 2]) << mode;
  }
}

TEST(ClosedFormRewards, RenyiTendsToKlAsAlphaTendsToOne) {
  auto rng = make_keyed_generator(23);
  const StateMatrix p = random_covariance(rng);
  const MatrixSensor sensor(random_h(2, rng), random_r(2, rng));
  const std::vector<PlannedMeasurement> plan{planned(sensor)};
  const double kl = reward("kl")->evaluate(single_component(p), plan, rng).value;
  double previous_gap = std::numeric_limits<double>::infinity();
  for (double alpha : {0.9, 0.99, 0.999, 0.9999}) {
    const double v = reward("renyi", {{"alpha", alpha}})->evaluate(single_component(p), plan, rng).value;
    const double gap = std::abs(v - kl);
    EXPECT_LT(gap, previous_gap);
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-3 * kl);
}

TEST(ClosedFormRewards, WeightsAndDetectionProbabilityScaleTheSum) {
  auto rng = make_keyed_generator(29);
  const StateMatrix p = random_covariance(rng);
  const MatrixSensor sensor(random_h(1, rng), random_r(1, rng));
  const std::vector<PlannedMeasurement> one{planned(sensor)}, two{planned(sensor), planned(sensor)};
  const auto renyi = reward("renyi", {{"mode", std::string("separable")}});
  BeliefView b = single_component(p);
  const double base = renyi->evaluate(b, one, rng).value;
  b.components[0].weight = 0.25;
  EXPECT_NEAR(renyi->evaluate(b, one, rng).value, 0.25 * base, 1e-12);
  // Separable: the same sensor twice, each with P(j) = 1/2.
  EXPECT_NEAR(renyi->evaluate(b, two, rng).value, 0.25 * base, 1e-12);
}

TEST(ClosedFormRewards, UnscentedLinearisationIsExactForLinearSensors) {
  auto rng = make_keyed_generator(43);
  for (const std::string mode : {"separable", "joint"}) {
    const auto jacobian = reward("renyi", {{"mode", mode}});
    const auto unscented = reward("renyi", {{"mode", mode}, {"linearisation", std::string("unscented")}});
    for (int trial = 0; trial < 5; ++trial) {
      const StateMatrix p = random_covariance(rng);
      const MatrixSensor a(random_h(1, rng), random_r(1, rng)), b(random_h(2, rng), random_r(2, rng));
      const std::vector<PlannedMeasurement> plan{planned(a), planned(b)};
      const double exact = jacobian->evaluate(single_component(p), plan, rng).value;
      EXPECT_NEAR(unscented->evaluate(single_component(p), plan, rng).value, exact, 1e-9 * exact) << mode;
    }
  }
}

TEST(ClosedFormRewards, UnscentedLinearisationStaysBoundedAtShortRange) {
  // A bearing 20 m from a component of 300 m position std: the Jacobian's Psi
  // is (300 / 20)^2 / sigma^2, the unscented one is bounded by the spread of
  // an angle.
  auto rng = make_keyed_generator(47);
  const auto aoa = conformance::load_sensor_plugin(kBuiltins / "infosched_sensor_aoa.so", "aoa");
  const BeliefView target = target_at((StateVector() << 20, 0, 0, 0).finished(), 300.0);
  const std::vector<PlannedMeasurement> plan{planned(*aoa)};
  const double jacobian = reward("kl")->evaluate(target, plan, rng).value;
  const double unscented = reward("kl", {{"linearisation", std::string("unscented")}})->evaluate(target, plan, rng).value;
  const double sigma = deg_to_rad(3.0);
  EXPECT_NEAR(jacobian, 0.5 * std::log1p(std::pow(300.0 / 20.0, 2) / (sigma * sigma)), 1e-9);
  EXPECT_LT(unscented, 0.5 * std::log1p(kPi * kPi / (sigma * sigma)));
  EXPECT_LT(unscented, jacobian);
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(MonteCarloReward, AgreesWithTheClosedFormInTheLinearGaussianCase) {
  auto rng = make_keyed_generator(31);
  const auto mc = reward("montecarlo", {{"samples", std::int64_t{3000}}, {"inner_samples", std::int64_t{300}}});
  const auto renyi = reward("renyi");
  for (int d : {1, 2}) {
    const StateMatrix p = random_covariance(rng);
    const MatrixSensor sensor(random_h(d, rng), random_r(d, rng));
    const std::vector<PlannedMeasurement> plan{planned(sensor)};
    const double exact = renyi->evaluate(single_component(p), plan, rng).value;
    const RewardEstimate e = mc->evaluate(single_component(p), plan, rng);
    EXPECT_NEAR(e.value, exact, 3.0 * e.std_error) << "d = " << d << ", standard error " << e.std_error;
    EXPECT_LT(e.std_error, 0.05 * exact);
  }
}

TEST(MonteCarloReward, UnbiasedFromLowToVeryHighInformationAtTheDefaultSampleCounts) {
  // A linear-Gaussian measurement of x, where the expected divergence is
  // exact, with Psi = P_xx / R from 0.01 to 10^4 (a prior of tens of metres
  // against a 2 ns TDOA is in the thousands). The estimate must sit within 3
  // of its own standard errors and within 2% of the truth: a standard error
  // that does not cover the error would hide a bias.
  const auto mc = reward("montecarlo");  // default samples
  const auto renyi = reward("renyi");
  StateMatrix p = StateMatrix::Identity() * 4.0;
  p(kX, kX) = p(kY, kY) = 900.0;
  MeasurementJacobian h = MeasurementJacobian::Zero(1, 4);
  h(0, kX) = 1.0;
  for (const double psi : {0.01, 0.1, 1.0, 10.0, 100.0, 1e3, 1e4}) {
    auto rng = make_keyed_generator(53, static_cast<std::uint64_t>(std::log10(psi) * 10 + 100));
    const MatrixSensor sensor(h, MeasurementMatrix::Constant(1, 1, 900.0 / psi));
    const std::vector<PlannedMeasurement> plan{planned(sensor)};
    const double exact = renyi->evaluate(single_component(p), plan, rng).value;
    const RewardEstimate e = mc->evaluate(single_component(p), plan, rng);
    EXPECT_NEAR(e.value, exact, 3.0 * e.std_error) << "Psi " << psi << ": exact " << exact << ", Monte Carlo "
                                                   << e.value << " +- " << e.std_error;
    EXPECT_LT(relative(e.value, exact), 0.02) << "Psi " << psi << ": exact " << exact << ", Monte Carlo " << e.value << " +- " << e.std_error;
  }
}

TEST(MonteCarloReward, AgreesWithRenyiForBearingsAndTdoaAtSmallPsi) {
  // A target 2.5 km away, position std 30 m: the bearing spread (0.012 rad) is
  // small against the 3 degree noise, and the TDOA baseline (oriented across
  // the line of sight) sees a path-difference spread of about 1 m against its
  // 1.8 m noise, so linearisation holds.
  auto rng = make_keyed_generator(37);
  const auto mc = reward("montecarlo", {{"samples", std::int64_t{8000}}, {"inner_samples", std::int64_t{200}}});
  const auto renyi = reward("renyi");
  const BeliefView target = target_at((StateVector() << 2000, 10, 1500, -5).finished(), 30.0);
  const auto aoa = conformance::load_sensor_plugin(kBuiltins / "infosched_sensor_aoa.so", "aoa");
  const auto tdoa = conformance::load_sensor_plugin(kBuiltins / "infosched_sensor_tdoa.so", "tdoa");
  for (const auto& [sensor, setting] : {std::pair{aoa, SensorSetting{}}, std::pair{tdoa, SensorSetting{127.0}}}) {
    const std::vector<PlannedMeasurement> plan{planned(*sensor, Vector2::Zero(), setting)};
    const double closed = renyi->evaluate(target, plan, rng).value;
    const RewardEstimate e = mc->evaluate(target, plan, rng);
    EXPECT_LT(relative(e.value, closed), 0.05) << "closed " << closed << ", Monte Carlo " << e.value << " +- "
                                               << e.std_error;
  }
}

TEST(MonteCarloReward, MeasuresTheLinearisationErrorAtCloseRange) {
  // Position std 800 m at 1 km: the bearing spread is far from linear. The
  // reference (exact posterior, no filter) and the closed form (linearised
  // at the mean) differ by far more than the reference's standard error; on
  // this case the closed form is about 4% low (2.54 against 2.64 +- 0.008).
  auto rng = make_keyed_generator(41);
  const auto mc = reward("montecarlo", {{"samples", std::int64_t{3000}}, {"inner_samples", std::int64_t{200}}});
  const auto renyi = reward("renyi");
  const BeliefView target = target_at((StateVector() << 1000, 0, 0, 0).finished(), 800.0);
  const auto aoa = conformance::load_sensor_plugin(kBuiltins / "infosched_sensor_aoa.so", "aoa");
  const std::vector<PlannedMeasurement> plan{planned(*aoa)};
  const double closed = renyi->evaluate(target, plan, rng).value;
  const RewardEstimate e = mc->evaluate(target, plan, rng);
  RecordProperty("closed_form", std::to_string(closed));
  RecordProperty("monte_carlo", std::to_string(e.value));
  EXPECT_GT(std::abs(e.value - closed), 5.0 * e.std_error) << "closed " << closed << ", Monte Carlo " << e.value;
  EXPECT_LT(e.std_error, 0.005 * e.value);
}

TEST(ClosedFormRewards, TheDefaultModeIsJointAndSeparableIsKeptWhenAskedFor) {
  // Two bearings from nearly the same place tell little more than one: the
  // joint reward (the default) scores the pair below the two alone added up,
  // the separable one their mean; the declared properties follow the mode.
  auto rng = make_keyed_generator(53);
  const test::BearingSensor bearing(0.02);
  const BeliefView b = target_at((StateVector() << 1000.0, 0.0, 800.0, 0.0).finished(), 200.0);
  const std::vector<PlannedMeasurement> one{planned(bearing)}, pair{planned(bearing), planned(bearing, {1.0, 0.0})};
  for (const std::string name : {"renyi", "kl"}) {
    const auto by_default = reward(name), joint = reward(name, {{"mode", std::string("joint")}}),
               separable = reward(name, {{"mode", std::string("separable")}});
    EXPECT_FALSE(by_default->properties().separable) << name;
    EXPECT_TRUE(separable->properties().separable) << name;
    EXPECT_EQ(by_default->evaluate(b, pair, rng).value, joint->evaluate(b, pair, rng).value) << name;
    const double single = separable->evaluate(b, one, rng).value;
    EXPECT_NEAR(separable->evaluate(b, pair, rng).value, single, 1e-3 * single) << name;
    EXPECT_LT(by_default->evaluate(b, pair, rng).value, 1.9 * single) << name;
  }
}

// The conformance suites on the reward plugins.
struct RenyiFactory {
  static std::shared_ptr<const Reward> make() { return reward("renyi", {{"mode", std::string("separable")}}); }
};
struct RenyiJointFactory {
  static std::shared_ptr<const Reward> make() { return reward("renyi", {{"mode", std::string("joint")}}); }
};
struct KlFactory {
  static std::shared_ptr<const Reward> make() { return reward("kl", {{"mode", std::string("separable")}}); }
};
struct MonteCarloFactory {
  static std::shared_ptr<const Reward> make() {
    return reward("montecarlo", {{"samples", std::int64_t{300}}, {"inner_samples", std::int64_t{100}}});
  }
  static conformance::RewardCheckOptions options() { return {.seed = 5, .beliefs = 4}; }
};

}  // namespace

namespace conformance {
using RewardFactories = ::testing::Types<RenyiFactory, RenyiJointFactory, KlFactory, MonteCarloFactory>;
INSTANTIATE_TYPED_TEST_SUITE_P(Builtin, RewardConformance, RewardFactories);
}  // namespace conformance

}  // namespace infosched
