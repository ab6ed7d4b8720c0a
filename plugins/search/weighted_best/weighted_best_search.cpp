// Search plugin `weighted_best`: quasi-continuous velocity control. For each
// platform in turn (others held), score its discrete actions, keep the best
// sensor and setting, and blend the velocities of its best k actions with
// weights proportional to their rewards. The blend of velocities inside the
// disk stays inside it. On a space without continuous velocities it returns
// the best discrete action.

#include <algorithm>
#include <numeric>

#include "infosched/plugin/manifest.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/search/coordinate_step.hpp"

namespace {

using namespace infosched;

const Parameter<std::int64_t> kBlended =
    Parameter<std::int64_t>("k", "", "how many of the best velocities to blend").defaults_to(3).at_least(1);

class WeightedBestSearch final : public ActionSearch {
 public:
  explicit WeightedBestSearch(const ParameterSet& p)
      : ActionSearch({.optimises = true, .exhaustive = false, .continuous_velocity = true}),
        k_(static_cast<std::size_t>(p[kBlended])) {}

  SearchResult search(const Objective& objective, const ActionSpace& space,
                      std::span<const PlatformAction> previous, RandomGenerator&) const override {
    SearchResult r;
    r.action = starting_point(space, previous);
    for (int p = 0; p < space.platform_count(); ++p) {
      const ScoredActions s = score_platform(objective, space, r.action, p);
      r.evaluations += static_cast<int>(s.actions.size());
      PlatformAction chosen = s.actions[s.best];
      if (space.platform(p).continuous_velocity()) {
        std::vector<std::size_t> same;
        for (std::size_t i = 0; i < s.actions.size(); ++i) {
          if (s.actions[i].sensor == chosen.sensor && s.actions[i].setting == chosen.setting) same.push_back(i);
        }
        std::sort(same.begin(), same.end(), [&](std::size_t a, std::size_t b) { return s.rewards[a] > s.rewards[b]; });
        same.resize(std::min(k_, same.size()));
        double total = 0.0;
        Vector2 blend = Vector2::Zero();
        for (std::size_t i : same) {
          const double w = std::max(0.0, s.rewards[i]);
          blend += w * s.actions[i].velocity;
          total += w;
        }
        if (total > 0.0) chosen.velocity = blend / total;
      }
      r.action[static_cast<std::size_t>(p)] = chosen;
    }
    r.reward = objective.evaluate(r.action);
    ++r.evaluations;
    return r;
  }

 private:
  std::size_t k_;
};

std::vector<PluginDescriptor> plugins() {
  return {search_plugin<WeightedBestSearch>(
      "weighted_best", "1.0.0", "Blend of the best k discrete velocities, weighted by reward",
      {kBlended})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
