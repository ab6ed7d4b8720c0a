#pragma once
// One realisation of one policy, with the tracker in the loop, scored: the
// layer above the simulation (sim/), the tracker (tracking/) and the scores
// (metrics/), which do not depend on one another in a cycle.

#include "infosched/metrics/metric_options.hpp"
#include "infosched/metrics/policy_evaluation.hpp"
#include "infosched/policy/policy.hpp"
#include "infosched/sim/scenario.hpp"
#include "infosched/sim/truth.hpp"
#include "infosched/tracking/tracker_options.hpp"

namespace infosched {

PolicyEvaluation evaluate_policy(const Scenario& scenario, const Truth& truth, const Policy& policy,
                                 const TrackerOptions& tracker, const MetricOptions& metrics);

}  // namespace infosched
