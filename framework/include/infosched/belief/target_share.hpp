#pragma once
// A target's share of the belief (BeliefComponent::weight is a component's
// weight within its target times it): P(theta) e_i / n(theta), the
// hypothesis' probability times the target's existence over the number of
// targets the hypothesis expects (the sum of its existences). Every
// producer of a BeliefView (the tracker's export, a reward case, the Python
// module) weighs its targets by this one definition.

namespace infosched {

// 0 when the hypothesis expects no target.
inline double target_share(double hypothesis_probability, double existence, double expected_targets) {
  return expected_targets > 0.0 ? hypothesis_probability * existence / expected_targets : 0.0;
}

}  // namespace infosched
