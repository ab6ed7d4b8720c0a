#include "infosched/policy/policy.hpp"

#include <cmath>

#include "infosched/math/angles.hpp"

namespace infosched {

std::vector<Vector2> velocity_grid(int directions, int speeds, double max_speed_mps) {
  std::vector<Vector2> out;
  for (int i = 1; i <= directions; ++i) {
    const double angle = 2.0 * kPi * i / directions;
    for (int j = 1; j <= speeds; ++j) {
      const double speed = j * max_speed_mps / speeds;
      out.emplace_back(speed * std::cos(angle), speed * std::sin(angle));
    }
  }
  return out;
}

}  // namespace infosched
