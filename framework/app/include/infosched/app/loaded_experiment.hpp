#pragma once
// What every front-end (the command line, the Python module) starts an
// experiment from: the plugins it may load, the config read strictly, and the
// scenario and policies built from it.

#include <string>
#include <vector>

#include "infosched/config/experiment_config.hpp"
#include "infosched/plugin/plugin_registry.hpp"
#include "infosched/policy/policy.hpp"
#include "infosched/sim/scenario.hpp"

namespace infosched::app {

// The registry of the built-in directory and INFOSCHED_PLUGIN_PATH, with a
// warning on stderr for each library there that failed to load.
PluginRegistry default_registry();

// The policy named `name` among a config's policies; throws ConfigError
// naming the config file and listing the policies it has.
const Policy& find_policy(const std::vector<Policy>& policies, const std::string& name,
                          const std::string& config_file);

// The registry is the first member, so it outlives the plugin objects.
struct LoadedExperiment {
  explicit LoadedExperiment(const std::string& config_file);
  PluginRegistry registry;
  ExperimentConfig config;
  Scenario scenario;
  std::vector<Policy> policies;
};

}  // namespace infosched::app
