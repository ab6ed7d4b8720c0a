// Search plugins `coordinate` and `grid`: multi-platform search one platform
// at a time, exhaustive over that platform's discrete actions, the others
// held at their current choice, repeated until no platform changes (or
// `passes` is reached). Cost linear in the number of platforms. `grid` is the
// same search with one pass by default (exact for a separable reward), the
// name the paper's configs use.

#include "infosched/plugin/manifest.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/search/coordinate_step.hpp"

namespace {

using namespace infosched;

// Declared without a default: `coordinate` and `grid` give their own.
const Parameter<std::int64_t> kPasses = Parameter<std::int64_t>("passes", "", "maximum passes over the platforms").at_least(1);

class CoordinateSearch final : public ActionSearch {
 public:
  explicit CoordinateSearch(const ParameterSet& p)
      : ActionSearch({.optimises = true, .exhaustive = false, .continuous_velocity = false}),
        passes_(static_cast<int>(p[kPasses])) {}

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

Parameter<std::int64_t> passes(std::int64_t default_passes) { return Parameter(kPasses).defaults_to(default_passes); }

std::vector<PluginDescriptor> plugins() {
  return {search_plugin<CoordinateSearch>("coordinate", "1.0.0",
                                          "One platform at a time, others held, repeated until no change",
                                          {passes(5)}),
          search_plugin<CoordinateSearch>(
              "grid", "1.0.0", "Exhaustive over each platform's discrete actions: coordinate with one pass by default",
              {passes(1)})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
