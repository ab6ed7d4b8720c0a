#include "infosched/policy/reward_objective.hpp"

#include "infosched/errors.hpp"

namespace infosched {

RewardObjective::RewardObjective(const Reward& reward, const BeliefView& belief,
                                 std::span<const PlatformAtDecision> platforms,
                                 double lookahead_s, RandomGenerator& rng,
                                 const DecisionContext* context)
    : reward_(reward),
      belief_(belief),
      platforms_(platforms),
      lookahead_s_(lookahead_s),
      rng_(rng),
      context_(context) {
  plan_.resize(platforms_.size());
  separable_ = reward_.properties().separable && reward_.properties().deterministic;
  terms_.resize(platforms_.size());
  if (context_ != nullptr && context_->undetected_weight > 0.0 && !belief_.undetected.empty()) {
    undetected_weight_ = context_->undetected_weight;
    undetected_.time_s = belief_.time_s;
    undetected_.process_noise_q = belief_.process_noise_q;
    undetected_.hypothesis_probabilities = {1.0};
    undetected_.components = belief_.undetected;
  }
}

double RewardObjective::value_of(std::span<const PlannedMeasurement> plan) const {
  double value = reward_.evaluate(belief_, plan, rng_).value;
  if (undetected_weight_ > 0.0) value += undetected_weight_ * reward_.evaluate(undetected_, plan, rng_).value;
  return value;
}

namespace {
// Continuous searches rarely repeat an action exactly; past this many terms a
// platform's new ones are computed without being remembered, so a lookup
// stays far cheaper than the sum over the belief it saves.
constexpr std::size_t kMaxRememberedTerms = 64;
}  // namespace

double RewardObjective::single_term(std::size_t p, const PlatformAction& a) const {
  auto& remembered = terms_[p];
  for (const RememberedTerm& t : remembered) {
    if (t.action == a) return t.value;
  }
  const PlannedMeasurement single = planned(p, a);
  const double value = value_of(std::span(&single, 1));
  if (remembered.size() < kMaxRememberedTerms) remembered.push_back({a, value});
  return value;
}

PlannedMeasurement RewardObjective::planned(std::size_t p, const PlatformAction& a) const {
  const PlatformAtDecision& platform = platforms_[p];
  PlannedMeasurement m;
  m.platform = static_cast<int>(p);
  m.sensor = a.sensor;
  m.model = platform.sensors.at(static_cast<std::size_t>(a.sensor));
  m.setting = a.setting;
  if (platform.controlled) {
    m.pose.position = platform.now.position + a.velocity * lookahead_s_;
    m.pose.velocity = a.velocity;
    m.pose.time_s = platform.now.time_s + lookahead_s_;
  } else {
    m.pose = platform.scripted_future;
  }
  return m;
}

double RewardObjective::evaluate(std::span<const PlatformAction> joint) const {
  if (joint.size() != platforms_.size()) {
    throw ParameterError("joint action has " + std::to_string(joint.size()) + " entries for " +
                         std::to_string(platforms_.size()) + " platforms");
  }
  if (separable_) {
    // The reward's own sum: (1/m) sum_j value({j}), in platform order.
    double total = 0.0;
    for (std::size_t p = 0; p < joint.size(); ++p) total += single_term(p, joint[p]);
    return total / static_cast<double>(joint.size());
  }
  for (std::size_t p = 0; p < joint.size(); ++p) plan_[p] = planned(p, joint[p]);
  return value_of(plan_);
}

void RewardObjective::evaluate_platform(int platform, std::span<const PlatformAction> base,
                                        std::span<const PlatformAction> candidates,
                                        std::span<double> rewards) const {
  if (!separable_) {
    // The reward's own: a joint reward computes the other platforms' part once.
    const auto p = static_cast<std::size_t>(platform);
    for (std::size_t j = 0; j < base.size(); ++j) plan_[j] = planned(j, base[j]);
    candidates_.resize(candidates.size());
    estimates_.resize(candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i) candidates_[i] = planned(p, candidates[i]);
    reward_.evaluate_alternatives(belief_, plan_, p, candidates_, rng_, estimates_);
    for (std::size_t i = 0; i < candidates.size(); ++i) rewards[i] = estimates_[i].value;
    if (undetected_weight_ > 0.0) {
      undetected_estimates_.resize(candidates.size());
      reward_.evaluate_alternatives(undetected_, plan_, p, candidates_, rng_, undetected_estimates_);
      for (std::size_t i = 0; i < candidates.size(); ++i) {
        rewards[i] += undetected_weight_ * undetected_estimates_[i].value;
      }
    }
    return;
  }
  // Separable: value(plan) = (1/m) sum_j value({j}) with value({j}) the single
  // measurement's reward (m = 1), so only the changed platform's term varies.
  const auto p = static_cast<std::size_t>(platform);
  const double m = static_cast<double>(base.size());
  double others = 0.0;
  for (std::size_t j = 0; j < base.size(); ++j) {
    if (j == p) continue;
    others += single_term(j, base[j]);
  }
  for (std::size_t i = 0; i < candidates.size(); ++i) rewards[i] = (others + single_term(p, candidates[i])) / m;
}

}  // namespace infosched
