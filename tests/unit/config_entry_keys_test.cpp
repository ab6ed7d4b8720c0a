// The list entries' scalar keys (targets, motion, sensor entries, arrival,
// policies, velocity grids, metric windows) are declared once: the reader
// enforces exactly each declaration, at the key's path, saying what it
// allows, and asks for each required key.

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "infosched/config/entry_option_keys.hpp"

namespace infosched {
namespace {

using Fields = std::vector<std::pair<std::string, std::string>>;

std::string flow(const Fields& fields) {
  std::string out = "{";
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? ", " : "") + fields[i].first + ": " + fields[i].second;
  return out + "}";
}

Fields with(Fields fields, const std::string& key, const std::string& value) {
  for (auto& [k, v] : fields) {
    if (k == key) {
      v = value;
      return fields;
    }
  }
  fields.emplace_back(key, value);
  return fields;
}

// A config with one entry of each kind; `entry` names the one to change.
struct Entries {
  Fields target{{"name", "T1"}, {"initial_state", "[0, 1, 1000, 0]"}};
  Fields waypoints{{"type", "waypoints"}, {"waypoints", "[[0, 0], [100, 0]]"}, {"speed_mps", "10"}};
  Fields controlled{{"type", "controlled"}, {"position", "[0, 500]"}, {"max_speed_mps", "10"}};
  Fields sensor{{"plugin", "aoa"}};
  Fields arrival{{"type", "fixed_rate"}, {"period_s", "1"}};
  Fields policy{{"name", "p"}, {"search", "{plugin: coordinate}"}};
  Fields velocities;
  Fields window{{"name", "w"}, {"from_s", "1"}, {"to_s", "5"}};

  std::string yaml() const {
    Fields s = sensor;
    s.emplace_back("arrival", flow(arrival));
    Fields p = policy;
    p.emplace_back("actions", "[{platform: C, velocities: " + flow(velocities) + "}]");
    return "experiment: {name: t}\nscenario:\n  duration_s: 10\n  targets: [" + flow(target) +
           "]\nplatforms:\n  - {name: W, motion: " + flow(waypoints) + ", sensors: [" + flow(s) +
           "]}\n  - {name: C, motion: " + flow(controlled) + ", sensors: [{plugin: aoa}]}\npolicies: [" + flow(p) +
           "]\nmetrics: {windows: [" + flow(window) + "]}\n";
  }
};

std::string load_problem(const std::string& text, std::string* key_path) {
  PluginRegistry registry;
  registry.add_directory(INFOSCHED_BUILTIN_PLUGIN_DIR);
  try {
    load_experiment_config_from_string(text, "entries.yaml", registry);
  } catch (const ConfigError& e) {
    *key_path = e.where().key_path;
    return e.problem();
  }
  return {};
}

// A value just outside the declaration, as YAML.
std::string outside(const ParameterSpec& spec) {
  if (spec.type == ParameterType::kBoolean) return "maybe";
  if (spec.min) return format_value(ParameterValue(*spec.min - (spec.min_exclusive ? 0.0 : 1.0)));
  if (spec.max) return format_value(ParameterValue(*spec.max + (spec.max_exclusive ? 0.0 : 1.0)));
  return "text";
}

// Each key given just outside its declaration fails at its path, saying
// what the declaration allows; a required key left out fails naming it.
template <typename Options>
void expect_enforced(const std::vector<OptionKey<Options>>& keys, Fields Entries::* entry, const std::string& path) {
  for (const auto& key : keys) {
    const std::string key_path = path + "." + key.spec.name;
    Entries entries;
    entries.*entry = with(entries.*entry, key.spec.name, outside(key.spec));
    std::string where;
    std::string problem = load_problem(entries.yaml(), &where);
    EXPECT_EQ(where, key_path) << problem;
    EXPECT_NE(problem.find(key.spec.allowed()), std::string::npos)
        << key_path << ": '" << problem << "' does not say '" << key.spec.allowed() << "'";
    if (key.spec.default_value) {
      EXPECT_EQ(key.spec.check(*key.spec.default_value), "") << key_path << ": the default is not allowed";
    }
    if (!key.required()) continue;
    Entries without;
    Fields& fields = without.*entry;
    for (auto it = fields.begin(); it != fields.end(); ++it) {
      if (it->first == key.spec.name) {
        fields.erase(it);
        break;
      }
    }
    problem = load_problem(without.yaml(), &where);
    EXPECT_NE(problem.find("missing"), std::string::npos) << key_path << ": " << problem;
    EXPECT_NE((where + problem).find(key.spec.name), std::string::npos) << where << ": " << problem;
  }
}

TEST(ConfigEntryKeys, TheBaseConfigLoads) {
  std::string where;
  EXPECT_EQ(load_problem(Entries{}.yaml(), &where), "") << where << "\n" << Entries{}.yaml();
}

TEST(ConfigEntryKeys, TheReaderEnforcesEachDeclaration) {
  expect_enforced(target_option_keys(), &Entries::target, "scenario.targets[0]");
  expect_enforced(waypoints_motion_keys(), &Entries::waypoints, "platforms[0].motion");
  expect_enforced(controlled_motion_keys(), &Entries::controlled, "platforms[1].motion");
  expect_enforced(sensor_entry_keys(), &Entries::sensor, "platforms[0].sensors[0]");
  expect_enforced(fixed_rate_arrival_keys(), &Entries::arrival, "platforms[0].sensors[0].arrival");
  expect_enforced(policy_option_keys(), &Entries::policy, "policies[0]");
  expect_enforced(velocity_grid_keys(), &Entries::velocities, "policies[0].actions[0].velocities");
  expect_enforced(window_option_keys(), &Entries::window, "metrics.windows[0]");
}

TEST(ConfigEntryKeys, ATargetsScanPeriodDefaultsToTheScenarios) {
  Entries entries;
  PluginRegistry registry;
  registry.add_directory(INFOSCHED_BUILTIN_PLUGIN_DIR);
  std::string text = entries.yaml();
  text.replace(text.find("duration_s: 10"), 14, "duration_s: 10\n  scan_period_s: 3.5");
  const ExperimentConfig config = load_experiment_config_from_string(text, "entries.yaml", registry);
  EXPECT_EQ(config.scenario.targets.at(0).spec.scan_period_s, 3.5);
  EXPECT_EQ(config.policies.at(0).platforms.at(1).directions, 8);  // the grid's declared defaults
  EXPECT_EQ(config.policies.at(0).platforms.at(1).speeds, 1);
}

}  // namespace
}  // namespace infosched
