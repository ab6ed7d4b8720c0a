#pragma once
// The subcommands of the `infosched` program: front-ends over the application
// layer (framework/app). Each registers its options on the CLI11 app and
// returns the exit status when run: 0 success, 1 failure (e.g. a conformance
// check failed), 2 bad usage or bad input (config, plugin).

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "infosched/app/experiment_runner.hpp"
#include "infosched/app/loaded_experiment.hpp"
#include "infosched/errors.hpp"

namespace infosched::cli {

using Command = std::function<int()>;

// `infosched run`: the application's run (app/experiment_runner.hpp) with a
// progress bar, the console table and the plots.
struct RunCommandOptions {
  app::RunOptions run;
  bool plot = true;
};
int run_command(const RunCommandOptions& options);
// The console table of a run, after which policy warnings (refused updates,
// repaired covariances) go to stderr.
void print_run_report(const app::RunReport& report, bool resume);

void add_plugin_commands(CLI::App& app, Command& selected);
void add_sweep_command(CLI::App& app, Command& selected);
void add_validate_command(CLI::App& app, Command& selected);
void add_simulate_command(CLI::App& app, Command& selected);
void add_run_command(CLI::App& app, Command& selected);
void add_reward_command(CLI::App& app, Command& selected);
void add_track_command(CLI::App& app, Command& selected);
void add_reference_command(CLI::App& app, Command& selected);
void add_serve_command(CLI::App& app, Command& selected);

}  // namespace infosched::cli
