#pragma once
// A track's density updated by one measurement: each component's posterior,
// weights normalised, and the log of their total before normalising
// (sum_a w_a P_D,a N(z; ...)): -inf if no component can have produced it.

#include <vector>

#include "infosched/math/gaussian_mixture.hpp"

namespace infosched {

struct MixtureUpdate {
  std::vector<GaussianComponent> components;
  double log_position = 0.0;
};

}  // namespace infosched
