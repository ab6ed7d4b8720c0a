#include "infosched/tracking/tracker_options.hpp"

namespace infosched {

std::string TrackerOptions::validate() const {
  if (!(process_noise_q >= 0.0)) return "process_noise_q must be >= 0";
  if (auto b = birth.validate(); !b.empty()) return "birth: " + b;
  if (!(birth_rate_hz >= 0.0)) return "birth_rate_hz must be >= 0";
  if (!(pulse_rate_hz > 0.0)) return "pulse_rate_hz must be > 0";
  if (max_hypotheses < 1) return "max_hypotheses must be >= 1";
  if (!(hypothesis_ratio >= 0.0 && hypothesis_ratio < 1.0)) return "hypothesis_ratio must be in [0, 1)";
  if (!(component_prune_weight >= 0.0 && component_prune_weight < 1.0)) {
    return "component_prune_weight must be in [0, 1)";
  }
  if (!(component_merge_distance >= 0.0)) return "component_merge_distance must be >= 0";
  if (max_components < 1) return "max_components must be >= 1";
  if (!(death_after_s > 0.0)) return "death_after_s must be > 0";
  return unscented.validate();
}

}  // namespace infosched
