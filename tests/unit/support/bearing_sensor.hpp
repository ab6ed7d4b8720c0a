#pragma once
// Test double: a bearings sensor at the platform's position (an independent
// copy of the AOA model: atan2 of the relative position, wrapped residuals,
// P_D given), for tests that must not depend on the plugin they check.

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/math/random.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched::test {

class BearingSensor final : public SensorModel {
 public:
  // `declares_geometry`: it says it is a bearing (SensorModel::bearing_geometry).
  explicit BearingSensor(double sigma_rad, double detection_probability = 1.0, bool declares_geometry = false)
      : sigma_(sigma_rad), detection_probability_(detection_probability), declares_geometry_(declares_geometry) {}
  std::optional<BearingGeometry> bearing_geometry(const PlatformPose& pose, const SensorSetting&) const override {
    if (!declares_geometry_) return std::nullopt;
    return BearingGeometry{pose.position, sigma_};
  }
  int measurement_dimension() const override { return 1; }
  std::span<const SettingSpec> settings() const override { return {}; }
  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    MeasurementSpace s;
    s.components[0] = {true, -M_PI, M_PI};
    return s;
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose& pose, const SensorSetting&) const override {
    const double dx = x[kX] - pose.position.x(), dy = x[kY] - pose.position.y();
    if (std::hypot(dx, dy) < 1e-9) throw DegenerateGeometryError("at the sensor");
    MeasurementVector z(1);
    z[0] = std::atan2(dy, dx);
    return z;
  }
  MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& pose, const SensorSetting&) const override {
    const double dx = x[kX] - pose.position.x(), dy = x[kY] - pose.position.y(), r2 = dx * dx + dy * dy;
    if (std::hypot(dx, dy) < 1e-9) throw DegenerateGeometryError("at the sensor");
    MeasurementJacobian j = MeasurementJacobian::Zero(1, kStateDim);
    j(0, kX) = -dy / r2;
    j(0, kY) = dx / r2;
    return j;
  }
  MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&, const SensorSetting&) const override {
    return MeasurementMatrix::Constant(1, 1, sigma_ * sigma_);
  }
  MeasurementVector residual(const MeasurementVector& a, const MeasurementVector& b) const override {
    MeasurementVector d(1);
    d[0] = wrap_angle(a[0] - b[0]);
    return d;
  }
  double detection_probability(const StateVector&, const PlatformPose&, const SensorSetting&) const override {
    return detection_probability_;
  }
  MeasurementVector sample(const StateVector& x, const PlatformPose& pose, const SensorSetting& s,
                           RandomGenerator& rng) const override {
    MeasurementVector z = measure(x, pose, s);
    z[0] = wrap_angle(z[0] + sigma_ * standard_normal(rng));
    return z;
  }
  GaussianMixture birth_density(const MeasurementVector&, const PlatformPose&, const SensorSetting&,
                                const BirthOptions&) const override {
    throw DegenerateGeometryError("not used here");
  }

 private:
  double sigma_;
  double detection_probability_;
  bool declares_geometry_;
};

}  // namespace infosched::test
