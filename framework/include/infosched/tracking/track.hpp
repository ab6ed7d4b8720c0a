#pragma once
// One target's density under one hypothesis: a Gaussian mixture at time_s.

#include <memory>
#include <vector>

#include "infosched/math/gaussian_mixture.hpp"

namespace infosched {

struct Track {
  int id = 0;                  // stable across hypotheses and time
  GaussianMixture density;     // weights normalised
  double time_s = 0.0;         // the time the density refers to
  double last_update_s = 0.0;  // last measurement assigned to it
};

// Hypotheses share tracks they did not change.
using TrackPtr = std::shared_ptr<const Track>;

struct Hypothesis {
  double log_weight = 0.0;  // normalised: log P(theta | Z)
  std::vector<TrackPtr> tracks;
};

}  // namespace infosched
