#include "infosched/metrics/metric_options.hpp"

#include <cmath>

namespace infosched {

std::string MetricOptions::validate() const {
  if (!(time_step_s > 0.0)) return "time_step_s must be > 0";
  if (!(ospa_cutoff_m > 0.0)) return "ospa_cutoff_m must be > 0";
  if (!(ospa_order >= 1.0)) return "ospa_order must be >= 1";
  if (!(average_from_s >= 0.0)) return "average_from_s must be >= 0";
  return {};
}

std::vector<double> MetricOptions::times(double duration_s) const {
  std::vector<double> out;
  const auto n = static_cast<long>(std::floor(duration_s / time_step_s + 1e-9));
  for (long k = 0; k <= n; ++k) out.push_back(static_cast<double>(k) * time_step_s);
  return out;
}

}  // namespace infosched
