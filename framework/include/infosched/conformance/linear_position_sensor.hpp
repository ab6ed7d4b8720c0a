#pragma once
// A linear-Gaussian sensor that measures a target's position with isotropic
// noise: the test double the reward conformance checks use, and a minimal
// example of the SensorModel interface.

#include "infosched/sensing/sensor_model.hpp"

namespace infosched::conformance {

class LinearPositionSensor final : public SensorModel {
 public:
  explicit LinearPositionSensor(double sigma_m, double detection_probability = 1.0);

  int measurement_dimension() const override { return 2; }
  std::span<const SettingSpec> settings() const override { return {}; }
  MeasurementSpace measurement_space(const PlatformPose& pose,
                                     const SensorSetting& setting) const override;
  MeasurementVector measure(const StateVector& x, const PlatformPose& pose,
                            const SensorSetting& setting) const override;
  MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& pose,
                               const SensorSetting& setting) const override;
  MeasurementMatrix noise_covariance(const StateVector& x, const PlatformPose& pose,
                                     const SensorSetting& setting) const override;
  MeasurementVector residual(const MeasurementVector& a, const MeasurementVector& b) const override;
  double detection_probability(const StateVector& x, const PlatformPose& pose,
                               const SensorSetting& setting) const override;
  MeasurementVector sample(const StateVector& x, const PlatformPose& pose,
                           const SensorSetting& setting, RandomGenerator& rng) const override;
  GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& pose,
                                const SensorSetting& setting,
                                const BirthOptions& options) const override;

 private:
  double sigma_m_;
  double detection_probability_;
};

}  // namespace infosched::conformance
