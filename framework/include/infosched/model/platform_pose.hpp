#pragma once
// Where a platform is, how it moves, at one instant.

#include "infosched/math/types.hpp"

namespace infosched {

struct PlatformPose {
  Vector2 position = Vector2::Zero();  // m
  Vector2 velocity = Vector2::Zero();  // m/s
  double time_s = 0.0;
};

}  // namespace infosched
