#pragma once
// The plugins a front-end can load, as JSON: kind, name, version,
// description, library, whether it was built optimised, and the parameter
// schema (`infosched plugins list --json`, the Python module's plugins()).

#include <nlohmann/json.hpp>

#include "infosched/plugin/plugin_registry.hpp"

namespace infosched::app {

// One plugin.
nlohmann::json plugin_json(const PluginInfo& plugin);
// Every plugin of default_registry().
nlohmann::json plugins_json();

}  // namespace infosched::app
