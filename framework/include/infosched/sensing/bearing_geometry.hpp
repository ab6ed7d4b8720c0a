#pragma once
// What a sensor declares when its measurement is a plain bearing: the angle
// from a point of the platform to the target, with additive Gaussian noise
// whose std does not depend on the target,
//   h(x) = atan2(y - receiver.y, x - receiver.x),  R = noise_std_rad^2.
// The tracker then updates a component whose spread holds the receiver along
// the rays from it (tracking/ray_bearing_update.hpp), where a linearisation
// of the bearing fails; the conformance kit checks a declaration against
// measure() and noise_covariance().

#include "infosched/math/types.hpp"

namespace infosched {

struct BearingGeometry {
  Vector2 receiver;             // the point the bearing is measured from (m)
  double noise_std_rad = 0.0;   // > 0
};

}  // namespace infosched
