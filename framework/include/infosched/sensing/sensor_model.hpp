#pragma once
// The interface of a sensor-model plugin (kind "sensor").
//
// A sensor model describes one kind of passive receiver: what it measures of a
// target given the platform's pose and the sensor's setting, how noisy that is,
// how likely a detection is, and how to start a target from one measurement.
// Implementations are immutable after construction and must be safe to call
// from several threads at once. Methods that meet a degenerate geometry (target
// at the sensor, NaN input, ...) throw DegenerateGeometryError rather than
// return NaN.

#include <span>
#include <string_view>

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/math/random.hpp"
#include "infosched/math/types.hpp"
#include "infosched/model/platform_pose.hpp"
#include "infosched/sensing/birth_options.hpp"
#include "infosched/sensing/measurement_space.hpp"
#include "infosched/sensing/position_derivatives.hpp"
#include "infosched/sensing/sensor_setting.hpp"

namespace infosched {

class SensorModel {
 public:
  virtual ~SensorModel();

  // Number of measurement components (1 or 2). Constant for the object.
  virtual int measurement_dimension() const = 0;

  // The values the scheduler may set per measurement, in the order used by
  // SensorSetting. Empty if the sensor has none. The span stays valid for the
  // object's lifetime.
  virtual std::span<const SettingSpec> settings() const = 0;

  // The sensor's measurement space seen from `pose` with `setting`: which
  // components are angles and their support (for false alarms and clutter).
  virtual MeasurementSpace measurement_space(const PlatformPose& pose,
                                             const SensorSetting& setting) const = 0;

  // Noise-free measurement h(x) of target state `x`.
  // Throws DegenerateGeometryError where h is undefined.
  virtual MeasurementVector measure(const StateVector& x, const PlatformPose& pose,
                                    const SensorSetting& setting) const = 0;

  // Analytic Jacobian dh/dx at `x` (d x 4). Throws DegenerateGeometryError where
  // h is not differentiable.
  virtual MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& pose,
                                       const SensorSetting& setting) const = 0;

  // Measurement noise covariance R (d x d, symmetric positive definite).
  virtual MeasurementMatrix noise_covariance(const StateVector& x, const PlatformPose& pose,
                                             const SensorSetting& setting) const = 0;

  // a - b in measurement space, with angle components wrapped to (-pi, pi].
  virtual MeasurementVector residual(const MeasurementVector& a,
                                     const MeasurementVector& b) const = 0;

  // Probability in [0, 1] that a pulse from a target at `x` is detected.
  virtual double detection_probability(const StateVector& x, const PlatformPose& pose,
                                       const SensorSetting& setting) const = 0;

  // A noisy measurement of `x`, drawn with `rng` (for simulation).
  virtual MeasurementVector sample(const StateVector& x, const PlatformPose& pose,
                                   const SensorSetting& setting, RandomGenerator& rng) const = 0;

  // A density over the state of a target that could have produced `z`: a
  // range-parameterised Gaussian mixture (weights normalised) built as
  // `options` says. Throws DegenerateGeometryError if `z` is impossible for the
  // geometry (e.g. a time difference longer than the baseline allows).
  virtual GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& pose,
                                        const SensorSetting& setting,
                                        const BirthOptions& options) const = 0;

  // Optional, for gradient-based planners: fills `out` with the linearisation
  // at (x, pose, setting) and its analytic derivatives with respect to the
  // platform's position, and returns true. The default returns false, and the
  // framework takes central differences instead (position_derivatives.hpp);
  // the conformance suite checks a sensor's own against them.
  virtual bool position_derivatives(const StateVector& x, const PlatformPose& pose, const SensorSetting& setting,
                                    LinearisationAtPose& out) const;
};

}  // namespace infosched
