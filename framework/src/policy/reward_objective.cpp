#include "infosched/policy/reward_objective.hpp"

#include "infosched/errors.hpp"

namespace infosched {

RewardObjective::RewardObjective(const Reward& reward, const BeliefView& belief,
                                 std::span<const PlatformAtDecision> platforms,
                                 double lookahead_s, RandomGenerator& rng)
    : reward_(reward), belief_(belief), platforms_(platforms), lookahead_s_(lookahead_s), rng_(rng) {
  plan_.resize(platforms_.size());
}

double RewardObjective::evaluate(std::span<const PlatformAction> joint) const {
  if (joint.size() != platforms_.size()) {
    throw ParameterError("joint action has " + std::to_string(joint.size()) + " entries for " +
                         std::to_string(platforms_.size()) + " platforms");
  }
  for (std::size_t p = 0; p < joint.size(); ++p) {
    const PlatformAtDecision& platform = platforms_[p];
    PlannedMeasurement& m = plan_[p];
    m.platform = static_cast<int>(p);
    m.sensor = joint[p].sensor;
    m.model = platform.sensors.at(static_cast<std::size_t>(joint[p].sensor));
    m.setting = joint[p].setting;
    if (platform.controlled) {
      m.pose.position = platform.now.position + joint[p].velocity * lookahead_s_;
      m.pose.velocity = joint[p].velocity;
      m.pose.time_s = platform.now.time_s + lookahead_s_;
    } else {
      m.pose = platform.scripted_future;
    }
  }
  return reward_.evaluate(belief_, plan_, rng_).value;
}

}  // namespace infosched
