#pragma once
// The subcommands of the `infosched` program. Each registers its options on
// the CLI11 app and returns the exit status when run: 0 success, 1 failure
// (e.g. a conformance check failed), 2 bad usage or bad input (config, plugin).

#include <CLI/CLI.hpp>
#include <functional>

namespace infosched::cli {

using Command = std::function<int()>;

void add_plugin_commands(CLI::App& app, Command& selected);
void add_validate_command(CLI::App& app, Command& selected);
void add_simulate_command(CLI::App& app, Command& selected);
void add_run_command(CLI::App& app, Command& selected);
void add_reward_command(CLI::App& app, Command& selected);
void add_track_command(CLI::App& app, Command& selected);

}  // namespace infosched::cli
