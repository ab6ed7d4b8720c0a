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
// Not yet used by the tracker: the next step of the close-range work of
// issue 10 (docs/results.md, "Known problems") is to update with it a
// component whose spread holds a bearing's receiver.

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/tracking/ukf_update.hpp"

namespace infosched {

// `bearing` and `sigma_rad` in radians; `nodes` Gauss-Hermite rays (>= 2).
// Throws NotPositiveDefiniteError if the prior's position block is not SPD,
// NumericalError if no ray carries prior mass (a bearing the prior cannot
// explain at all).
UkfUpdate ray_bearing_update(const GaussianComponent& prior, double bearing, double sigma_rad,
                             const Vector2& receiver, int nodes = 16);

}  // namespace infosched
