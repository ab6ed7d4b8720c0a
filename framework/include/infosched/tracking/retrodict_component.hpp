#pragma once
// A component back in time, given only what it holds now (the constant-
// velocity model run backwards): x(t - tau) = F(-tau) (x(t) - w),
// w ~ N(0, Q(tau)). Where a track is weighed against a measurement it took
// before the later ones (EmitterOrigin, taking back a birth).

#include "infosched/math/gaussian_mixture.hpp"

namespace infosched {

// tau_s <= 0 returns c.
GaussianComponent retrodict_component(const GaussianComponent& c, double q, double tau_s);

}  // namespace infosched
