#include "infosched/conformance/reward_checks.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <sstream>

#include "conformance/geometry_sampler.hpp"
#include "infosched/conformance/linear_position_sensor.hpp"

namespace infosched::conformance {

using detail::uniform;

namespace {

// A belief of one or two hypotheses with one or two targets of up to three
// components, positions within a few km, position std 50-500 m.
BeliefView random_belief(RandomGenerator& rng) {
  BeliefView b;
  b.time_s = 10.0;
  const int hypotheses = 1 + static_cast<int>(uniform01(rng) * 2);
  double total = 0.0;
  for (int h = 0; h < hypotheses; ++h) {
    b.hypothesis_probabilities.push_back(uniform(rng, 0.2, 1.0));
    total += b.hypothesis_probabilities.back();
  }
  for (auto& p : b.hypothesis_probabilities) p /= total;
  for (int h = 0; h < hypotheses; ++h) {
    const int targets = 1 + static_cast<int>(uniform01(rng) * 2);
    for (int t = 0; t < targets; ++t) {
      const int components = 1 + static_cast<int>(uniform01(rng) * 3);
      for (int a = 0; a < components; ++a) {
        BeliefComponent c;
        c.hypothesis = h;
        c.target = t;
        c.weight = b.hypothesis_probabilities[h] / (components * targets);
        c.mean << uniform(rng, -3000, 3000), uniform(rng, -30, 30), uniform(rng, -3000, 3000),
            uniform(rng, -30, 30);
        Eigen::Matrix4d a_mat;
        for (int i = 0; i < 16; ++i) a_mat(i) = uniform(rng, -1.0, 1.0);
        c.covariance = a_mat * a_mat.transpose() * 0.1 + Eigen::Matrix4d::Identity();
        const double s = uniform(rng, 50, 500);
        c.covariance(0, 0) += s * s;
        c.covariance(2, 2) += s * s;
        c.covariance(1, 1) += 100;
        c.covariance(3, 3) += 100;
        b.components.push_back(c);
      }
    }
  }
  return b;
}

std::vector<PlannedMeasurement> plan_for(const std::vector<const SensorModel*>& sensors) {
  std::vector<PlannedMeasurement> plan;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    PlannedMeasurement m;
    m.platform = static_cast<int>(i);
    m.model = sensors[i];
    m.pose.position = {1000.0 * static_cast<double>(i), -500.0};
    m.pose.time_s = 10.0;
    plan.push_back(m);
  }
  return plan;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace

CheckResult check_reward_finite_nonnegative(const Reward& reward, const RewardCheckOptions& o) {
  const std::string name = "finite_and_nonnegative";
  auto rng = make_keyed_generator(o.seed, 11);
  const LinearPositionSensor a(20.0), b(200.0, 0.7);
  for (int k = 0; k < o.beliefs; ++k) {
    const BeliefView belief = random_belief(rng);
    for (const auto& sensors : {std::vector<const SensorModel*>{&a},
                                std::vector<const SensorModel*>{&a, &b}}) {
      const auto plan = plan_for(sensors);
      const RewardEstimate e = reward.evaluate(belief, plan, rng);
      const double v = e.value;
      // Monte Carlo rewards may dip below zero by their sampling noise.
      if (!std::isfinite(v) || v < -1e-12 - 3.0 * e.std_error) {
        return CheckResult::fail(name, "reward " + number(v) + " on random belief " +
                                           std::to_string(k));
      }
    }
  }
  return CheckResult::pass(name);
}

CheckResult check_reward_uninformative(const Reward& reward, const RewardCheckOptions& o) {
  const std::string name = "uninformative_measurement_gives_zero";
  auto rng = make_keyed_generator(o.seed, 12);
  const LinearPositionSensor sharp(10.0), blind(5e7);
  for (int k = 0; k < o.beliefs; ++k) {
    const BeliefView belief = random_belief(rng);
    const double informative = reward.evaluate(belief, plan_for({&sharp}), rng).value;
    const RewardEstimate blind_estimate = reward.evaluate(belief, plan_for({&blind}), rng);
    const double uninformative = blind_estimate.value;
    if (!(std::abs(uninformative) <= 1e-6 * informative + 1e-12 + 3.0 * blind_estimate.std_error)) {
      return CheckResult::fail(name, "noise std 5e7 m gives reward " + number(uninformative) +
                                         " against " + number(informative) +
                                         " for noise std 10 m; expected about zero");
    }
  }
  return CheckResult::pass(name);
}

CheckResult check_reward_monotone_in_noise(const Reward& reward, const RewardCheckOptions& o) {
  const std::string name = "monotone_in_noise";
  auto rng = make_keyed_generator(o.seed, 13);
  const std::vector<double> sigmas{1.0, 10.0, 100.0, 1000.0, 10000.0};
  for (int k = 0; k < o.beliefs; ++k) {
    const BeliefView belief = random_belief(rng);
    double previous = std::numeric_limits<double>::infinity();
    double previous_error = 0.0;
    for (double s : sigmas) {
      const LinearPositionSensor sensor(s);
      const RewardEstimate e = reward.evaluate(belief, plan_for({&sensor}), rng);
      // Allow Monte Carlo rewards their standard error.
      if (e.value > previous + 3.0 * (e.std_error + previous_error) + 1e-12 * std::abs(previous)) {
        return CheckResult::fail(name, "reward grew from " + number(previous) + " to " +
                                           number(e.value) + " as the noise std grew to " +
                                           number(s) + " m");
      }
      previous = e.value;
      previous_error = e.std_error;
    }
  }
  return CheckResult::pass(name);
}

CheckResult check_reward_deterministic(const Reward& reward, const RewardCheckOptions& o) {
  const std::string name = "deterministic";
  if (!reward.properties().deterministic) {
    return CheckResult::skip(name, "the reward declares itself non-deterministic");
  }
  auto rng = make_keyed_generator(o.seed, 14);
  const LinearPositionSensor sensor(30.0);
  for (int k = 0; k < o.beliefs; ++k) {
    const BeliefView belief = random_belief(rng);
    auto r1 = make_keyed_generator(o.seed, 15, static_cast<std::uint64_t>(k));
    auto r2 = make_keyed_generator(o.seed, 16, static_cast<std::uint64_t>(k));
    const double a = reward.evaluate(belief, plan_for({&sensor}), r1).value;
    const double b = reward.evaluate(belief, plan_for({&sensor}), r2).value;
    if (a != b) {
      return CheckResult::fail(name, "two evaluations of the same inputs gave " + number(a) +
                                         " and " + number(b));
    }
  }
  return CheckResult::pass(name);
}

namespace {
// |a - b| within rounding and three combined standard errors.
// Equal up to rounding and, for a Monte Carlo reward, 4.5 reported standard
// errors: a check makes tens of comparisons, and at 3 a correct estimator
// failed one in a few seeds (the normal tail beyond 4.5 is 7e-6 per comparison).
bool agree(const RewardEstimate& a, const RewardEstimate& b, double b_scale = 1.0) {
  const double tolerance = 1e-9 * std::abs(b.value * b_scale) + 1e-12 +
                           4.5 * std::sqrt(a.std_error * a.std_error + b_scale * b_scale * b.std_error * b.std_error);
  return std::abs(a.value - b_scale * b.value) <= tolerance;
}
}  // namespace

CheckResult check_reward_separable(const Reward& reward, const RewardCheckOptions& o) {
  const std::string name = "separable_when_declared";
  if (!reward.properties().separable) {
    return CheckResult::skip(name, "the reward does not declare itself separable");
  }
  auto rng = make_keyed_generator(o.seed, 17);
  const LinearPositionSensor a(20.0), b(80.0);
  for (int k = 0; k < o.beliefs; ++k) {
    const BeliefView belief = random_belief(rng);
    const auto both = plan_for({&a, &b});
    const RewardEstimate pair = reward.evaluate(belief, both, rng);
    const RewardEstimate a_only = reward.evaluate(belief, std::span(&both[0], 1), rng);
    const RewardEstimate b_only = reward.evaluate(belief, std::span(&both[1], 1), rng);
    const RewardEstimate mean{0.5 * (a_only.value + b_only.value),
                              0.5 * std::sqrt(a_only.std_error * a_only.std_error + b_only.std_error * b_only.std_error)};
    if (!agree(pair, mean)) {
      return CheckResult::fail(name, "plan of two gives " + number(pair.value) + ", the singles " +
                                         number(a_only.value) + " and " + number(b_only.value) +
                                         "; a separable reward must give their mean");
    }
  }
  return CheckResult::pass(name);
}

CheckResult check_reward_detection_probability(const Reward& reward, const RewardCheckOptions& o) {
  const std::string name = "detection_probability_scales_a_measurement";
  auto rng = make_keyed_generator(o.seed, 18);
  const LinearPositionSensor sure(40.0), unsure(40.0, 0.35);
  for (int k = 0; k < o.beliefs; ++k) {
    const BeliefView belief = random_belief(rng);
    const RewardEstimate full = reward.evaluate(belief, plan_for({&sure}), rng);
    const RewardEstimate partial = reward.evaluate(belief, plan_for({&unsure}), rng);
    if (!agree(partial, full, 0.35)) {
      return CheckResult::fail(name, "P_D = 0.35 gives " + number(partial.value) + " (standard error " +
                                         number(partial.std_error) + "), P_D = 1 gives " + number(full.value) +
                                         " (" + number(full.std_error) + "); expected 0.35 times that");
    }
  }
  return CheckResult::pass(name);
}

CheckResult check_reward_per_target(const Reward& reward, const RewardCheckOptions& o) {
  const std::string name = "value_is_per_target";
  auto rng = make_keyed_generator(o.seed, 19);
  const LinearPositionSensor sensor(30.0);
  for (int k = 0; k < o.beliefs; ++k) {
    const BeliefView belief = random_belief(rng);
    BeliefView split = belief;
    split.components.clear();
    int targets = 0;
    for (const auto& c : belief.components) targets = std::max(targets, c.target + 1);
    for (const auto& c : belief.components) {
      BeliefComponent half = c;
      half.weight = 0.5 * c.weight;
      split.components.push_back(half);
      half.target = c.target + targets;  // its twin
      split.components.push_back(half);
    }
    const RewardEstimate one = reward.evaluate(belief, plan_for({&sensor}), rng);
    const RewardEstimate two = reward.evaluate(split, plan_for({&sensor}), rng);
    if (!agree(two, one)) {
      return CheckResult::fail(name, "every target split into two identical halves changes the value from " +
                                         number(one.value) + " to " + number(two.value));
    }
  }
  return CheckResult::pass(name);
}

CheckReport check_reward(const Reward& reward, const RewardCheckOptions& o) {
  return {check_reward_finite_nonnegative(reward, o), check_reward_uninformative(reward, o),
          check_reward_monotone_in_noise(reward, o), check_reward_deterministic(reward, o),
          check_reward_separable(reward, o), check_reward_detection_probability(reward, o),
          check_reward_per_target(reward, o)};
}

}  // namespace infosched::conformance
