#include "infosched/conformance/load_plugin.hpp"

#include "infosched/plugin/plugin_registry.hpp"

namespace infosched::conformance {

namespace {
PluginInfo find(PluginRegistry& registry, PluginKind kind, const std::filesystem::path& library,
                std::string_view name) {
  return registry.resolve(kind, library.string() + ":" + std::string(name));
}
}  // namespace

std::shared_ptr<SensorModel> load_sensor_plugin(
    const std::filesystem::path& library, std::string_view name,
    const std::map<std::string, ParameterValue>& parameters) {
  PluginRegistry registry;
  const PluginInfo p = find(registry, PluginKind::kSensor, library, name);
  return PluginRegistry::create_sensor(p, ParameterSet::resolve(p.descriptor->parameters, parameters));
}
std::shared_ptr<Reward> load_reward_plugin(
    const std::filesystem::path& library, std::string_view name,
    const std::map<std::string, ParameterValue>& parameters) {
  PluginRegistry registry;
  const PluginInfo p = find(registry, PluginKind::kReward, library, name);
  return PluginRegistry::create_reward(p, ParameterSet::resolve(p.descriptor->parameters, parameters));
}
std::shared_ptr<ActionSearch> load_search_plugin(
    const std::filesystem::path& library, std::string_view name,
    const std::map<std::string, ParameterValue>& parameters) {
  PluginRegistry registry;
  const PluginInfo p = find(registry, PluginKind::kSearch, library, name);
  return PluginRegistry::create_search(p, ParameterSet::resolve(p.descriptor->parameters, parameters));
}

}  // namespace infosched::conformance
