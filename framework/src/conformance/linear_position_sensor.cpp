#include "infosched/conformance/linear_position_sensor.hpp"

#include <cmath>

#include "infosched/errors.hpp"

namespace infosched::conformance {

LinearPositionSensor::LinearPositionSensor(double sigma_m, double detection_probability)
    : sigma_m_(sigma_m), detection_probability_(detection_probability) {
  if (!(sigma_m_ > 0.0)) throw ParameterError("LinearPositionSensor: sigma_m must be > 0");
}

MeasurementSpace LinearPositionSensor::measurement_space(const PlatformPose& pose,
                                                         const SensorSetting&) const {
  MeasurementSpace s;
  s.dimension = 2;
  s.components[0] = {false, pose.position.x() - 1e4, pose.position.x() + 1e4};
  s.components[1] = {false, pose.position.y() - 1e4, pose.position.y() + 1e4};
  return s;
}

MeasurementVector LinearPositionSensor::measure(const StateVector& x, const PlatformPose&,
                                                const SensorSetting&) const {
  if (!x.allFinite()) throw DegenerateGeometryError("LinearPositionSensor: non-finite state");
  return position_of(x);
}

MeasurementJacobian LinearPositionSensor::jacobian(const StateVector&, const PlatformPose&,
                                                   const SensorSetting&) const {
  MeasurementJacobian h = MeasurementJacobian::Zero(2, kStateDim);
  h(0, kX) = 1.0;
  h(1, kY) = 1.0;
  return h;
}

MeasurementMatrix LinearPositionSensor::noise_covariance(const StateVector&, const PlatformPose&,
                                                         const SensorSetting&) const {
  return MeasurementMatrix::Identity(2, 2) * (sigma_m_ * sigma_m_);
}

MeasurementVector LinearPositionSensor::residual(const MeasurementVector& a,
                                                 const MeasurementVector& b) const {
  return a - b;
}

double LinearPositionSensor::detection_probability(const StateVector&, const PlatformPose&,
                                                   const SensorSetting&) const {
  return detection_probability_;
}

MeasurementVector LinearPositionSensor::sample(const StateVector& x, const PlatformPose& pose,
                                               const SensorSetting& setting,
                                               RandomGenerator& rng) const {
  MeasurementVector z = measure(x, pose, setting);
  z[0] += sigma_m_ * standard_normal(rng);
  z[1] += sigma_m_ * standard_normal(rng);
  return z;
}

GaussianMixture LinearPositionSensor::birth_density(const MeasurementVector& z,
                                                    const PlatformPose&, const SensorSetting&,
                                                    const BirthOptions& options) const {
  GaussianComponent c;
  c.mean << z[0], 0.0, z[1], 0.0;
  c.covariance.setZero();
  c.covariance(kX, kX) = c.covariance(kY, kY) = sigma_m_ * sigma_m_;
  c.covariance(kVx, kVx) = c.covariance(kVy, kVy) =
      options.velocity_std_mps * options.velocity_std_mps;
  return GaussianMixture({c});
}

}  // namespace infosched::conformance
