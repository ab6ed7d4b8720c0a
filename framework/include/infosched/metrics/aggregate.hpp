#pragma once
// Averages of per-realisation metrics over realisations, per policy and time
// bin, and the time-averaged figures of summary.json. The accumulators take
// realisations one at a time (in realisation order, so the sums are the same
// bits however the work was spread) in memory independent of their number.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "infosched/metrics/latency_histogram.hpp"
#include "infosched/metrics/ratio_of_totals.hpp"

#include "infosched/metrics/policy_evaluation.hpp"

namespace infosched {

struct TimeSeries {
  std::vector<double> time_s;
  std::vector<double> rms_position_m;    // sqrt(sum sq error / assigned); NaN if none
  std::vector<double> pcrlb_position_m;  // sqrt(mean bound)
  std::vector<double> ospa_m;
  std::vector<double> cardinality_mean;
  std::vector<double> true_cardinality_mean;
  std::vector<double> cardinality_error;  // mean |estimated - true|
  std::vector<double> nees_mean;
  std::vector<double> gospa_m;                // mean over realisations
  std::vector<double> gospa_localisation_m;   // (mean localisation part)^(1/p)
  std::vector<double> gospa_missed;           // mean number of missed targets
  std::vector<double> gospa_false;            // mean number of false tracks
  // Share of the present targets without an assigned estimate (the RMS does
  // not see them).
  std::vector<double> uncovered_share;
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
  int realisations = 0;                   // with an MSE for both (bins without an assigned estimate are skipped)
  // Time-averaged GOSPA, every realisation and bin (a lost track counts).
  double gospa_m = 0.0;
  double reference_gospa_m = 0.0;
  double gospa_difference_m = 0.0;
  double gospa_difference_ci95_m = 0.0;   // half-width
  int gospa_realisations = 0;
};

// Per realisation: the time average over [from_s, to_s] of the squared
// position error per assigned target (NaN if none was assigned).
double realisation_mse(const PolicyEvaluation& run, const std::vector<double>& times, double from_s, double to_s);
// Per realisation: the time average of GOSPA over [from_s, to_s].
double realisation_gospa(const PolicyEvaluation& run, const std::vector<double>& times, double from_s, double to_s);
// Per realisation: the mean NEES over [from_s, to_s] of assigned targets
// (sum over bins of NEES / number of NEES values; NaN if none).
double realisation_nees(const PolicyEvaluation& run, const std::vector<double>& times, double from_s, double to_s);

PairedComparison compare(const std::string& window, double from_s, double to_s, const std::vector<double>& times,
                         const std::vector<const PolicyEvaluation*>& policy,
                         const std::vector<const PolicyEvaluation*>& reference);

struct PolicySummary {
  std::string name;
  TimeSeries series;
  double rms_position_m = 0.0;        // time average over bins from average_from_s where defined
  double rms_position_final_m = 0.0;
  double pcrlb_position_m = 0.0;
  // sqrt(sum of squared errors / sum of bounds) over the same (realisation,
  // bin, target) triples from average_from_s: targets with both an assigned
  // estimate and a bound. Below 1 means the tracker beats the bound (which a
  // valid lower bound forbids, up to sampling error).
  double rms_over_pcrlb_paired = 0.0;
  // Its 95% interval over realisations (ratio_of_totals.hpp): the Monte
  // Carlo error of the figure, not the spread of single realisations.
  double rms_over_pcrlb_paired_low95 = 0.0, rms_over_pcrlb_paired_high95 = 0.0;
  double ospa_m = 0.0;
  double cardinality_error = 0.0;
  double nees_mean = 0.0;
  // GOSPA and its parts: localisation (m), missed and false (mean numbers).
  double gospa_m = 0.0, gospa_localisation_m = 0.0, gospa_missed = 0.0, gospa_false = 0.0;
  double uncovered_share = 0.0;
  double track_breaks = 0.0, label_switches = 0.0;  // means per realisation
  // Targets that appear after the start, over all realisations: how many,
  // the mean time to their first reported track with its 95% interval (over
  // those tracked at all), and the share never tracked while present.
  int appearing_targets = 0;
  double first_track_delay_s = 0.0, first_track_delay_ci95_s = 0.0;
  double never_tracked_share = 0.0;
  // Over all realisations: pulses not measured (degenerate geometry), search
  // results moved to keep the stand-off, decisions the decision budget
  // stopped short.
  std::int64_t degenerate_pulses = 0, stand_off_corrections = 0, budget_cuts = 0;
  TrackerCounts tracker_counts;  // over all realisations
  // Paired estimates, over all realisations and bins, left out of the NEES
  // because their covariance is not positive definite (a tracker defect).
  std::int64_t nees_refused = 0;
  double final_cardinality_correct = 0.0;  // share of realisations
  double decision_time_median_us = 0.0;
  double decision_time_p99_us = 0.0;
  double cpu_s = 0.0;
  std::vector<PairedComparison> comparisons;  // against the first policy
  // Against the policy named "random" when it is not the first; else empty.
  std::vector<PairedComparison> comparisons_vs_random;
};

// One window's paired comparison, realisation by realisation.
class PairedAccumulator {
 public:
  PairedAccumulator(std::string window, double from_s, double to_s, std::vector<double> times);
  void add(const PolicyEvaluation& policy, const PolicyEvaluation& reference);
  PairedComparison result() const;

 private:
  struct Sums {
    double difference = 0.0, difference_sq = 0.0, policy_sum = 0.0, reference_sum = 0.0;
    int count = 0;
    void add(double policy, double reference);
    std::pair<double, double> mean_ci95() const;
  };
  std::string window_;
  double from_s_, to_s_;
  std::vector<double> times_;
  Sums mse_, gospa_;
};

// One policy's summary, realisation by realisation; `runs` is how many will
// be added (the means divide by it as they go).
class PolicyAccumulator {
 public:
  PolicyAccumulator(std::string name, std::vector<double> times, std::size_t runs, double average_from_s,
                    double gospa_order);
  void add(const PolicyEvaluation& run);
  PolicySummary summary() const;  // comparisons left empty

 private:
  struct BinTotals {
    BinMetrics sum;                  // the bin's numbers summed over realisations
    double cardinality_error = 0.0;  // sum of |estimated - true|
  };
  std::string name_;
  std::vector<double> times_;
  double runs_;
  double from_s_, order_;
  std::vector<BinTotals> bins_;
  LatencyHistogram latencies_;
  RatioOfTotals paired_ratio_;  // realisations' paired squared error over bound
  PolicySummary totals_;        // the counters, summed as realisations come
  double delay_sum_ = 0.0, delay_sq_ = 0.0;
  int delays_ = 0;
  int final_correct_ = 0;
  std::size_t added_ = 0;
};

// `runs[r]` is the evaluation of this policy in realisation r.
PolicySummary summarise(const std::string& name, const std::vector<double>& times,
                        const std::vector<const PolicyEvaluation*>& runs, double average_from_s = 0.0,
                        double gospa_order = 2.0);

// Time average of the defined (non-NaN) entries of `v` with time >= from_s.
double time_average(const std::vector<double>& time_s, const std::vector<double>& v, double from_s = 0.0);

}  // namespace infosched
