#include "infosched/tracking/belief_reduction.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "infosched/math/gaussian_mixture.hpp"

namespace infosched {

void reduce_belief(BeliefView& view, std::size_t max_components) {
  if (max_components == 0 || view.components.size() <= max_components) return;
  struct Group {
    BeliefComponent tag;  // hypothesis, target and existence of the group
    GaussianMixture mixture;
  };
  std::vector<Group> groups;
  std::map<std::pair<int, int>, std::size_t> index;
  std::size_t total = 0;
  for (const BeliefComponent& c : view.components) {
    if (!(c.weight > 0.0)) continue;
    const auto [it, inserted] = index.try_emplace({c.hypothesis, c.target}, groups.size());
    if (inserted) groups.push_back({c, GaussianMixture{}});
    groups[it->second].mixture.add({c.weight, c.mean, c.covariance});
    ++total;
  }
  std::vector<BeliefComponent> out;
  out.reserve(max_components + groups.size());
  for (Group& g : groups) {
    const double share = static_cast<double>(g.mixture.size()) * static_cast<double>(max_components) /
                         static_cast<double>(total);
    const double weight = g.mixture.total_weight();
    g.mixture.reduce(std::max<std::size_t>(1, static_cast<std::size_t>(share)));
    // reduce() keeps the weights' sum, but rounding may move it: keep the
    // group's share of the belief exactly.
    const double kept = g.mixture.total_weight();
    for (const GaussianComponent& c : g.mixture.components()) {
      BeliefComponent b = g.tag;
      b.weight = c.weight * weight / kept;
      b.mean = c.mean;
      b.covariance = c.covariance;
      out.push_back(b);
    }
  }
  view.components = std::move(out);
}

}  // namespace infosched
