#pragma once
// A scalar measurement's linearisation at many target states at once, in
// structure-of-arrays form: the reward kernel scores every belief component
// against each candidate sensor action, and arrays let the compiler
// vectorise that loop.

#include <array>
#include <cstddef>
#include <vector>

#include "infosched/math/types.hpp"

namespace infosched {

struct ScalarLinearisations {
  std::vector<double> detection;                        // P_D; 0 where the geometry is degenerate
  std::array<std::vector<double>, kStateDim> jacobian;  // dh/dx_i (0 where degenerate)
  std::vector<double> variance;                         // R (1 where degenerate)
  // True when the sensor knows that the velocity columns are all 0 (a
  // bearing, a time difference): the kernel then need not look. resize()
  // sets it false, so a sensor that does not say so is looked at.
  bool position_only = false;

  void resize(std::size_t n) {
    position_only = false;
    detection.resize(n);
    for (auto& column : jacobian) column.resize(n);
    variance.resize(n);
  }
  std::size_t size() const { return detection.size(); }
};

}  // namespace infosched
