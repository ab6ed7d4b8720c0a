#pragma once
// How a sensor should spawn a new target's density from one measurement:
// range-parameterised components (paper §III).

#include <string>

namespace infosched {

struct BirthOptions {
  int components = 6;            // N_r, number of range components
  double min_range_m = 100.0;    // r_min
  double max_range_m = 10000.0;  // r_max
  double velocity_std_mps = 50.0;  // sigma_v per velocity axis, zero-mean prior

  // Empty if valid, else a message naming the field and the violated constraint.
  std::string validate() const;
};

}  // namespace infosched
