// Example out-of-tree sensor plugin `example_range`: measures the distance to
// the target (for instance an active ranging sensor), h(x) = ||p - rho||.
// Its birth density is a ring of components around the sensor.

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace {

using namespace infosched;

class RangeSensor final : public SensorModel {
 public:
  explicit RangeSensor(const ParameterSet& p)
      : sigma_m_(p.real("sigma_m")), ring_components_(static_cast<int>(p.integer("ring_components"))) {}

  int measurement_dimension() const override { return 1; }
  std::span<const SettingSpec> settings() const override { return {}; }

  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    MeasurementSpace s;
    s.components[0] = {false, 0.0, 50000.0};
    return s;
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose& pose,
                            const SensorSetting&) const override {
    MeasurementVector z(1);
    z[0] = offset(x, pose).norm();
    return z;
  }
  MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& pose,
                               const SensorSetting&) const override {
    const Vector2 d = offset(x, pose);
    MeasurementJacobian h = MeasurementJacobian::Zero(1, kStateDim);
    h(0, kX) = d.x() / d.norm();
    h(0, kY) = d.y() / d.norm();
    return h;
  }
  MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&,
                                     const SensorSetting&) const override {
    return MeasurementMatrix::Constant(1, 1, sigma_m_ * sigma_m_);
  }
  MeasurementVector residual(const MeasurementVector& a, const MeasurementVector& b) const override {
    return a - b;
  }
  double detection_probability(const StateVector&, const PlatformPose&,
                               const SensorSetting&) const override {
    return 1.0;
  }
  MeasurementVector sample(const StateVector& x, const PlatformPose& pose, const SensorSetting& s,
                           RandomGenerator& rng) const override {
    MeasurementVector z = measure(x, pose, s);
    z[0] += sigma_m_ * standard_normal(rng);
    return z;
  }
  GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& pose,
                                const SensorSetting&, const BirthOptions& o) const override {
    if (!(z[0] > 0.0)) throw DegenerateGeometryError("example_range: non-positive range");
    GaussianMixture ring;
    // Tangential std of a uniform spread over one arc, widened a little so
    // neighbouring components overlap.
    const double arc = 2.0 * kPi * z[0] / ring_components_;
    const double tangential_std = 1.5 * arc / std::sqrt(12.0);
    for (int i = 0; i < ring_components_; ++i) {
      const double angle = 2.0 * kPi * i / ring_components_;
      const Vector2 u(std::cos(angle), std::sin(angle)), t(-u.y(), u.x());
      const Matrix2 cov = sigma_m_ * sigma_m_ * u * u.transpose() +
                          tangential_std * tangential_std * t * t.transpose();
      GaussianComponent c;
      c.weight = 1.0 / ring_components_;
      c.mean << pose.position.x() + z[0] * u.x(), 0.0, pose.position.y() + z[0] * u.y(), 0.0;
      c.covariance.setZero();
      c.covariance(kX, kX) = cov(0, 0);
      c.covariance(kX, kY) = c.covariance(kY, kX) = cov(0, 1);
      c.covariance(kY, kY) = cov(1, 1);
      c.covariance(kVx, kVx) = c.covariance(kVy, kVy) = o.velocity_std_mps * o.velocity_std_mps;
      ring.add(c);
    }
    return ring;
  }

 private:
  static Vector2 offset(const StateVector& x, const PlatformPose& pose) {
    if (!x.allFinite()) throw DegenerateGeometryError("example_range: non-finite state");
    const Vector2 d = position_of(x) - pose.position;
    if (d.norm() < 1e-3) throw DegenerateGeometryError("example_range: target at the sensor");
    return d;
  }
  double sigma_m_;
  int ring_components_;
};

std::vector<PluginDescriptor> plugins() {
  return {sensor_plugin<RangeSensor>(
      "example_range", "0.1.0", "Example out-of-tree plugin: range-only sensor",
      {ParameterSpec::real("sigma_m", "m", "range noise standard deviation")
           .defaults_to(10.0)
           .greater_than(0.0),
       ParameterSpec::integer("ring_components", "", "components of the birth ring")
           .defaults_to(std::int64_t{36})
           .at_least(4)})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
