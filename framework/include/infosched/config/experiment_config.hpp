#pragma once
// The typed, validated content of an experiment config file. Every value has
// passed the schema; every plugin reference is resolved and its parameters are
// validated against the plugin's declared schema.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "infosched/errors.hpp"
#include "infosched/metrics/metric_options.hpp"
#include "infosched/model/platform_motion.hpp"
#include "infosched/model/target_trajectory.hpp"
#include "infosched/parameters/parameter.hpp"
#include "infosched/plugin/plugin_registry.hpp"
#include "infosched/policy/policy.hpp"
#include "infosched/sim/scenario.hpp"
#include "infosched/tracking/tracker_options.hpp"

namespace infosched {

// A plugin named in the config, with its validated parameters.
struct PluginReference {
  std::string reference;  // as written: "aoa" or "lib.so:name"
  PluginInfo plugin;
  ParameterSet parameters;
  SourceLocation where;  // of the mapping holding `plugin:`
};

struct ExperimentSettings {
  std::string name;
  std::int64_t realisations = 1;
  std::uint64_t seed = 1;
  std::int64_t threads = 1;
  std::filesystem::path output_dir;  // default: results/<name>
};

struct PolicyConfig {
  std::string name;
  std::optional<PluginReference> reward;  // baselines need none
  PluginReference search;
  double lookahead_s = 2.0;
  double stand_off_m = 0.0;  // 0: off
  double undetected_weight = 0.0;  // 0: off
  std::int64_t decision_budget_evaluations = 0;  // 0: no limit
  double decision_budget_ms = 0.0;               // 0: no limit
  std::vector<PlatformChoices> platforms;  // one per platform, resolved from `actions`
};

struct ExperimentConfig {
  std::filesystem::path file;
  std::string description;
  ExperimentSettings experiment;
  std::vector<std::filesystem::path> plugin_paths;  // absolute
  // The world as it is simulated: targets, and platforms with their sensor
  // objects (created while reading: their settings are needed). No mirror
  // of it: the config reader fills the simulation's own structs.
  Scenario scenario;
  double scan_period_s = 2.0;  // the targets' default pulse period
  // [platform][sensor]: the plugin each of scenario's sensors was made from.
  std::vector<std::vector<PluginReference>> sensor_plugins;
  TrackerOptions tracker;  // pulse_rate_hz from the scenario's scan period
  MetricOptions metrics;
  std::vector<PolicyConfig> policies;
};

// Reads and validates `file`. Plugin paths it names are added to `registry`
// (relative paths are taken from the config file's directory) before its
// plugin references are resolved. Throws ConfigError (file:line:col, key path,
// what is allowed) for every schema violation and for plugin problems met while
// resolving a reference.
ExperimentConfig load_experiment_config(const std::filesystem::path& file,
                                        PluginRegistry& registry);

// The same, from YAML text; `name` stands for the file name in messages.
ExperimentConfig load_experiment_config_from_string(const std::string& text,
                                                    const std::string& name,
                                                    PluginRegistry& registry);

// Runs every plugin factory the config names once, so that a parameter
// combination a plugin refuses is reported now (as a ConfigError at the
// plugin's location), not in the middle of a run. (Sensors are created while
// reading.)
void instantiate_plugins(const ExperimentConfig& config);

// Creates each policy's reward and search; throws ConfigError like
// instantiate_plugins.
std::vector<Policy> build_policies(const ExperimentConfig& config);

}  // namespace infosched
