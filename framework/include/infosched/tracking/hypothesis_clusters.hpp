#pragma once
// The belief as independent clusters: groups of tracks that have not
// competed for a measurement with any track of another group lately, each
// with hypotheses of its own (track-oriented MHT's clusters). The joint
// belief is their product, so K hypotheses per cluster stand for K^C joint
// ones: an ambiguity at one end of the scene no longer takes hypotheses
// from another's, which a single budget of K joint hypotheses does once
// targets are many.
//
// A measurement joins every cluster with a track that may have produced it
// into one (the product of their hypotheses), is taken in that cluster
// alone, and the cluster then splits where its tracks have not competed
// within a window. Approximation: a split keeps each part's marginal, so
// what the parts' hypotheses still said of each other is lost; the window
// is what makes that small.

#include <cstddef>
#include <span>
#include <vector>

#include "infosched/tracking/track.hpp"

namespace infosched {

// The tracks (by id) that may each have produced one measurement.
struct Competition {
  double time_s = 0.0;
  std::vector<int> ids;
};

struct HypothesisCluster {
  std::vector<Hypothesis> hypotheses;  // normalised, best first
  std::vector<Competition> competitions;
};

// The k most probable hypotheses of the clusters' product, best first, each
// holding the clusters' tracks in cluster order, normalised over the k.
// No cluster: one hypothesis without tracks.
std::vector<Hypothesis> best_of_product(std::span<const HypothesisCluster> clusters, std::size_t k);

// The clusters as one: the k best of their product and all their
// competitions.
HypothesisCluster joined(std::span<const HypothesisCluster> clusters, std::size_t k);

// The cluster's competitions since `since_s` link its track ids; each group
// of linked ids becomes a cluster of its own, with the marginal hypotheses
// of those ids (hypotheses holding the same versions of them summed). A
// group that holds no track in any hypothesis is dropped. One group: the
// cluster as it was (competitions before since_s forgotten).
std::vector<HypothesisCluster> split(HypothesisCluster cluster, double since_s);

}  // namespace infosched
