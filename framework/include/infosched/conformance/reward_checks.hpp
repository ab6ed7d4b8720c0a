#pragma once
// The contract every reward plugin must meet, checked with a linear position
// sensor (conformance/linear_position_sensor.hpp) on random beliefs.

#include <cstdint>

#include "infosched/conformance/check_result.hpp"
#include "infosched/reward/reward.hpp"

namespace infosched::conformance {

struct RewardCheckOptions {
  std::uint64_t seed = 20261213;
  int beliefs = 50;
};

// Finite and non-negative on random beliefs and plans.
CheckResult check_reward_finite_nonnegative(const Reward& reward, const RewardCheckOptions& o = {});
// Tends to zero for an uninformative measurement (noise 1e5 times the prior std).
CheckResult check_reward_uninformative(const Reward& reward, const RewardCheckOptions& o = {});
// Does not increase when the measurement noise grows.
CheckResult check_reward_monotone_in_noise(const Reward& reward, const RewardCheckOptions& o = {});
// Same inputs and generator state give the same value if it says it is deterministic.
CheckResult check_reward_deterministic(const Reward& reward, const RewardCheckOptions& o = {});
// If separable: the value of a two-platform plan is the mean of the values of
// its two measurements, each evaluated as a plan of one (reward.hpp).
CheckResult check_reward_separable(const Reward& reward, const RewardCheckOptions& o = {});
// evaluate_alternatives gives, for each candidate, what evaluate() gives for
// the plan with that candidate in place.
CheckResult check_reward_alternatives(const Reward& reward, const RewardCheckOptions& o = {});
// One measurement received with probability P_D is worth P_D times the same
// measurement received surely (a miss teaches nothing).
CheckResult check_reward_detection_probability(const Reward& reward, const RewardCheckOptions& o = {});
// The value is per target: every target split into two identical targets of
// half the weight leaves it unchanged (it does not grow with the number of
// targets).
CheckResult check_reward_per_target(const Reward& reward, const RewardCheckOptions& o = {});

CheckReport check_reward(const Reward& reward, const RewardCheckOptions& o = {});

}  // namespace infosched::conformance
