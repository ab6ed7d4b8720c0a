#include "infosched/tracking/hypothesis_merge.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <unordered_map>

#include "infosched/math/log_sum_exp.hpp"

namespace infosched {

namespace {

// A kept hypothesis, the tracks it is compared by (sorted by id), and the
// hypotheses merged into it.
struct Kept {
  std::size_t index;
  std::vector<const Track*> by_id;
  std::vector<std::size_t> merged;
};

std::vector<const Track*> sorted_by_id(const Hypothesis& h) {
  std::vector<const Track*> out;
  out.reserve(h.tracks.size());
  for (const auto& t : h.tracks) out.push_back(t.get());
  std::sort(out.begin(), out.end(), [](const Track* a, const Track* b) { return a->id < b->id; });
  return out;
}

bool unique_ids(const std::vector<const Track*>& by_id) {
  return std::adjacent_find(by_id.begin(), by_id.end(),
                            [](const Track* a, const Track* b) { return a->id == b->id; }) == by_id.end();
}

// The hypotheses grouped by similarity: each group a kept hypothesis and the
// ones that say the same (the same tracks by id, each version within
// max_distance_sq of the kept one's and its existence within
// max_existence_difference).
std::vector<Kept> similar_groups(const std::vector<Hypothesis>& hypotheses, double max_distance_sq,
                                 double max_existence_difference) {
  // Moments of each distinct track, computed once.
  struct Moments {
    StateVector mean;
    std::optional<Eigen::LDLT<StateMatrix>> covariance;  // only for kept hypotheses' tracks
  };
  std::unordered_map<const Track*, Moments> moments;
  const auto mean_of = [&](const Track* t) -> Moments& {
    auto it = moments.find(t);
    if (it == moments.end()) it = moments.emplace(t, Moments{t->density.mean(), std::nullopt}).first;
    return it->second;
  };
  const auto close = [&](const Track* kept, const Track* other) {
    if (kept == other) return true;
    if (kept->id != other->id || std::abs(kept->existence - other->existence) > max_existence_difference) return false;
    Moments& k = mean_of(kept);
    if (!k.covariance) k.covariance.emplace(kept->density.covariance());
    if (k.covariance->info() != Eigen::Success) return false;
    const StateVector d = mean_of(other).mean - k.mean;
    return d.dot(k.covariance->solve(d)) <= max_distance_sq;
  };
  std::vector<Kept> kept;
  for (std::size_t h = 0; h < hypotheses.size(); ++h) {
    std::vector<const Track*> by_id = sorted_by_id(hypotheses[h]);
    bool merged = false;
    if (unique_ids(by_id)) {
      for (Kept& k : kept) {
        if (k.by_id.size() != by_id.size()) continue;
        bool same = true;
        for (std::size_t i = 0; same && i < by_id.size(); ++i) same = close(k.by_id[i], by_id[i]);
        if (same) {
          k.merged.push_back(h);
          merged = true;
          break;
        }
      }
    }
    if (!merged) kept.push_back({h, std::move(by_id), {}});
  }
  return kept;
}

// One track from its versions in a group's hypotheses, each with its
// hypothesis' share of the group's weight: existence the weighted mean, the
// density the existence-weighted mixture of the versions'.
TrackPtr combined_track(const Track& track, const std::vector<std::pair<const Track*, double>>& versions,
                        const std::function<void(GaussianMixture&)>& tidy) {
  double mass = 0.0, weight = 0.0, last_update = track.last_update_s;
  bool confirmed = false;
  std::vector<GaussianComponent> mixture;
  for (const auto& [t, w] : versions) {
    mass += w * t->existence;
    weight += w;
    last_update = std::max(last_update, t->last_update_s);
    confirmed = confirmed || t->confirmed;
    for (GaussianComponent c : t->density.components()) {
      c.weight *= w * t->existence;
      mixture.push_back(std::move(c));
    }
  }
  auto combined = std::make_shared<Track>(track);
  combined->density = GaussianMixture(std::move(mixture));
  tidy(combined->density);
  combined->existence = std::min(1.0, mass / weight);
  combined->last_update_s = last_update;
  combined->confirmed = confirmed;
  return combined;
}

// A group's hypotheses as one, with their total weight.
Hypothesis merged_group(const std::vector<Hypothesis>& hypotheses, const Kept& k,
                        const std::function<void(GaussianMixture&)>& tidy) {
  Hypothesis merged = hypotheses[k.index];
  if (k.merged.empty()) return merged;
  std::vector<std::size_t> members{k.index};
  members.insert(members.end(), k.merged.begin(), k.merged.end());
  std::vector<double> logs;
  for (const std::size_t m : members) logs.push_back(hypotheses[m].log_weight);
  const double log_total = log_sum_exp(logs);
  for (TrackPtr& track : merged.tracks) {
    // This track's versions in the members, with their weights.
    std::vector<std::pair<const Track*, double>> versions;
    bool all_same = true;
    for (const std::size_t m : members) {
      for (const auto& t : hypotheses[m].tracks) {
        if (t->id != track->id) continue;
        versions.emplace_back(t.get(), std::exp(hypotheses[m].log_weight - log_total));
        all_same = all_same && t.get() == track.get();
        break;
      }
    }
    if (!all_same) track = combined_track(*track, versions, tidy);
  }
  merged.log_weight = log_total;
  return merged;
}

}  // namespace

std::size_t merge_similar_hypotheses(std::vector<Hypothesis>& hypotheses, double max_distance_sq,
                                     double max_existence_difference,
                                     const std::function<void(GaussianMixture&)>& tidy) {
  if (hypotheses.size() < 2 || !(max_distance_sq > 0.0)) return 0;
  const std::vector<Kept> kept = similar_groups(hypotheses, max_distance_sq, max_existence_difference);
  if (kept.size() == hypotheses.size()) return 0;
  std::vector<Hypothesis> out;
  out.reserve(kept.size());
  for (const Kept& k : kept) out.push_back(merged_group(hypotheses, k, tidy));
  const std::size_t merged_away = hypotheses.size() - out.size();
  std::stable_sort(out.begin(), out.end(),
                   [](const Hypothesis& a, const Hypothesis& b) { return a.log_weight > b.log_weight; });
  hypotheses = std::move(out);
  return merged_away;
}

}  // namespace infosched
