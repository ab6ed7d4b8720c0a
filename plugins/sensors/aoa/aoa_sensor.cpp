// Sensor plugin `aoa`: a passive bearings (angle-of-arrival) receiver,
//   h(x) = atan2(y - zeta, x - xi),  noise std sigma_phi,
// with range-parameterised birth along the bearing ray (SPEC sections 1-2).

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace {

using namespace infosched;

// Closer than this to the sensor a bearing is meaningless.
constexpr double kMinRangeM = 1e-3;

class AoaSensor final : public SensorModel {
 public:
  explicit AoaSensor(const ParameterSet& p)
      : sigma_rad_(deg_to_rad(p.real("sigma_deg"))),
        detection_probability_(p.real("detection_probability")),
        detection_half_range_m_(p.real("detection_half_range_m")) {}

  int measurement_dimension() const override { return 1; }
  std::span<const SettingSpec> settings() const override { return {}; }

  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    MeasurementSpace s;
    s.dimension = 1;
    s.components[0] = {true, -kPi, kPi};
    return s;
  }

  MeasurementVector measure(const StateVector& x, const PlatformPose& pose,
                            const SensorSetting&) const override {
    const Vector2 d = offset(x, pose);
    MeasurementVector z(1);
    z[0] = std::atan2(d.y(), d.x());
    return z;
  }

  MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& pose,
                               const SensorSetting&) const override {
    const Vector2 d = offset(x, pose);
    const double r2 = d.squaredNorm();
    MeasurementJacobian h = MeasurementJacobian::Zero(1, kStateDim);
    h(0, kX) = -d.y() / r2;
    h(0, kY) = d.x() / r2;
    return h;
  }

  MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&,
                                     const SensorSetting&) const override {
    return MeasurementMatrix::Constant(1, 1, sigma_rad_ * sigma_rad_);
  }

  MeasurementVector residual(const MeasurementVector& a, const MeasurementVector& b) const override {
    MeasurementVector r(1);
    r[0] = wrap_angle(a[0] - b[0]);
    return r;
  }

  double detection_probability(const StateVector& x, const PlatformPose& pose,
                               const SensorSetting&) const override {
    if (detection_half_range_m_ <= 0.0) return detection_probability_;
    const double ratio = offset(x, pose).norm() / detection_half_range_m_;
    return detection_probability_ * std::exp2(-ratio * ratio);
  }

  MeasurementVector sample(const StateVector& x, const PlatformPose& pose,
                           const SensorSetting& setting, RandomGenerator& rng) const override {
    MeasurementVector z = measure(x, pose, setting);
    z[0] = wrap_angle(z[0] + sigma_rad_ * standard_normal(rng));
    return z;
  }

  GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& pose,
                                const SensorSetting&, const BirthOptions& o) const override {
    const std::string invalid = o.validate();
    if (!invalid.empty()) throw ParameterError("aoa birth: " + invalid);
    if (z.size() != 1 || !std::isfinite(z[0])) {
      throw DegenerateGeometryError("aoa birth: the bearing is not a finite scalar");
    }
    // Geometrically spaced range intervals of equal coefficient of variation.
    const double n = o.components;
    const double rho = std::pow(o.max_range_m / o.min_range_m, 1.0 / n);
    const double cv = 2.0 * (rho - 1.0) / ((rho + 1.0) * std::sqrt(12.0));
    const Vector2 along(std::cos(z[0]), std::sin(z[0]));
    const Vector2 across(-along.y(), along.x());
    GaussianMixture mixture;
    for (int i = 1; i <= o.components; ++i) {
      const double r = 0.5 * o.min_range_m * (std::pow(rho, i) + std::pow(rho, i - 1));
      const double range_std = cv * r;
      const double cross_std = r * sigma_rad_;
      const Matrix2 position_cov = range_std * range_std * along * along.transpose() +
                                   cross_std * cross_std * across * across.transpose();
      GaussianComponent c;
      c.weight = 1.0 / n;
      const Vector2 p = pose.position + r * along;
      c.mean << p.x(), 0.0, p.y(), 0.0;
      c.covariance.setZero();
      c.covariance(kX, kX) = position_cov(0, 0);
      c.covariance(kX, kY) = c.covariance(kY, kX) = position_cov(0, 1);
      c.covariance(kY, kY) = position_cov(1, 1);
      c.covariance(kVx, kVx) = c.covariance(kVy, kVy) = o.velocity_std_mps * o.velocity_std_mps;
      mixture.add(c);
    }
    return mixture;
  }

 private:
  static Vector2 offset(const StateVector& x, const PlatformPose& pose) {
    if (!x.allFinite() || !pose.position.allFinite()) {
      throw DegenerateGeometryError("aoa: target state or sensor position is not finite");
    }
    const Vector2 d = position_of(x) - pose.position;
    if (d.norm() < kMinRangeM) {
      throw DegenerateGeometryError("aoa: bearing from the sensor's own position is undefined");
    }
    return d;
  }

  double sigma_rad_;
  double detection_probability_;
  double detection_half_range_m_;
};

std::vector<PluginDescriptor> plugins() {
  return {sensor_plugin<AoaSensor>(
      "aoa", "1.0.0", "Passive bearings (angle-of-arrival) receiver",
      {ParameterSpec::real("sigma_deg", "deg", "bearing noise standard deviation")
           .defaults_to(3.0)
           .greater_than(0.0)
           .less_than(180.0),
       ParameterSpec::real("detection_probability", "", "P_D of a pulse at close range")
           .defaults_to(1.0)
           .at_least(0.0)
           .at_most(1.0),
       ParameterSpec::real("detection_half_range_m", "m",
                           "range at which P_D has halved (P_D * 2^-(r/r_half)^2); 0: constant")
           .defaults_to(0.0)
           .at_least(0.0)})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
