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
  for (std::size_t p = 0; p < joint.size(); ++p) plan_[p] = planned(p, joint[p]);
  return reward_.evaluate(belief_, plan_, rng_).value;
}

void RewardObjective::evaluate_platform(int platform, std::span<const PlatformAction> base,
                                        std::span<const PlatformAction> candidates,
                                        std::span<double> rewards) const {
  if (!reward_.properties().separable || !reward_.properties().deterministic) {
    Objective::evaluate_platform(platform, base, candidates, rewards);
    return;
  }
  // Separable: value(plan) = (1/m) sum_j value({j}) with value({j}) the single
  // measurement's reward (m = 1), so only the changed platform's term varies.
  const auto p = static_cast<std::size_t>(platform);
  const double m = static_cast<double>(base.size());
  double others = 0.0;
  for (std::size_t j = 0; j < base.size(); ++j) {
    if (j == p) continue;
    const PlannedMeasurement single = planned(j, base[j]);
    others += reward_.evaluate(belief_, std::span(&single, 1), rng_).value;
  }
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const PlannedMeasurement single = planned(p, candidates[i]);
    rewards[i] = (others + reward_.evaluate(belief_, std::span(&single, 1), rng_).value) / m;
  }
}

}  // namespace infosched
