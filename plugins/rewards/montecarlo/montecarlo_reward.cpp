// Reward plugin `montecarlo`: the reference the closed forms are measured
// against. Draws measurements from the predictive distribution (hypothesis,
// target, component, state, detection, noise), runs the tracker's own UKF
// update of that target's mixture, and estimates the Renyi divergence of order
// alpha between the posterior and prior mixtures by importance sampling from
// the posterior:
//   I_alpha = 1/(alpha - 1) log E_post[(prior(y) / post(y))^(1 - alpha)].
// Slow by design; reports its standard error over the outer draws.

#include <Eigen/Cholesky>
#include <cmath>
#include <map>

#include "infosched/errors.hpp"
#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/reward/reward_mode_parameter.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "infosched/tracking/ukf_update.hpp"

namespace {

using namespace infosched;

StateVector draw(const GaussianComponent& c, RandomGenerator& rng) {
  StateVector w;
  for (int i = 0; i < kStateDim; ++i) w[i] = standard_normal(rng);
  return c.mean + StateMatrix(c.covariance.llt().matrixL()) * w;
}

const GaussianComponent& pick(const GaussianMixture& m, RandomGenerator& rng) {
  double u = uniform01(rng) * m.total_weight();
  for (const auto& c : m.components()) {
    if ((u -= c.weight) <= 0.0) return c;
  }
  return m.components().back();
}

class MonteCarloReward final : public Reward {
 public:
  explicit MonteCarloReward(const ParameterSet& p)
      : alpha_(p.real("alpha")),
        mode_(reward_mode(p)),
        samples_(static_cast<int>(p.integer("samples"))),
        inner_samples_(static_cast<int>(p.integer("inner_samples"))) {}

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
    const UnscentedTransform ut;
    double sum = 0.0, sum_sq = 0.0;
    for (int s = 0; s < samples_; ++s) {
      double u = uniform01(rng) * total_share;
      std::size_t g = 0;
      while (g + 1 < targets.size() && (u -= shares[g]) > 0.0) ++g;
      const double v = one_draw(targets[g], plan, ut, rng);
      sum += v;
      sum_sq += v * v;
    }
    const double n = samples_;
    const double mean = sum / n;
    const double variance = std::max(0.0, (sum_sq / n - mean * mean) * n / (n - 1.0));
    return {total_share * mean, total_share * std::sqrt(variance / n)};
  }

 private:
  // The divergence for one draw of (component, state, detections, noise).
  double one_draw(const GaussianMixture& prior, std::span<const PlannedMeasurement> plan,
                  const UnscentedTransform& ut, RandomGenerator& rng) const {
    const StateVector x = draw(pick(prior, rng), rng);
    GaussianMixture posterior = prior;
    bool measured = false;
    const auto measure_with = [&](const PlannedMeasurement& m) {
      try {
        if (uniform01(rng) >= m.model->detection_probability(x, m.pose, m.setting)) return;
        const MeasurementVector z = m.model->sample(x, m.pose, m.setting, rng);
        GaussianMixture next;
        std::vector<double> logs;
        for (const auto& c : posterior.components()) {
          try {
            const UkfUpdate up = ukf_update(c, z, *m.model, m.pose, m.setting, ut);
            next.add(up.posterior);
            logs.push_back(std::log(c.weight) + up.log_likelihood);
          } catch (const NumericalError&) {
          }
        }
        if (next.empty()) return;
        const double top = *std::max_element(logs.begin(), logs.end());
        for (std::size_t i = 0; i < logs.size(); ++i) next.components()[i].weight = std::exp(logs[i] - top);
        next.normalise();
        posterior = std::move(next);
        measured = true;
      } catch (const DegenerateGeometryError&) {
      }
    };
    if (mode_ == RewardMode::kSeparable) {
      measure_with(plan[static_cast<std::size_t>(uniform01(rng) * static_cast<double>(plan.size())) % plan.size()]);
    } else {
      for (const auto& m : plan) measure_with(m);
    }
    if (!measured) return 0.0;
    // Importance sampling from the posterior.
    std::vector<double> log_ratio;
    log_ratio.reserve(static_cast<std::size_t>(inner_samples_));
    for (int k = 0; k < inner_samples_; ++k) {
      const StateVector y = draw(pick(posterior, rng), rng);
      log_ratio.push_back((1.0 - alpha_) * (prior.log_density(y) - posterior.log_density(y)));
    }
    const double top = *std::max_element(log_ratio.begin(), log_ratio.end());
    double acc = 0.0;
    for (double l : log_ratio) acc += std::exp(l - top);
    const double log_mean = top + std::log(acc / inner_samples_);
    // Not clipped at zero: single draws may fall below it by sampling noise,
    // and clipping would bias small divergences upwards.
    return log_mean / (alpha_ - 1.0);
  }

  double alpha_;
  RewardMode mode_;
  int samples_;
  int inner_samples_;
};

std::vector<PluginDescriptor> plugins() {
  return {reward_plugin<MonteCarloReward>(
      "montecarlo", "1.0.0", "Monte Carlo reference: expected Renyi divergence by sampling and the UKF update",
      {ParameterSpec::real("alpha", "", "order of the divergence").defaults_to(0.5).greater_than(0.0).less_than(1.0),
       reward_mode_parameter(),
       ParameterSpec::integer("samples", "", "outer draws of (target, state, measurement)")
           .defaults_to(std::int64_t{400})
           .at_least(2),
       ParameterSpec::integer("inner_samples", "", "importance samples per divergence")
           .defaults_to(std::int64_t{200})
           .at_least(2)})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
