#include "infosched/conformance/plugin_checks.hpp"

#include <cmath>

#include "infosched/conformance/checks.hpp"
#include "infosched/errors.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched::conformance {

namespace {

// Creates the plugin (discarding it) or throws what its factory throws.
void create(const PluginInfo& plugin, const ParameterSet& p) {
  switch (plugin.descriptor->kind) {
    case PluginKind::kSensor: PluginRegistry::create_sensor(plugin, p); break;
    case PluginKind::kReward: PluginRegistry::create_reward(plugin, p); break;
    case PluginKind::kSearch: PluginRegistry::create_search(plugin, p); break;
  }
}

CheckReport run_kind_checks(const PluginInfo& plugin, const ParameterSet& p) {
  switch (plugin.descriptor->kind) {
    case PluginKind::kSensor: return check_sensor(*PluginRegistry::create_sensor(plugin, p));
    case PluginKind::kReward: return check_reward(*PluginRegistry::create_reward(plugin, p));
    case PluginKind::kSearch: return check_search(*PluginRegistry::create_search(plugin, p));
  }
  return {};
}

bool allowed(const ParameterSpec& spec, const ParameterValue& v) { return spec.check(v).empty(); }

CheckResult check_each_parameter_changed(const PluginInfo& plugin, const std::map<std::string, ParameterValue>& base) {
  const std::string name = "instantiate_with_each_parameter_changed";
  const ParameterSet resolved = ParameterSet::resolve(plugin.descriptor->parameters, base);
  int changed = 0;
  std::string untried;
  for (const ParameterSpec& spec : plugin.descriptor->parameters) {
    const ParameterValue current = resolved.values().at(spec.name);
    const std::optional<ParameterValue> other = another_allowed_value(spec, current);
    if (!other) {
      untried += (untried.empty() ? "" : ", ") + spec.name;
      continue;
    }
    std::map<std::string, ParameterValue> given = base;
    given[spec.name] = *other;
    try {
      create(plugin, ParameterSet::resolve(plugin.descriptor->parameters, given));
    } catch (const std::exception& e) {
      // The registry reports a read of an undeclared parameter as a defect.
      const std::string what = e.what();
      if (what.find("has a defect") != std::string::npos) {
        return CheckResult::fail(name, "with " + spec.name + " = " + format_value(*other) + ": " + what);
      }
      return CheckResult::fail(name, "refuses " + spec.name + " = " + format_value(*other) +
                                         ", which its schema allows (" + spec.allowed() + "): " + what +
                                         "; tighten the declaration or accept the value");
    }
    ++changed;
  }
  std::string detail = "created with each of " + std::to_string(changed) + " parameter(s) changed";
  if (!untried.empty()) detail += "; not tried (no obvious other value): " + untried;
  return CheckResult::pass(name, detail);
}

}  // namespace

std::optional<ParameterValue> another_allowed_value(const ParameterSpec& spec, const ParameterValue& from) {
  std::vector<ParameterValue> candidates;
  if (const double* d = std::get_if<double>(&from)) {
    const double lo = spec.min.value_or(-1e300), hi = spec.max.value_or(1e300);
    for (double v : {*d * 2.0, *d * 0.5, *d == 0.0 ? 1.0 : -*d, 0.5 * (lo + hi), *d + 1.0, *d - 1.0})
      candidates.emplace_back(v);
  } else if (const std::int64_t* i = std::get_if<std::int64_t>(&from)) {
    for (std::int64_t v : {*i + 1, *i - 1, *i * 2}) candidates.emplace_back(v);
  } else if (const bool* b = std::get_if<bool>(&from)) {
    candidates.emplace_back(!*b);
  } else if (const std::string* s = std::get_if<std::string>(&from)) {
    for (const std::string& c : spec.choices) candidates.emplace_back(c);
    (void)s;
  }
  for (const ParameterValue& v : candidates) {
    if (v != from && allowed(spec, v)) return v;
  }
  return std::nullopt;
}

CheckReport check_plugin(const PluginInfo& plugin, const std::map<std::string, ParameterValue>& given) {
  const std::string name = given.empty() ? "instantiate_with_defaults" : "instantiate_with_given_parameters";
  ParameterSet parameters;
  try {
    parameters = ParameterSet::resolve(plugin.descriptor->parameters, given);
  } catch (const ParameterError& e) {
    return {CheckResult::fail(name, std::string(given.empty() ? "cannot create with default parameters: "
                                                              : "cannot create with the given parameters: ") +
                                        e.what())};
  }
  CheckReport report;
  try {
    create(plugin, parameters);
    report.push_back(CheckResult::pass(name));
    report.push_back(check_each_parameter_changed(plugin, given));
    for (auto& r : run_kind_checks(plugin, parameters)) report.push_back(std::move(r));
  } catch (const PluginError& e) {
    report.push_back(CheckResult::fail(name, e.what()));
  } catch (const std::exception& e) {
    report.push_back(CheckResult::fail("checks_completed",
                                       std::string("a check was aborted by an exception: ") + e.what()));
  }
  return report;
}

}  // namespace infosched::conformance
