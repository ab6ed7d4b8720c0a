#include "infosched/tracking/tracker_options.hpp"

#include <cmath>

#include "infosched/math/angles.hpp"

#include "infosched/tracking/tracker_option_keys.hpp"

namespace infosched {

bool TrackerModel::fixed_rate_at(int platform, int sensor) const {
  const auto p = static_cast<std::size_t>(platform), s = static_cast<std::size_t>(sensor);
  return platform >= 0 && p < receiver_pulse_rate_hz.size() && sensor >= 0 && s < receiver_pulse_rate_hz[p].size() &&
         receiver_pulse_rate_hz[p][s] > 0.0;
}

double TrackerModel::pulse_rate_at(int platform, int sensor) const {
  if (fixed_rate_at(platform, sensor)) {
    return receiver_pulse_rate_hz[static_cast<std::size_t>(platform)][static_cast<std::size_t>(sensor)];
  }
  return pulse_rate_hz;
}

double TrackerOptions::min_beam_rate() const {
  const double period = scan_timing.max_period_s > 0.0 ? scan_timing.max_period_s : 1.5 / model.pulse_rate_hz;
  return 2.0 * kPi / period;
}

double TrackerOptions::max_beam_rate() const {
  const double period = scan_timing.min_period_s > 0.0 ? scan_timing.min_period_s : (2.0 / 3.0) / model.pulse_rate_hz;
  return 2.0 * kPi / period;
}

std::string TrackerOptions::validate() const {
  // Each option against its one declaration (tracker_option_keys), then
  // what relates two of them and what a config does not set.
  if (auto problem = check_options(tracker_option_keys(), *this); !problem.empty()) return problem;
  if (auto b = model.birth.validate(); !b.empty()) return "birth: " + b;
  if (auto u = undetected.validate(); !u.empty()) return u;
  if (existence_report_threshold < budgets.existence_prune_threshold) {
    return "existence_report_threshold must be at least existence_prune_threshold";
  }
  if (!(model.pulse_rate_hz > 0.0)) return "pulse_rate_hz must be > 0";
  if (!(max_beam_rate() > min_beam_rate())) {
    return "scan_timing.min_period_s must be less than scan_timing.max_period_s (0 for either: from the scan period)";
  }
  for (const auto& rates : model.receiver_pulse_rate_hz)
    for (double r : rates)
      if (!(r >= 0.0) || !std::isfinite(r)) return "receiver_pulse_rate_hz entries must be finite and >= 0";
  return {};
}

}  // namespace infosched
