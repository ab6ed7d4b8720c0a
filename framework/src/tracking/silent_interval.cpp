#include "infosched/tracking/silent_interval.hpp"

#include <cmath>

namespace infosched {

SilentIntervalResult silent_interval(double existence, double death_rate_hz, std::span<const double> weights,
                                     std::span<const double> detection_rates_hz, double tau_s,
                                     std::span<double> posterior_weights) {
  double alive = 0.0, died = 0.0, survive_weights = 0.0;
  for (std::size_t a = 0; a < weights.size(); ++a) {
    const double hazard = death_rate_hz + detection_rates_hz[a];
    const double stay = std::exp(-hazard * tau_s);
    alive += weights[a] * stay;
    // mu / h (1 - e^{-h tau}), with its limit mu tau as h -> 0.
    died += weights[a] * (hazard > 0.0 ? death_rate_hz / hazard * -std::expm1(-hazard * tau_s) : 0.0);
    posterior_weights[a] = weights[a] * std::exp(-detection_rates_hz[a] * tau_s);
    survive_weights += posterior_weights[a];
  }
  if (survive_weights > 0.0) {
    for (auto& w : posterior_weights) w /= survive_weights;
  }
  const double a = existence * alive;
  const double total = a + existence * died + (1.0 - existence);
  SilentIntervalResult out;
  out.existence = total > 0.0 ? a / total : 0.0;
  out.log_likelihood = std::log(total);
  return out;
}

}  // namespace infosched
