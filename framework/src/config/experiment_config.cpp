#include "infosched/config/experiment_config.hpp"

#include <set>

#include "config/config_node.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

using config::ConfigNode;

namespace {

PluginReference read_plugin_reference(const ConfigNode& node, PluginKind kind,
                                      PluginRegistry& registry,
                                      const std::filesystem::path& base_directory) {
  node.expect_map();
  node.allow_keys({"plugin", "params"});
  const ConfigNode plugin_node = node.require("plugin");
  PluginReference ref;
  ref.reference = plugin_node.as_string();
  ref.where = node.where();
  try {
    ref.plugin = registry.resolve(kind, ref.reference, base_directory);
  } catch (const PluginError& e) {
    plugin_node.fail(e.what());
  }
  const std::string label =
      std::string(to_string(kind)) + " plugin '" + ref.plugin.descriptor->name + "'";
  ref.parameters =
      config::parameters_from_yaml(ref.plugin.descriptor->parameters, node.get("params"), node,
                                   label);
  return ref;
}

std::string unique_name(const ConfigNode& owner, std::set<std::string>& seen,
                        const std::string& what) {
  const ConfigNode name_node = owner.require("name");
  std::string name = name_node.as_string();
  if (name.empty()) name_node.fail(what + " name must not be empty");
  if (!seen.insert(name).second) name_node.fail("another " + what + " is already named '" + name + "'");
  return name;
}

ExperimentConfig read(const ConfigNode& root, const std::filesystem::path& file,
                      PluginRegistry& registry) {
  ExperimentConfig cfg;
  cfg.file = file;
  const auto base = file.has_parent_path() ? std::filesystem::absolute(file).parent_path()
                                           : std::filesystem::current_path();
  root.allow_keys({"description", "experiment", "plugin_paths", "platforms", "policies"});
  cfg.description = root.string("description", "");

  const ConfigNode exp = root.require("experiment");
  exp.expect_map();
  exp.allow_keys({"name", "realisations", "seed", "threads", "output_dir"});
  cfg.experiment.name = exp.require("name").as_string();
  if (cfg.experiment.name.empty() ||
      cfg.experiment.name.find_first_of("/\\ ") != std::string::npos) {
    exp.require("name").fail("must be a non-empty name without '/', '\\' or spaces");
  }
  cfg.experiment.realisations = exp.integer("realisations", 1, 1, 1000000);
  cfg.experiment.seed = static_cast<std::uint64_t>(exp.integer("seed", 1, 0));
  cfg.experiment.threads = exp.integer("threads", 1, 1, 256);
  cfg.experiment.output_dir =
      exp.get("output_dir") ? std::filesystem::path(exp.require("output_dir").as_string())
                            : std::filesystem::path("results") / cfg.experiment.name;

  if (auto paths = root.get("plugin_paths")) {
    for (const auto& item : paths->items()) {
      std::filesystem::path p = item.as_string();
      if (p.is_relative()) p = base / p;
      std::error_code ec;
      if (!std::filesystem::exists(p, ec)) item.fail("no such file or directory: " + p.string());
      try {
        if (std::filesystem::is_directory(p, ec)) {
          const auto before = registry.load_problems().size();
          registry.add_directory(p);
          if (registry.load_problems().size() > before) item.fail(registry.load_problems().back());
        } else {
          registry.add_library(p);
        }
      } catch (const PluginError& e) {
        item.fail(e.what());
      }
      cfg.plugin_paths.push_back(p);
    }
  }

  const ConfigNode platforms = root.require("platforms");
  std::set<std::string> platform_names;
  const auto platform_items = platforms.items();
  if (platform_items.empty()) platforms.fail("at least one platform is required");
  for (const auto& p : platform_items) {
    p.expect_map();
    p.allow_keys({"name", "sensors"});
    PlatformConfig platform;
    platform.name = unique_name(p, platform_names, "platform");
    const ConfigNode sensors = p.require("sensors");
    const auto sensor_items = sensors.items();
    if (sensor_items.empty()) sensors.fail("a platform needs at least one sensor");
    for (const auto& s : sensor_items) {
      platform.sensors.push_back(
          SensorConfig{read_plugin_reference(s, PluginKind::kSensor, registry, base)});
    }
    cfg.platforms.push_back(std::move(platform));
  }

  const ConfigNode policies = root.require("policies");
  std::set<std::string> policy_names;
  const auto policy_items = policies.items();
  if (policy_items.empty()) policies.fail("at least one policy is required");
  for (const auto& p : policy_items) {
    p.expect_map();
    p.allow_keys({"name", "reward", "search"});
    PolicyConfig policy;
    policy.name = unique_name(p, policy_names, "policy");
    if (auto reward = p.get("reward")) {
      policy.reward = read_plugin_reference(*reward, PluginKind::kReward, registry, base);
    }
    policy.search = read_plugin_reference(p.require("search"), PluginKind::kSearch, registry, base);
    cfg.policies.push_back(std::move(policy));
  }
  return cfg;
}

template <typename Create>
void try_create(const PluginReference& ref, Create create) {
  try {
    create(ref.plugin, ref.parameters);
  } catch (const PluginError& e) {
    throw ConfigError(ref.where, e.what());
  }
}

}  // namespace

// yaml-cpp may still throw on odd input (a mapping used as a key, say); report
// it like every other config error.
template <typename Read>
ExperimentConfig guarded(const std::string& name, Read read_config) {
  try {
    return read_config();
  } catch (const YAML::Exception& e) {
    throw ConfigError(SourceLocation{name, e.mark.line + 1, e.mark.column + 1, ""},
                      "unsupported YAML here: " + e.msg);
  }
}

ExperimentConfig load_experiment_config(const std::filesystem::path& file,
                                        PluginRegistry& registry) {
  return guarded(file.string(), [&] { return read(ConfigNode::load_file(file), file, registry); });
}

ExperimentConfig load_experiment_config_from_string(const std::string& text,
                                                    const std::string& name,
                                                    PluginRegistry& registry) {
  return guarded(name, [&] {
    return read(ConfigNode::load_string(text, name), std::filesystem::path(name), registry);
  });
}

void instantiate_plugins(const ExperimentConfig& config) {
  for (const auto& platform : config.platforms)
    for (const auto& sensor : platform.sensors)
      try_create(sensor.model, &PluginRegistry::create_sensor);
  for (const auto& policy : config.policies) {
    if (policy.reward) try_create(*policy.reward, &PluginRegistry::create_reward);
    try_create(policy.search, &PluginRegistry::create_search);
  }
}

}  // namespace infosched
