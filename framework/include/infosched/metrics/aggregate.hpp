#pragma once
// Averages of per-realisation metrics over realisations, per policy and time
// bin, and the time-averaged figures of summary.json.

#include <string>
#include <vector>

#include "infosched/sim/policy_evaluation.hpp"

namespace infosched {

struct TimeSeries {
  std::vector<double> time_s;
  std::vector<double> rms_position_m;    // sqrt(sum sq error / assigned); NaN if none
  std::vector<double> pcrlb_position_m;  // sqrt(mean bound)
  std::vector<double> ospa_m;
  std::vector<double> cardinality_mean;
  std::vector<double> cardinality_error;  // mean |estimated - true|
  std::vector<double> nees_mean;
};

struct PolicySummary {
  std::string name;
  TimeSeries series;
  double rms_position_m = 0.0;        // time average over bins from average_from_s where defined
  double rms_position_final_m = 0.0;
  double pcrlb_position_m = 0.0;
  double ospa_m = 0.0;
  double cardinality_error = 0.0;
  double nees_mean = 0.0;
  double final_cardinality_correct = 0.0;  // share of realisations
  double decision_time_median_us = 0.0;
  double decision_time_p99_us = 0.0;
  double cpu_s = 0.0;
};

// `runs[r]` is the evaluation of this policy in realisation r.
PolicySummary summarise(const std::string& name, const std::vector<double>& times,
                        const std::vector<const PolicyEvaluation*>& runs, double average_from_s = 0.0);

// Time average of the defined (non-NaN) entries of `v` with time >= from_s.
double time_average(const std::vector<double>& time_s, const std::vector<double>& v, double from_s = 0.0);

}  // namespace infosched
