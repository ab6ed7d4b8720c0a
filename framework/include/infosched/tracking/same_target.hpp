#pragma once
// Which track of one hypothesis stands for the same target as a track of
// another. Tracks keep their id through updates, but one target can be held
// under different ids in different hypotheses (born from different
// measurements), so the id alone undercounts it.

#include <vector>

#include "infosched/tracking/track.hpp"

namespace infosched {

// The 99.9% point of chi-square with 4 degrees of freedom: a squared
// Mahalanobis distance of 4-D states beyond it is not one target's spread.
inline constexpr double kChiSquare4Point999 = 18.47;

// For each of `reported`, the index in `held` of its counterpart, or -1:
// the track with the same id, else the nearest (squared Mahalanobis distance
// of the means under the summed covariances) below kChiSquare4Point999.
// Each held track is used at most once; ids are matched first, then the
// rest in the order of `reported`.
std::vector<int> same_target_counterparts(const std::vector<TrackPtr>& reported, const std::vector<TrackPtr>& held);

}  // namespace infosched
