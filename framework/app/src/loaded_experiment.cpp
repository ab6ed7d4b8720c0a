#include "infosched/app/loaded_experiment.hpp"

#include <iostream>

#include "infosched/errors.hpp"
#include "infosched/util/suggest.hpp"

namespace infosched::app {

PluginRegistry default_registry() {
  PluginRegistry registry = PluginRegistry::with_default_paths();
  for (const auto& problem : registry.load_problems()) std::cerr << "infosched: warning: " << problem << "\n";
  return registry;
}

const Policy& find_policy(const std::vector<Policy>& policies, const std::string& name,
                          const std::string& config_file) {
  std::vector<std::string> names;
  for (const auto& p : policies) {
    if (p.name == name) return p;
    names.push_back(p.name);
  }
  const std::string hint = closest_match(name, names);
  throw ConfigError(SourceLocation{config_file, 0, 0, "policies"},
                    "no policy named '" + name + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                        "; the config has: " + join(names));
}

LoadedExperiment::LoadedExperiment(const std::string& config_file)
    : registry(default_registry()),
      config(load_experiment_config(config_file, registry)),
      scenario(config.scenario),
      policies(build_policies(config)) {}

}  // namespace infosched::app
