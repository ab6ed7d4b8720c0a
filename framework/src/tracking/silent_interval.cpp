#include "infosched/tracking/silent_interval.hpp"

#include <cmath>
#include <vector>

namespace infosched {

namespace {

// mu / h (exp(-h from) - exp(-h to)): the chance of dying in [from, to]
// with no Poisson detection before, given alive and silent at 0; its limit
// as h -> 0 is 0 (then mu = 0 too).
double died_between(double death_rate_hz, double hazard, double from_s, double to_s) {
  if (!(hazard > 0.0) || to_s <= from_s) return 0.0;
  return death_rate_hz / hazard * std::exp(-hazard * from_s) * -std::expm1(-hazard * (to_s - from_s));
}

SilentIntervalResult finish(double existence, double alive, double died, std::span<double> posterior_weights) {
  double survive_weights = 0.0;
  for (double w : posterior_weights) survive_weights += w;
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

}  // namespace

SilentIntervalResult silent_interval(double existence, double death_rate_hz, std::span<const double> weights,
                                     std::span<const double> detection_rates_hz, double tau_s,
                                     std::span<double> posterior_weights) {
  std::vector<ComponentSilence> components(weights.size());
  for (std::size_t a = 0; a < weights.size(); ++a) components[a].detection_rate_hz = detection_rates_hz[a];
  return silent_interval(existence, death_rate_hz, weights, components, tau_s, posterior_weights);
}

SilentIntervalResult silent_interval(double existence, double death_rate_hz, std::span<const double> weights,
                                     std::span<const ComponentSilence> components, double tau_s,
                                     std::span<double> posterior_weights) {
  double alive = 0.0, died = 0.0;
  for (std::size_t a = 0; a < weights.size(); ++a) {
    const ComponentSilence& c = components[a];
    const double hazard = death_rate_hz + c.detection_rate_hz;
    double missed = 1.0, from = 0.0, died_a = 0.0;
    for (const MissedPulse& p : c.pulses) {
      died_a += missed * died_between(death_rate_hz, hazard, from, p.offset_s);
      missed *= 1.0 - p.detection_probability;
      from = p.offset_s;
    }
    died_a += missed * died_between(death_rate_hz, hazard, from, tau_s);
    alive += weights[a] * missed * std::exp(-hazard * tau_s);
    died += weights[a] * died_a;
    posterior_weights[a] = weights[a] * missed * std::exp(-c.detection_rate_hz * tau_s);
  }
  return finish(existence, alive, died, posterior_weights);
}

}  // namespace infosched
