#include "infosched/conformance/checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <sstream>
#include <string>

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

namespace {
// Runs `per_belief(belief, k, rng)` on o.beliefs random beliefs drawn from
// the check's own stream (the same generator then serves the evaluations);
// the first message it returns fails the check.
template <typename PerBelief>
CheckResult over_random_beliefs(const std::string& name, const RewardCheckOptions& o, std::uint64_t stream,
                                PerBelief per_belief) {
  auto rng = make_keyed_generator(o.seed, stream);
  for (int k = 0; k < o.beliefs; ++k) {
    const BeliefView belief = random_belief(rng);
    if (const std::optional<std::string> failure = per_belief(belief, k, rng)) return CheckResult::fail(name, *failure);
  }
  return CheckResult::pass(name);
}

using Failure = std::optional<std::string>;
}  // namespace

CheckResult check_reward_finite_nonnegative(const Reward& reward, const RewardCheckOptions& o) {
  const LinearPositionSensor a(20.0), b(200.0, 0.7);
  return over_random_beliefs("finite_and_nonnegative", o, 11, [&](const BeliefView& belief, int k, auto& rng) {
    for (const auto& sensors : {std::vector<const SensorModel*>{&a}, std::vector<const SensorModel*>{&a, &b}}) {
      const RewardEstimate e = reward.evaluate(belief, plan_for(sensors), rng);
      // Monte Carlo rewards may dip below zero by their sampling noise.
      if (!std::isfinite(e.value) || e.value < -1e-12 - 3.0 * e.std_error) {
        return Failure("reward " + number(e.value) + " on random belief " + std::to_string(k));
      }
    }
    return Failure();
  });
}

CheckResult check_reward_uninformative(const Reward& reward, const RewardCheckOptions& o) {
  const LinearPositionSensor sharp(10.0), blind(5e7);
  return over_random_beliefs("uninformative_measurement_gives_zero", o, 12, [&](const BeliefView& belief, int, auto& rng) {
    const double informative = reward.evaluate(belief, plan_for({&sharp}), rng).value;
    const RewardEstimate uninformative = reward.evaluate(belief, plan_for({&blind}), rng);
    if (std::abs(uninformative.value) <= 1e-6 * informative + 1e-12 + 3.0 * uninformative.std_error) return Failure();
    return Failure("noise std 5e7 m gives reward " + number(uninformative.value) + " against " + number(informative) +
                   " for noise std 10 m; expected about zero");
  });
}

CheckResult check_reward_monotone_in_noise(const Reward& reward, const RewardCheckOptions& o) {
  return over_random_beliefs("monotone_in_noise", o, 13, [&](const BeliefView& belief, int, auto& rng) {
    double previous = std::numeric_limits<double>::infinity();
    double previous_error = 0.0;
    for (double s : {1.0, 10.0, 100.0, 1000.0, 10000.0}) {
      const LinearPositionSensor sensor(s);
      const RewardEstimate e = reward.evaluate(belief, plan_for({&sensor}), rng);
      // Allow Monte Carlo rewards their standard error.
      if (e.value > previous + 3.0 * (e.std_error + previous_error) + 1e-12 * std::abs(previous)) {
        return Failure("reward grew from " + number(previous) + " to " + number(e.value) +
                       " as the noise std grew to " + number(s) + " m");
      }
      previous = e.value;
      previous_error = e.std_error;
    }
    return Failure();
  });
}

CheckResult check_reward_deterministic(const Reward& reward, const RewardCheckOptions& o) {
  const std::string name = "deterministic";
  if (!reward.properties().deterministic) {
    return CheckResult::skip(name, "the reward declares itself non-deterministic");
  }
  const LinearPositionSensor sensor(30.0);
  return over_random_beliefs(name, o, 14, [&](const BeliefView& belief, int k, auto&) {
    auto r1 = make_keyed_generator(o.seed, 15, static_cast<std::uint64_t>(k));
    auto r2 = make_keyed_generator(o.seed, 16, static_cast<std::uint64_t>(k));
    const double a = reward.evaluate(belief, plan_for({&sensor}), r1).value;
    const double b = reward.evaluate(belief, plan_for({&sensor}), r2).value;
    if (a == b) return Failure();
    return Failure("two evaluations of the same inputs gave " + number(a) + " and " + number(b));
  });
}

namespace {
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
  const LinearPositionSensor a(20.0), b(80.0);
  const auto both = plan_for({&a, &b});
  return over_random_beliefs(name, o, 17, [&](const BeliefView& belief, int, auto& rng) {
    const RewardEstimate pair = reward.evaluate(belief, both, rng);
    const RewardEstimate a_only = reward.evaluate(belief, std::span(&both[0], 1), rng);
    const RewardEstimate b_only = reward.evaluate(belief, std::span(&both[1], 1), rng);
    const RewardEstimate mean{0.5 * (a_only.value + b_only.value),
                              0.5 * std::sqrt(a_only.std_error * a_only.std_error + b_only.std_error * b_only.std_error)};
    if (agree(pair, mean)) return Failure();
    return Failure("plan of two gives " + number(pair.value) + ", the singles " + number(a_only.value) + " and " +
                   number(b_only.value) + "; a separable reward must give their mean");
  });
}

CheckResult check_reward_alternatives(const Reward& reward, const RewardCheckOptions& o) {
  const LinearPositionSensor a(20.0), b(200.0, 0.7), c(80.0, 0.5);
  const LinearPositionSensor near(50.0), poor(300.0, 0.4);
  const auto plan = plan_for({&a, &b, &c});
  std::vector<PlannedMeasurement> candidates = plan_for({&near, &poor});
  for (auto& m : candidates) m.pose.position.y() += 700.0;
  return over_random_beliefs("alternatives_match_evaluate", o, 20, [&](const BeliefView& belief, int, auto& rng) {
    for (const std::size_t changing : {std::size_t{0}, std::size_t{2}}) {
      std::vector<RewardEstimate> out(candidates.size());
      reward.evaluate_alternatives(belief, plan, changing, candidates, rng, out);
      for (std::size_t i = 0; i < candidates.size(); ++i) {
        std::vector<PlannedMeasurement> trial = plan;
        trial[changing] = candidates[i];
        const RewardEstimate whole = reward.evaluate(belief, trial, rng);
        if (!agree(out[i], whole)) {
          return Failure("evaluate_alternatives gives " + number(out[i].value) + " for candidate " +
                         std::to_string(i) + " in entry " + std::to_string(changing) + ", evaluate() of that plan " +
                         number(whole.value));
        }
      }
    }
    return Failure();
  });
}

CheckResult check_reward_detection_probability(const Reward& reward, const RewardCheckOptions& o) {
  const LinearPositionSensor sure(40.0), unsure(40.0, 0.35);
  return over_random_beliefs(
      "detection_probability_scales_a_measurement", o, 18, [&](const BeliefView& belief, int, auto& rng) {
        const RewardEstimate full = reward.evaluate(belief, plan_for({&sure}), rng);
        const RewardEstimate partial = reward.evaluate(belief, plan_for({&unsure}), rng);
        if (agree(partial, full, 0.35)) return Failure();
        return Failure("P_D = 0.35 gives " + number(partial.value) + " (standard error " + number(partial.std_error) +
                       "), P_D = 1 gives " + number(full.value) + " (" + number(full.std_error) +
                       "); expected 0.35 times that");
      });
}

CheckResult check_reward_per_target(const Reward& reward, const RewardCheckOptions& o) {
  const LinearPositionSensor sensor(30.0);
  return over_random_beliefs("value_is_per_target", o, 19, [&](const BeliefView& belief, int, auto& rng) {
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
    if (agree(two, one)) return Failure();
    return Failure("every target split into two identical halves changes the value from " + number(one.value) +
                   " to " + number(two.value));
  });
}

CheckReport check_reward(const Reward& reward, const RewardCheckOptions& o) {
  return {check_reward_finite_nonnegative(reward, o), check_reward_uninformative(reward, o),
          check_reward_monotone_in_noise(reward, o), check_reward_deterministic(reward, o),
          check_reward_separable(reward, o), check_reward_alternatives(reward, o),
          check_reward_detection_probability(reward, o),
          check_reward_per_target(reward, o)};
}

}  // namespace infosched::conformance
