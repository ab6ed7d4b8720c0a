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
  o.model.birth_rate_hz = 0.0;
  o.model.pulse_rate_hz = 0.5;
  o.budgets.component_prune_weight = 0.0;
  o.merge.component_distance = 0.0;
  o.budgets.hypothesis_ratio = 0.0;
  o.merge.hypothesis_distance = 0.0;
  o.association.uncontested = uncontested;
  o.model.initial_tracks = std::move(targets);
  return o;
}

}  // namespace infosched::test_support
