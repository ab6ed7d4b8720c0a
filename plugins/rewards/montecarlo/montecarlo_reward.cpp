// Reward plugin `montecarlo`: the reference the closed forms are measured
// against. Draws measurements from the predictive distribution (hypothesis,
// target, component, state, detection, noise) and estimates the Renyi
// divergence of order alpha between the exact posterior and the prior of that
// target. With L(y) the likelihood of the received measurements at state y,
// the posterior is prior L / c, c = E_prior[L], so
//   I_alpha = 1/(alpha - 1) (log E_prior[L^alpha] - alpha log E_prior[L]),
// which needs no filter. Both expectations are estimated by importance
// sampling from a defensive mixture g = (q + prior) / 2, q the UKF posterior:
// q puts samples where the posterior is even when it is thousands of times
// narrower than the prior, the prior half keeps every weight
// prior L^a / g <= 2 L^a bounded wherever the UKF is wrong, so the reference
// is exact in the limit for nonlinear sensors too (the UKF only proposes).
// The halves are stratified and the log of each mean is corrected for its
// first-order bias. The outer draws are averaged with control variates of
// exactly known mean (their random inputs' moments; see controls()). Slow by
// design; reports its standard error from the regression's residuals.

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/reward/closed_form.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "infosched/sensing/ukf_update.hpp"

namespace {

using namespace infosched;

StateVector draw(const GaussianComponent& c, RandomGenerator& rng, StateVector* normals = nullptr) {
  StateVector w;
  for (int i = 0; i < kStateDim; ++i) w[i] = standard_normal(rng);
  if (normals) *normals = w;
  return c.mean + StateMatrix(c.covariance.llt().matrixL()) * w;
}

// Control variates of one outer draw: functions of its standard normal inputs
// whose means are known exactly (0) from how they were drawn — the whitened
// state deviation u (4) and, when a measurement was received (D = 1), its
// whitened noise w (up to 2): u, D w and every product u_i u_j - delta_ij,
// D (w_k w_l - delta_kl), D u_i w_k. They depend on no model approximation,
// so regressing the draws' divergences on them removes most of the outer
// sampling noise and no bias.
constexpr int kNormals = kStateDim + 2;
constexpr int kControls = kNormals + kNormals * (kNormals + 1) / 2;
using Controls = Eigen::Matrix<double, kControls, 1>;

// `noise_dims`: the received measurement's whitened noise components in w
// (0: nothing received, so D = 0).
Controls controls(const StateVector& u, const Eigen::Vector2d& w, int noise_dims) {
  Eigen::Matrix<double, kNormals, 1> g = Eigen::Matrix<double, kNormals, 1>::Zero();
  g.head<kStateDim>() = u;
  for (int k = 0; k < noise_dims; ++k) g[kStateDim + k] = w[k];
  const auto drawn = [&](int i) { return i < kStateDim || i - kStateDim < noise_dims; };
  Controls c;
  int k = 0;
  for (int i = 0; i < kNormals; ++i) c[k++] = g[i];
  for (int i = 0; i < kNormals; ++i) {
    for (int j = i; j < kNormals; ++j) c[k++] = g[i] * g[j] - (i == j && drawn(i) ? 1.0 : 0.0);
  }
  return c;
}

const GaussianComponent& pick(const GaussianMixture& m, RandomGenerator& rng) {
  double u = uniform01(rng) * m.total_weight();
  for (const auto& c : m.components()) {
    if ((u -= c.weight) <= 0.0) return c;
  }
  return m.components().back();
}

const Parameter<double> kAlpha =
    Parameter<double>("alpha", "", "order of the divergence").defaults_to(0.5).greater_than(0.0).less_than(1.0);
const Parameter<std::int64_t> kSamples =
    Parameter<std::int64_t>("samples", "", "outer draws of (target, state, measurement)").defaults_to(400).at_least(2);
const Parameter<std::int64_t> kInnerSamples =
    Parameter<std::int64_t>("inner_samples", "", "importance samples per divergence").defaults_to(200).at_least(2);

class MonteCarloReward final : public Reward {
 public:
  explicit MonteCarloReward(const ParameterSet& p)
      : alpha_(p[kAlpha]),
        mode_(closed_form_options(p).mode),
        samples_(static_cast<int>(p[kSamples])),
        inner_samples_(static_cast<int>(p[kInnerSamples])) {}

  RewardProperties properties() const override {
    return {.separable = mode_ == RewardMode::kSeparable, .deterministic = false};
  }

  RewardEstimate evaluate(const BeliefView& belief, std::span<const PlannedMeasurement> plan,
                          RandomGenerator& rng) const override {
    if (plan.empty()) return {0.0, 0.0};
    // The target mixtures, each with its share P(theta) / r(theta).
    std::map<std::pair<int, int>, GaussianMixture> groups;
    for (const auto& c : belief.components) {
      if (c.weight > 0.0) groups[{c.hypothesis, c.target}].add({c.weight, c.mean, c.covariance});
    }
    std::vector<GaussianMixture> targets;
    std::vector<double> shares;
    double total_share = 0.0;
    for (auto& [key, mixture] : groups) {
      shares.push_back(mixture.total_weight());
      total_share += shares.back();
      mixture.normalise();
      targets.push_back(std::move(mixture));
    }
    if (targets.empty()) return {0.0, 0.0};
    Eigen::MatrixXd design(samples_, kControls + 1);
    Eigen::VectorXd values(samples_);
    for (int s = 0; s < samples_; ++s) {
      double u = uniform01(rng) * total_share;
      std::size_t g = 0;
      while (g + 1 < targets.size() && (u -= shares[g]) > 0.0) ++g;
      Controls c;
      values[s] = one_draw(targets[g], plan, rng, c);
      design(s, 0) = 1.0;
      design.row(s).tail<kControls>() = c.transpose();
    }
    const auto [mean, std_error] = controlled_mean(design, values);
    return {total_share * mean, total_share * std_error};
  }

  // The mean of `values` by regression on the zero-mean controls (the
  // intercept), with its standard error from the residuals; the plain sample
  // mean when there are too few draws to fit the controls.
  static std::pair<double, double> controlled_mean(const Eigen::MatrixXd& design, const Eigen::VectorXd& values) {
    const auto n = static_cast<double>(values.size());
    const auto columns = static_cast<double>(design.cols());
    if (n < 4.0 * columns) {
      const double mean = values.mean();
      const double variance = (values.array() - mean).square().sum() / (n - 1.0);
      return {mean, std::sqrt(variance / n)};
    }
    const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> fit(design);
    const Eigen::VectorXd beta = fit.solve(values);
    const double rss = (values - design * beta).squaredNorm();
    const double dof = n - static_cast<double>(fit.rank());
    return {beta[0], std::sqrt(rss / dof / n)};
  }

 private:
  // log N(z; h(y), R(y)) of every received measurement at state y.
  struct Received {
    const PlannedMeasurement* plan;
    MeasurementVector z;
  };
  static double log_likelihood(const std::vector<Received>& received, const StateVector& y) {
    double total = 0.0;
    for (const auto& r : received) {
      const SensorModel& sensor = *r.plan->model;
      const MeasurementVector e = sensor.residual(r.z, sensor.measure(y, r.plan->pose, r.plan->setting));
      const Eigen::LLT<MeasurementMatrix> llt(sensor.noise_covariance(y, r.plan->pose, r.plan->setting));
      const MeasurementVector w = llt.matrixL().solve(e);
      double log_det = 0.0;
      for (int i = 0; i < e.size(); ++i) log_det += 2.0 * std::log(llt.matrixL()(i, i));
      total += -0.5 * (w.squaredNorm() + log_det + static_cast<double>(e.size()) * std::log(2.0 * kPi));
    }
    return total;
  }

  // log of the mean of exp(v) over two equal strata, corrected for the
  // first-order bias of the log of a sample mean (-Var / (2 mean^2)).
  static double corrected_log_mean(const std::vector<double>& v) {
    const double top = *std::max_element(v.begin(), v.end());
    if (!std::isfinite(top)) return top;
    const std::size_t half = v.size() / 2;
    double mean = 0.0, variance = 0.0;
    for (int stratum = 0; stratum < 2; ++stratum) {
      const std::size_t from = stratum == 0 ? 0 : half, to = stratum == 0 ? half : v.size();
      const double n = static_cast<double>(to - from);
      double sum = 0.0, sum_sq = 0.0;
      for (std::size_t i = from; i < to; ++i) {
        const double x = std::exp(v[i] - top);
        sum += x;
        sum_sq += x * x;
      }
      const double m = sum / n;
      mean += 0.5 * m;
      variance += 0.25 * std::max(0.0, (sum_sq / n - m * m) / (n - 1.0));  // of the stratum mean
    }
    if (mean <= 0.0) return -std::numeric_limits<double>::infinity();
    return top + std::log(mean) + variance / (2.0 * mean * mean);
  }

  // The divergence for one draw of (component, state, detections, noise).
  double one_draw(const GaussianMixture& prior, std::span<const PlannedMeasurement> plan,
                  RandomGenerator& rng, Controls& c) const {
    StateVector u;
    const StateVector x = draw(pick(prior, rng), rng, &u);
    std::vector<Received> received;
    GaussianMixture proposal = prior;  // becomes the UKF posterior, the proposal's informed half
    const auto measure_with = [&](const PlannedMeasurement& m) {
      try {
        if (uniform01(rng) >= m.model->detection_probability(x, m.pose, m.setting)) return;
        const MeasurementVector z = m.model->sample(x, m.pose, m.setting, rng);
        received.push_back({&m, z});
        GaussianMixture next;
        std::vector<double> logs;
        for (const auto& c : proposal.components()) {
          try {
            const UkfUpdate up = ukf_update(c, z, *m.model, m.pose, m.setting);
            next.add(up.posterior);
            logs.push_back(std::log(c.weight) + up.log_likelihood);
          } catch (const NumericalError&) {
          }
        }
        if (next.empty()) return;
        const double top = *std::max_element(logs.begin(), logs.end());
        for (std::size_t i = 0; i < logs.size(); ++i) next.components()[i].weight = std::exp(logs[i] - top);
        next.normalise();
        proposal = std::move(next);
      } catch (const DegenerateGeometryError&) {
      }
    };
    if (mode_ == RewardMode::kSeparable) {
      measure_with(plan[static_cast<std::size_t>(uniform01(rng) * static_cast<double>(plan.size())) % plan.size()]);
    } else {
      for (const auto& m : plan) measure_with(m);
    }
    // The first received measurement's whitened noise, for the controls.
    Eigen::Vector2d w = Eigen::Vector2d::Zero();
    int noise_dims = 0;
    if (!received.empty()) {
      const PlannedMeasurement& m = *received.front().plan;
      const MeasurementVector v = m.model->residual(received.front().z, m.model->measure(x, m.pose, m.setting));
      const Eigen::LLT<MeasurementMatrix> llt(m.model->noise_covariance(x, m.pose, m.setting));
      const MeasurementVector white = llt.matrixL().solve(v);
      noise_dims = static_cast<int>(std::min<Eigen::Index>(2, white.size()));
      for (int k = 0; k < noise_dims; ++k) w[k] = white[k];
    }
    c = controls(u, w, noise_dims);
    if (received.empty()) return 0.0;  // a miss teaches nothing
    // Stratified: the first half from the proposal, the second from the prior.
    std::vector<double> a, b, weight;
    a.reserve(static_cast<std::size_t>(inner_samples_));
    b.reserve(static_cast<std::size_t>(inner_samples_));
    weight.reserve(static_cast<std::size_t>(inner_samples_));
    const double log_half = std::log(0.5);
    for (int k = 0; k < inner_samples_; ++k) {
      const StateVector y = draw(pick(k < inner_samples_ / 2 ? proposal : prior, rng), rng);
      const double log_p = prior.log_density(y), log_q = proposal.log_density(y);
      const double log_g = log_half + std::max(log_p, log_q) + std::log1p(std::exp(-std::abs(log_p - log_q)));
      double log_l = -std::numeric_limits<double>::infinity();
      try {
        log_l = log_likelihood(received, y);
      } catch (const DegenerateGeometryError&) {
      }
      a.push_back(log_p + alpha_ * log_l - log_g);
      b.push_back(log_p + log_l - log_g);
      weight.push_back(log_p - log_g);
    }
    // Self-normalised: E_g[prior / g] = 1 exactly, so dividing both means by
    // the sample mean of prior / g removes the proposal's own sampling noise
    // (which does not cancel between the two terms when alpha < 1).
    const double log_w = corrected_log_mean(weight);
    const double log_a = corrected_log_mean(a) - log_w, log_b = corrected_log_mean(b) - log_w;
    if (!std::isfinite(log_a) || !std::isfinite(log_b)) return 0.0;
    return (log_a - alpha_ * log_b) / (alpha_ - 1.0);
  }

  double alpha_;
  RewardMode mode_;
  int samples_, inner_samples_;  // outer (measurements) and inner (posterior) samples
};

std::vector<PluginDescriptor> plugins() {
  return {reward_plugin<MonteCarloReward>(
      "montecarlo", "1.0.0", "Monte Carlo reference: expected Renyi divergence by sampling and the UKF update",
      {kAlpha, reward_mode_parameter(), kSamples, kInnerSamples})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
