#pragma once
// Settings of the multiple-hypothesis Gaussian-mixture tracker (SPEC 2).

#include <string>
#include <vector>

#include "infosched/math/gaussian_mixture.hpp"

#include "infosched/math/unscented_transform.hpp"
#include "infosched/sensing/birth_options.hpp"

namespace infosched {

struct TrackerOptions {
  double process_noise_q = 1.0;  // q of the CV model (m^2/s^3)
  BirthOptions birth;            // range parameterisation of new targets
  // Prior rate (per second, per receiver) of measurements from targets not yet
  // tracked; with the false-alarm rate it sets the odds of birth vs clutter.
  double birth_rate_hz = 0.01;
  // Expected pulse rate of a tracked target at a receiver (1 / T_scan).
  double pulse_rate_hz = 0.5;
  int max_hypotheses = 10;          // K
  double hypothesis_ratio = 1e-3;   // drop hypotheses below this ratio of the best
  double component_prune_weight = 1e-4;
  double component_merge_distance = 0.0;  // squared Mahalanobis; 0: no merging
  int max_components = 24;
  double death_after_s = 10.0;  // a track unobserved this long dies
  UnscentedParameters unscented;
  // Targets known at t = 0 (each a mixture), besides or instead of birth
  // (birth_rate_hz = 0 switches birth off).
  std::vector<GaussianMixture> initial_tracks;

  // Empty if valid, else a message naming the field and the constraint.
  std::string validate() const;
};

}  // namespace infosched
