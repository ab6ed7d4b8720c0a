// Search plugin `coordinate`: multi-platform search one platform at a time,
// the others held at their current choice, repeated until no platform changes
// (or `passes` is reached). Cost linear in the number of platforms.

#include "infosched/plugin/manifest.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/search/coordinate_step.hpp"

namespace {

using namespace infosched;

class CoordinateSearch final : public ActionSearch {
 public:
  explicit CoordinateSearch(const ParameterSet& p) : passes_(static_cast<int>(p.integer("passes"))) {}
  SearchCapabilities capabilities() const override {
    return {.optimises = true, .exhaustive = false, .continuous_velocity = false};
  }
  SearchResult search(const Objective& objective, const ActionSpace& space,
                      std::span<const PlatformAction> previous, RandomGenerator&) const override {
    SearchResult r;
    r.action = starting_point(space, previous);
    for (int pass = 0; pass < passes_; ++pass) {
      if (!coordinate_pass(objective, space, r.action, r.evaluations)) break;
    }
    r.reward = objective.evaluate(r.action);
    ++r.evaluations;
    return r;
  }

 private:
  int passes_;
};

std::vector<PluginDescriptor> plugins() {
  return {search_plugin<CoordinateSearch>(
      "coordinate", "1.0.0", "One platform at a time, others held, repeated until no change",
      {ParameterSpec::integer("passes", "", "maximum passes over the platforms").defaults_to(std::int64_t{5}).at_least(1)})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
