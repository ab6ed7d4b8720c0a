#include "infosched/math/angles.hpp"

#include <cmath>

namespace infosched {

double wrap_angle(double radians) {
  if (radians > -kPi && radians <= kPi) return radians;
  double r = std::remainder(radians, 2.0 * kPi);  // in [-pi, pi]
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

}  // namespace infosched
