#pragma once
// Readers of config pieces that more than one input file uses (the experiment
// config and the reward case): a plugin reference with its parameters, and a
// Gaussian mixture. Private to the core library.

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <span>
#include <string_view>

#include "config/config_node.hpp"
#include "infosched/config/experiment_config.hpp"
#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/plugin/plugin_registry.hpp"
#include "infosched/sensing/sensor_setting.hpp"

namespace infosched::config {

// `{plugin: NAME, params: {...}}`, resolved in `registry` (a library path
// relative to `base_directory`) and its parameters validated. With
// `caller_checks_keys` the mapping holds keys of the caller's too, which the
// caller checks; otherwise only plugin and params are allowed.
PluginReference read_plugin_reference(const ConfigNode& node, PluginKind kind, PluginRegistry& registry,
                                      const std::filesystem::path& base_directory, bool caller_checks_keys = false);

// A mapping of setting names to values: fails on a name `specs` does not
// declare, with "did you mean" and the declared names.
void check_setting_names(const ConfigNode& settings, std::span<const SettingSpec> specs,
                         const std::string& sensor_label);

// The settings of a sensor an action space offers: the Cartesian product of
// each declared setting's values from `own` ({setting: [values] or {count: n}
// for n evenly spaced over [min, max)}), its default where `own` (may be
// absent) does not name it. Names are checked; values outside the declared
// range fail.
std::vector<SensorSetting> setting_combinations(const std::optional<ConfigNode>& own,
                                                std::span<const SettingSpec> specs, const std::string& sensor_label);

// `{mean: [x, vx, y, vy], covariance: 4x4}` (or `std` / `variance`, its
// diagonal) with the given weight; the covariance symmetric positive definite.
GaussianComponent read_gaussian(const ConfigNode& node, double weight);
// A list of `{weight (default 1, >= 0), mean, covariance}`, at least one.
std::vector<GaussianComponent> read_components(const ConfigNode& components);

// `{components: [{weight, mean, covariance}, ...]}` or `{mean, covariance}`:
// means [x, vx, y, vy], covariances 4x4 symmetric positive definite.
GaussianMixture read_mixture(const ConfigNode& node);

}  // namespace infosched::config
