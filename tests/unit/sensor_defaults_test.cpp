// SensorModel's defaults: a sensor that writes only measurement_space,
// measure, noise_covariance and birth_density passes the whole conformance
// kit, its default Jacobian matches the analytic one, and a sensor that does
// not initiate tracks (a range rate) is checked for it and never starts one
// in the tracker; the built-in sensors' batch linearisation is their
// per-state one.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "infosched/conformance/checks.hpp"
#include "infosched/conformance/load_plugin.hpp"
#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/sensing/range_parameterisation.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace infosched {
namespace {

Vector2 offset_of(const StateVector& x, const PlatformPose& pose) {
  const Vector2 d = position_of(x) - pose.position;
  if (!x.allFinite() || !(d.norm() > 1e-6)) throw DegenerateGeometryError("test sensor: target at the sensor");
  return d;
}

// A bearing sensor written as a minimal plugin: four methods.
class MinimalBearing : public SensorModel {
 public:
  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    MeasurementSpace s;
    s.components[0] = {true, -kPi, kPi};
    return s;
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose& pose, const SensorSetting&) const override {
    const Vector2 d = offset_of(x, pose);
    return MeasurementVector::Constant(1, std::atan2(d.y(), d.x()));
  }
  MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&, const SensorSetting&) const override {
    return MeasurementMatrix::Constant(1, 1, sigma_ * sigma_);
  }
  GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& pose, const SensorSetting&,
                                const BirthOptions& o) const override {
    const Vector2 along(std::cos(z[0]), std::sin(z[0])), across(-along.y(), along.x());
    const auto ranges = range_parameterisation(o);
    GaussianMixture m;
    for (const auto& [r, r_std] : ranges) {
      const Matrix2 cov = r_std * r_std * along * along.transpose() +
                          (r * sigma_) * (r * sigma_) * across * across.transpose();
      m.add(birth_component(1.0 / static_cast<double>(ranges.size()), pose.position + r * along, cov,
                            o.velocity_std_mps));
    }
    return m;
  }
  double sigma_ = deg_to_rad(1.0);
};

// The minimal bearing declaring its bearing geometry: honest with the
// defaults, or from a receiver `offset` off its position, or with a noise
// std `std_factor` times its own.
class DeclaringBearing final : public MinimalBearing {
 public:
  explicit DeclaringBearing(Vector2 offset = Vector2::Zero(), double std_factor = 1.0)
      : offset_(std::move(offset)), std_factor_(std_factor) {}
  std::optional<BearingGeometry> bearing_geometry(const PlatformPose& pose, const SensorSetting&) const override {
    return BearingGeometry{pose.position + offset_, std_factor_ * sigma_};
  }
  Vector2 offset_;
  double std_factor_;
};

// A range-rate (Doppler) receiver: one range rate says nothing about where a
// target is, so it does not initiate tracks and writes no birth density.
class RangeRate : public SensorModel {
 public:
  bool initiates_tracks() const override { return false; }
  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    MeasurementSpace s;
    s.components[0] = {false, -400.0, 400.0};
    return s;
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose& pose, const SensorSetting&) const override {
    const Vector2 d = offset_of(x, pose);
    const Vector2 v(x[kVx] - pose.velocity.x(), x[kVy] - pose.velocity.y());
    return MeasurementVector::Constant(1, d.dot(v) / d.norm());
  }
  MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&, const SensorSetting&) const override {
    return MeasurementMatrix::Constant(1, 1, 0.5 * 0.5);
  }
};

// The same, but it claims not to initiate tracks and still returns a density.
class RangeRateWithBirth final : public RangeRate {
 public:
  GaussianMixture birth_density(const MeasurementVector&, const PlatformPose& pose, const SensorSetting&,
                                const BirthOptions& o) const override {
    GaussianMixture m;
    m.add(birth_component(1.0, pose.position, Matrix2::Identity() * 1e6, o.velocity_std_mps));
    return m;
  }
};

// A range rate that claims to be a bearing.
class RangeRateClaimingABearing final : public RangeRate {
 public:
  std::optional<BearingGeometry> bearing_geometry(const PlatformPose& pose, const SensorSetting&) const override {
    return BearingGeometry{pose.position, 0.5};
  }
};

// A range rate whose batch linearisation claims to be of position alone.
class RangeRateClaimingPositionOnly final : public RangeRate {
 public:
  void linearise_scalar(std::span<const StateVector> states, const PlatformPose& pose, const SensorSetting& setting,
                        ScalarLinearisations& out) const override {
    SensorModel::linearise_scalar(states, pose, setting, out);
    out.position_only = true;
  }
};

// A position fix: a measurement of two components.
class PositionFix final : public SensorModel {
 public:
  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    MeasurementSpace s;
    s.dimension = 2;
    s.components[0] = s.components[1] = {false, -1e5, 1e5};
    return s;
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose&, const SensorSetting&) const override {
    return position_of(x);
  }
  MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&, const SensorSetting&) const override {
    return MeasurementMatrix::Identity(2, 2);
  }
};

// Bearing and range out to 800 m, whose birth is one Gaussian at the
// measured position; it refuses a measurement beyond its reach.
class ShortRangeFix final : public SensorModel {
 public:
  static constexpr double kReachM = 800.0, kSigmaRad = 0.01, kSigmaM = 2.0;
  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    return MeasurementSpace{2, {{{true, -kPi, kPi}, {false, 0.0, kReachM}}}};
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose& pose, const SensorSetting&) const override {
    const Vector2 d = offset_of(x, pose);
    return Vector2(std::atan2(d.y(), d.x()), d.norm());
  }
  MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&, const SensorSetting&) const override {
    return Vector2(kSigmaRad * kSigmaRad, kSigmaM * kSigmaM).asDiagonal();
  }
  GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& pose, const SensorSetting&,
                                const BirthOptions& o) const override {
    if (!(z[1] > 0.0 && z[1] <= kReachM)) throw DegenerateGeometryError("short-range fix: beyond its reach");
    const Vector2 along(std::cos(z[0]), std::sin(z[0])), across(-along.y(), along.x());
    const Matrix2 cov = kSigmaM * kSigmaM * along * along.transpose() +
                        (z[1] * kSigmaRad) * (z[1] * kSigmaRad) * across * across.transpose();
    GaussianMixture m;
    m.add(birth_component(1.0, pose.position + z[1] * along, cov, o.velocity_std_mps));
    return m;
  }
};

TEST(SensorDefaults, TheBirthCheckDrawsTargetsWhereTheSensorMeasures) {
  // The check's targets lie at 200 m - 10 km: without keeping to the
  // declared space a quarter of them would be within reach, too few to judge.
  const conformance::CheckResult r = conformance::check_sensor_birth(ShortRangeFix{});
  EXPECT_TRUE(r.passed) << r.detail;
  EXPECT_NE(r.detail.find("of 200 geometries"), std::string::npos) << r.detail;
  EXPECT_NE(r.detail.find("outside the measurement space not drawn"), std::string::npos) << r.detail;
  // A reach the check's ranges never come to: the failure says why.
  conformance::SensorCheckOptions far;
  far.birth.min_range_m = 1000.0;
  const conformance::CheckResult none = conformance::check_sensor_birth(ShortRangeFix{}, far);
  EXPECT_FALSE(none.passed);
  EXPECT_NE(none.detail.find("fell outside the declared measurement space"), std::string::npos) << none.detail;
}

TEST(SensorDefaults, TheScalarLinearisationIsDetectionJacobianAndNoisePerState) {
  const MinimalBearing sensor;
  StateVector away, at_sensor = StateVector::Zero();
  away << 300.0, 1.0, -400.0, 2.0;
  const std::vector<StateVector> states{away, at_sensor};
  ScalarLinearisations out;
  sensor.linearise_scalar(states, PlatformPose{}, SensorSetting{}, out);
  ASSERT_EQ(out.size(), 2u);
  const MeasurementJacobian h = sensor.jacobian(away, PlatformPose{}, SensorSetting{});
  EXPECT_EQ(out.detection[0], 1.0);
  for (int k = 0; k < kStateDim; ++k) EXPECT_EQ(out.jacobian[static_cast<std::size_t>(k)][0], h(0, k));
  EXPECT_EQ(out.variance[0], sensor.sigma_ * sensor.sigma_);
  // At the sensor the bearing is undefined: it contributes nothing.
  EXPECT_EQ(out.detection[1], 0.0);
  for (int k = 0; k < kStateDim; ++k) EXPECT_EQ(out.jacobian[static_cast<std::size_t>(k)][1], 0.0);
  EXPECT_EQ(out.variance[1], 1.0);
  // Only a scalar measurement has one.
  try {
    PositionFix().linearise_scalar(states, PlatformPose{}, SensorSetting{}, out);
    FAIL() << "a 2-D sensor was linearised as a scalar one";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("has 2 components, not 1"), std::string::npos) << e.what();
  }
}

TEST(SensorDefaults, AMinimalSensorPassesTheConformanceKit) {
  const MinimalBearing sensor;
  EXPECT_EQ(sensor.measurement_dimension(), 1);
  EXPECT_TRUE(sensor.settings().empty());
  EXPECT_TRUE(sensor.initiates_tracks());
  for (const auto& r : conformance::check_sensor(sensor)) EXPECT_TRUE(r.passed) << r.name << ": " << r.detail;
}

TEST(SensorDefaults, TheNumericJacobianMatchesTheAnalyticOne) {
  const MinimalBearing sensor;
  PlatformPose pose;
  pose.position = Vector2(100.0, -50.0);
  // Bearings within a step of +-pi: the difference must go through the
  // wrapped residual.
  for (const StateVector& x : {StateVector{3100, 5, 900, -2}, StateVector{-2900, 0, -50.0001, 1},
                               StateVector{-2900, 0, -49.9999, 1}}) {
    const Vector2 d = position_of(x) - pose.position;
    const double r2 = d.squaredNorm();
    const MeasurementJacobian h = sensor.jacobian(x, pose, {});
    // d atan2(dy, dx) = (-dy, dx) / r^2; central differences with a step of
    // cbrt(eps) |x| err by about (step / r)^2 relative.
    const double tolerance = 1e-8 / std::sqrt(r2);
    EXPECT_NEAR(h(0, kX), -d.y() / r2, tolerance);
    EXPECT_NEAR(h(0, kY), d.x() / r2, tolerance);
    EXPECT_NEAR(h(0, kVx), 0.0, 1e-12);
    EXPECT_NEAR(h(0, kVy), 0.0, 1e-12);
  }
}

TEST(SensorDefaults, TheNumericJacobianMatchesTheBuiltInSensorsAnalyticOnes) {
  // SensorModel::jacobian called on aoa and tdoa themselves: the default
  // central differences of their measure() against their own analytic H.
  const std::filesystem::path dir = INFOSCHED_BUILTIN_PLUGIN_DIR;
  auto rng = make_keyed_generator(12);
  for (const std::string name : {"aoa", "tdoa"}) {
    const auto sensor = conformance::load_sensor_plugin(dir / ("infosched_sensor_" + name + ".so"), name);
    const SensorSetting setting = sensor->default_setting();
    int compared = 0;
    for (int k = 0; k < 200; ++k) {
      PlatformPose pose;
      pose.position = Vector2(4000.0 * uniform01(rng) - 2000.0, 4000.0 * uniform01(rng) - 2000.0);
      const StateVector x{4000.0 * uniform01(rng) - 2000.0, 20.0 * standard_normal(rng),
                          4000.0 * uniform01(rng) - 2000.0, 20.0 * standard_normal(rng)};
      if ((position_of(x) - pose.position).norm() < 200.0) continue;
      MeasurementJacobian analytic, numeric;
      try {
        analytic = sensor->jacobian(x, pose, setting);
        numeric = sensor->SensorModel::jacobian(x, pose, setting);
      } catch (const DegenerateGeometryError&) {
        continue;  // e.g. a TDOA on its baseline's extension
      }
      ++compared;
      // Central differences at a relative step of cbrt(eps): relative error
      // about 1e-10 at these ranges; 1e-6 of the row's size leaves margin.
      for (int i = 0; i < analytic.rows(); ++i) {
        const double scale = analytic.row(i).norm();
        EXPECT_LT((numeric.row(i) - analytic.row(i)).norm(), 1e-6 * scale) << name << " geometry " << k;
      }
    }
    EXPECT_GT(compared, 150) << name;
  }
}

TEST(SensorDefaults, TheBuiltInSensorsBatchLinearisationIsTheirPerStateOne) {
  // aoa's and tdoa's own linearise_scalar (the reward kernel's input, in
  // vectorised passes) against SensorModel's default over their per-state
  // methods, on a batch long enough for the vector loops' bodies and with
  // the states the passes must leave out: at the sensor, within a millimetre
  // of it, NaN, infinite velocity (for TDOA the platform's position is
  // between its two receivers, not degenerate). With P_D constant and falling with range.
  const std::filesystem::path dir = INFOSCHED_BUILTIN_PLUGIN_DIR;
  auto rng = make_keyed_generator(13);
  const std::vector<std::pair<std::string, std::map<std::string, ParameterValue>>> cases{
      {"aoa", {}},
      {"aoa", {{"detection_probability", 0.8}, {"detection_half_range_m", 3000.0}}},
      {"tdoa", {}},
      {"tdoa", {{"detection_probability", 0.8}, {"detection_half_range_m", 3000.0}}}};
  for (const auto& [name, parameters] : cases) {
    const auto sensor = conformance::load_sensor_plugin(dir / ("infosched_sensor_" + name + ".so"), name, parameters);
    const SensorSetting setting = sensor->default_setting();
    PlatformPose pose;
    pose.position = Vector2(300.0, -200.0);
    std::vector<StateVector> states;
    for (int k = 0; k < 37; ++k) {
      states.push_back(StateVector{8000.0 * uniform01(rng) - 4000.0, 20.0 * standard_normal(rng),
                                   8000.0 * uniform01(rng) - 4000.0, 20.0 * standard_normal(rng)});
    }
    states[3][kX] = pose.position.x();
    states[3][kY] = pose.position.y();                                  // at the platform
    states[8] << pose.position.x() + 4e-4, 1.0, pose.position.y(), 0.0;  // within a millimetre
    states[13][kX] = std::numeric_limits<double>::quiet_NaN();
    states[21][kVy] = std::numeric_limits<double>::infinity();
    ScalarLinearisations own, reference;
    sensor->linearise_scalar(states, pose, setting, own);
    sensor->SensorModel::linearise_scalar(states, pose, setting, reference);
    ASSERT_EQ(own.size(), states.size()) << name;
    int used = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      EXPECT_NEAR(own.detection[i], reference.detection[i], 1e-15) << name << " state " << i;
      EXPECT_NEAR(own.variance[i], reference.variance[i], 1e-15 * reference.variance[i]) << name << " state " << i;
      for (std::size_t c = 0; c < kStateDim; ++c) {
        const double expected = reference.jacobian[c][i];
        EXPECT_NEAR(own.jacobian[c][i], expected, 1e-14 * std::abs(expected)) << name << " state " << i << " column " << c;
      }
      used += reference.detection[i] > 0.0;
    }
    for (const std::size_t left_out : {13, 21}) EXPECT_EQ(own.detection[left_out], 0.0) << name << " state " << left_out;
    if (name == "aoa") {
      EXPECT_EQ(own.detection[3], 0.0);  // a bearing from the sensor itself (TDOA: between its two)
    }
    EXPECT_GT(used, 30) << name;
  }
}

TEST(SensorDefaults, ABatchLinearisationThatWronglyClaimsPositionOnlyFailsTheKit) {
  // The kernel reads only the position block of a covariance for such a
  // sensor, so the claim must hold: the kit looks at the velocity columns.
  const conformance::CheckResult honest = conformance::check_sensor_scalar_linearisation(RangeRate(), {});
  EXPECT_TRUE(honest.passed) << honest.detail;
  const conformance::CheckResult r =
      conformance::check_sensor_scalar_linearisation(RangeRateClaimingPositionOnly(), {});
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.detail.find("position_only"), std::string::npos) << r.detail;
}

TEST(SensorDefaults, ADeclaredBearingGeometryIsCheckedAgainstTheMeasurement) {
  // None declared by default; the honest declaration passes, and each lie
  // fails the check naming what it got wrong.
  const conformance::CheckResult none = conformance::check_sensor_bearing_geometry(MinimalBearing(), {});
  EXPECT_TRUE(none.passed) << none.detail;
  EXPECT_NE(none.detail.find("no bearing geometry"), std::string::npos) << none.detail;
  EXPECT_FALSE(MinimalBearing().bearing_geometry(SensorModel::reference_pose(), SensorSetting{}).has_value());
  const conformance::CheckResult honest = conformance::check_sensor_bearing_geometry(DeclaringBearing(), {});
  EXPECT_TRUE(honest.passed) << honest.detail;
  // A receiver 5 m off: at 200 m and more the bearing differs by up to 1.4 degrees.
  const conformance::CheckResult moved = conformance::check_sensor_bearing_geometry(DeclaringBearing({5.0, 0.0}), {});
  EXPECT_FALSE(moved.passed);
  EXPECT_NE(moved.detail.find("differs from the bearing"), std::string::npos) << moved.detail;
  const conformance::CheckResult noisier =
      conformance::check_sensor_bearing_geometry(DeclaringBearing(Vector2::Zero(), 1.001), {});
  EXPECT_FALSE(noisier.passed);
  EXPECT_NE(noisier.detail.find("variance"), std::string::npos) << noisier.detail;
  const conformance::CheckResult no_angle = conformance::check_sensor_bearing_geometry(RangeRateClaimingABearing(), {});
  EXPECT_FALSE(no_angle.passed);
  EXPECT_NE(no_angle.detail.find("not one angle"), std::string::npos) << no_angle.detail;
  // And the whole kit runs the check.
  bool ran = false;
  for (const auto& r : conformance::check_sensor(DeclaringBearing({5.0, 0.0}), {})) {
    if (r.name == "bearing_geometry_matches_measurement") ran = !r.passed;
  }
  EXPECT_TRUE(ran);
}

TEST(SensorDefaults, TheBuiltInBearingSensorDeclaresItsGeometryAndTdoaDoesNot) {
  // aoa measures from its own position with sigma_deg; a time difference is
  // no bearing.
  const std::filesystem::path dir = INFOSCHED_BUILTIN_PLUGIN_DIR;
  const auto aoa = conformance::load_sensor_plugin(dir / "infosched_sensor_aoa.so", "aoa", {{"sigma_deg", 2.0}});
  PlatformPose pose;
  pose.position = Vector2(300.0, -40.0);
  const auto declared = aoa->bearing_geometry(pose, aoa->default_setting());
  ASSERT_TRUE(declared.has_value());
  EXPECT_EQ(declared->receiver, pose.position);
  EXPECT_NEAR(declared->noise_std_rad, deg_to_rad(2.0), 1e-15);
  const auto tdoa = conformance::load_sensor_plugin(dir / "infosched_sensor_tdoa.so", "tdoa");
  EXPECT_FALSE(tdoa->bearing_geometry(pose, tdoa->default_setting()).has_value());
}

TEST(SensorDefaults, ResidualAndSampleWrapAngles) {
  const MinimalBearing sensor;
  MeasurementVector a(1), b(1);
  a << 3.1;
  b << -3.1;
  EXPECT_NEAR(sensor.residual(a, b)[0], 6.2 - 2 * kPi, 1e-12);
  const RangeRate doppler;
  EXPECT_NEAR(doppler.residual(a, b)[0], 6.2, 1e-12);  // not an angle: no wrap
  auto rng = make_keyed_generator(3);
  PlatformPose pose;
  const StateVector west{-1000, 0, 0.0, 0};  // bearing pi: half the draws wrap
  for (int i = 0; i < 1000; ++i) {
    const double z = sensor.sample(west, pose, {}, rng)[0];
    ASSERT_GT(z, -kPi);
    ASSERT_LE(z, kPi);
  }
}

TEST(SensorDefaults, ASensorThatDoesNotInitiateTracksIsCheckedForIt) {
  const RangeRate doppler;
  EXPECT_THROW(doppler.birth_density(MeasurementVector::Zero(1), {}, {}, BirthOptions{}), TrackInitiationError);
  for (const auto& r : conformance::check_sensor(doppler)) EXPECT_TRUE(r.passed) << r.name << ": " << r.detail;
  const conformance::CheckResult claims = conformance::check_sensor_birth(RangeRateWithBirth{});
  EXPECT_FALSE(claims.passed);
  EXPECT_NE(claims.detail.find("initiates_tracks() is false"), std::string::npos) << claims.detail;
}

TEST(SensorDefaults, ASensorThatInitiatesTracksMustWriteABirthDensity) {
  class NoBirth final : public RangeRate {
    bool initiates_tracks() const override { return true; }
  };
  const conformance::CheckResult r = conformance::check_sensor_birth(NoBirth{});
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.detail.find("birth_density is not written"), std::string::npos) << r.detail;
}

TEST(SensorDefaults, TheTrackerStartsNoTrackFromASensorThatDoesNotInitiateThem) {
  TrackerOptions options;
  options.model.birth_rate_hz = 0.01;
  const RangeRateWithBirth doppler;  // even one that would return a density
  const MinimalBearing bearing;
  const auto feed = [&](const SensorModel& sensor, MultiBernoulliMixtureTracker& tracker) {
    PlatformPose pose;
    const StateVector x{2000, -10, 1500, 5};
    auto rng = make_keyed_generator(9);
    for (int k = 1; k <= 10; ++k) {
      pose.time_s = k;
      Measurement m;
      m.time_s = k;
      m.pose = pose;
      m.value = sensor.sample(x, pose, {}, rng);
      tracker.update(m, sensor, 0.1);
    }
  };
  MultiBernoulliMixtureTracker from_doppler(options);
  feed(doppler, from_doppler);
  for (const auto& h : from_doppler.hypotheses()) EXPECT_TRUE(h.tracks.empty());
  MultiBernoulliMixtureTracker from_bearings(options);  // the control: bearings do start one
  feed(bearing, from_bearings);
  EXPECT_FALSE(from_bearings.estimates(10.0).empty());
}

}  // namespace
}  // namespace infosched
