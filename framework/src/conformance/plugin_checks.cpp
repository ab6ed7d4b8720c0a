#include "infosched/conformance/plugin_checks.hpp"

#include "infosched/conformance/reward_checks.hpp"
#include "infosched/conformance/search_checks.hpp"
#include "infosched/conformance/sensor_checks.hpp"
#include "infosched/errors.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched::conformance {

CheckReport check_plugin(const PluginInfo& plugin) {
  const std::string name = "instantiate_with_defaults";
  ParameterSet defaults;
  try {
    defaults = ParameterSet::resolve(plugin.descriptor->parameters, {});
  } catch (const ParameterError& e) {
    return {CheckResult::fail(name, std::string("cannot create with default parameters: ") +
                                        e.what())};
  }
  CheckReport report;
  try {
    switch (plugin.descriptor->kind) {
      case PluginKind::kSensor: {
        auto sensor = PluginRegistry::create_sensor(plugin, defaults);
        report.push_back(CheckResult::pass(name));
        for (auto& r : check_sensor(*sensor)) report.push_back(std::move(r));
        break;
      }
      case PluginKind::kReward: {
        auto reward = PluginRegistry::create_reward(plugin, defaults);
        report.push_back(CheckResult::pass(name));
        for (auto& r : check_reward(*reward)) report.push_back(std::move(r));
        break;
      }
      case PluginKind::kSearch: {
        auto search = PluginRegistry::create_search(plugin, defaults);
        report.push_back(CheckResult::pass(name));
        for (auto& r : check_search(*search)) report.push_back(std::move(r));
        break;
      }
    }
  } catch (const PluginError& e) {
    report.push_back(CheckResult::fail(name, e.what()));
  } catch (const std::exception& e) {
    report.push_back(CheckResult::fail("checks_completed",
                                       std::string("a check was aborted by an exception: ") +
                                           e.what()));
  }
  return report;
}

}  // namespace infosched::conformance
