// Sensor plugin `range_rate`: the rate at which the range to the target
// changes, h(x) = d . (v - v_rho) / |d| with d = p - rho (a Doppler or FDOA
// receiver). One range rate says nothing about where a target is, so it does
// not initiate tracks: it only updates tracks that a position sensor started.
// It measures the velocity directly, which a reward of the whole state values
// (renyi/kl `marginal` chooses what is scored).

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/sensing/detection_model.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace {

using namespace infosched;

const Parameter<double> kSigmaMps =
    Parameter<double>("sigma_mps", "m/s", "range-rate noise std").defaults_to(0.5).greater_than(0.0);
const Parameter<double> kMaxRateMps =
    Parameter<double>("max_rate_mps", "m/s", "largest range rate measured (bounds the clutter density)")
        .defaults_to(400.0)
        .greater_than(0.0);

class RangeRateSensor final : public SensorModel {
 public:
  explicit RangeRateSensor(const ParameterSet& p)
      : sigma_mps_(p[kSigmaMps]), max_rate_mps_(p[kMaxRateMps]), detection_(p) {}

  bool initiates_tracks() const override { return false; }

  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    return MeasurementSpace{1, {{{false, -max_rate_mps_, max_rate_mps_}}}};
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose& pose, const SensorSetting&) const override {
    const Geometry g = geometry(x, pose);
    return MeasurementVector::Constant(1, g.rate);
  }
  // dh/dp = (u - h d^) / r and dh/dv = d^, with u the relative velocity.
  MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& pose, const SensorSetting&) const override {
    const Geometry g = geometry(x, pose);
    const Vector2 dp = (g.relative_velocity - g.rate * g.direction) / g.range;
    MeasurementJacobian h(1, kStateDim);
    h(0, kX) = dp.x();
    h(0, kY) = dp.y();
    h(0, kVx) = g.direction.x();
    h(0, kVy) = g.direction.y();
    return h;
  }
  MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&, const SensorSetting&) const override {
    return MeasurementMatrix::Constant(1, 1, sigma_mps_ * sigma_mps_);
  }
  double detection_probability(const StateVector& x, const PlatformPose& pose, const SensorSetting&) const override {
    return detection_.at_range(geometry(x, pose).range);
  }

 private:
  struct Geometry {
    double range;
    Vector2 direction;          // unit, sensor to target
    Vector2 relative_velocity;  // target's minus platform's
    double rate;
  };
  static Geometry geometry(const StateVector& x, const PlatformPose& pose) {
    if (!x.allFinite() || !pose.position.allFinite() || !pose.velocity.allFinite()) {
      throw DegenerateGeometryError("range_rate: target state or platform pose is not finite");
    }
    const Vector2 d = position_of(x) - pose.position;
    const double r = d.norm();
    if (!(r > 1e-3)) throw DegenerateGeometryError("range_rate: target at the sensor");
    Geometry g{r, d / r, velocity_of(x) - pose.velocity, 0.0};
    g.rate = g.direction.dot(g.relative_velocity);
    return g;
  }
  double sigma_mps_;
  double max_rate_mps_;
  RangeDetectionModel detection_;
};

std::vector<PluginDescriptor> plugins() {
  ParameterSchema schema = RangeDetectionModel::parameters({kSigmaMps, kMaxRateMps});
  return {sensor_plugin<RangeRateSensor>("range_rate", "1.1.0",
                                         "Range rate (Doppler/FDOA); updates tracks, does not start them",
                                         std::move(schema))};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
