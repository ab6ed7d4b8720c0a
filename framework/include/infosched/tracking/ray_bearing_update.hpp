#pragma once
// The bearing update of a component whose spread holds its receiver, from the
// posterior itself rather than a linearisation. There the unscented update is
// overconfident and learns almost nothing (scripts/close_range_update_study.py:
// position NEES 3.3-4.0 where 2 is consistent, squared error 34-39 m^2 against
// the prior's 39); the posterior's own moments are consistent with a quarter
// to two fifths of that error.
//
// The bearing z = atan2(y - y_s, x - x_s) + noise fixes the ray from the
// receiver s up to the noise. Along the ray at angle theta the position prior
// times the polar Jacobian r is r times a Gaussian in r, whose moments over
// r > 0 have a closed form; the rays are the Gauss-Hermite nodes of the
// bearing's likelihood, weighted by the prior mass along each. The velocity
// follows from the position by the component's linear-Gaussian conditional.
//
// The tracker updates with it, instead of splitting and the unscented
// update, each component whose position spread holds the receiver of a
// sensor that declares a bearing geometry (SensorModel::bearing_geometry).

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/tracking/ukf_update.hpp"

namespace infosched {

struct RayUpdateOptions {
  bool enabled = true;
  // A component holds the receiver when the receiver lies within this
  // Mahalanobis distance of its position (in its position covariance). Out
  // to about 10 the split unscented update is still overconfident (position
  // NEES 66 at 3, 6.6 at 5, 2.5 at 10 against 2); 10 against 3 in paper B,
  // scheduled: MSE -3.0 +- 1.0 m^2 at the same run time
  // (docs/data/ray_update_reach.md, scripts/measure_ray_update_reach.sh).
  double receiver_within_std = 10.0;
  int rays = 16;  // Gauss-Hermite nodes over the bearing's likelihood
  // Ranges: tracker_option_keys.hpp (the ray_update section).
};

// Whether `receiver` lies within `within_std` Mahalanobis distances of the
// position of `c`. False where the position block is not SPD.
bool holds_receiver(const GaussianComponent& c, const Vector2& receiver, double within_std);

// `bearing` and `sigma_rad` in radians; `nodes` Gauss-Hermite rays (>= 2).
// Throws NotPositiveDefiniteError if the prior's position block is not SPD,
// NumericalError if no ray carries prior mass (a bearing the prior cannot
// explain at all).
UkfUpdate ray_bearing_update(const GaussianComponent& prior, double bearing, double sigma_rad,
                             const Vector2& receiver, int nodes = 16);

}  // namespace infosched
