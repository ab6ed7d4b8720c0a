// Search plugin `fixed`: the same choice from every platform's action space at
// every decision, whatever the belief. The paper's baseline (both sensors AOA
// always) is this search over an action space that offers AOA.

#include <algorithm>

#include "infosched/errors.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/search/action_search.hpp"

namespace {

using namespace infosched;

const Parameter<std::int64_t> kSensorChoice =
    Parameter<std::int64_t>("sensor_choice", "", "index into the platform's sensor choices").defaults_to(0).at_least(0);
const Parameter<std::int64_t> kSettingChoice =
    Parameter<std::int64_t>("setting_choice", "", "index into that sensor's settings").defaults_to(0).at_least(0);
const Parameter<std::int64_t> kVelocityChoice =
    Parameter<std::int64_t>("velocity_choice", "", "index into the platform's velocities").defaults_to(0).at_least(0);

class FixedSearch final : public ActionSearch {
 public:
  explicit FixedSearch(const ParameterSet& p)
      : ActionSearch({.optimises = false, .exhaustive = false, .continuous_velocity = false}),
        sensor_choice_(p[kSensorChoice]),
        setting_choice_(p[kSettingChoice]),
        velocity_choice_(p[kVelocityChoice]) {}

  SearchResult search(const Objective&, const ActionSpace& space, std::span<const PlatformAction>,
                      RandomGenerator&) const override {
    SearchResult result;
    for (int p = 0; p < space.platform_count(); ++p) {
      const PlatformActionSpace& s = space.platform(p);
      // Indices past the end of a shorter list take its last entry, so one
      // policy serves platforms with different action spaces.
      const auto& choice = s.sensors()[clamp(sensor_choice_, s.sensors().size())];
      PlatformAction a;
      a.sensor = choice.sensor;
      a.setting = choice.settings[clamp(setting_choice_, choice.settings.size())];
      a.velocity = s.velocities()[clamp(velocity_choice_, s.velocities().size())];
      result.action.push_back(a);
    }
    return result;
  }

 private:
  static std::size_t clamp(std::int64_t index, std::size_t size) {
    return std::min(static_cast<std::size_t>(index), size - 1);
  }
  std::int64_t sensor_choice_;
  std::int64_t setting_choice_;
  std::int64_t velocity_choice_;
};

std::vector<PluginDescriptor> plugins() {
  return {search_plugin<FixedSearch>(
      "fixed", "1.0.0", "Always the same action: fixed indices into each platform's action space",
      {kSensorChoice, kSettingChoice, kVelocityChoice})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
