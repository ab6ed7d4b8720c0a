// Sensor plugin `aoa`: a passive bearings (angle-of-arrival) receiver,
//   h(x) = atan2(y - zeta, x - xi),  noise std sigma_phi,
// with range-parameterised birth along the bearing ray (paper §II–III).

#include <algorithm>
#include <cmath>
#include <limits>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/sensing/detection_model.hpp"
#include "infosched/sensing/range_parameterisation.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace {

using namespace infosched;

// Closer than this to the sensor a bearing is meaningless.
constexpr double kMinRangeM = 1e-3;
constexpr double kLargest = std::numeric_limits<double>::max();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const Parameter<double> kSigmaDeg =
    Parameter<double>("sigma_deg", "deg", "bearing noise standard deviation").defaults_to(3.0).greater_than(0.0).less_than(180.0);

class AoaSensor final : public SensorModel {
 public:
  explicit AoaSensor(const ParameterSet& p)
      : sigma_rad_(deg_to_rad(p[kSigmaDeg])),
        detection_(p) {}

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
    return detection_.at_range(offset(x, pose).norm());
  }

  // The reward kernel's input from one offset per state: P_D from its norm,
  // H = [-dy, 0, dx, 0] / r^2, R = sigma^2 (the values of the methods above).
  void linearise_scalar(std::span<const StateVector> states, const PlatformPose& pose, const SensorSetting&,
                        ScalarLinearisations& out) const override {
    const std::size_t n = states.size();
    out.resize(n);
    const double px = pose.position.x(), py = pose.position.y();
    const bool pose_finite = pose.position.allFinite();
    const double variance = sigma_rad_ * sigma_rad_;
    // Three passes, so that the first and the last vectorise: the ranges,
    // P_D at them, and the rest. The first two write into the velocity
    // columns of the Jacobian, which are zero for a bearing and are zeroed
    // last. Selects, not branches: the same bits as one loop over the
    // per-state methods.
    double *range = out.jacobian[kVx].data(), *detection = out.jacobian[kVy].data();
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i) {
      const StateVector& x = states[i];
      const double dx = x[kX] - px, dy = x[kY] - py;
      const bool finite = pose_finite & (std::abs(x[kX]) <= kLargest) & (std::abs(x[kVx]) <= kLargest) &
                          (std::abs(x[kY]) <= kLargest) & (std::abs(x[kVy]) <= kLargest);
      range[i] = finite ? std::sqrt(dx * dx + dy * dy) : kNaN;
    }
    detection_.at_ranges({range, n}, {detection, n});
    double *pd = out.detection.data(), *hx = out.jacobian[kX].data(), *hy = out.jacobian[kY].data(),
           *r = out.variance.data();
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i) {
      const StateVector& x = states[i];
      const double dx = x[kX] - px, dy = x[kY] - py, r2 = dx * dx + dy * dy;
      const double h_x = -dy / r2, h_y = dx / r2;
      // False for a NaN range. (r2 > 0 follows from the range; it is there
      // so the loads above are needed whatever `used` is, and the compiler
      // does not sink them behind a branch, which stops the vectorising.)
      const bool used = (range[i] >= kMinRangeM) & (detection[i] > 0.0) & (r2 > 0.0);
      pd[i] = used ? detection[i] : 0.0;
      hx[i] = used ? h_x : 0.0;
      hy[i] = used ? h_y : 0.0;
      r[i] = used ? variance : 1.0;
    }
    std::fill_n(range, n, 0.0);
    std::fill_n(detection, n, 0.0);
    out.position_only = true;
  }

  // H = [-dy, 0, dx, 0] / r^2 with d = target - sensor, so moving the
  // sensor by e changes d by -e.
  bool position_derivatives(const StateVector& x, const PlatformPose& pose, const SensorSetting& setting,
                            LinearisationAtPose& out) const override {
    const Vector2 d = offset(x, pose);
    const double r2 = d.squaredNorm(), r4 = r2 * r2, r = std::sqrt(r2);
    out.jacobian = jacobian(x, pose, setting);
    out.noise = noise_covariance(x, pose, setting);
    out.detection = detection_.at_range(r);
    const double cross = (d.x() * d.x() - d.y() * d.y()) / r4, twice = 2.0 * d.x() * d.y() / r4;
    for (auto& dh : out.d_jacobian) dh = MeasurementJacobian::Zero(1, kStateDim);
    out.d_jacobian[0](0, kX) = -twice;
    out.d_jacobian[0](0, kY) = cross;
    out.d_jacobian[1](0, kX) = cross;
    out.d_jacobian[1](0, kY) = twice;
    for (auto& dr : out.d_noise) dr = MeasurementMatrix::Zero(1, 1);
    const double dpd = detection_.derivative_at_range(r);
    out.d_detection = {-dpd * d.x() / r, -dpd * d.y() / r};
    return true;
  }

  // The bearing is measured from the platform's own position, with a
  // constant noise std.
  std::optional<BearingGeometry> bearing_geometry(const PlatformPose& pose, const SensorSetting&) const override {
    return BearingGeometry{pose.position, sigma_rad_};
  }

  MeasurementVector sample(const StateVector& x, const PlatformPose& pose,
                           const SensorSetting& setting, RandomGenerator& rng) const override {
    MeasurementVector z = measure(x, pose, setting);
    z[0] = wrap_angle(z[0] + sigma_rad_ * standard_normal(rng));
    return z;
  }

  GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& pose,
                                const SensorSetting&, const BirthOptions& o) const override {
    if (z.size() != 1 || !std::isfinite(z[0])) {
      throw DegenerateGeometryError("aoa birth: the bearing is not a finite scalar");
    }
    const auto ranges = range_parameterisation(o);
    const Vector2 along(std::cos(z[0]), std::sin(z[0]));
    const Vector2 across(-along.y(), along.x());
    GaussianMixture mixture;
    for (const auto& [r, range_std] : ranges) {
      const double cross_std = r * sigma_rad_;
      const Matrix2 position_cov = range_std * range_std * along * along.transpose() +
                                   cross_std * cross_std * across * across.transpose();
      mixture.add(birth_component(1.0 / static_cast<double>(ranges.size()),
                                  pose.position + r * along, position_cov, o.velocity_std_mps));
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
  RangeDetectionModel detection_;
};

std::vector<PluginDescriptor> plugins() {
  ParameterSchema schema = RangeDetectionModel::parameters({kSigmaDeg});
  return {sensor_plugin<AoaSensor>("aoa", "1.1.0", "Passive bearings (angle-of-arrival) receiver",
                                   std::move(schema))};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
