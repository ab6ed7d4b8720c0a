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

  void resize(std::size_t n) {
    detection.resize(n);
    for (auto& column : jacobian) column.resize(n);
    variance.resize(n);
  }
  std::size_t size() const { return detection.size(); }
};

}  // namespace infosched
