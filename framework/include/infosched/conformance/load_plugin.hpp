#pragma once
// Create a plugin object straight from a library file, for conformance test
// factories: load_sensor_plugin("build/my_sensor.so", "my_sensor").

#include <filesystem>
#include <map>
#include <memory>
#include <string_view>

#include "infosched/parameters/parameter.hpp"

namespace infosched {
class SensorModel;
class Reward;
class ActionSearch;
}  // namespace infosched

namespace infosched::conformance {

// Each throws the loader's PluginError or a ParameterError.
std::shared_ptr<SensorModel> load_sensor_plugin(
    const std::filesystem::path& library, std::string_view name,
    const std::map<std::string, ParameterValue>& parameters = {});
std::shared_ptr<Reward> load_reward_plugin(
    const std::filesystem::path& library, std::string_view name,
    const std::map<std::string, ParameterValue>& parameters = {});
std::shared_ptr<ActionSearch> load_search_plugin(
    const std::filesystem::path& library, std::string_view name,
    const std::map<std::string, ParameterValue>& parameters = {});

}  // namespace infosched::conformance
