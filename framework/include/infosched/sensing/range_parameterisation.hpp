#pragma once
// Range-parameterised birth (paper §III): N_r ranges geometrically spaced
// between r_min and r_max, each with the same coefficient of variation:
//   rho = (r_max / r_min)^(1 / N_r),  r_i = r_min / 2 (rho^i + rho^(i-1)),
//   std_i = C_r r_i,  C_r = 2 (rho - 1) / ((rho + 1) sqrt(12)).
// Each sensor places the components along its own locus (bearing ray,
// hyperbola branch, ...).

#include <vector>

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/sensing/birth_options.hpp"

namespace infosched {

struct RangeComponent {
  double range_m = 0.0;
  double range_std_m = 0.0;
};

// Throws ParameterError if the options are invalid.
std::vector<RangeComponent> range_parameterisation(const BirthOptions& options);

// A birth component: position mean and covariance as given, velocity
// zero-mean with std velocity_std_mps per axis, uncorrelated with position.
GaussianComponent birth_component(double weight, const Vector2& position,
                                  const Matrix2& position_covariance, double velocity_std_mps);

}  // namespace infosched
