#pragma once
// A reward case evaluated (`infosched reward CASE.json`, the Python module's
// evaluate_reward_case): the reward of each of its joint actions.

#include <nlohmann/json.hpp>

#include "infosched/config/reward_case.hpp"

namespace infosched::app {

// {rewards, std_errors} in the order of the case's joint actions, and with
// top_k the best ones (index, reward, action).
nlohmann::json evaluate_reward_case(const RewardCase& c);

}  // namespace infosched::app
