// The defaults of SensorModel: everything a sensor need not write, built on
// the four methods it must (measurement_space, measure, noise_covariance,
// birth_density).

#include <cmath>
#include <limits>
#include <string>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/math/spd.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

PlatformPose SensorModel::reference_pose() { return PlatformPose{}; }

SensorSetting SensorModel::default_setting() const {
  SensorSetting s;
  for (const SettingSpec& spec : settings()) s.push_back(spec.default_value);
  return s;
}

bool SensorModel::initiates_tracks() const { return true; }

GaussianMixture SensorModel::birth_density(const MeasurementVector&, const PlatformPose&, const SensorSetting&,
                                           const BirthOptions&) const {
  throw TrackInitiationError("this sensor does not start tracks (SensorModel::initiates_tracks)");
}

int SensorModel::measurement_dimension() const {
  return measurement_space(reference_pose(), default_setting()).dimension;
}

std::span<const SettingSpec> SensorModel::settings() const { return {}; }

MeasurementVector SensorModel::residual(const MeasurementVector& a, const MeasurementVector& b) const {
  const MeasurementSpace space = measurement_space(reference_pose(), default_setting());
  MeasurementVector d = a - b;
  for (int i = 0; i < d.size() && i < space.dimension; ++i) {
    if (space.components[static_cast<std::size_t>(i)].is_angle) d[i] = wrap_angle(d[i]);
  }
  return d;
}

double SensorModel::detection_probability(const StateVector&, const PlatformPose&, const SensorSetting&) const {
  return 1.0;
}

MeasurementJacobian SensorModel::jacobian(const StateVector& x, const PlatformPose& pose,
                                          const SensorSetting& setting) const {
  // Central differences: truncation error ~ h^2 h''' and rounding ~ eps |h| / step
  // balance at a step of cbrt(eps) in relative terms.
  const double relative_step = std::cbrt(std::numeric_limits<double>::epsilon());
  const MeasurementVector z = measure(x, pose, setting);
  MeasurementJacobian jac(z.size(), kStateDim);
  for (int j = 0; j < kStateDim; ++j) {
    const double step = relative_step * std::max(1.0, std::abs(x[j]));
    StateVector plus = x, minus = x;
    plus[j] += step;
    minus[j] -= step;
    jac.col(j) = residual(measure(plus, pose, setting), measure(minus, pose, setting)) / (plus[j] - minus[j]);
  }
  if (!jac.allFinite()) throw DegenerateGeometryError("numerical Jacobian is not finite");
  return jac;
}

MeasurementVector SensorModel::sample(const StateVector& x, const PlatformPose& pose, const SensorSetting& setting,
                                      RandomGenerator& rng) const {
  const MeasurementVector z = measure(x, pose, setting);
  const auto llt = checked_cholesky(noise_covariance(x, pose, setting), "measurement noise");
  MeasurementVector n(z.size());
  for (int i = 0; i < n.size(); ++i) n[i] = standard_normal(rng);
  const MeasurementVector noisy = z + llt.matrixL() * n;
  // z + (noisy - z), wrapped: angle components land in (-pi, pi].
  const MeasurementVector zero = MeasurementVector::Zero(z.size());
  return residual(noisy, zero);
}

void SensorModel::linearise_scalar(std::span<const StateVector> states, const PlatformPose& pose,
                                   const SensorSetting& setting, ScalarLinearisations& out) const {
  if (measurement_dimension() != 1) {
    throw ParameterError("linearise_scalar: the sensor's measurement has " + std::to_string(measurement_dimension()) +
                         " components, not 1");
  }
  out.resize(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    double pd = 0.0;
    MeasurementJacobian h = MeasurementJacobian::Zero(1, kStateDim);
    double variance = 1.0;
    try {
      pd = detection_probability(states[i], pose, setting);
      if (pd > 0.0) {
        h = jacobian(states[i], pose, setting);
        variance = noise_covariance(states[i], pose, setting)(0, 0);
      }
    } catch (const DegenerateGeometryError&) {
      pd = 0.0;
    }
    if (!(pd > 0.0)) {  // degenerate, undetectable or NaN: contributes nothing
      pd = 0.0;
      h.setZero();
      variance = 1.0;
    }
    out.detection[i] = pd;
    for (int k = 0; k < kStateDim; ++k) out.jacobian[static_cast<std::size_t>(k)][i] = h(0, k);
    out.variance[i] = variance;
  }
}

}  // namespace infosched
