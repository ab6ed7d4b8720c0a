#include "infosched/metrics/aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <type_traits>
#include <utility>

namespace infosched {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

double time_average(const std::vector<double>& time_s, const std::vector<double>& v, double from_s) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (time_s[k] < from_s || std::isnan(v[k])) continue;
    sum += v[k];
    ++n;
  }
  return n ? sum / n : kNaN;
}

namespace {
// sum / count over the bins of [from_s, to_s], each bin adding what `part`
// gives (value, count); NaN when the count stays zero.
template <typename Part>
double window_mean(const PolicyEvaluation& run, const std::vector<double>& times, double from_s, double to_s,
                   Part part) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (times[k] < from_s || times[k] > to_s) continue;
    const auto [value, count] = part(run.bins[k]);
    if (count == 0) continue;
    sum += value;
    n += count;
  }
  return n ? sum / n : kNaN;
}
}  // namespace

double realisation_mse(const PolicyEvaluation& run, const std::vector<double>& times, double from_s, double to_s) {
  return window_mean(run, times, from_s, to_s, [](const BinMetrics& b) {
    return std::pair{b.assigned ? b.squared_error_m2 / b.assigned : 0.0, b.assigned ? 1 : 0};
  });
}

double realisation_nees(const PolicyEvaluation& run, const std::vector<double>& times, double from_s, double to_s) {
  return window_mean(run, times, from_s, to_s, [](const BinMetrics& b) { return std::pair{b.nees, b.nees_count}; });
}

double realisation_gospa(const PolicyEvaluation& run, const std::vector<double>& times, double from_s, double to_s) {
  return window_mean(run, times, from_s, to_s, [](const BinMetrics& b) { return std::pair{b.gospa_m, 1}; });
}

PairedAccumulator::PairedAccumulator(std::string window, double from_s, double to_s, std::vector<double> times)
    : window_(std::move(window)), from_s_(from_s), to_s_(to_s), times_(std::move(times)) {}

void PairedAccumulator::add(const PolicyEvaluation& policy, const PolicyEvaluation& reference) {
  // Paired per realisation: MSE (where both have an assigned estimate) and
  // GOSPA (every realisation).
  const double a = realisation_mse(policy, times_, from_s_, to_s_);
  const double b = realisation_mse(reference, times_, from_s_, to_s_);
  if (!std::isnan(a) && !std::isnan(b)) mse_.add(a, b);
  const double ga = realisation_gospa(policy, times_, from_s_, to_s_);
  const double gb = realisation_gospa(reference, times_, from_s_, to_s_);
  if (!std::isnan(ga) && !std::isnan(gb)) gospa_.add(ga, gb);
}

void PairedAccumulator::Sums::add(double policy, double reference) {
  const double d = policy - reference;
  difference += d;
  difference_sq += d * d;
  policy_sum += policy;
  reference_sum += reference;
  ++count;
}

std::pair<double, double> PairedAccumulator::Sums::mean_ci95() const {
  // Mean and 95% half-width of the differences.
  const double n = static_cast<double>(count);
  if (count < 2) return {kNaN, kNaN};
  const double mean = difference / n;
  const double variance = std::max(0.0, (difference_sq / n - mean * mean) * n / (n - 1.0));
  return {mean, 1.96 * std::sqrt(variance / n)};
}

PairedComparison PairedAccumulator::result() const {
  PairedComparison c{window_, from_s_, to_s_};
  c.realisations = mse_.count;
  std::tie(c.mse_difference_m2, c.mse_difference_ci95_m2) = mse_.mean_ci95();
  const bool enough = c.realisations >= 2;
  c.rms_position_m = enough ? std::sqrt(mse_.policy_sum / c.realisations) : kNaN;
  c.reference_rms_position_m = enough ? std::sqrt(mse_.reference_sum / c.realisations) : kNaN;
  c.gospa_realisations = gospa_.count;
  std::tie(c.gospa_difference_m, c.gospa_difference_ci95_m) = gospa_.mean_ci95();
  c.gospa_m = c.gospa_realisations ? gospa_.policy_sum / c.gospa_realisations : kNaN;
  c.reference_gospa_m = c.gospa_realisations ? gospa_.reference_sum / c.gospa_realisations : kNaN;
  return c;
}

PairedComparison compare(const std::string& window, double from_s, double to_s, const std::vector<double>& times,
                         const std::vector<const PolicyEvaluation*>& policy,
                         const std::vector<const PolicyEvaluation*>& reference) {
  PairedAccumulator acc(window, from_s, to_s, times);
  for (std::size_t r = 0; r < policy.size(); ++r) acc.add(*policy[r], *reference[r]);
  return acc.result();
}

PolicyAccumulator::PolicyAccumulator(std::string name, std::vector<double> times, std::size_t runs, double from_s,
                                     double gospa_order)
    : name_(std::move(name)),
      times_(std::move(times)),
      runs_(static_cast<double>(runs)),
      from_s_(from_s),
      order_(gospa_order),
      bins_(times_.size()) {}

namespace {
template <typename T>
void add_if_number(T& total, const T& value) {
  if constexpr (std::is_arithmetic_v<T>) total += value;
}

// Adds a bin's numbers to the total's (its per-target lists stay empty).
void add_numbers(BinMetrics& total, const BinMetrics& b) {
  std::apply([&](auto&... sum) { std::apply([&](const auto&... value) { (add_if_number(sum, value), ...); },
                                            BinMetrics::recorded_fields(b)); },
             BinMetrics::recorded_fields(total));
}
}  // namespace

void PolicyAccumulator::add(const PolicyEvaluation& run) {
  double paired_sq = 0.0, paired_bound = 0.0;
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const BinMetrics& b = run.bins[k];
    if (times_[k] >= from_s_) {
      paired_sq += b.paired_squared_error_m2;
      paired_bound += b.paired_bound_m2;
    }
    add_numbers(bins_[k].sum, b);
    bins_[k].cardinality_error += std::abs(b.cardinality - b.true_cardinality);
  }
  paired_ratio_.add(paired_sq, paired_bound);
  for (const double us : run.decision_us) latencies_.add(us);
  // The counters go straight into the summary's own fields.
  totals_.cpu_s += run.cpu_s;
  totals_.track_breaks += run.track_breaks / runs_;
  totals_.label_switches += run.label_switches / runs_;
  totals_.degenerate_pulses += run.degenerate_pulses;
  totals_.stand_off_corrections += run.stand_off_corrections;
  totals_.budget_cuts += run.budget_cuts;
  totals_.tracker_counts += run.tracker_counts;
  for (const double d : run.first_track_delay_s) {
    ++totals_.appearing_targets;
    if (!std::isfinite(d)) continue;
    delay_sum_ += d;
    delay_sq_ += d * d;
    ++delays_;
  }
  final_correct_ += run.final_cardinality == run.final_true_cardinality;
  ++added_;
}

PolicySummary PolicyAccumulator::summary() const {
  PolicySummary s = totals_;
  s.name = name_;
  s.series.time_s = times_;
  const double r = runs_;
  double paired_sq = 0.0, paired_bound = 0.0;
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const BinMetrics& t = bins_[k].sum;
    s.series.rms_position_m.push_back(t.assigned ? std::sqrt(t.squared_error_m2 / t.assigned) : kNaN);
    s.series.pcrlb_position_m.push_back(t.bound_count ? std::sqrt(t.bound_m2 / t.bound_count) : kNaN);
    s.series.ospa_m.push_back(t.ospa_m / r);
    s.series.cardinality_mean.push_back(t.cardinality / r);
    s.series.true_cardinality_mean.push_back(t.true_cardinality / r);
    s.series.cardinality_error.push_back(bins_[k].cardinality_error / r);
    s.series.nees_mean.push_back(t.nees_count ? t.nees / t.nees_count : kNaN);
    s.nees_refused += t.nees_refused;
    s.series.gospa_m.push_back(t.gospa_m / r);
    s.series.gospa_localisation_m.push_back(std::pow(t.gospa_localisation / r, 1.0 / order_));
    s.series.gospa_missed.push_back(t.gospa_missed / r);
    s.series.gospa_false.push_back(t.gospa_false / r);
    s.series.uncovered_share.push_back(t.true_cardinality > 0 ? 1.0 - t.assigned / t.true_cardinality : kNaN);
    if (times_[k] >= from_s_) {
      paired_sq += t.paired_squared_error_m2;
      paired_bound += t.paired_bound_m2;
    }
  }
  s.rms_position_m = time_average(times_, s.series.rms_position_m, from_s_);
  s.rms_position_final_m = s.series.rms_position_m.empty() ? kNaN : s.series.rms_position_m.back();
  s.pcrlb_position_m = time_average(times_, s.series.pcrlb_position_m, from_s_);
  s.rms_over_pcrlb_paired = paired_bound > 0.0 ? std::sqrt(paired_sq / paired_bound) : kNaN;
  std::tie(s.rms_over_pcrlb_paired_low95, s.rms_over_pcrlb_paired_high95) = paired_ratio_.sqrt_ci95();
  s.ospa_m = time_average(times_, s.series.ospa_m, from_s_);
  s.cardinality_error = time_average(times_, s.series.cardinality_error, from_s_);
  s.nees_mean = time_average(times_, s.series.nees_mean, from_s_);
  s.gospa_m = time_average(times_, s.series.gospa_m, from_s_);
  s.gospa_localisation_m = time_average(times_, s.series.gospa_localisation_m, from_s_);
  s.gospa_missed = time_average(times_, s.series.gospa_missed, from_s_);
  s.gospa_false = time_average(times_, s.series.gospa_false, from_s_);
  s.uncovered_share = time_average(times_, s.series.uncovered_share, from_s_);
  s.final_cardinality_correct = added_ == 0 ? kNaN : final_correct_ / r;
  s.first_track_delay_s = delays_ ? delay_sum_ / delays_ : kNaN;
  s.first_track_delay_ci95_s =
      delays_ > 1 ? 1.96 * std::sqrt(std::max(0.0, (delay_sq_ - delays_ * s.first_track_delay_s * s.first_track_delay_s) /
                                                       (delays_ - 1)) / delays_)
                  : kNaN;
  s.never_tracked_share =
      s.appearing_targets ? 1.0 - static_cast<double>(delays_) / s.appearing_targets : kNaN;
  s.decision_time_median_us = latencies_.quantile(0.5);
  s.decision_time_p99_us = latencies_.quantile(0.99);
  return s;
}

PolicySummary summarise(const std::string& name, const std::vector<double>& times,
                        const std::vector<const PolicyEvaluation*>& runs, double from_s, double order) {
  PolicyAccumulator acc(name, times, runs.size(), from_s, order);
  for (const auto* run : runs) acc.add(*run);
  return acc.summary();
}

}  // namespace infosched
