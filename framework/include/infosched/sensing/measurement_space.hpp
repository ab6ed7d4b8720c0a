#pragma once
// What a sensor's measurements look like: per component whether it is an
// angle (wrapped to (-pi, pi]) and the interval it lives in. Used to wrap
// residuals, to draw uniform false alarms and to compute the clutter density.

#include <array>

#include "infosched/math/types.hpp"

namespace infosched {

struct MeasurementSpace {
  struct Component {
    bool is_angle = false;  // wrapped to (-pi, pi]
    double min = 0.0;       // lower end of the support
    double max = 0.0;       // upper end of the support
  };
  int dimension = 1;
  std::array<Component, kMaxMeasurementDim> components{};

  // Product of the component intervals; 1 / volume is the clutter density.
  double volume() const {
    double v = 1.0;
    for (int i = 0; i < dimension; ++i) v *= components[i].max - components[i].min;
    return v;
  }
};

}  // namespace infosched
