#pragma once
// Tracker options for hand cases of known targets: no birth, every component
// and hypothesis kept (nothing pruned or merged), a pulse rate of 0.5 Hz.

#include <string>
#include <utility>
#include <vector>

#include "infosched/tracking/tracker_options.hpp"

namespace infosched::test_support {

inline TrackerOptions known_targets(AssociationUpdate uncontested, std::vector<GaussianMixture> targets) {
  TrackerOptions o;
  o.birth_rate_hz = 0.0;
  o.pulse_rate_hz = 0.5;
  o.component_prune_weight = 0.0;
  o.component_merge_distance = 0.0;
  o.hypothesis_ratio = 0.0;
  o.hypothesis_merge_distance = 0.0;
  o.uncontested_update = uncontested;
  o.initial_tracks = std::move(targets);
  return o;
}

}  // namespace infosched::test_support
