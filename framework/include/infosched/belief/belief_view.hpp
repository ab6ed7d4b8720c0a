#pragma once
// What a reward reads of the tracker's belief for one decision: every
// (hypothesis, target, component) flattened into one contiguous array, already
// predicted to the evaluation time t_k + T. Built once per decision, then read
// by every candidate action without allocation.

#include <vector>

#include "infosched/math/types.hpp"

namespace infosched {

struct BeliefComponent {
  // P(theta) * w_i^a(theta) * e_i / n(theta): hypothesis probability times the
  // component's weight within its target and the target's existence
  // probability e_i, shared among the n(theta) = sum_i e_i targets expected
  // under the hypothesis (with e_i = 1, the paper's P(theta) w / r(theta)).
  double weight = 0.0;
  StateVector mean = StateVector::Zero();           // predicted to time_s
  StateMatrix covariance = StateMatrix::Identity();  // predicted to time_s
  int hypothesis = 0;  // index into BeliefView::hypothesis_probabilities
  int target = 0;      // index of the target within its hypothesis
  double existence = 1.0;  // e_i: probability that the target exists
};

struct BeliefView {
  double time_s = 0.0;  // the time the components are predicted to (t_k + T)
  // q (m^2/s^3) of the constant-velocity model the components were predicted
  // with, for planners that predict them further ahead.
  double process_noise_q = 0.0;
  std::vector<double> hypothesis_probabilities;
  std::vector<BeliefComponent> components;
  // Targets not yet detected, one entry per cell of the tracker's undetected
  // intensity (empty unless it keeps one): weight the expected number of
  // undetected targets in the cell (not normalised), the mean at its centre
  // at rest, the covariance the cell's spread in position and the birth's
  // in velocity, target the cell's index, existence the chance that the cell
  // holds at least one.
  std::vector<BeliefComponent> undetected;
};

}  // namespace infosched
