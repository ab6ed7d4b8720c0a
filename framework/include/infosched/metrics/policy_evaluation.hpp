#pragma once
// The scores of one realisation of one policy with the tracker in the loop,
// per time bin: squared position error of assigned targets, OSPA, GOSPA,
// cardinality, NEES and the Cramer-Rao bound along the true trajectories
// (evaluation/evaluate_policy.hpp computes them).

#include <cstdint>
#include <tuple>
#include <vector>

#include "infosched/sim/engine.hpp"
#include "infosched/tracking/tracker_counts.hpp"

namespace infosched {

struct BinMetrics {
  double squared_error_m2 = 0.0;  // sum over assigned targets
  int assigned = 0;
  double ospa_m = 0.0;
  double cardinality = 0.0;       // estimated number of targets
  double true_cardinality = 0.0;
  double nees = 0.0;              // sum over targets paired on the whole state (assign_states)
  int nees_count = 0;
  int nees_refused = 0;           // paired estimates whose covariance is not positive definite
  double bound_m2 = 0.0;          // sum over present targets with a bound
  int bound_count = 0;
  double gospa_m = 0.0;           // GOSPA (alpha = 2, the OSPA cut-off and order)
  double gospa_localisation = 0.0;  // its localisation part, sum of d^p (m^p)
  int gospa_missed = 0;
  int gospa_false = 0;
  // The same (target, bin) pairs on both sides: targets with an assigned
  // estimate and a bound (RMS over bound without selection effects: a newly
  // born target's large bound counts only once it has an estimate).
  double paired_squared_error_m2 = 0.0;
  double paired_bound_m2 = 0.0;
  int paired_count = 0;
  // Per target: squared position error of its assigned estimate, NaN if none.
  std::vector<double> target_squared_error_m2;
  // Per target of the scenario: the id of the track paired with it on the
  // whole state (assign_states), -1 if it is absent or has none (for track
  // breaks and label switches).
  std::vector<int> assigned_track;

  // The members a realisation record keeps, in its JSON array's order: the
  // record's writer and reader, and the sums over realisations
  // (metrics/aggregate.cpp), all go through this one list.
  template <typename Bin>
  static auto recorded_fields(Bin& b) {
    return std::tie(b.squared_error_m2, b.assigned, b.ospa_m, b.cardinality, b.true_cardinality, b.nees,
                    b.nees_count, b.bound_m2, b.bound_count, b.gospa_m, b.gospa_localisation, b.gospa_missed,
                    b.gospa_false, b.assigned_track, b.paired_squared_error_m2, b.paired_bound_m2, b.paired_count,
                    b.nees_refused);
  }
};

// A platform at a metric time: where it is and the action in force.
struct PlatformSnapshot {
  Vector2 position = Vector2::Zero();
  int sensor = 0;
  SensorSetting setting;
};

struct PolicyEvaluation {
  std::vector<BinMetrics> bins;      // at MetricOptions::times(duration)
  std::vector<double> decision_us;   // latency of each decision
  double cpu_s = 0.0;
  int final_cardinality = 0;
  int final_true_cardinality = 0;
  // Over the run: a present target that had a track and then has none
  // (break), or whose track changes to another id (label switch).
  int track_breaks = 0;
  int label_switches = 0;
  // Per target that appears after the start (appear_s > 0) and is there at
  // some metric time, in the scenario's order: the time from its appearance to the first metric time
  // at which a reported track is assigned to it; NaN if none ever is while
  // it is present (metrics/score.hpp).
  std::vector<double> first_track_delay_s;
  int degenerate_pulses = 0;      // pulses not measured: degenerate geometry (target at the receiver)
  int stand_off_corrections = 0;  // search results moved to keep the policy's stand-off
  int budget_cuts = 0;            // decisions the policy's decision budget stopped short
  TrackerCounts tracker_counts;
  std::vector<Decision> decisions;   // for action statistics
  std::vector<std::vector<PlatformSnapshot>> platforms;  // [bin][platform]
};

}  // namespace infosched
