// `infosched reward CASE.json`: evaluate a reward on a given belief for a list
// of candidate joint actions, JSON in and out (debugging and cross-checking).
// The case is read strictly (config/reward_case.hpp); this only evaluates it.

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "infosched/config/reward_case.hpp"
#include "infosched/math/random.hpp"

namespace infosched::cli {

namespace {

int evaluate_case(const std::string& file) {
  PluginRegistry registry = default_registry();
  const RewardCase c = load_reward_case(file, registry);
  nlohmann::json rewards = nlohmann::json::array(), errors = nlohmann::json::array();
  auto rng = make_keyed_generator(c.seed);
  for (const auto& plan : c.actions) {
    const RewardEstimate e = c.reward->evaluate(c.belief, plan, rng);
    rewards.push_back(e.value);
    errors.push_back(e.std_error);
  }
  std::cout << nlohmann::json{{"rewards", rewards}, {"std_errors", errors}}.dump(2) << "\n";
  return 0;
}

}  // namespace

void add_reward_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand("reward", "evaluate a reward on a belief for candidate actions (JSON in and out)");
  auto file = std::make_shared<std::string>();
  cmd->add_option("CASE", *file, "case file (JSON); see docs/config.md")->required();
  cmd->callback([&selected, file] { selected = [file] { return evaluate_case(*file); }; });
}

}  // namespace infosched::cli
