#include "infosched/metrics/aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

PolicySummary summarise(const std::string& name, const std::vector<double>& times,
                        const std::vector<const PolicyEvaluation*>& runs, double from_s) {
  PolicySummary s;
  s.name = name;
  s.series.time_s = times;
  const double r = static_cast<double>(runs.size());
  std::vector<double> latencies;
  int final_correct = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    double sq = 0, bound = 0, ospa = 0, card = 0, card_err = 0, nees = 0;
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
    }
    s.series.rms_position_m.push_back(assigned ? std::sqrt(sq / assigned) : kNaN);
    s.series.pcrlb_position_m.push_back(bound_n ? std::sqrt(bound / bound_n) : kNaN);
    s.series.ospa_m.push_back(ospa / r);
    s.series.cardinality_mean.push_back(card / r);
    s.series.cardinality_error.push_back(card_err / r);
    s.series.nees_mean.push_back(nees_n ? nees / nees_n : kNaN);
  }
  for (const auto* run : runs) {
    latencies.insert(latencies.end(), run->decision_us.begin(), run->decision_us.end());
    s.cpu_s += run->cpu_s;
    final_correct += run->final_cardinality == run->final_true_cardinality;
  }
  s.rms_position_m = time_average(times, s.series.rms_position_m, from_s);
  s.rms_position_final_m = s.series.rms_position_m.empty() ? kNaN : s.series.rms_position_m.back();
  s.pcrlb_position_m = time_average(times, s.series.pcrlb_position_m, from_s);
  s.ospa_m = time_average(times, s.series.ospa_m, from_s);
  s.cardinality_error = time_average(times, s.series.cardinality_error, from_s);
  s.nees_mean = time_average(times, s.series.nees_mean, from_s);
  s.final_cardinality_correct = runs.empty() ? kNaN : final_correct / r;
  s.decision_time_median_us = quantile(latencies, 0.5);
  s.decision_time_p99_us = quantile(latencies, 0.99);
  return s;
}

}  // namespace infosched
