#include "infosched/conformance/load_plugin.hpp"

#include "infosched/plugin/plugin_registry.hpp"

namespace infosched::conformance {

namespace {
// Resolves `name` in `library` (its own registry: nothing else is loaded)
// and makes it with `create` from the given parameters, defaults filled in.
template <typename Create>
auto load(PluginKind kind, const std::filesystem::path& library, std::string_view name,
          const std::map<std::string, ParameterValue>& parameters, Create create) {
  PluginRegistry registry;
  const PluginInfo p = registry.resolve(kind, library.string() + ":" + std::string(name));
  return create(p, ParameterSet::resolve(p.descriptor->parameters, parameters));
}
}  // namespace

std::shared_ptr<SensorModel> load_sensor_plugin(const std::filesystem::path& library, std::string_view name,
                                                const std::map<std::string, ParameterValue>& parameters) {
  return load(PluginKind::kSensor, library, name, parameters, &PluginRegistry::create_sensor);
}
std::shared_ptr<Reward> load_reward_plugin(const std::filesystem::path& library, std::string_view name,
                                           const std::map<std::string, ParameterValue>& parameters) {
  return load(PluginKind::kReward, library, name, parameters, &PluginRegistry::create_reward);
}
std::shared_ptr<ActionSearch> load_search_plugin(const std::filesystem::path& library, std::string_view name,
                                                 const std::map<std::string, ParameterValue>& parameters) {
  return load(PluginKind::kSearch, library, name, parameters, &PluginRegistry::create_search);
}

}  // namespace infosched::conformance
