#pragma once

#include <utility>
#include <vector>

#include "infosched/math/gaussian_mixture.hpp"

namespace infosched {

// A Bernoulli that took a measurement with probability `share` (given that
// it exists): its update's components weighted by share, its own by 1 - share.
inline GaussianMixture taken_with_share(std::vector<GaussianComponent> updated, const GaussianMixture& prior,
                                        double share) {
  for (auto& c : updated) c.weight *= share;
  if (share < 1.0) {
    updated.reserve(updated.size() + prior.size());
    for (auto c : prior.components()) {
      c.weight *= 1.0 - share;
      updated.push_back(std::move(c));
    }
  }
  return GaussianMixture(std::move(updated));
}

}  // namespace infosched
