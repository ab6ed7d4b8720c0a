#include "infosched/app/reward_case_evaluation.hpp"

#include <algorithm>
#include <numeric>

#include "infosched/math/random.hpp"

namespace infosched::app {

namespace {

// A joint action as the case could spell it: per platform null (no
// measurement) or {sensor, plugin, setting, velocity}.
nlohmann::json action_json(const RewardCase& c, const std::vector<PlannedMeasurement>& plan) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t j = 0; j < c.platforms.size(); ++j) out.push_back(nullptr);
  for (const auto& m : plan) {
    nlohmann::json setting = nlohmann::json::object();
    const auto specs = m.model->settings();
    for (std::size_t k = 0; k < specs.size(); ++k) setting[specs[k].name] = m.setting[static_cast<int>(k)];
    const auto j = static_cast<std::size_t>(m.platform);
    out[j] = {{"sensor", m.sensor},
              {"plugin", c.platforms[j].sensor_names[static_cast<std::size_t>(m.sensor)]},
              {"setting", setting},
              {"velocity", {m.pose.velocity.x(), m.pose.velocity.y()}}};
  }
  return out;
}

}  // namespace

nlohmann::json evaluate_reward_case(const RewardCase& c) {
  std::vector<double> values, errors;
  auto rng = make_keyed_generator(c.seed);
  for (const auto& plan : c.actions) {
    // A joint action in which no platform measures gains nothing.
    const RewardEstimate e = plan.empty() ? RewardEstimate{} : c.reward->evaluate(c.belief, plan, rng);
    values.push_back(e.value);
    errors.push_back(e.std_error);
  }
  nlohmann::json out{{"rewards", values}, {"std_errors", errors}};
  if (c.top_k > 0) {
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), 0);
    const std::size_t k = std::min(c.top_k, order.size());
    // Highest first; ties in the order of the actions.
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), order.end(),
                      [&](std::size_t a, std::size_t b) { return values[a] > values[b] || (values[a] == values[b] && a < b); });
    nlohmann::json top = nlohmann::json::array();
    for (std::size_t i = 0; i < k; ++i) {
      top.push_back({{"index", order[i]}, {"reward", values[order[i]]}, {"action", action_json(c, c.actions[order[i]])}});
    }
    out["top"] = top;
  }
  return out;
}

}  // namespace infosched::app
