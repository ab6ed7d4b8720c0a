// Search plugin `random`: each platform draws an action uniformly from its
// discrete action space (or, with `continuous`, a velocity uniform over the
// disk |v| <= v_max). The draws use the engine's generator, so all policies
// of a realisation see common random numbers and runs repeat exactly.

#include <cmath>

#include "infosched/math/angles.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/search/action_search.hpp"

namespace {

using namespace infosched;

const Parameter<bool> kContinuous =
    Parameter<bool>("continuous",
                    "draw velocities uniformly over the disk |v| <= v_max where the action space allows continuous velocities")
        .defaults_to(false);

class RandomSearch final : public ActionSearch {
 public:
  explicit RandomSearch(const ParameterSet& p)
      : ActionSearch({.optimises = false, .exhaustive = false, .continuous_velocity = p[kContinuous]}) {}

  SearchResult search(const Objective&, const ActionSpace& space, std::span<const PlatformAction>,
                      RandomGenerator& rng) const override {
    SearchResult result;
    for (const auto& s : space.platforms()) {
      const auto index = static_cast<std::size_t>(uniform01(rng) * static_cast<double>(s.size()));
      PlatformAction a = s.action(std::min(index, s.size() - 1));
      if (capabilities().continuous_velocity && s.continuous_velocity()) {
        // Uniform over the disk: radius ~ sqrt(U).
        const double r = s.max_speed_mps() * std::sqrt(uniform01(rng));
        const double angle = 2.0 * kPi * uniform01(rng);
        a.velocity = {r * std::cos(angle), r * std::sin(angle)};
      }
      result.action.push_back(a);
    }
    return result;
  }
};

std::vector<PluginDescriptor> plugins() {
  return {search_plugin<RandomSearch>(
      "random", "1.0.0", "Uniformly random action per platform (baseline)",
      {kContinuous})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
