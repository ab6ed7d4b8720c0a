#pragma once
// Bounding the belief handed to the rewards and planners. Each (hypothesis,
// target) keeps a share of `max_components` in proportion to its number of
// components (at least one), and is reduced to it by West's moment-preserving
// merge (GaussianMixture::reduce): the lightest component into its nearest,
// repeatedly. Unlike dropping the lightest components, this keeps each
// target's weight, mean and covariance, so a bounded belief is still the
// same belief to second order.

#include <cstddef>

#include "infosched/belief/belief_view.hpp"

namespace infosched {

// Reduces `view.components` to about `max_components` (never fewer than one
// per (hypothesis, target)); 0 or a view already that small: unchanged.
// Component order: grouped by (hypothesis, target), in order of first
// appearance.
void reduce_belief(BeliefView& view, std::size_t max_components);

}  // namespace infosched
