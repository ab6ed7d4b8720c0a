#pragma once
// The gradient of a HorizonObjective by forward-mode automatic
// differentiation with ceres::Jet: the parameters are seeded in chunks of the
// Jet's width, one pass of value<Jet>() per chunk (a 2-platform, 5-step plan
// has 20 parameters: one pass of width 20).

#include <algorithm>
#include <vector>

#include <ceres/jet.h>

#include "infosched/planning/horizon_objective.hpp"

namespace infosched {

template <int N>
struct ScalarValue<ceres::Jet<double, N>> {
  static double of(const ceres::Jet<double, N>& x) { return x.a; }
};

namespace horizon_detail {

template <int N>
void gradient_in_chunks(const HorizonObjective& f, const double* x, double* gradient) {
  using Jet = ceres::Jet<double, N>;
  const int n = f.parameter_count();
  std::vector<Jet> seeded(static_cast<std::size_t>(n));
  for (int start = 0; start < n; start += N) {
    for (int i = 0; i < n; ++i) {
      seeded[static_cast<std::size_t>(i)] = Jet(x[i]);
      if (i >= start && i < start + N) seeded[static_cast<std::size_t>(i)].v[i - start] = 1.0;
    }
    const Jet value = f.value<Jet>(seeded.data());
    for (int i = start; i < std::min(n, start + N); ++i) gradient[i] = value.v[i - start];
  }
}

}  // namespace horizon_detail

// dJ/dx at `x`, which must be the point of f's last prepare().
inline void horizon_gradient(const HorizonObjective& f, const double* x, double* gradient) {
  // Widths that fit the usual plans (2 x steps x platforms) without waste.
  const int n = f.parameter_count();
  if (n <= 4) {
    horizon_detail::gradient_in_chunks<4>(f, x, gradient);
  } else if (n <= 8) {
    horizon_detail::gradient_in_chunks<8>(f, x, gradient);
  } else if (n <= 12) {
    horizon_detail::gradient_in_chunks<12>(f, x, gradient);
  } else if (n <= 16) {
    horizon_detail::gradient_in_chunks<16>(f, x, gradient);
  } else if (n <= 20) {
    horizon_detail::gradient_in_chunks<20>(f, x, gradient);
  } else {
    horizon_detail::gradient_in_chunks<32>(f, x, gradient);
  }
}

}  // namespace infosched
