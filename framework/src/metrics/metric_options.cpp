#include "infosched/metrics/metric_options.hpp"

#include <cmath>

#include "infosched/metrics/metric_option_keys.hpp"

namespace infosched {

std::string MetricOptions::validate() const { return check_options(metric_option_keys(), *this); }

std::vector<double> MetricOptions::times(double duration_s) const {
  std::vector<double> out;
  const auto n = static_cast<long>(std::floor(duration_s / time_step_s + 1e-9));
  for (long k = 0; k <= n; ++k) out.push_back(static_cast<double>(k) * time_step_s);
  return out;
}

}  // namespace infosched
