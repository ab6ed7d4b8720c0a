#pragma once
// Scoring a tracker's estimates against the truth at one time: assignment,
// squared position error, OSPA, cardinality and NEES (one metric bin).

#include <vector>

#include "infosched/metrics/metric_options.hpp"
#include "infosched/sim/policy_evaluation.hpp"
#include "infosched/sim/truth.hpp"
#include "infosched/tracking/mht_tracker.hpp"

namespace infosched {

BinMetrics score_estimates(const Truth& truth, double t, const std::vector<TrackEstimate>& estimates,
                           const MetricOptions& metrics);

// Counts the run's track breaks (a present target had a track at its previous
// bin and has none) and label switches (its track changed to another id)
// from the bins' assigned tracks.
void count_track_continuity(const Truth& truth, const std::vector<double>& times, PolicyEvaluation& run);

}  // namespace infosched
