#pragma once
// Scoring a tracker's estimates against the truth at one time: assignment,
// squared position error, OSPA, cardinality and NEES (one metric bin).

#include <vector>

#include "infosched/metrics/metric_options.hpp"
#include "infosched/metrics/policy_evaluation.hpp"
#include "infosched/sim/truth.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace infosched {

BinMetrics score_estimates(const Truth& truth, double t, const std::vector<TrackEstimate>& estimates,
                           const MetricOptions& metrics);

// Adds the position bound ([bin][target], NaN where none: position_bound.hpp)
// to the bins: over present targets, and paired with the assigned estimates.
void add_position_bound(const std::vector<std::vector<double>>& bound, std::vector<BinMetrics>& bins);

// Counts the run's track breaks (a present target had a track at its previous
// bin and has none) and label switches (its track changed to another id)
// from the bins' assigned tracks.
void count_track_continuity(const Truth& truth, const std::vector<double>& times, PolicyEvaluation& run);

// How long each target that appears after the start went untracked: from its
// appear_s to the first metric time with an assigned reported track (the
// bins' assigned tracks), NaN if none while it is present. A target there at
// no metric time (one that appears after the run) is not counted.
void time_to_first_track(const Truth& truth, const std::vector<double>& times, PolicyEvaluation& run);

}  // namespace infosched
