#pragma once
// The interface of a sensor-model plugin (kind "sensor").
//
// A sensor model describes one kind of passive receiver: what it measures of a
// target given the platform's pose and the sensor's setting, how noisy that is,
// how likely a detection is, and how to start a target from one measurement.
// A minimal sensor writes four methods: measurement_space, measure,
// noise_covariance and birth_density; the rest have defaults built on them.
// Implementations are immutable after construction and must be safe to call
// from several threads at once. Methods that meet a degenerate geometry (target
// at the sensor, NaN input, ...) throw DegenerateGeometryError rather than
// return NaN.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/math/random.hpp"
#include "infosched/math/types.hpp"
#include "infosched/model/platform_pose.hpp"
#include "infosched/sensing/birth_options.hpp"
#include "infosched/sensing/sensor_setting.hpp"

namespace infosched {

// A scalar measurement's linearisation at many target states at once, in
// structure-of-arrays form: the reward kernel scores every belief component
// against each candidate sensor action, and arrays let the compiler
// vectorise that loop.
struct ScalarLinearisations {
  std::vector<double> detection;                        // P_D; 0 where the geometry is degenerate
  std::array<std::vector<double>, kStateDim> jacobian;  // dh/dx_i (0 where degenerate)
  std::vector<double> variance;                         // R (1 where degenerate)
  // True when the sensor knows that the velocity columns are all 0 (a
  // bearing, a time difference): the kernel then need not look. resize()
  // sets it false, so a sensor that does not say so is looked at.
  bool position_only = false;

  void resize(std::size_t n) {
    position_only = false;
    detection.resize(n);
    for (auto& column : jacobian) column.resize(n);
    variance.resize(n);
  }
  std::size_t size() const { return detection.size(); }
};

// What a sensor's measurements look like: per component whether it is an
// angle (wrapped to (-pi, pi]) and the interval it lives in. Used to wrap
// residuals, to draw uniform false alarms and to compute the clutter density.
struct MeasurementSpace {
  struct Component {
    bool is_angle = false;  // wrapped to (-pi, pi]
    double min = 0.0;       // lower end of the support
    double max = 0.0;       // upper end of the support
  };
  int dimension = 1;
  std::array<Component, kMaxMeasurementDim> components{};

  // Product of the component intervals; 1 / volume is the clutter density.
  double volume() const {
    double v = 1.0;
    for (int i = 0; i < dimension; ++i) v *= components[i].max - components[i].min;
    return v;
  }
};

// What a sensor declares when its measurement is a plain bearing: the angle
// from a point of the platform to the target, with additive Gaussian noise
// whose std does not depend on the target,
//   h(x) = atan2(y - receiver.y, x - receiver.x),  R = noise_std_rad^2.
// The tracker then updates a component whose spread holds the receiver along
// the rays from it (tracking/ray_bearing_update.hpp), where a linearisation
// of the bearing fails; the conformance kit checks a declaration against
// measure() and noise_covariance().
struct BearingGeometry {
  Vector2 receiver;             // the point the bearing is measured from (m)
  double noise_std_rad = 0.0;   // > 0
};

// A sensor's linearisation at a target state and how it changes as the
// platform moves: derivatives with respect to the platform's position (x, y)
// of the Jacobian H, the noise covariance R and the detection probability
// P_D. Gradient-based planners chain them through a plan (the horizon
// planner); the reward of one step needs only the values.
struct LinearisationAtPose {
  MeasurementJacobian jacobian;                   // H (d x 4)
  MeasurementMatrix noise;                        // R (d x d)
  double detection = 1.0;                         // P_D
  std::array<MeasurementJacobian, 2> d_jacobian;  // dH/dx, dH/dy of the platform position
  std::array<MeasurementMatrix, 2> d_noise;       // dR/dx, dR/dy
  std::array<double, 2> d_detection{};            // dP_D/dx, dP_D/dy
};

class SensorModel {
 public:
  virtual ~SensorModel();

  // --- What every sensor writes ---------------------------------------------

  // The sensor's measurement space seen from `pose` with `setting`: which
  // components are angles and their support (for false alarms and clutter).
  // Its dimension and which components are angles must not depend on the pose
  // or the setting (the defaults below read them at a reference pose).
  virtual MeasurementSpace measurement_space(const PlatformPose& pose,
                                             const SensorSetting& setting) const = 0;

  // Noise-free measurement h(x) of target state `x`.
  // Throws DegenerateGeometryError where h is undefined.
  virtual MeasurementVector measure(const StateVector& x, const PlatformPose& pose,
                                    const SensorSetting& setting) const = 0;

  // Measurement noise covariance R (d x d, symmetric positive definite).
  virtual MeasurementMatrix noise_covariance(const StateVector& x, const PlatformPose& pose,
                                             const SensorSetting& setting) const = 0;

  // A density over the state of a target that could have produced `z`: a
  // range-parameterised Gaussian mixture (weights normalised) built as
  // `options` says. Throws DegenerateGeometryError if `z` is impossible for the
  // geometry (e.g. a time difference longer than the baseline allows).
  // Default: throws TrackInitiationError; a sensor that cannot place a target
  // from one measurement (a range rate, say) leaves it so and returns false
  // from initiates_tracks().
  virtual GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& pose,
                                        const SensorSetting& setting,
                                        const BirthOptions& options) const;

  // --- Defaults a sensor may override ----------------------------------------

  // Whether this sensor's measurements may start a track. Default true. When
  // false the tracker only updates existing tracks with its measurements; one
  // that no track explains is a false alarm (or unassociated), never a birth,
  // and the conformance kit checks that birth_density refuses.
  virtual bool initiates_tracks() const;

  // Number of measurement components (1..kMaxMeasurementDim). Constant for the
  // object. Default: measurement_space(reference_pose(), default setting).dimension.
  virtual int measurement_dimension() const;

  // The values the scheduler may set per measurement, in the order used by
  // SensorSetting. Default: none. The span stays valid for the object's lifetime.
  virtual std::span<const SettingSpec> settings() const;

  // Jacobian dh/dx at `x` (d x 4). Throws DegenerateGeometryError where h is
  // not differentiable. Default: central differences of measure() through
  // residual() (so an angle wraps), steps cbrt(machine epsilon) x max(1, |x_i|);
  // an analytic Jacobian is faster and exact, and the conformance kit checks
  // either against finite differences.
  virtual MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& pose,
                                       const SensorSetting& setting) const;

  // a - b in measurement space, with angle components wrapped to (-pi, pi].
  // Default: from the angle flags of the measurement space.
  virtual MeasurementVector residual(const MeasurementVector& a,
                                     const MeasurementVector& b) const;

  // Probability in [0, 1] that a pulse from a target at `x` is detected.
  // Default 1; RangeDetectionModel gives the standard parameters.
  virtual double detection_probability(const StateVector& x, const PlatformPose& pose,
                                       const SensorSetting& setting) const;

  // A noisy measurement of `x`, drawn with `rng` (for simulation). Default:
  // measure(x) + L n with L L' = R and n standard normal, angles wrapped.
  virtual MeasurementVector sample(const StateVector& x, const PlatformPose& pose,
                                   const SensorSetting& setting, RandomGenerator& rng) const;

  // Optional, for gradient-based planners: fills `out` with the linearisation
  // at (x, pose, setting) and its analytic derivatives with respect to the
  // platform's position, and returns true. The default returns false, and the
  // framework takes central differences instead (position_derivatives.hpp);
  // the conformance suite checks a sensor's own against them.
  virtual bool position_derivatives(const StateVector& x, const PlatformPose& pose, const SensorSetting& setting,
                                    LinearisationAtPose& out) const;

  // For a scalar measurement (measurement_dimension() == 1), the reward
  // kernel's input: at each of `states`, the detection probability, the
  // Jacobian row and the noise variance, into `out` (resized to
  // states.size()); a state where the geometry is degenerate gets detection
  // 0, a zero Jacobian and variance 1. Default: detection_probability,
  // jacobian and noise_covariance per state. A sensor may override it to
  // compute all three from one geometry computation per state; the
  // conformance kit checks an override against the default.
  virtual void linearise_scalar(std::span<const StateVector> states, const PlatformPose& pose,
                                const SensorSetting& setting, ScalarLinearisations& out) const;

  // Optional: a sensor whose measurement at `pose` with `setting` is exactly
  // a bearing from a point with target-independent noise (bearing_geometry.hpp)
  // returns that point and the noise std, and a component whose spread holds
  // the point is then updated exactly along the rays from it. Default: none
  // (the tracker linearises). The conformance kit checks a declaration
  // against measure() and noise_covariance().
  virtual std::optional<BearingGeometry> bearing_geometry(const PlatformPose& pose,
                                                          const SensorSetting& setting) const;

  // The pose and setting the defaults read the measurement space at: the
  // origin, at rest, and every setting at its declared default.
  static PlatformPose reference_pose();
  SensorSetting default_setting() const;
};

}  // namespace infosched
