#include "config/shared_readers.hpp"

#include <algorithm>
#include <cmath>

#include "infosched/math/spd.hpp"
#include "infosched/util/suggest.hpp"

namespace infosched::config {

PluginReference read_plugin_reference(const ConfigNode& node, PluginKind kind,
                                      PluginRegistry& registry,
                                      const std::filesystem::path& base_directory,
                                      bool caller_checks_keys) {
  node.expect_map();
  if (!caller_checks_keys) node.allow_keys({"plugin", "params"});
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

void check_setting_names(const ConfigNode& settings, std::span<const SettingSpec> specs,
                         const std::string& sensor_label) {
  settings.expect_map();
  std::vector<std::string> names;
  for (const auto& spec : specs) names.push_back(spec.name);
  for (const auto& [key, value] : settings.entries()) {
    if (std::find(names.begin(), names.end(), key) != names.end()) continue;
    const std::string hint = closest_match(key, names);
    value.fail(sensor_label + " has no setting '" + key + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
               "; its settings: " + (names.empty() ? std::string("none") : join(names)));
  }
}

// The values of one setting: a list, or {count: n} for n evenly spaced values
// over [min, max) of the setting's declared interval (e.g. q_phi orientations).
namespace {

std::vector<double> read_setting_values(const ConfigNode& node, const SettingSpec& spec) {
  std::vector<double> values;
  if (node.is_map()) {
    node.allow_keys({"count"});
    const auto count = node.integer("count", 1, 1, 10000);
    for (std::int64_t i = 0; i < count; ++i) {
      values.push_back(spec.min + (spec.max - spec.min) * static_cast<double>(i) / static_cast<double>(count));
    }
  } else {
    values = node.as_real_list();
    if (values.empty()) node.fail("give at least one value");
  }
  for (const double v : values) {
    if (v < spec.min || v > spec.max) {
      node.fail("value " + std::to_string(v) + " is outside " + spec.name + "'s range [" +
                std::to_string(spec.min) + ", " + std::to_string(spec.max) + "] (" + spec.unit + ")");
    }
  }
  return values;
}

}  // namespace

std::vector<SensorSetting> setting_combinations(const std::optional<ConfigNode>& own,
                                                std::span<const SettingSpec> specs, const std::string& sensor_label) {
  if (own) check_setting_names(*own, specs, sensor_label);
  std::vector<SensorSetting> combos{SensorSetting{}};
  for (const auto& spec : specs) {
    std::vector<double> values{spec.default_value};
    if (own) {
      if (auto v = own->get(spec.name)) values = read_setting_values(*v, spec);
    }
    std::vector<SensorSetting> next;
    for (const auto& base : combos) {
      for (const double v : values) {
        SensorSetting with = base;
        with.push_back(v);
        next.push_back(with);
      }
    }
    combos = std::move(next);
  }
  return combos;
}

GaussianComponent read_gaussian(const ConfigNode& c, double weight) {
  GaussianComponent g;
  g.weight = weight;
  const auto mean = c.require("mean").as_real_list();
  if (mean.size() != 4) c.require("mean").fail("expected [x, vx, y, vy]");
  g.mean << mean[0], mean[1], mean[2], mean[3];
  // The covariance in full, or its diagonal as standard deviations or
  // variances (uncorrelated coordinates).
  const auto cov_node = c.get("covariance"), std_node = c.get("std"), var_node = c.get("variance");
  if ((cov_node ? 1 : 0) + (std_node ? 1 : 0) + (var_node ? 1 : 0) != 1) {
    c.fail("give exactly one of covariance (4x4), std ([x, vx, y, vy] standard deviations) or variance (the diagonal)");
  }
  if (cov_node) {
    const ConfigNode& cov = *cov_node;
    const auto rows = cov.items();
    if (rows.size() != 4) cov.fail("expected a 4x4 matrix (a list of 4 rows)");
    for (int i = 0; i < 4; ++i) {
      const auto row = rows[static_cast<std::size_t>(i)].as_real_list();
      if (row.size() != 4) rows[static_cast<std::size_t>(i)].fail("expected 4 numbers");
      for (int j = 0; j < 4; ++j) g.covariance(i, j) = row[static_cast<std::size_t>(j)];
    }
    if (!is_symmetric_positive_definite(g.covariance)) cov.fail("must be symmetric positive definite");
  } else {
    const ConfigNode& diagonal = std_node ? *std_node : *var_node;
    const auto d = diagonal.as_real_list();
    if (d.size() != 4) diagonal.fail("expected 4 numbers [x, vx, y, vy]");
    g.covariance.setZero();
    for (int i = 0; i < 4; ++i) {
      const double v = d[static_cast<std::size_t>(i)];
      if (!(v > 0.0) || !std::isfinite(v)) diagonal.fail("every entry must be finite and > 0");
      g.covariance(i, i) = std_node ? v * v : v;
    }
  }
  return g;
}

std::vector<GaussianComponent> read_components(const ConfigNode& components) {
  std::vector<GaussianComponent> out;
  for (const auto& c : components.items()) {
    c.expect_map();
    c.allow_keys({"weight", "mean", "covariance", "std", "variance"});
    out.push_back(read_gaussian(c, c.real("weight", 1.0, 0.0)));
  }
  if (out.empty()) components.fail("give at least one component");
  return out;
}

GaussianMixture read_mixture(const ConfigNode& node) {
  node.expect_map();
  if (auto components = node.get("components")) {
    node.allow_keys({"components"});
    return GaussianMixture(read_components(*components));
  }
  node.allow_keys({"mean", "covariance", "std", "variance"});
  return GaussianMixture({read_gaussian(node, 1.0)});
}

}  // namespace infosched::config
