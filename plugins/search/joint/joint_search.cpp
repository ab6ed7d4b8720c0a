// Search plugin `joint`: exhaustive over the product of all platforms' discrete
// action sets: the global optimum, the reference for `coordinate`. Refuses
// product sets larger than `max_joint_actions`.

#include "infosched/errors.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/search/action_search.hpp"

namespace {

using namespace infosched;

const Parameter<std::int64_t> kMaxJointActions =
    Parameter<std::int64_t>("max_joint_actions", "", "refuse product sets larger than this").defaults_to(100000).at_least(1);

class JointSearch final : public ActionSearch {
 public:
  explicit JointSearch(const ParameterSet& p)
      : ActionSearch({.optimises = true, .exhaustive = true, .continuous_velocity = false}),
        max_(static_cast<std::size_t>(p[kMaxJointActions])) {}

  SearchResult search(const Objective& objective, const ActionSpace& space, std::span<const PlatformAction>,
                      RandomGenerator&) const override {
    const std::size_t total = space.joint_size();
    if (total > max_) {
      throw ParameterError("joint search: the product action set has " + std::to_string(total) +
                           " joint actions, more than max_joint_actions = " + std::to_string(max_) +
                           "; use `coordinate`, or raise max_joint_actions");
    }
    std::vector<std::vector<PlatformAction>> sets;
    for (const auto& p : space.platforms()) sets.push_back(p.enumerate());
    JointAction joint(sets.size());
    std::vector<std::size_t> index(sets.size(), 0);
    SearchResult r;
    double best = -std::numeric_limits<double>::infinity();
    while (true) {
      for (std::size_t p = 0; p < sets.size(); ++p) joint[p] = sets[p][index[p]];
      const double v = objective.evaluate(joint);
      ++r.evaluations;
      if (v > best) {
        best = v;
        r.action = joint;
      }
      std::size_t p = 0;
      while (p < sets.size() && ++index[p] == sets[p].size()) index[p++] = 0;
      if (p == sets.size()) break;
    }
    r.reward = best;
    return r;
  }

 private:
  std::size_t max_;
};

std::vector<PluginDescriptor> plugins() {
  return {search_plugin<JointSearch>(
      "joint", "1.0.0", "Exhaustive over the product of all platforms' actions (small teams only)",
      {kMaxJointActions})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
