#pragma once
// The contract every sensor-model plugin must meet, as checks over random
// geometries with a fixed seed. False-alarm rates of the statistical checks are
// stated per check; with the fixed seed the outcome is deterministic.

#include <cstdint>

#include "infosched/conformance/check_result.hpp"
#include "infosched/sensing/birth_options.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched::conformance {

struct SensorCheckOptions {
  std::uint64_t seed = 20261213;
  int geometries = 200;       // random (state, pose, setting) cases per check
  int samples = 4000;         // noisy draws per geometry in the sampling check
  int sampling_geometries = 5;
  // Relative tolerance of the Jacobian against central differences, per row.
  double jacobian_tolerance = 1e-5;
  BirthOptions birth{8, 100.0, 20000.0, 30.0};
  // The birth density must cover the truth in at least this share of cases.
  double birth_coverage = 0.95;
  // ... and say where it is: its components' mean 1-sigma position area at
  // most this share of the annulus [min_range_m, max_range_m].
  double birth_max_area_share = 0.02;
};

// Analytic Jacobian vs central finite differences of measure(): no geometry
// may differ by more than 1e-2 (relative, per row), and at most 2% by more than
// jacobian_tolerance (rounding near singular geometry).
CheckResult check_sensor_jacobian(const SensorModel& sensor, const SensorCheckOptions& o = {});
// A sensor's own position_derivatives() (if it offers them) agree with
// central differences of jacobian(), noise_covariance() and
// detection_probability() in the platform position, the same way: none off by
// more than 1e-2 (relative to the derivative's scale), at most 2% beyond
// jacobian_tolerance. Passes (saying so) for a sensor that offers none.
CheckResult check_sensor_position_derivatives(const SensorModel& sensor, const SensorCheckOptions& o = {});
// residual(z, z) = 0, angle components wrapped to (-pi, pi] (also across +-pi),
// linear components antisymmetric.
CheckResult check_sensor_residual(const SensorModel& sensor, const SensorCheckOptions& o = {});
// R symmetric positive definite with the declared dimension; P_D in [0, 1].
CheckResult check_sensor_noise_and_detection(const SensorModel& sensor,
                                             const SensorCheckOptions& o = {});
// Sample mean and variance of noisy measurements match h(x) and R: mean
// residual by a chi-square test, each variance by a normal approximation of
// the chi-square, each at a false-alarm rate of 1e-4 per geometry.
CheckResult check_sensor_sampling(const SensorModel& sensor, const SensorCheckOptions& o = {});
// The birth density from a noisy measurement of a target at a range inside
// [2 r_min, r_max / 2] has a component whose 99.9% position ellipse holds the
// truth, in at least birth_coverage of the geometries; weights are normalised,
// covariances SPD, and the components' mean 1-sigma area at most
// birth_max_area_share of the annulus (a birth diffuse enough covers anything).
CheckResult check_sensor_birth(const SensorModel& sensor, const SensorCheckOptions& o = {});
// Degenerate geometry (target at the sensor, NaN state) is reported as
// DegenerateGeometryError, not returned as NaN; a finite value there must be
// the measurement's limit (within 1 mm it changes as the Jacobian says).
CheckResult check_sensor_degenerate_geometry(const SensorModel& sensor,
                                             const SensorCheckOptions& o = {});

// For a scalar measurement, linearise_scalar() (the reward kernel's input)
// agrees with the default built on detection_probability(), jacobian() and
// noise_covariance(), on batches holding a random state, a state at the
// sensor (degenerate: detection 0, zero Jacobian, variance 1) and a state
// 100 m off: detection and variance to 1e-12, the Jacobian to 1e-9 of its
// row's scale. Passes (saying so) for a measurement of two components.
CheckResult check_sensor_scalar_linearisation(const SensorModel& sensor, const SensorCheckOptions& o = {});

// A declared bearing_geometry() is what the sensor measures: one angle
// component, a finite receiver and a positive noise std, and at random
// geometries (each at the geometry's target and at one up to 1.5 km away)
// measure() the bearing from the receiver to 1e-9 rad and noise_covariance()
// the declared variance to 1e-12 (relative). Passes (saying so) for a sensor
// that declares none.
CheckResult check_sensor_bearing_geometry(const SensorModel& sensor, const SensorCheckOptions& o = {});

// All of the above.
CheckReport check_sensor(const SensorModel& sensor, const SensorCheckOptions& o = {});

}  // namespace infosched::conformance
