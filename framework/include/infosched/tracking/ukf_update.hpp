#pragma once
// Prediction of a Gaussian component with the CV model, and its unscented
// Kalman filter update with one measurement through any sensor plugin.

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/math/unscented_transform.hpp"
#include "infosched/model/platform_pose.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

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

// Iterated posterior linearisation (IPLF; Garcia-Fernandez, Svensson,
// Morelande and Sarkka 2015): the measurement function is replaced by its
// statistical linear regression, y = A x + b + e, e ~ N(0, Omega), over the
// current posterior (sigma points of N(m_i, P_i)), and the prior is updated
// with that linear model; repeated up to `iterations` times or until the mean
// moves less than 1e-6 of its standard deviation. The first iteration is the
// UKF update. The likelihood is that of the last linearisation. Accurate
// where one linearisation at the prior is not: a wide component at short
// range, across which a bearing curves. Throws as ukf_update.
UkfUpdate iplf_update(const GaussianComponent& prior, const MeasurementVector& z,
                      const SensorModel& sensor, const PlatformPose& pose,
                      const SensorSetting& setting, const UnscentedTransform& ut, int iterations);

}  // namespace infosched
