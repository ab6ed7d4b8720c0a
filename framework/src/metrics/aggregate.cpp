#include "infosched/metrics/aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

namespace infosched {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}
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

double realisation_mse(const PolicyEvaluation& run, const std::vector<double>& times, double from_s, double to_s) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (times[k] < from_s || times[k] > to_s || run.bins[k].assigned == 0) continue;
    sum += run.bins[k].squared_error_m2 / run.bins[k].assigned;
    ++n;
  }
  return n ? sum / n : kNaN;
}

double realisation_gospa(const PolicyEvaluation& run, const std::vector<double>& times, double from_s, double to_s) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (times[k] < from_s || times[k] > to_s) continue;
    sum += run.bins[k].gospa_m;
    ++n;
  }
  return n ? sum / n : kNaN;
}

namespace {
// Mean and 95% half-width of a sample.
std::pair<double, double> mean_ci95(const std::vector<double>& d) {
  const double n = static_cast<double>(d.size());
  if (d.size() < 2) return {kNaN, kNaN};
  double sum = 0.0, sum_sq = 0.0;
  for (double x : d) {
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  const double variance = std::max(0.0, (sum_sq / n - mean * mean) * n / (n - 1.0));
  return {mean, 1.96 * std::sqrt(variance / n)};
}
}  // namespace

PairedComparison compare(const std::string& window, double from_s, double to_s, const std::vector<double>& times,
                         const std::vector<const PolicyEvaluation*>& policy,
                         const std::vector<const PolicyEvaluation*>& reference) {
  PairedComparison c{window, from_s, to_s};
  // Per realisation, paired: MSE (realisations where both have an assigned
  // estimate) and GOSPA (every realisation).
  std::vector<double> mse_differences, gospa_differences;
  double mse_p = 0.0, mse_r = 0.0, gospa_p = 0.0, gospa_r = 0.0;
  for (std::size_t r = 0; r < policy.size(); ++r) {
    const double a = realisation_mse(*policy[r], times, from_s, to_s);
    const double b = realisation_mse(*reference[r], times, from_s, to_s);
    if (!std::isnan(a) && !std::isnan(b)) {
      mse_differences.push_back(a - b);
      mse_p += a;
      mse_r += b;
    }
    const double ga = realisation_gospa(*policy[r], times, from_s, to_s);
    const double gb = realisation_gospa(*reference[r], times, from_s, to_s);
    if (!std::isnan(ga) && !std::isnan(gb)) {
      gospa_differences.push_back(ga - gb);
      gospa_p += ga;
      gospa_r += gb;
    }
  }
  c.realisations = static_cast<int>(mse_differences.size());
  std::tie(c.mse_difference_m2, c.mse_difference_ci95_m2) = mean_ci95(mse_differences);
  const bool enough = c.realisations >= 2;
  c.rms_position_m = enough ? std::sqrt(mse_p / c.realisations) : kNaN;
  c.reference_rms_position_m = enough ? std::sqrt(mse_r / c.realisations) : kNaN;
  c.gospa_realisations = static_cast<int>(gospa_differences.size());
  std::tie(c.gospa_difference_m, c.gospa_difference_ci95_m) = mean_ci95(gospa_differences);
  c.gospa_m = c.gospa_realisations ? gospa_p / c.gospa_realisations : kNaN;
  c.reference_gospa_m = c.gospa_realisations ? gospa_r / c.gospa_realisations : kNaN;
  return c;
}

PolicySummary summarise(const std::string& name, const std::vector<double>& times,
                        const std::vector<const PolicyEvaluation*>& runs, double from_s, double order) {
  PolicySummary s;
  s.name = name;
  s.series.time_s = times;
  const double r = static_cast<double>(runs.size());
  std::vector<double> latencies;
  int final_correct = 0;
  double paired_sq = 0.0, paired_bound = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    double sq = 0, bound = 0, ospa = 0, card = 0, card_err = 0, nees = 0;
    double gospa = 0, localisation = 0, missed = 0, false_tracks = 0, present = 0;
    int assigned = 0, bound_n = 0, nees_n = 0;
    for (const auto* run : runs) {
      const BinMetrics& b = run->bins[k];
      sq += b.squared_error_m2;
      assigned += b.assigned;
      bound += b.bound_m2;
      bound_n += b.bound_count;
      ospa += b.ospa_m;
      card += b.cardinality;
      card_err += std::abs(b.cardinality - b.true_cardinality);
      nees += b.nees;
      nees_n += b.nees_count;
      gospa += b.gospa_m;
      localisation += b.gospa_localisation;
      missed += b.gospa_missed;
      false_tracks += b.gospa_false;
      present += b.true_cardinality;
      if (times[k] >= from_s) {
        paired_sq += b.paired_squared_error_m2;
        paired_bound += b.paired_bound_m2;
      }
    }
    s.series.rms_position_m.push_back(assigned ? std::sqrt(sq / assigned) : kNaN);
    s.series.pcrlb_position_m.push_back(bound_n ? std::sqrt(bound / bound_n) : kNaN);
    s.series.ospa_m.push_back(ospa / r);
    s.series.cardinality_mean.push_back(card / r);
    s.series.true_cardinality_mean.push_back(present / r);
    s.series.cardinality_error.push_back(card_err / r);
    s.series.nees_mean.push_back(nees_n ? nees / nees_n : kNaN);
    s.series.gospa_m.push_back(gospa / r);
    s.series.gospa_localisation_m.push_back(std::pow(localisation / r, 1.0 / order));
    s.series.gospa_missed.push_back(missed / r);
    s.series.gospa_false.push_back(false_tracks / r);
    s.series.uncovered_share.push_back(present > 0 ? 1.0 - assigned / present : kNaN);
  }
  for (const auto* run : runs) {
    latencies.insert(latencies.end(), run->decision_us.begin(), run->decision_us.end());
    s.cpu_s += run->cpu_s;
    final_correct += run->final_cardinality == run->final_true_cardinality;
    s.track_breaks += run->track_breaks / r;
    s.label_switches += run->label_switches / r;
    s.rejected_updates += run->rejected_updates;
    s.degenerate_pulses += run->degenerate_pulses;
  }
  s.rms_position_m = time_average(times, s.series.rms_position_m, from_s);
  s.rms_position_final_m = s.series.rms_position_m.empty() ? kNaN : s.series.rms_position_m.back();
  s.pcrlb_position_m = time_average(times, s.series.pcrlb_position_m, from_s);
  s.rms_over_pcrlb_paired = paired_bound > 0.0 ? std::sqrt(paired_sq / paired_bound) : kNaN;
  s.ospa_m = time_average(times, s.series.ospa_m, from_s);
  s.cardinality_error = time_average(times, s.series.cardinality_error, from_s);
  s.nees_mean = time_average(times, s.series.nees_mean, from_s);
  s.gospa_m = time_average(times, s.series.gospa_m, from_s);
  s.gospa_localisation_m = time_average(times, s.series.gospa_localisation_m, from_s);
  s.gospa_missed = time_average(times, s.series.gospa_missed, from_s);
  s.gospa_false = time_average(times, s.series.gospa_false, from_s);
  s.uncovered_share = time_average(times, s.series.uncovered_share, from_s);
  s.final_cardinality_correct = runs.empty() ? kNaN : final_correct / r;
  s.decision_time_median_us = quantile(latencies, 0.5);
  s.decision_time_p99_us = quantile(latencies, 0.99);
  return s;
}

}  // namespace infosched
