#pragma once
// Prediction of a Gaussian component with the CV model, and its unscented
// Kalman filter update with one measurement through any sensor plugin.

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/model/platform_pose.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

class UnscentedTransform;  // math/unscented_transform.hpp, inside the framework

// The component predicted over tau_s >= 0 (weight unchanged).
GaussianComponent predict_component(const GaussianComponent& c, double q, double tau_s);

struct UkfUpdate {
  GaussianComponent posterior;  // weight unchanged
  double log_likelihood = 0.0;  // log N(z; predicted measurement, S)
};

// Updates `prior` with measurement `z` of `sensor` at `pose` with `setting`:
// angle-aware through the sensor's residual. The posterior covariance is kept
// symmetric and, if rounding pushed it out of the cone, repaired. Throws
// DegenerateGeometryError (sigma point at the sensor) or
// NotPositiveDefiniteError (prior covariance not SPD).
UkfUpdate ukf_update(const GaussianComponent& prior, const MeasurementVector& z,
                     const SensorModel& sensor, const PlatformPose& pose,
                     const SensorSetting& setting, const UnscentedTransform& ut);
// The same with the default unscented parameters (UnscentedParameters{}),
// which the tracker uses unless configured otherwise.
UkfUpdate ukf_update(const GaussianComponent& prior, const MeasurementVector& z,
                     const SensorModel& sensor, const PlatformPose& pose,
                     const SensorSetting& setting);

}  // namespace infosched
