#pragma once
// A sensor's linearisation at a target state and how it changes as the
// platform moves: derivatives with respect to the platform's position (x, y)
// of the Jacobian H, the noise covariance R and the detection probability
// P_D. Gradient-based planners chain them through a plan (the horizon
// planner); the reward of one step needs only the values.

#include <array>

#include "infosched/math/types.hpp"
#include "infosched/model/platform_pose.hpp"
#include "infosched/sensing/sensor_setting.hpp"

namespace infosched {

class SensorModel;

struct LinearisationAtPose {
  MeasurementJacobian jacobian;                   // H (d x 4)
  MeasurementMatrix noise;                        // R (d x d)
  double detection = 1.0;                         // P_D
  std::array<MeasurementJacobian, 2> d_jacobian;  // dH/dx, dH/dy of the platform position
  std::array<MeasurementMatrix, 2> d_noise;       // dR/dx, dR/dy
  std::array<double, 2> d_detection{};            // dP_D/dx, dP_D/dy
};

// The linearisation of `sensor` at (x, pose, setting) with its position
// derivatives: the sensor's own (SensorModel::position_derivatives) if it
// offers them, else central differences of its jacobian(), noise_covariance()
// and detection_probability(). Throws DegenerateGeometryError where the sensor
// does.
LinearisationAtPose linearise_with_position_derivatives(const SensorModel& sensor, const StateVector& x,
                                                        const PlatformPose& pose, const SensorSetting& setting);

// The same by central differences only (what the conformance suite compares a
// sensor's own derivatives with).
LinearisationAtPose numeric_position_derivatives(const SensorModel& sensor, const StateVector& x,
                                                 const PlatformPose& pose, const SensorSetting& setting);

}  // namespace infosched
