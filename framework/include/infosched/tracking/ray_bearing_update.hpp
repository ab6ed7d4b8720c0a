#pragma once
// The bearing update of a component whose spread holds its receiver, from the
// posterior itself rather than a linearisation. There the unscented update is
// overconfident and learns almost nothing, where the posterior's own moments
// are consistent with a fraction of the error (docs/data/ray_update_reach.md).
//
// The bearing z = atan2(y - y_s, x - x_s) + noise fixes the ray from the
// receiver s up to the noise. Along the ray at angle theta the position prior
// times the polar Jacobian r is r times a Gaussian in r, whose moments over
// r > 0 have a closed form; the rays are the Gauss-Hermite nodes of a
// Gaussian fitted to the posterior over the ray's angle, each weighted by
// that posterior over the fit. The velocity
// follows from the position by the component's linear-Gaussian conditional.
//
// The tracker updates with it, instead of splitting and the unscented
// update, each component whose position spread holds the receiver of a
// sensor that declares a bearing geometry (SensorModel::bearing_geometry).

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/sensing/ukf_update.hpp"

namespace infosched {

struct RayUpdateOptions {
  bool enabled = true;
  // A component takes the ray update where its receiver is close enough for
  // the unscented update to go wrong. That depends on the bearing's noise as
  // well as on the distance: the bearing's curvature across the component,
  // in units of its noise, is about 1 / (d^2 sigma) for a receiver d
  // Mahalanobis distances away and a noise of sigma rad, and the split
  // unscented update's consistency is alike at alike curvature whatever the
  // noise (docs/data/ray_update_reach.md). So the reach is where the
  // curvature falls to curvature_at_least, at most receiver_within_std; the
  // default, 0.573, keeps the reach of 10 std at 1 deg (5.9 std at 2.9 deg);
  // curvature_at_least 0 leaves receiver_within_std alone.
  double curvature_at_least = 0.573;
  double receiver_within_std = 10.0;
  int rays = 16;  // Gauss-Hermite nodes over the posterior's angle
  // Ranges: tracker_option_keys.hpp (the ray_update section).
};

// The Mahalanobis distance within which a receiver whose bearings have the
// noise `noise_std_rad` (> 0) takes the ray update under `options`.
double ray_update_reach(const RayUpdateOptions& options, double noise_std_rad);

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
