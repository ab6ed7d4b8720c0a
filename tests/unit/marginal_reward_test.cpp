// The divergence of a marginal (position or velocity only) in `renyi` and
// `kl`: the whole-state marginal is the full reward, and the position and
// velocity marginals match a Monte Carlo average of the Gaussian divergence
// between the marginals of posterior and prior, over measurements drawn from
// the predictive distribution of the linearised model.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <filesystem>

#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/conformance/load_plugin.hpp"
#include "infosched/math/random.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {
namespace {

const std::filesystem::path kPlugins = INFOSCHED_BUILTIN_PLUGIN_DIR;

std::shared_ptr<Reward> reward(const std::string& plugin, const std::string& marginal,
                               const std::string& mode = "separable") {
  std::map<std::string, ParameterValue> p{{"marginal", marginal}, {"mode", mode}};
  if (plugin == "renyi") p["alpha"] = 0.3;
  return conformance::load_reward_plugin(kPlugins / ("infosched_reward_" + plugin + ".so"), plugin, p);
}

// A component with correlated position and velocity, so that a position
// measurement also informs the velocity.
BeliefComponent component() {
  BeliefComponent c;
  c.weight = 1.0;
  c.mean << 1500, 10, 900, -5;
  Eigen::Matrix4d a;
  a << 60, 0, 0, 0, 8, 5, 0, 0, 20, 3, 40, 0, -4, 1, 6, 4;
  c.covariance = a * a.transpose();
  return c;
}

// log |A| for SPD A.
double log_det(const Eigen::MatrixXd& a) {
  const Eigen::LLT<Eigen::MatrixXd> llt(a);
  return 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
}

// D_alpha(N(m1, S1) || N(m2, S2)) (alpha = 1: Kullback-Leibler), from the
// textbook Gaussian forms, not from Psi.
double gaussian_divergence(const Eigen::VectorXd& m1, const Eigen::MatrixXd& s1, const Eigen::VectorXd& m2,
                           const Eigen::MatrixXd& s2, double alpha) {
  const Eigen::VectorXd d = m1 - m2;
  const auto k = static_cast<double>(m1.size());
  if (alpha == 1.0) {
    const Eigen::MatrixXd s2_inv = s2.inverse();
    return 0.5 * ((s2_inv * s1).trace() + d.dot(s2_inv * d) - k + log_det(s2) - log_det(s1));
  }
  const Eigen::MatrixXd sa = alpha * s2 + (1.0 - alpha) * s1;
  return 0.5 * alpha * d.dot(sa.inverse() * d) -
         (log_det(sa) - (1.0 - alpha) * log_det(s1) - alpha * log_det(s2)) / (2.0 * (alpha - 1.0));
}

struct MonteCarlo {
  double mean = 0.0;
  double std_error = 0.0;
};

// E over z of the divergence between the marginals (rows `first`, `first`+2
// of the state: x and y for 0, vx and vy for 1) of posterior and prior, under
// z = H x + v, v ~ N(0, R), z drawn from its predictive distribution.
MonteCarlo monte_carlo(const BeliefComponent& c, const MeasurementJacobian& h, const MeasurementMatrix& r,
                       int first, double alpha, int samples) {
  const Eigen::MatrixXd p = c.covariance, hd = h, rd = r;
  const Eigen::MatrixXd s = hd * p * hd.transpose() + rd;
  const Eigen::MatrixXd k = p * hd.transpose() * s.inverse();
  const Eigen::MatrixXd posterior = p - k * s * k.transpose();
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(2, 4);
  e(0, first) = e(1, first + 2) = 1.0;
  const Eigen::MatrixXd prior_m = e * p * e.transpose(), posterior_m = e * posterior * e.transpose();
  const Eigen::VectorXd prior_mean = e * Eigen::VectorXd(c.mean);
  const Eigen::MatrixXd l = s.llt().matrixL();
  auto rng = make_keyed_generator(41);
  double sum = 0.0, sq = 0.0;
  for (int i = 0; i < samples; ++i) {
    Eigen::VectorXd n(s.rows());
    for (int j = 0; j < n.size(); ++j) n[j] = standard_normal(rng);
    const Eigen::VectorXd innovation = l * n;
    const Eigen::VectorXd posterior_mean = prior_mean + e * k * innovation;
    const double v = gaussian_divergence(posterior_mean, posterior_m, prior_mean, prior_m, alpha);
    sum += v;
    sq += v * v;
  }
  const double mean = sum / samples;
  return {mean, std::sqrt((sq / samples - mean * mean) / samples)};
}

BeliefView one_component_belief() {
  BeliefView belief;
  belief.hypothesis_probabilities = {1.0};
  belief.components = {component()};
  return belief;
}

// The sensors the tests measure with: linear in position (2-D) and aoa (1-D).
struct Sensors {
  conformance::LinearPositionSensor linear{25.0};
  std::shared_ptr<SensorModel> aoa = conformance::load_sensor_plugin(kPlugins / "infosched_sensor_aoa.so", "aoa");
  std::vector<const SensorModel*> all() const { return {&linear, aoa.get()}; }
};

PlannedMeasurement planned(const SensorModel& sensor) {
  PlannedMeasurement m;
  m.model = &sensor;
  m.pose.position = Vector2(200.0, -300.0);
  return m;
}

TEST(MarginalReward, TheWholeStateIsTheFullReward) {
  const Sensors sensors;
  const BeliefView belief = one_component_belief();
  auto rng = make_keyed_generator(1);
  for (const std::string plugin : {"renyi", "kl"}) {
    for (const SensorModel* s : sensors.all()) {
      const PlannedMeasurement m = planned(*s);
      const double full = reward(plugin, "state")->evaluate(belief, std::span(&m, 1), rng).value;
      std::map<std::string, ParameterValue> p;
      if (plugin == "renyi") p["alpha"] = 0.3;
      const double plain =
          conformance::load_reward_plugin(kPlugins / ("infosched_reward_" + plugin + ".so"), plugin, p)
              ->evaluate(belief, std::span(&m, 1), rng)
              .value;
      EXPECT_NEAR(full, plain, 1e-12 * std::abs(plain)) << plugin;
      EXPECT_GT(full, 0.0);
    }
  }
}

TEST(MarginalReward, PositionAndVelocityMatchMonteCarlo) {
  const Sensors sensors;
  const BeliefView belief = one_component_belief();
  auto rng = make_keyed_generator(2);
  const int samples = 40000;
  for (const SensorModel* s : sensors.all()) {
    const PlannedMeasurement m = planned(*s);
    const MeasurementJacobian h = s->jacobian(belief.components[0].mean, m.pose, m.setting);
    const MeasurementMatrix r = s->noise_covariance(belief.components[0].mean, m.pose, m.setting);
    for (const std::string plugin : {"renyi", "kl"}) {
      const double alpha = plugin == "renyi" ? 0.3 : 1.0;
      for (const auto& [marginal, first] : {std::pair<std::string, int>{"position", 0}, {"velocity", 1}}) {
        const double closed = reward(plugin, marginal)->evaluate(belief, std::span(&m, 1), rng).value;
        const MonteCarlo mc = monte_carlo(belief.components[0], h, r, first, alpha, samples);
        // 4.5 standard errors: 16 comparisons in this test.
        EXPECT_NEAR(closed, mc.mean, 4.5 * mc.std_error + 1e-12) << plugin << " " << marginal;
        EXPECT_GT(closed, 0.0) << plugin << " " << marginal;
      }
    }
  }
}

TEST(MarginalReward, AMarginalNeverGainsMoreThanTheWholeState) {
  // The divergence of a marginal is at most that of the joint (data
  // processing). A position measurement informs the velocity only through the
  // position, so the position marginal carries all of it; the velocity's
  // carries less.
  const conformance::LinearPositionSensor sensor(25.0);
  const BeliefView belief = one_component_belief();
  auto rng = make_keyed_generator(3);
  const PlannedMeasurement m = planned(sensor);
  for (const std::string plugin : {"renyi", "kl"}) {
    const double full = reward(plugin, "state")->evaluate(belief, std::span(&m, 1), rng).value;
    EXPECT_NEAR(reward(plugin, "position")->evaluate(belief, std::span(&m, 1), rng).value, full, 1e-9 * full);
    EXPECT_LT(reward(plugin, "velocity")->evaluate(belief, std::span(&m, 1), rng).value, 0.9 * full) << plugin;
  }
}

TEST(MarginalReward, JointModeTakesTheExpectationOverDetections) {
  // Joint mode over one sensor with P_D: P_D times the value of a sure
  // detection, which is the separable value.
  const conformance::LinearPositionSensor sure(25.0), unsure(25.0, 0.35);
  const BeliefView belief = one_component_belief();
  auto rng = make_keyed_generator(4);
  const PlannedMeasurement a = planned(sure), b = planned(unsure);
  for (const std::string plugin : {"renyi", "kl"}) {
    for (const std::string marginal : {"position", "velocity"}) {
      const double separable = reward(plugin, marginal)->evaluate(belief, std::span(&a, 1), rng).value;
      const double joint = reward(plugin, marginal, "joint")->evaluate(belief, std::span(&b, 1), rng).value;
      EXPECT_NEAR(joint, 0.35 * separable, 1e-12 * separable) << plugin << " " << marginal;
    }
  }
}

TEST(MarginalReward, AMarginalNeedsTheJacobianLinearisation) {
  EXPECT_THROW(conformance::load_reward_plugin(kPlugins / "infosched_reward_kl.so", "kl",
                                               {{"marginal", std::string("position")},
                                                {"linearisation", std::string("unscented")}}),
               std::exception);
}

}  // namespace
}  // namespace infosched
