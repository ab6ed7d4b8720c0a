#include "infosched/tracking/hypothesis_clusters.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <set>
#include <unordered_map>
#include <utility>

#include "infosched/math/log_sum_exp.hpp"

namespace infosched {

namespace {

void normalise_and_sort(std::vector<Hypothesis>& hypotheses) {
  if (hypotheses.empty()) return;
  std::vector<double> logs;
  logs.reserve(hypotheses.size());
  for (const Hypothesis& h : hypotheses) logs.push_back(h.log_weight);
  const double total = log_sum_exp(logs);
  for (Hypothesis& h : hypotheses) h.log_weight -= total;
  std::stable_sort(hypotheses.begin(), hypotheses.end(),
                   [](const Hypothesis& a, const Hypothesis& b) { return a.log_weight > b.log_weight; });
}

// Union-find over the indices 0..n-1.
class Groups {
 public:
  explicit Groups(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t root(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void link(std::size_t a, std::size_t b) { parent_[root(a)] = root(b); }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace

std::vector<Hypothesis> best_of_product(std::span<const HypothesisCluster> clusters, std::size_t k) {
  if (clusters.empty()) return {Hypothesis{0.0, {}}};
  for (const HypothesisCluster& c : clusters) {
    if (c.hypotheses.empty()) return {};
  }
  // Each cluster's hypotheses are best first, so the product's best are
  // found from (0, ..., 0) by stepping one cluster at a time.
  using Pick = std::vector<std::size_t>;
  const auto log_weight = [&](const Pick& pick) {
    double sum = 0.0;
    for (std::size_t c = 0; c < clusters.size(); ++c) sum += clusters[c].hypotheses[pick[c]].log_weight;
    return sum;
  };
  std::priority_queue<std::pair<double, Pick>> frontier;
  std::set<Pick> seen;
  Pick first(clusters.size(), 0);
  frontier.emplace(log_weight(first), first);
  seen.insert(first);
  std::vector<Hypothesis> out;
  while (!frontier.empty() && out.size() < k) {
    auto [weight, pick] = frontier.top();
    frontier.pop();
    Hypothesis h{weight, {}};
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      const auto& tracks = clusters[c].hypotheses[pick[c]].tracks;
      h.tracks.insert(h.tracks.end(), tracks.begin(), tracks.end());
    }
    out.push_back(std::move(h));
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      if (pick[c] + 1 >= clusters[c].hypotheses.size()) continue;
      Pick next = pick;
      ++next[c];
      if (seen.insert(next).second) frontier.emplace(log_weight(next), std::move(next));
    }
  }
  normalise_and_sort(out);
  return out;
}

HypothesisCluster joined(std::span<const HypothesisCluster> clusters, std::size_t k) {
  HypothesisCluster out;
  out.hypotheses = best_of_product(clusters, k);
  for (const HypothesisCluster& c : clusters) {
    out.competitions.insert(out.competitions.end(), c.competitions.begin(), c.competitions.end());
  }
  return out;
}

std::vector<HypothesisCluster> split(HypothesisCluster cluster, double since_s) {
  std::erase_if(cluster.competitions, [&](const Competition& c) { return c.time_s < since_s; });
  std::map<int, std::size_t> index_of;  // track id -> its place among the ids
  for (const Hypothesis& h : cluster.hypotheses) {
    for (const TrackPtr& t : h.tracks) index_of.try_emplace(t->id, index_of.size());
  }
  Groups groups(index_of.size());
  for (const Competition& c : cluster.competitions) {
    std::optional<std::size_t> first;
    for (const int id : c.ids) {
      const auto it = index_of.find(id);
      if (it == index_of.end()) continue;  // ended since
      if (first)
        groups.link(*first, it->second);
      else
        first = it->second;
    }
  }
  std::map<std::size_t, std::size_t> group_of_root;
  std::vector<std::size_t> group_of(index_of.size());
  for (std::size_t i = 0; i < index_of.size(); ++i) {
    group_of[i] = group_of_root.try_emplace(groups.root(i), group_of_root.size()).first->second;
  }
  if (group_of_root.size() <= 1) {
    if (index_of.empty()) return {};
    return {std::move(cluster)};
  }
  std::vector<HypothesisCluster> parts(group_of_root.size());
  std::vector<std::map<std::vector<const Track*>, std::size_t>> place(parts.size());
  for (const Hypothesis& h : cluster.hypotheses) {
    std::vector<std::vector<TrackPtr>> tracks(parts.size());
    for (const TrackPtr& t : h.tracks) tracks[group_of[index_of.at(t->id)]].push_back(t);
    for (std::size_t g = 0; g < parts.size(); ++g) {
      std::vector<const Track*> key;
      for (const TrackPtr& t : tracks[g]) key.push_back(t.get());
      const auto [it, is_new] = place[g].try_emplace(std::move(key), parts[g].hypotheses.size());
      if (is_new) {
        parts[g].hypotheses.push_back(Hypothesis{h.log_weight, std::move(tracks[g])});
      } else {
        double& w = parts[g].hypotheses[it->second].log_weight;
        w = log_sum_exp(std::vector<double>{w, h.log_weight});
      }
    }
  }
  for (const Competition& c : cluster.competitions) {
    for (const int id : c.ids) {
      if (const auto it = index_of.find(id); it != index_of.end()) {
        parts[group_of[it->second]].competitions.push_back(c);
        break;
      }
    }
  }
  for (HypothesisCluster& p : parts) normalise_and_sort(p.hypotheses);
  return parts;
}

}  // namespace infosched
