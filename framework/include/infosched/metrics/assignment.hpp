#pragma once
// Optimal assignment of estimated to true target positions, and the OSPA
// distance built on it (Schuhmacher, Vo and Vo 2008).

#include <span>
#include <vector>

#include "infosched/math/types.hpp"

namespace infosched {

// For each true position the index of its estimate (-1: none), minimising the
// sum of min(d, cutoff)^2 over pairs; pairs farther than `cutoff` are left
// unassigned. Exhaustive for up to 8 on the smaller side, greedy beyond.
std::vector<int> assign_estimates(std::span<const Vector2> truth, std::span<const Vector2> estimates,
                                  double cutoff_m);

// OSPA distance of order p with cut-off c between two finite sets of points.
// 0 for two empty sets; c if exactly one is empty.
double ospa_distance(std::span<const Vector2> a, std::span<const Vector2> b, double cutoff_m,
                     double order);

}  // namespace infosched
