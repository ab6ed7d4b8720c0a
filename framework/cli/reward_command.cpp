// `infosched reward CASE.json`: evaluate a reward on a given belief for a list
// of candidate joint actions, JSON in and out (debugging and cross-checking).
// The case is read strictly (config/reward_case.hpp); this only evaluates it.

#include <iostream>

#include "commands.hpp"
#include "infosched/app/reward_case_evaluation.hpp"
#include "infosched/config/reward_case.hpp"

namespace infosched::cli {

namespace {

int evaluate_case(const std::string& file) {
  PluginRegistry registry = app::default_registry();
  std::cout << app::evaluate_reward_case(load_reward_case(file, registry)).dump(2) << "\n";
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
