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

}  // namespace infosched
