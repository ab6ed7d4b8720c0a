#pragma once
// A sensor's linearisation with its derivatives in the platform position
// (LinearisationAtPose, sensor_model.hpp), from the sensor's own or by
// central differences: what the horizon planner chains through a plan.

#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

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
