#include "infosched/sensing/birth_options.hpp"

#include <cmath>

namespace infosched {

std::string BirthOptions::validate() const {
  if (components < 1) return "components (N_r) must be >= 1, got " + std::to_string(components);
  if (!(min_range_m > 0.0)) return "min_range_m must be > 0, got " + std::to_string(min_range_m);
  if (!(max_range_m > min_range_m)) {
    return "max_range_m must be > min_range_m (" + std::to_string(min_range_m) + "), got " +
           std::to_string(max_range_m);
  }
  if (!(velocity_std_mps > 0.0) || !std::isfinite(velocity_std_mps)) {
    return "velocity_std_mps must be > 0, got " + std::to_string(velocity_std_mps);
  }
  return {};
}

}  // namespace infosched
