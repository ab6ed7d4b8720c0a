// Search plugin `grid`: exhaustive over a platform's discrete actions. With
// several platforms, one coordinate pass: each platform in turn, the others
// held at their previous choice (exact for a separable reward).

#include "infosched/plugin/manifest.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/search/coordinate_step.hpp"

namespace {

using namespace infosched;

class GridSearch final : public ActionSearch {
 public:
  explicit GridSearch(const ParameterSet&) {}
  SearchCapabilities capabilities() const override {
    return {.optimises = true, .exhaustive = false, .continuous_velocity = false};
  }
  SearchResult search(const Objective& objective, const ActionSpace& space,
                      std::span<const PlatformAction> previous, RandomGenerator&) const override {
    SearchResult r;
    r.action = starting_point(space, previous);
    coordinate_pass(objective, space, r.action, r.evaluations);
    r.reward = objective.evaluate(r.action);
    ++r.evaluations;
    return r;
  }
};

std::vector<PluginDescriptor> plugins() {
  return {search_plugin<GridSearch>("grid", "1.0.0",
                                    "Exhaustive over each platform's discrete actions (one coordinate pass)", {})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
