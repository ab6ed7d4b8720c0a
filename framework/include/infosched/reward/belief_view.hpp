#pragma once
// What a reward reads of the tracker's belief for one decision: every
// (hypothesis, target, component) flattened into one contiguous array, already
// predicted to the evaluation time t_k + T. Built once per decision, then read
// by every candidate action without allocation.

#include <vector>

#include "infosched/math/types.hpp"

namespace infosched {

struct BeliefComponent {
  // P(theta) * w_i^a(theta) / r(theta): hypothesis probability times the
  // component's weight within its target, shared among the r(theta) targets.
  double weight = 0.0;
  StateVector mean = StateVector::Zero();           // predicted to time_s
  StateMatrix covariance = StateMatrix::Identity();  // predicted to time_s
  int hypothesis = 0;  // index into BeliefView::hypothesis_probabilities
  int target = 0;      // index of the target within its hypothesis
};

struct BeliefView {
  double time_s = 0.0;  // the time the components are predicted to (t_k + T)
  std::vector<double> hypothesis_probabilities;
  std::vector<BeliefComponent> components;
};

}  // namespace infosched
