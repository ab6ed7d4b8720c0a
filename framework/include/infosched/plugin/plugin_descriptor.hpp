#pragma once
// The description of one plugin in a library's manifest: its kind, name,
// version, one-line description, parameter schema and factory.

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "infosched/parameters/parameter.hpp"

namespace infosched {

class SensorModel;
class Reward;
class ActionSearch;

enum class PluginKind { kSensor, kReward, kSearch };

// "sensor", "reward", "search".
std::string_view to_string(PluginKind kind);

struct PluginDescriptor {
  PluginKind kind = PluginKind::kSensor;
  std::string name;         // unique per kind among all loaded libraries
  std::string version;      // the plugin's own version
  std::string description;  // one line
  ParameterSchema parameters;

  // Exactly the factory matching `kind` is set. It receives validated
  // parameters and may throw (std::exception) to refuse them; the loader turns
  // that into a PluginFactoryError carrying the message.
  std::function<std::unique_ptr<SensorModel>(const ParameterSet&)> make_sensor;
  std::function<std::unique_ptr<Reward>(const ParameterSet&)> make_reward;
  std::function<std::unique_ptr<ActionSearch>(const ParameterSet&)> make_search;
};

// Descriptors for a plugin class T constructible from `const ParameterSet&`.
template <typename T>
PluginDescriptor sensor_plugin(std::string name, std::string version, std::string description,
                               ParameterSchema parameters) {
  PluginDescriptor d{PluginKind::kSensor, std::move(name), std::move(version),
                     std::move(description), std::move(parameters), {}, {}, {}};
  d.make_sensor = [](const ParameterSet& p) { return std::make_unique<T>(p); };
  return d;
}
template <typename T>
PluginDescriptor reward_plugin(std::string name, std::string version, std::string description,
                               ParameterSchema parameters) {
  PluginDescriptor d{PluginKind::kReward, std::move(name), std::move(version),
                     std::move(description), std::move(parameters), {}, {}, {}};
  d.make_reward = [](const ParameterSet& p) { return std::make_unique<T>(p); };
  return d;
}
// A reward plugin made by a function (one that wraps a reward the core
// offers, say make_closed_form_reward).
inline PluginDescriptor reward_plugin(std::string name, std::string version, std::string description,
                                      ParameterSchema parameters,
                                      std::function<std::unique_ptr<Reward>(const ParameterSet&)> make) {
  PluginDescriptor d{PluginKind::kReward, std::move(name), std::move(version),
                     std::move(description), std::move(parameters), {}, {}, {}};
  d.make_reward = std::move(make);
  return d;
}
template <typename T>
PluginDescriptor search_plugin(std::string name, std::string version, std::string description,
                               ParameterSchema parameters) {
  PluginDescriptor d{PluginKind::kSearch, std::move(name), std::move(version),
                     std::move(description), std::move(parameters), {}, {}, {}};
  d.make_search = [](const ParameterSet& p) { return std::make_unique<T>(p); };
  return d;
}

}  // namespace infosched
