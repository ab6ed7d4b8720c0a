#pragma once
// Random test geometries shared by the conformance checks.

#include <cmath>

#include "infosched/math/angles.hpp"
#include "infosched/math/random.hpp"
#include "infosched/model/platform_pose.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched::conformance::detail {

struct Geometry {
  StateVector state;
  PlatformPose pose;
  SensorSetting setting;
  double range_m = 0.0;
};

inline double uniform(RandomGenerator& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

// A platform somewhere in a 10 km box, a target at a log-uniform range in
// [min_range, max_range] in a uniform direction, settings uniform in their
// declared intervals.
inline Geometry random_geometry(const SensorModel& sensor, RandomGenerator& rng,
                                double min_range_m, double max_range_m) {
  Geometry g;
  g.pose.position = {uniform(rng, -5000, 5000), uniform(rng, -5000, 5000)};
  g.pose.velocity = {uniform(rng, -50, 50), uniform(rng, -50, 50)};
  g.pose.time_s = uniform(rng, 0, 100);
  g.range_m = min_range_m * std::pow(max_range_m / min_range_m, uniform01(rng));
  const double direction = uniform(rng, -kPi, kPi);
  g.state << g.pose.position.x() + g.range_m * std::cos(direction), uniform(rng, -60, 60),
      g.pose.position.y() + g.range_m * std::sin(direction), uniform(rng, -60, 60);
  for (const auto& spec : sensor.settings()) g.setting.push_back(uniform(rng, spec.min, spec.max));
  return g;
}

}  // namespace infosched::conformance::detail
