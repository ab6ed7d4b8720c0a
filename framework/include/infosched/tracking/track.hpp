#pragma once
// One potential target under one hypothesis: a Bernoulli track, which exists
// with probability `existence` and then has the Gaussian-mixture density.

#include <memory>
#include <vector>

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/tracking/emitter_timing.hpp"

namespace infosched {

struct Track {
  int id = 0;                  // stable across hypotheses and time
  double existence = 1.0;      // probability that the target exists
  GaussianMixture density;     // weights normalised; given that it exists
  double time_s = 0.0;         // the time existence and density refer to
  double last_update_s = 0.0;  // last measurement assigned to it
  // Its existence has reached the report threshold once (and, with
  // association.tentative_until_beam, its beam is fitted). Confirmed tracks
  // are held per hypothesis and branch it on an association another
  // confirmed track contests (on every one with uncontested_update
  // "branch"); tentative ones are shared by every hypothesis
  // (TrackerOptions::association.tentative).
  bool confirmed = true;
  // What it knows of its emitter's beam, and the measurements it may take
  // back on the beam's fit (emitter_timing.hpp).
  EmitterTiming emitter;
};

// Hypotheses share tracks they did not change.
using TrackPtr = std::shared_ptr<const Track>;

struct Hypothesis {
  double log_weight = 0.0;  // normalised: log P(theta | Z)
  std::vector<TrackPtr> tracks;
};

}  // namespace infosched
