#include "infosched/tracking/tracker_options.hpp"

#include <cmath>

#include "infosched/tracking/tracker_option_keys.hpp"

namespace infosched {

double TrackerOptions::pulse_rate_at(int platform, int sensor) const {
  const auto p = static_cast<std::size_t>(platform), s = static_cast<std::size_t>(sensor);
  if (platform >= 0 && p < receiver_pulse_rate_hz.size() && sensor >= 0 && s < receiver_pulse_rate_hz[p].size() &&
      receiver_pulse_rate_hz[p][s] > 0.0) {
    return receiver_pulse_rate_hz[p][s];
  }
  return pulse_rate_hz;
}

std::string TrackerOptions::validate() const {
  // Each option against its one declaration (tracker_option_keys), then
  // what relates two of them and what a config does not set.
  if (auto problem = check_options(tracker_option_keys(), *this); !problem.empty()) return problem;
  if (auto b = birth.validate(); !b.empty()) return "birth: " + b;
  if (existence_report_threshold < existence_prune_threshold) {
    return "existence_report_threshold must be at least existence_prune_threshold";
  }
  if (!(pulse_rate_hz > 0.0)) return "pulse_rate_hz must be > 0";
  for (const auto& rates : receiver_pulse_rate_hz)
    for (double r : rates)
      if (!(r >= 0.0) || !std::isfinite(r)) return "receiver_pulse_rate_hz entries must be finite and >= 0";
  return {};
}

}  // namespace infosched
