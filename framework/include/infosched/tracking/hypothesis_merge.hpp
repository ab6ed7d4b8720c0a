#pragma once
// Merging hypotheses that say the same thing. Two hypotheses that once
// differed in an association whose tracks have since converged (a false
// alarm a track barely moved for, taken in one and not in the other) keep
// their weight ratio for ever: later measurements fit both alike. Left
// alone they fill the hypothesis budget with copies, and a real ambiguity
// later finds no room. Hypotheses with the same track ids whose tracks are
// pairwise close become one: its weight the sum, each track the mixture of
// its versions (weighted by hypothesis weight times existence), its
// existence their weighted mean.

#include <functional>
#include <vector>

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/tracking/track.hpp"

namespace infosched {

// Two versions of one track are close when their existences differ by at
// most `max_existence_difference` and the squared Mahalanobis distance of
// their means, in the heavier hypothesis' version's covariance, is at most
// `max_distance_sq`. `hypotheses` are sorted by weight, heaviest first, and
// stay so; each lighter one merges into the heaviest it matches. `tidy`
// reduces a merged track's mixture. Returns how many were merged away.
std::size_t merge_similar_hypotheses(std::vector<Hypothesis>& hypotheses, double max_distance_sq,
                                     double max_existence_difference,
                                     const std::function<void(GaussianMixture&)>& tidy);

}  // namespace infosched
