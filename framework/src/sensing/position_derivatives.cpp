#include "infosched/sensing/position_derivatives.hpp"

#include <algorithm>

#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

LinearisationAtPose numeric_position_derivatives(const SensorModel& sensor, const StateVector& x,
                                                 const PlatformPose& pose, const SensorSetting& setting) {
  LinearisationAtPose out;
  out.jacobian = sensor.jacobian(x, pose, setting);
  out.noise = sensor.noise_covariance(x, pose, setting);
  out.detection = sensor.detection_probability(x, pose, setting);
  // A step relative to the range keeps the truncation error (step/range)^2
  // and the rounding error eps range/step both near 1e-8 of the value.
  const double range = (position_of(x) - pose.position).norm();
  const double step = 1e-4 * std::max(1.0, range);
  for (int axis = 0; axis < 2; ++axis) {
    PlatformPose plus = pose, minus = pose;
    plus.position[axis] += step;
    minus.position[axis] -= step;
    const auto ua = static_cast<std::size_t>(axis);
    out.d_jacobian[ua] = (sensor.jacobian(x, plus, setting) - sensor.jacobian(x, minus, setting)) / (2.0 * step);
    out.d_noise[ua] =
        (sensor.noise_covariance(x, plus, setting) - sensor.noise_covariance(x, minus, setting)) / (2.0 * step);
    out.d_detection[ua] = (sensor.detection_probability(x, plus, setting) -
                           sensor.detection_probability(x, minus, setting)) /
                          (2.0 * step);
  }
  return out;
}

LinearisationAtPose linearise_with_position_derivatives(const SensorModel& sensor, const StateVector& x,
                                                        const PlatformPose& pose, const SensorSetting& setting) {
  LinearisationAtPose out;
  if (sensor.position_derivatives(x, pose, setting, out)) return out;
  return numeric_position_derivatives(sensor, x, pose, setting);
}

}  // namespace infosched
