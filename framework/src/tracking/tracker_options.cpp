#include "infosched/tracking/tracker_options.hpp"

#include <cmath>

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
  if (!(process_noise_q >= 0.0)) return "process_noise_q must be >= 0";
  if (auto b = birth.validate(); !b.empty()) return "birth: " + b;
  if (!(birth_rate_hz >= 0.0)) return "birth_rate_hz must be >= 0";
  if (!(pulse_rate_hz > 0.0)) return "pulse_rate_hz must be > 0";
  for (const auto& rates : receiver_pulse_rate_hz)
    for (double r : rates)
      if (!(r >= 0.0) || !std::isfinite(r)) return "receiver_pulse_rate_hz entries must be finite and >= 0";
  if (!(target_lifetime_s > 0.0)) return "target_lifetime_s must be > 0";
  if (!(existence_prune_threshold > 0.0 && existence_prune_threshold < 1.0)) {
    return "existence_prune_threshold must be in (0, 1)";
  }
  if (!(existence_report_threshold >= existence_prune_threshold && existence_report_threshold <= 1.0)) {
    return "existence_report_threshold must be in [existence_prune_threshold, 1]";
  }
  if (max_hypotheses < 1) return "max_hypotheses must be >= 1";
  if (!(hypothesis_ratio >= 0.0 && hypothesis_ratio < 1.0)) return "hypothesis_ratio must be in [0, 1)";
  if (!(gate_margin >= 0.0 && gate_margin <= 1.0)) return "gate_margin must be in [0, 1]";
  if (!(component_prune_weight >= 0.0 && component_prune_weight < 1.0)) {
    return "component_prune_weight must be in [0, 1)";
  }
  if (!(component_merge_distance >= 0.0)) return "component_merge_distance must be >= 0";
  if (max_components < 1) return "max_components must be >= 1";
  if (!(death_after_s > 0.0)) return "death_after_s must be > 0";
  if (belief_max_components < 1) return "belief_max_components must be >= 1";
  if (!(belief_min_weight >= 0.0 && belief_min_weight < 1.0)) return "belief_min_weight must be in [0, 1)";
  if (!(belief_min_existence >= 0.0 && belief_min_existence < 1.0)) return "belief_min_existence must be in [0, 1)";
  if (auto problem = split.validate(); !problem.empty()) return problem;
  return unscented.validate();
}

}  // namespace infosched
