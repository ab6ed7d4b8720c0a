// `infosched validate CONFIG`: everything a run would check before starting.

#include <iostream>

#include "commands.hpp"
#include "infosched/config/experiment_config.hpp"

namespace infosched::cli {

void add_validate_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand("validate", "check an experiment config without running it");
  auto file = std::make_shared<std::string>();
  cmd->add_option("CONFIG", *file, "experiment config (YAML)")->required();
  cmd->callback([&selected, file] {
    selected = [file] {
      PluginRegistry registry = app::default_registry();
      const ExperimentConfig config = load_experiment_config(*file, registry);
      instantiate_plugins(config);
      std::cout << *file << ": OK (" << config.scenario.platforms.size() << " platform(s), "
                << config.policies.size() << " polic" << (config.policies.size() == 1 ? "y" : "ies")
                << ", " << config.experiment.realisations << " realisation(s))\n";
      return 0;
    };
  });
}

}  // namespace infosched::cli
