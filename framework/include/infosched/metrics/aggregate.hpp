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

// A policy against the reference policy over one window, realisation by
// realisation: the mean and 95% interval of the difference in time-averaged
// squared position error (policy minus reference; negative: better).
struct PairedComparison {
  std::string window;
  double from_s = 0.0, to_s = 0.0;
  double rms_position_m = 0.0;            // of this policy over the window
  double reference_rms_position_m = 0.0;
  double mse_difference_m2 = 0.0;
  double mse_difference_ci95_m2 = 0.0;    // half-width
  int realisations = 0;
};

// Per realisation: the time average over [from_s, to_s] of the squared
// position error per assigned target (NaN if none was assigned).
double realisation_mse(const PolicyEvaluation& run, const std::vector<double>& times, double from_s, double to_s);

PairedComparison compare(const std::string& window, double from_s, double to_s, const std::vector<double>& times,
                         const std::vector<const PolicyEvaluation*>& policy,
                         const std::vector<const PolicyEvaluation*>& reference);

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
  std::vector<PairedComparison> comparisons;  // against the first policy
};

// `runs[r]` is the evaluation of this policy in realisation r.
PolicySummary summarise(const std::string& name, const std::vector<double>& times,
                        const std::vector<const PolicyEvaluation*>& runs, double average_from_s = 0.0);

// Time average of the defined (non-NaN) entries of `v` with time >= from_s.
double time_average(const std::vector<double>& time_s, const std::vector<double>& v, double from_s = 0.0);

}  // namespace infosched
