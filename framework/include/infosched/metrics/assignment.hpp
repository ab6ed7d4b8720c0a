#pragma once
// Optimal assignment of estimated to true target positions, and the OSPA
// distance built on it (Schuhmacher, Vo and Vo 2008).

#include <span>
#include <vector>

#include "infosched/math/types.hpp"

namespace infosched {

// For each true position the index of its estimate (-1: none), minimising the
// sum of min(d, cutoff)^order over pairs; pairs farther than `cutoff` are left
// unassigned. Exhaustive for up to 8 on the larger side, greedy beyond.
std::vector<int> assign_estimates(std::span<const Vector2> truth, std::span<const Vector2> estimates,
                                  double cutoff_m, double order = 2.0);

// For each true state the index of the estimate that is the same target,
// judged on the whole state (-1: none). Only pairs closer in position than
// `cutoff_m` may be paired; among the assignments with the most such pairs it
// takes the one with the least total NEES, (x - m)' P^-1 (x - m). Where
// targets are apart this is the position assignment; where two cross, it
// pairs each track with the target whose velocity it carries, which the
// position alone cannot tell. Exhaustive for up to 8, greedy beyond.
struct StateEstimate {
  StateVector mean;
  StateMatrix covariance;
};
std::vector<int> assign_states(std::span<const StateVector> truth, std::span<const StateEstimate> estimates,
                               double cutoff_m);

// The generalised OSPA distance (GOSPA; Rahmathullah, Garcia-Fernandez and
// Svensson 2017) with alpha = 2, and its parts: with the optimal assignment,
// GOSPA^p = sum over assigned pairs of d^p + c^p / 2 (missed + false).
struct Gospa {
  double distance_m = 0.0;
  double localisation = 0.0;  // sum of d^p over assigned pairs (m^p)
  int missed = 0;             // true targets without an estimate
  int false_tracks = 0;       // estimates without a true target
};
Gospa gospa(std::span<const Vector2> truth, std::span<const Vector2> estimates, double cutoff_m, double order);

// OSPA distance of order p with cut-off c between two finite sets of points.
// 0 for two empty sets; c if exactly one is empty.
double ospa_distance(std::span<const Vector2> a, std::span<const Vector2> b, double cutoff_m,
                     double order);

}  // namespace infosched
