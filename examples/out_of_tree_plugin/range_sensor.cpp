// Example out-of-tree sensor plugin `example_range`: the distance to the
// target, h(x) = ||p - rho|| (an active ranging sensor, say). It writes what
// every sensor must; SensorModel's defaults give the Jacobian (central
// differences), the residual, sampling and the dimension.
#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/sensing/detection_model.hpp"
#include "infosched/sensing/range_parameterisation.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace {
using namespace infosched;

double range(const StateVector& x, const PlatformPose& pose) {
  const double r = (position_of(x) - pose.position).norm();
  return r > 1e-3 ? r : throw DegenerateGeometryError("example_range: target at the sensor, or NaN");
}

const Parameter<double> kSigmaM = Parameter<double>("sigma_m", "m", "range noise std").defaults_to(10.0).greater_than(0.0);

class RangeSensor final : public SensorModel {
  double sigma_m_;
  RangeDetectionModel detection_;

 public:
  explicit RangeSensor(const ParameterSet& p) : sigma_m_(p[kSigmaM]), detection_(p) {}

  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    return MeasurementSpace{1, {{{false, 0.0, 50000.0}}}};  // bounded: its volume gives the clutter density
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose& pose, const SensorSetting&) const override {
    return MeasurementVector::Constant(1, range(x, pose));
  }
  MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&, const SensorSetting&) const override {
    return MeasurementMatrix::Constant(1, 1, sigma_m_ * sigma_m_);
  }
  double detection_probability(const StateVector& x, const PlatformPose& p, const SensorSetting&) const override {
    return detection_.at_range(range(x, p));  // the standard detection_probability, detection_half_range_m
  }
  // A ring of 36 components at the measured range; neighbouring arcs overlap
  // (tangential std 1.5 x that of a uniform spread over one arc).
  GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& pose, const SensorSetting&,
                                const BirthOptions& o) const override {
    if (!(z[0] > 0.0)) throw DegenerateGeometryError("example_range: non-positive range");
    GaussianMixture ring;
    for (int i = 0; i < 36; ++i) {
      const Vector2 u(std::cos(2.0 * kPi * i / 36), std::sin(2.0 * kPi * i / 36)),
          t = 1.5 * (2.0 * kPi * z[0] / 36) / std::sqrt(12.0) * Vector2(-u.y(), u.x());
      const Matrix2 cov = sigma_m_ * sigma_m_ * u * u.transpose() + t * t.transpose();
      ring.add(birth_component(1.0 / 36, pose.position + z[0] * u, cov, o.velocity_std_mps));
    }
    return ring;
  }
};

std::vector<PluginDescriptor> plugins() {
  ParameterSchema schema = RangeDetectionModel::parameters({kSigmaM});
  return {sensor_plugin<RangeSensor>("example_range", "0.2.0", "Example: range-only sensor", std::move(schema))};
}
}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
