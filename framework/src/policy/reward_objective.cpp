#include "infosched/policy/reward_objective.hpp"

#include <algorithm>

#include "infosched/errors.hpp"

namespace infosched {

RewardObjective::RewardObjective(const Reward& reward, const BeliefView& belief,
                                 std::span<const PlatformAtDecision> platforms,
                                 double lookahead_s, RandomGenerator& rng,
                                 const DecisionContext* context)
    : reward_(reward),
      belief_(with_undetected(belief, context)),
      platforms_(platforms),
      lookahead_s_(lookahead_s),
      rng_(rng),
      context_(context) {
  plan_.resize(platforms_.size());
  separable_ = reward_.properties().separable && reward_.properties().deterministic;
  terms_.resize(platforms_.size());
}

const BeliefView& RewardObjective::with_undetected(const BeliefView& belief, const DecisionContext* context) {
  const double weight = context != nullptr ? context->undetected_weight : 0.0;
  if (!(weight > 0.0) || belief.undetected.empty()) return belief;
  // Rewards are sums over components linear in their weights, so one belief
  // holding the tracks and the cells (as further targets, weighted by
  // undetected_weight) scores the sum of the two terms in one evaluation.
  int targets = 0;
  for (const BeliefComponent& c : belief.components) targets = std::max(targets, c.target + 1);
  combined_ = belief;
  combined_.undetected.clear();
  if (combined_.hypothesis_probabilities.empty()) combined_.hypothesis_probabilities = {1.0};
  for (const BeliefComponent& cell : belief.undetected) {
    BeliefComponent c = cell;
    c.weight = weight * cell.weight;
    c.hypothesis = 0;
    c.target = targets + cell.target;
    combined_.components.push_back(c);
  }
  return combined_;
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
  const double value = reward_.evaluate(belief_, std::span(&single, 1), rng_).value;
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
  if (meter_ != nullptr) meter_->spend(1);
  double value = 0.0;
  if (separable_) {
    // The reward's own sum: (1/m) sum_j value({j}), in platform order.
    double total = 0.0;
    for (std::size_t p = 0; p < joint.size(); ++p) total += single_term(p, joint[p]);
    value = total / static_cast<double>(joint.size());
  } else {
    for (std::size_t p = 0; p < joint.size(); ++p) plan_[p] = planned(p, joint[p]);
    value = reward_.evaluate(belief_, plan_, rng_).value;
  }
  remember(value, joint);
  return value;
}

void RewardObjective::remember(double value, std::span<const PlatformAction> joint) const {
  if (meter_ == nullptr || (best_ && !(value > best_->first))) return;
  best_.emplace(value, JointAction(joint.begin(), joint.end()));
}

void RewardObjective::evaluate_platform(int platform, std::span<const PlatformAction> base,
                                        std::span<const PlatformAction> candidates,
                                        std::span<double> rewards) const {
  if (meter_ != nullptr) {
    meter_->spend(static_cast<std::int64_t>(candidates.size()));
    evaluate_platform_unmetered(platform, base, candidates, rewards);
    JointAction joint(base.begin(), base.end());
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      joint[static_cast<std::size_t>(platform)] = candidates[i];
      remember(rewards[i], joint);
    }
    return;
  }
  evaluate_platform_unmetered(platform, base, candidates, rewards);
}

void RewardObjective::evaluate_platform_unmetered(int platform, std::span<const PlatformAction> base,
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
