// `infosched config-reference`: the reference tables of the core config,
// from the options' declarations (what docs/config.md holds).

#include <iostream>

#include "commands.hpp"
#include "infosched/config/config_reference.hpp"

namespace infosched::cli {

void add_reference_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand("config-reference",
                                 "print the core config's option tables (markdown: experiment, scenario, list entries, tracker, metrics) from their declarations");
  cmd->callback([&selected] {
    selected = [] {
      std::cout << core_config_reference();
      return 0;
    };
  });
}

}  // namespace infosched::cli
