#pragma once
// The subcommands of the `infosched` program. Each registers its options on
// the CLI11 app and returns the exit status when run: 0 success, 1 failure
// (e.g. a conformance check failed), 2 bad usage or bad input (config, plugin).

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "infosched/config/experiment_config.hpp"
#include "infosched/config/reward_case.hpp"
#include "infosched/errors.hpp"
#include "infosched/plugin/plugin_registry.hpp"
#include "infosched/policy/policy.hpp"
#include "infosched/sim/scenario.hpp"

namespace infosched::cli {

using Command = std::function<int()>;

// The registry of the built-in directory and INFOSCHED_PLUGIN_PATH, with a
// warning on stderr for each library there that failed to load.
PluginRegistry default_registry();

// The policy named `name` among a config's policies; throws ConfigError
// naming the config file and listing the policies it has.
const Policy& find_policy(const std::vector<Policy>& policies, const std::string& name,
                          const std::string& config_file);

// What run, simulate and track start from: the plugins (default_registry),
// the config read strictly, and the scenario and policies built from it. The
// registry is the first member, so it outlives the plugin objects.
struct LoadedExperiment {
  explicit LoadedExperiment(const std::string& config_file);
  PluginRegistry registry;
  ExperimentConfig config;
  Scenario scenario;
  std::vector<Policy> policies;
};

// `infosched run`: every policy of a config over Monte Carlo realisations,
// with summary.json, timeseries.csv, runs.csv, actions.csv, paths.csv and plots
// in `out` (docs/outputs.md). Returns the exit status.
struct RunOptions {
  std::string config;
  int runs = 0;     // 0: the config's
  int threads = 0;  // 0: the config's
  long long seed = -1;
  std::string out;
  std::vector<std::string> policies;  // empty: all
  // key.path=value changes of the config (config_override.hpp); the changed
  // config is written to out/config.yaml and run from there, so `out` is
  // required with them.
  std::vector<std::string> sets;
  bool plot = true;
  bool resume = false;
  bool quiet = false;  // no progress, no table on stdout (the Python module)
  // Asked before each realisation starts, from any thread; true stops the run
  // with RunInterrupted once the realisations under way have finished (their
  // records are written, so --resume carries on from there).
  std::function<bool()> stop_requested;
};
struct RunInterrupted : Error {
  using Error::Error;
};
// Runs it; `written_to`, if given, receives the output directory the run
// wrote (--out, or the config's output_dir).
int run_experiment(const RunOptions& options, std::filesystem::path* written_to = nullptr);

// `infosched reward`'s output for a case: {rewards, std_errors} in the order
// of its joint actions, and with top_k the best ones (index, reward, action).
nlohmann::json evaluate_reward_case(const RewardCase& c);

// Every loadable plugin with its parameter schema, as `plugins list --json`
// prints it.
nlohmann::json plugins_json();

void add_plugin_commands(CLI::App& app, Command& selected);
void add_sweep_command(CLI::App& app, Command& selected);
void add_validate_command(CLI::App& app, Command& selected);
void add_simulate_command(CLI::App& app, Command& selected);
void add_run_command(CLI::App& app, Command& selected);
void add_reward_command(CLI::App& app, Command& selected);
void add_track_command(CLI::App& app, Command& selected);
void add_reference_command(CLI::App& app, Command& selected);

}  // namespace infosched::cli
