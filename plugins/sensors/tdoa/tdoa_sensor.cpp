// Sensor plugin `tdoa`: a compound time-difference-of-arrival receiver. Two
// sub-sensors at rho +- r [cos phi, sin phi] (separation 2r, orientation phi,
// the per-measurement setting `orientation_deg`) measure
//   h(x) = (||p - rho_1|| - ||p - rho_2||) / c,  noise std sigma_dt.
// Birth places range-parameterised components along both arms of the
// hyperbola branch that matches the measurement (paper §II–III).

#include <array>
#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/sensing/detection_model.hpp"
#include "infosched/sensing/range_parameterisation.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace {

using namespace infosched;

constexpr double kMinRangeM = 1e-3;

const Parameter<double> kSigmaNs =
    Parameter<double>("sigma_ns", "ns", "time-difference noise standard deviation").defaults_to(6.0).greater_than(0.0);
const Parameter<double> kHalfSeparationM =
    Parameter<double>("r_m", "m", "half-separation r of the two sub-sensors").defaults_to(50.0).greater_than(0.0);
const Parameter<double> kSpeedOfLightMps =
    Parameter<double>("speed_of_light_mps", "m/s", "propagation speed c").defaults_to(299792458.0).greater_than(0.0);

class TdoaSensor final : public SensorModel {
 public:
  explicit TdoaSensor(const ParameterSet& p)
      : sigma_s_(p[kSigmaNs] * 1e-9),
        half_separation_m_(p[kHalfSeparationM]),
        speed_of_light_mps_(p[kSpeedOfLightMps]),
        detection_(p) {
    settings_[0] = SettingSpec{"orientation_deg", "deg", 0.0, 180.0, 0.0,
                               "baseline orientation phi, counter-clockwise from the x axis"};
  }

  int measurement_dimension() const override { return 1; }
  std::span<const SettingSpec> settings() const override { return settings_; }

  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    MeasurementSpace s;
    const double max_s = 2.0 * half_separation_m_ / speed_of_light_mps_;
    s.components[0] = {false, -max_s, max_s};
    return s;
  }

  MeasurementVector measure(const StateVector& x, const PlatformPose& pose,
                            const SensorSetting& setting) const override {
    const Geometry g = geometry(x, pose, setting);
    MeasurementVector z(1);
    z[0] = (g.d1.norm() - g.d2.norm()) / speed_of_light_mps_;
    return z;
  }

  MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& pose,
                               const SensorSetting& setting) const override {
    const Geometry g = geometry(x, pose, setting);
    const Vector2 grad = (g.d1 / g.d1.norm() - g.d2 / g.d2.norm()) / speed_of_light_mps_;
    MeasurementJacobian h = MeasurementJacobian::Zero(1, kStateDim);
    h(0, kX) = grad.x();
    h(0, kY) = grad.y();
    return h;
  }

  MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&,
                                     const SensorSetting&) const override {
    return MeasurementMatrix::Constant(1, 1, sigma_s_ * sigma_s_);
  }

  MeasurementVector residual(const MeasurementVector& a, const MeasurementVector& b) const override {
    return a - b;
  }

  double detection_probability(const StateVector& x, const PlatformPose& pose,
                               const SensorSetting& setting) const override {
    const Geometry g = geometry(x, pose, setting);
    return detection_.at_range(0.5 * (g.d1 + g.d2).norm());
  }

  // The reward kernel's input from one geometry per state, with the
  // sub-sensor positions found once per call (the values of the methods
  // above, to the bit).
  void linearise_scalar(std::span<const StateVector> states, const PlatformPose& pose, const SensorSetting& setting,
                        ScalarLinearisations& out) const override {
    out.resize(states.size());
    const bool finite = pose.position.allFinite() && (setting.size() == 0 || std::isfinite(setting[0]));
    const Vector2 axis = finite ? baseline_axis(setting) : Vector2::Zero();
    const Vector2 first = pose.position + half_separation_m_ * axis, second = pose.position - half_separation_m_ * axis;
    const double variance = sigma_s_ * sigma_s_;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const StateVector& x = states[i];
      double pd = 0.0;
      Vector2 grad = Vector2::Zero();
      if (finite && x.allFinite()) {
        const Vector2 p = position_of(x);
        const Vector2 d1 = p - first, d2 = p - second;
        const double n1 = d1.norm(), n2 = d2.norm();
        if (n1 >= kMinRangeM && n2 >= kMinRangeM) {
          pd = detection_.at_range(0.5 * (d1 + d2).norm());
          grad = (d1 / n1 - d2 / n2) / speed_of_light_mps_;
        }
      }
      const bool used = pd > 0.0;
      out.detection[i] = used ? pd : 0.0;
      out.jacobian[kX][i] = used ? grad.x() : 0.0;
      out.jacobian[kVx][i] = 0.0;
      out.jacobian[kY][i] = used ? grad.y() : 0.0;
      out.jacobian[kVy][i] = 0.0;
      out.variance[i] = used ? variance : 1.0;
    }
    out.position_only = true;
  }

  // H's position part is (u1 - u2) / c with u = d / |d| the unit vectors
  // from the sub-sensors; moving the platform by e moves both sub-sensors by
  // e, and du/de = -(I - u u') / |d|.
  bool position_derivatives(const StateVector& x, const PlatformPose& pose, const SensorSetting& setting,
                            LinearisationAtPose& out) const override {
    const Geometry g = geometry(x, pose, setting);
    out.jacobian = jacobian(x, pose, setting);
    out.noise = noise_covariance(x, pose, setting);
    const Vector2 centre_offset = 0.5 * (g.d1 + g.d2);
    const double range = centre_offset.norm();
    out.detection = detection_.at_range(range);
    const double n1 = g.d1.norm(), n2 = g.d2.norm();
    const Vector2 u1 = g.d1 / n1, u2 = g.d2 / n2;
    const Matrix2 grad = -((Matrix2::Identity() - u1 * u1.transpose()) / n1 -
                           (Matrix2::Identity() - u2 * u2.transpose()) / n2) /
                         speed_of_light_mps_;
    const double dpd = range > 0.0 ? detection_.derivative_at_range(range) / range : 0.0;
    for (int axis = 0; axis < 2; ++axis) {
      const auto a = static_cast<std::size_t>(axis);
      out.d_jacobian[a] = MeasurementJacobian::Zero(1, kStateDim);
      out.d_jacobian[a](0, kX) = grad(0, axis);
      out.d_jacobian[a](0, kY) = grad(1, axis);
      out.d_noise[a] = MeasurementMatrix::Zero(1, 1);
      out.d_detection[a] = -dpd * centre_offset[axis];
    }
    return true;
  }

  MeasurementVector sample(const StateVector& x, const PlatformPose& pose,
                           const SensorSetting& setting, RandomGenerator& rng) const override {
    MeasurementVector z = measure(x, pose, setting);
    z[0] += sigma_s_ * standard_normal(rng);
    return z;
  }

  GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& pose,
                                const SensorSetting& setting,
                                const BirthOptions& o) const override {
    if (z.size() != 1 || !std::isfinite(z[0])) {
      throw DegenerateGeometryError("tdoa birth: the time difference is not a finite scalar");
    }
    const double r = half_separation_m_;
    // Path difference d = ||p - rho_1|| - ||p - rho_2||; a hyperbola with foci
    // at +-r on the baseline and semi-axes |a| = |d| / 2, b^2 = r^2 - a^2.
    const double a = 0.5 * z[0] * speed_of_light_mps_;
    if (!(std::abs(a) < r)) {
      throw DegenerateGeometryError(
          "tdoa birth: a path difference of " + std::to_string(2 * a) +
          " m is impossible for a baseline of " + std::to_string(2 * r) +
          " m (target on the baseline extension, or noise pushed it past the limit)");
    }
    const double b = std::sqrt(r * r - a * a);
    const Vector2 axis = baseline_axis(setting);
    const Vector2 normal(-axis.y(), axis.x());
    const auto ranges = range_parameterisation(o);
    const double weight = 1.0 / (2.0 * static_cast<double>(ranges.size()));
    GaussianMixture mixture;
    for (const auto& [range, range_std] : ranges) {
      if (range < std::abs(a)) continue;
      // Points of the branch at distance `range` from the centre:
      // sinh^2 t = (range^2 - a^2) / r^2, x' = -a cosh t (closer to rho_2 when d > 0).
      const double sh = std::sqrt((range * range - a * a) / (r * r));
      const double ch = std::sqrt(1.0 + sh * sh);
      for (double arm : {1.0, -1.0}) {
        const Vector2 local(-a * ch, arm * b * sh);
        const Vector2 p = pose.position + local.x() * axis + local.y() * normal;
        // Across the curve the spread follows the timing noise through the
        // gradient of the path difference; along it, the range spacing.
        const Vector2 d1 = p - (pose.position + r * axis), d2 = p - (pose.position - r * axis);
        const Vector2 grad = d1 / d1.norm() - d2 / d2.norm();
        const double grad_norm = std::max(grad.norm(), 1e-6);
        const Vector2 across = grad / grad_norm;
        const Vector2 along(-across.y(), across.x());
        const double across_std =
            std::min(speed_of_light_mps_ * sigma_s_ / grad_norm, 10.0 * range_std + range);
        const Matrix2 cov = range_std * range_std * along * along.transpose() +
                            across_std * across_std * across * across.transpose();
        mixture.add(birth_component(weight, p, cov, o.velocity_std_mps));
      }
    }
    if (mixture.empty()) {
      throw DegenerateGeometryError("tdoa birth: no birth range lies on the hyperbola branch");
    }
    mixture.normalise();
    return mixture;
  }

 private:
  struct Geometry {
    Vector2 d1;  // target minus sub-sensor 1
    Vector2 d2;  // target minus sub-sensor 2
  };

  static Vector2 baseline_axis(const SensorSetting& setting) {
    const double phi = deg_to_rad(setting.size() > 0 ? setting[0] : 0.0);
    return {std::cos(phi), std::sin(phi)};
  }

  Geometry geometry(const StateVector& x, const PlatformPose& pose,
                    const SensorSetting& setting) const {
    if (!x.allFinite() || !pose.position.allFinite() ||
        (setting.size() > 0 && !std::isfinite(setting[0]))) {
      throw DegenerateGeometryError("tdoa: target state, sensor position or orientation is not finite");
    }
    const Vector2 axis = baseline_axis(setting);
    const Vector2 p = position_of(x);
    Geometry g{p - (pose.position + half_separation_m_ * axis),
               p - (pose.position - half_separation_m_ * axis)};
    if (g.d1.norm() < kMinRangeM || g.d2.norm() < kMinRangeM) {
      throw DegenerateGeometryError("tdoa: target at a sub-sensor position");
    }
    return g;
  }

  double sigma_s_;
  double half_separation_m_;
  double speed_of_light_mps_;
  RangeDetectionModel detection_;
  std::array<SettingSpec, 1> settings_;
};

std::vector<PluginDescriptor> plugins() {
  ParameterSchema schema = RangeDetectionModel::parameters({kSigmaNs, kHalfSeparationM, kSpeedOfLightMps});
  return {sensor_plugin<TdoaSensor>("tdoa", "1.1.0",
                                    "Compound TDOA receiver: two sub-sensors, settable orientation",
                                    std::move(schema))};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
