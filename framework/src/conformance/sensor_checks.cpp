#include "infosched/conformance/checks.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "conformance/geometry_sampler.hpp"
#include "infosched/errors.hpp"
#include "infosched/math/spd.hpp"
#include "infosched/sensing/position_derivatives.hpp"

namespace infosched::conformance {

using detail::Geometry;
using detail::random_geometry;

namespace {
std::string describe(const Geometry& g) {
  std::ostringstream s;
  s << "state [" << g.state.transpose() << "], sensor at [" << g.pose.position.transpose()
    << "]";
  if (g.setting.size() > 0) {
    s << ", setting [";
    for (int i = 0; i < g.setting.size(); ++i) s << (i ? ", " : "") << g.setting[i];
    s << "]";
  }
  return s.str();
}
}  // namespace

namespace {

// The verdict of a derivative check over random geometries: no geometry may
// be clearly wrong (checked by the caller), and at most 2% may miss the tight
// tolerance (rounding near singular geometry).
struct DerivativeTally {
  int tested = 0;
  int above_tolerance = 0;
  double worst = 0.0;
  std::string worst_case;

  void add(double err, double tolerance, const std::string& where) {
    ++tested;
    if (err > tolerance) {
      ++above_tolerance;
      if (worst_case.empty()) worst_case = where;
    }
    worst = std::max(worst, err);
  }

  CheckResult verdict(const std::string& name, int geometries, double tolerance) const {
    if (tested < geometries / 2) {
      return CheckResult::fail(name, "only " + std::to_string(tested) + " of " + std::to_string(geometries) +
                                         " random geometries could be evaluated");
    }
    std::ostringstream s;
    s << tested << " geometries, worst relative error " << worst << ", " << above_tolerance << " above " << tolerance;
    if (above_tolerance > tested / 50) {
      return CheckResult::fail(name, s.str() + " (more than 2% of the geometries), e.g. at " + worst_case);
    }
    return CheckResult::pass(name, s.str());
  }
};

}  // namespace

CheckResult check_sensor_jacobian(const SensorModel& sensor, const SensorCheckOptions& o) {
  const std::string name = "jacobian_matches_finite_differences";
  auto rng = make_keyed_generator(o.seed, 1);
  const int d = sensor.measurement_dimension();
  // Near singular geometry (a TDOA target on the baseline extension, where the
  // gradient vanishes) rounding in h swamps the differences: a few such cases
  // may miss the tight tolerance, but none may be far off, as a wrong Jacobian is.
  constexpr double kClearlyWrong = 1e-2;
  DerivativeTally tally;
  for (int k = 0; k < o.geometries; ++k) {
    const Geometry g = random_geometry(sensor, rng, 200.0, 20000.0);
    MeasurementJacobian analytic;
    MeasurementJacobian numeric(d, kStateDim);
    try {
      analytic = sensor.jacobian(g.state, g.pose, g.setting);
      for (int j = 0; j < kStateDim; ++j) {
        const double h = 1e-3 * std::max(1.0, std::abs(g.state[j])) * 1e-2;
        StateVector plus = g.state, minus = g.state;
        plus[j] += h;
        minus[j] -= h;
        const MeasurementVector diff = sensor.residual(sensor.measure(plus, g.pose, g.setting),
                                                       sensor.measure(minus, g.pose, g.setting));
        numeric.col(j) = diff / (2.0 * h);
      }
    } catch (const DegenerateGeometryError&) {
      continue;
    }
    if (analytic.rows() != d || analytic.cols() != kStateDim) {
      return CheckResult::fail(name, "jacobian() returned " + std::to_string(analytic.rows()) +
                                         "x" + std::to_string(analytic.cols()) + ", expected " +
                                         std::to_string(d) + "x4");
    }
    double geometry_err = 0.0;
    for (int r = 0; r < d; ++r) {
      const double scale = numeric.row(r).norm();
      const double err = (analytic.row(r) - numeric.row(r)).norm() / std::max(scale, 1e-300);
      if (!std::isfinite(err) || err > kClearlyWrong) {
        std::ostringstream s;
        s << "row " << r << " differs from central differences by " << err
          << " (relative) at " << describe(g) << ": analytic [" << analytic.row(r)
          << "], numeric [" << numeric.row(r) << "]";
        return CheckResult::fail(name, s.str());
      }
      geometry_err = std::max(geometry_err, err);
    }
    tally.add(geometry_err, o.jacobian_tolerance, describe(g));
  }
  return tally.verdict(name, o.geometries, o.jacobian_tolerance);
}

CheckResult check_sensor_position_derivatives(const SensorModel& sensor, const SensorCheckOptions& o) {
  const std::string name = "position_derivatives_match_finite_differences";
  auto rng = make_keyed_generator(o.seed, 7);
  constexpr double kClearlyWrong = 1e-2;
  DerivativeTally tally;
  for (int k = 0; k < o.geometries; ++k) {
    const Geometry g = random_geometry(sensor, rng, 200.0, 20000.0);
    LinearisationAtPose analytic;
    LinearisationAtPose numeric;
    try {
      if (!sensor.position_derivatives(g.state, g.pose, g.setting, analytic)) {
        return CheckResult::pass(name, "the sensor offers no analytic position derivatives (planners take central "
                                       "differences)");
      }
      numeric = numeric_position_derivatives(sensor, g.state, g.pose, g.setting);
    } catch (const DegenerateGeometryError&) {
      continue;
    }
    // Each derivative relative to the scale of its value's change over the
    // range (a derivative of exactly zero is compared absolutely to that scale).
    const double range = std::max(1.0, (position_of(g.state) - g.pose.position).norm());
    auto relative = [&](double a, double n, double value_scale) {
      const double scale = std::max({std::abs(n), std::abs(a), value_scale / range, 1e-300});
      return std::abs(a - n) / scale;
    };
    double err = 0.0;
    std::string what;
    auto track = [&](double e, const std::string& label) {
      if (!(e <= err)) {
        err = std::isfinite(e) ? e : std::numeric_limits<double>::infinity();
        what = label;
      }
    };
    if (analytic.jacobian.rows() != numeric.jacobian.rows() || analytic.noise.rows() != numeric.noise.rows()) {
      return CheckResult::fail(name, "position_derivatives() filled a linearisation of another size than jacobian() "
                                     "and noise_covariance() give");
    }
    for (int axis = 0; axis < 2; ++axis) {
      const auto a = static_cast<std::size_t>(axis);
      const std::string xy = axis == 0 ? "x" : "y";
      if (analytic.d_jacobian[a].rows() != numeric.d_jacobian[a].rows() ||
          analytic.d_noise[a].rows() != numeric.d_noise[a].rows()) {
        return CheckResult::fail(name, "d/d" + xy + " of the Jacobian or noise has the wrong size");
      }
      const double h_scale = numeric.jacobian.norm();
      for (int r = 0; r < numeric.jacobian.rows(); ++r) {
        const double row_scale = std::max(numeric.d_jacobian[a].row(r).norm(), analytic.d_jacobian[a].row(r).norm());
        const double e = (analytic.d_jacobian[a].row(r) - numeric.d_jacobian[a].row(r)).norm() /
                         std::max({row_scale, h_scale / range, 1e-300});
        track(e, "dH/d" + xy + " row " + std::to_string(r));
      }
      const double r_scale = numeric.noise.norm();
      track((analytic.d_noise[a] - numeric.d_noise[a]).norm() /
                std::max({numeric.d_noise[a].norm(), r_scale / range, 1e-300}),
            "dR/d" + xy);
      track(relative(analytic.d_detection[a], numeric.d_detection[a], numeric.detection), "dP_D/d" + xy);
    }
    track((analytic.jacobian - numeric.jacobian).norm() / std::max(numeric.jacobian.norm(), 1e-300), "H itself");
    if (err > kClearlyWrong) {
      std::ostringstream s;
      s << what << " differs from central differences by " << err << " (relative) at " << describe(g);
      return CheckResult::fail(name, s.str());
    }
    tally.add(err, o.jacobian_tolerance, describe(g));
  }
  return tally.verdict(name, o.geometries, o.jacobian_tolerance);
}

CheckResult check_sensor_residual(const SensorModel& sensor, const SensorCheckOptions& o) {
  const std::string name = "residual_wraps_angles";
  auto rng = make_keyed_generator(o.seed, 2);
  const int d = sensor.measurement_dimension();
  for (int k = 0; k < o.geometries; ++k) {
    const Geometry g = random_geometry(sensor, rng, 200.0, 20000.0);
    MeasurementVector z;
    try {
      z = sensor.measure(g.state, g.pose, g.setting);
    } catch (const DegenerateGeometryError&) {
      continue;
    }
    if (z.size() != d) {
      return CheckResult::fail(name, "measure() returned " + std::to_string(z.size()) +
                                         " components, measurement_dimension() says " +
                                         std::to_string(d));
    }
    const MeasurementVector zero = sensor.residual(z, z);
    if (zero.size() != d || zero.cwiseAbs().maxCoeff() > 1e-12 * (1.0 + z.cwiseAbs().maxCoeff())) {
      return CheckResult::fail(name, "residual(z, z) is not zero at " + describe(g));
    }
    const MeasurementSpace space = sensor.measurement_space(g.pose, g.setting);
    for (int i = 0; i < d; ++i) {
      const auto& c = space.components[i];
      if (!c.is_angle) {
        MeasurementVector a = z, b = z;
        b[i] += 0.1 * (std::abs(z[i]) + 1e-9);
        const double ab = sensor.residual(a, b)[i], ba = sensor.residual(b, a)[i];
        if (std::abs(ab + ba) > 1e-12 * (std::abs(ab) + 1e-300)) {
          return CheckResult::fail(name, "residual of linear component " + std::to_string(i) +
                                             " is not antisymmetric");
        }
        continue;
      }
      MeasurementVector a = z, b = z;
      a[i] = kPi - 0.1;
      b[i] = -kPi + 0.1;
      const double across = sensor.residual(a, b)[i];
      if (std::abs(across - (-0.2)) > 1e-9) {
        return CheckResult::fail(name, "angle component " + std::to_string(i) +
                                           ": residual(pi - 0.1, -pi + 0.1) = " +
                                           std::to_string(across) + ", expected -0.2 (wrapped)");
      }
      a[i] = 3.0;
      b[i] = -3.0;
      const double r = sensor.residual(a, b)[i];
      if (!(r > -kPi && r <= kPi)) {
        return CheckResult::fail(name, "angle residual " + std::to_string(r) +
                                           " is outside (-pi, pi]");
      }
    }
  }
  return CheckResult::pass(name);
}

CheckResult check_sensor_noise_and_detection(const SensorModel& sensor,
                                             const SensorCheckOptions& o) {
  const std::string name = "noise_spd_and_detection_probability";
  auto rng = make_keyed_generator(o.seed, 3);
  const int d = sensor.measurement_dimension();
  if (d < 1 || d > kMaxMeasurementDim) {
    return CheckResult::fail(name, "measurement_dimension() = " + std::to_string(d) +
                                       ", must be 1 or 2");
  }
  for (int k = 0; k < o.geometries; ++k) {
    const Geometry g = random_geometry(sensor, rng, 200.0, 20000.0);
    try {
      const MeasurementMatrix r = sensor.noise_covariance(g.state, g.pose, g.setting);
      if (r.rows() != d || r.cols() != d) {
        return CheckResult::fail(name, "noise_covariance() has the wrong size");
      }
      if (!is_symmetric_positive_definite(r, 1e-12)) {
        return CheckResult::fail(name, "noise covariance is not symmetric positive definite at " +
                                           describe(g));
      }
      const double pd = sensor.detection_probability(g.state, g.pose, g.setting);
      if (!(pd >= 0.0 && pd <= 1.0)) {
        return CheckResult::fail(name, "detection probability " + std::to_string(pd) +
                                           " is outside [0, 1] at " + describe(g));
      }
    } catch (const DegenerateGeometryError&) {
      continue;
    }
  }
  return CheckResult::pass(name);
}

CheckResult check_sensor_sampling(const SensorModel& sensor, const SensorCheckOptions& o) {
  const std::string name = "sampling_matches_noise_model";
  auto rng = make_keyed_generator(o.seed, 4);
  const int d = sensor.measurement_dimension();
  // chi-square quantiles at 1 - 1e-4 for 1 and 2 degrees of freedom.
  const double mean_threshold = d == 1 ? 15.137 : 18.421;
  const double variance_z_threshold = 3.891;  // two-sided normal, 1e-4
  std::ostringstream summary;
  for (int k = 0; k < o.sampling_geometries; ++k) {
    const Geometry g = random_geometry(sensor, rng, 500.0, 10000.0);
    MeasurementVector truth;
    MeasurementMatrix r;
    try {
      truth = sensor.measure(g.state, g.pose, g.setting);
      r = sensor.noise_covariance(g.state, g.pose, g.setting);
    } catch (const DegenerateGeometryError&) {
      continue;
    }
    MeasurementVector mean = MeasurementVector::Zero(d);
    MeasurementMatrix scatter = MeasurementMatrix::Zero(d, d);
    std::vector<MeasurementVector> residuals;
    residuals.reserve(o.samples);
    for (int s = 0; s < o.samples; ++s) {
      residuals.push_back(sensor.residual(sensor.sample(g.state, g.pose, g.setting, rng), truth));
      mean += residuals.back();
    }
    mean /= o.samples;
    for (const auto& e : residuals) scatter += (e - mean) * (e - mean).transpose();
    scatter /= (o.samples - 1);
    const double n = o.samples;
    const double mean_stat = n * mean.dot(r.llt().solve(mean));
    if (!(mean_stat < mean_threshold)) {
      std::ostringstream s;
      s << "sample mean of the residuals is biased: n m' R^-1 m = " << mean_stat
        << " exceeds the chi-square(" << d << ") 1e-4 quantile " << mean_threshold << " at "
        << describe(g);
      return CheckResult::fail(name, s.str());
    }
    for (int i = 0; i < d; ++i) {
      const double ratio = scatter(i, i) / r(i, i);
      const double z = (ratio - 1.0) / std::sqrt(2.0 / (n - 1.0));
      if (!(std::abs(z) < variance_z_threshold)) {
        std::ostringstream s;
        s << "sample variance of component " << i << " is " << ratio
          << " times the declared noise variance (z = " << z << ") at " << describe(g);
        return CheckResult::fail(name, s.str());
      }
    }
    summary << (k ? ", " : "") << mean_stat;
  }
  return CheckResult::pass(name, "mean statistics: " + summary.str());
}

namespace {
// Whether the target's noiseless measurement lies in the sensor's declared
// space (its bounded components; angles always do): a birth is asked of
// what the sensor can measure. A geometry the sensor cannot measure at all
// counts as inside, for the caller to skip.
bool measurable(const SensorModel& sensor, const Geometry& g) {
  const MeasurementSpace space = sensor.measurement_space(g.pose, g.setting);
  MeasurementVector z;
  try {
    z = sensor.measure(g.state, g.pose, g.setting);
  } catch (const DegenerateGeometryError&) {
    return true;
  }
  for (int i = 0; i < space.dimension && i < z.size(); ++i) {
    const auto& c = space.components[static_cast<std::size_t>(i)];
    if (!c.is_angle && !(z[i] >= c.min && z[i] <= c.max)) return false;
  }
  return true;
}

// A sensor that says it starts no track must refuse every measurement.
CheckResult check_refuses_births(const SensorModel& sensor, const SensorCheckOptions& o, const std::string& name,
                                 RandomGenerator& rng) {
  for (int k = 0; k < o.geometries; ++k) {
    const Geometry g = random_geometry(sensor, rng, 2.0 * o.birth.min_range_m, 0.5 * o.birth.max_range_m);
    try {
      const MeasurementVector z = sensor.sample(g.state, g.pose, g.setting, rng);
      sensor.birth_density(z, g.pose, g.setting, o.birth);
    } catch (const DegenerateGeometryError&) {
      continue;
    }
    return CheckResult::fail(name, "initiates_tracks() is false, yet birth_density returned a density at " +
                                       describe(g) + " (the tracker would never use it: remove it, or return "
                                       "true from initiates_tracks())");
  }
  return CheckResult::pass(name, "does not initiate tracks; birth_density refused all " +
                                     std::to_string(o.geometries) + " geometries");
}
}  // namespace

CheckResult check_sensor_birth(const SensorModel& sensor, const SensorCheckOptions& o) {
  const std::string name = "birth_density_covers_truth";
  auto rng = make_keyed_generator(o.seed, 5);
  const std::string invalid = o.birth.validate();
  if (!invalid.empty()) return CheckResult::fail(name, "bad check options: " + invalid);
  int covered = 0, tested = 0;
  std::string first_miss;
  // A birth must also say where the target is: the mean 1-sigma area of its
  // components, against the annulus [min_range, max_range] a measurement
  // that said nothing would leave. (Coverage alone passes any birth that is
  // diffuse enough.)
  const double annulus = kPi * (o.birth.max_range_m * o.birth.max_range_m - o.birth.min_range_m * o.birth.min_range_m);
  double worst_area_share = 0.0;
  if (!sensor.initiates_tracks()) return check_refuses_births(sensor, o, name, rng);
  // Targets at ranges the birth options span, kept where the sensor can
  // measure them (a short-range sensor sees only the nearest).
  int drawn = 0, outside = 0;
  for (int k = 0; k < o.geometries && drawn < 20 * o.geometries; ++drawn) {
    const Geometry g =
        random_geometry(sensor, rng, 2.0 * o.birth.min_range_m, 0.5 * o.birth.max_range_m);
    if (!measurable(sensor, g)) {
      ++outside;
      continue;
    }
    ++k;
    GaussianMixture birth;
    try {
      const MeasurementVector z = sensor.sample(g.state, g.pose, g.setting, rng);
      birth = sensor.birth_density(z, g.pose, g.setting, o.birth);
    } catch (const TrackInitiationError&) {
      return CheckResult::fail(name, "initiates_tracks() is true (the default), but birth_density is not "
                                     "written: write it, or return false from initiates_tracks() if one "
                                     "measurement cannot place a target");
    } catch (const DegenerateGeometryError&) {
      continue;
    }
    ++tested;
    if (birth.empty()) return CheckResult::fail(name, "birth density has no components");
    if (std::abs(birth.total_weight() - 1.0) > 1e-9) {
      return CheckResult::fail(name, "birth weights sum to " + std::to_string(birth.total_weight()));
    }
    double best = std::numeric_limits<double>::infinity();
    double area = 0.0;
    for (const auto& c : birth.components()) {
      if (!is_symmetric_positive_definite(c.covariance)) {
        return CheckResult::fail(name, "a birth component covariance is not SPD at " + describe(g));
      }
      const Vector2 dp = position_of(g.state) - position_of(c.mean);
      Matrix2 p;
      p << c.covariance(kX, kX), c.covariance(kX, kY), c.covariance(kY, kX),
          c.covariance(kY, kY);
      best = std::min(best, dp.dot(p.llt().solve(dp)));
      area += c.weight / birth.total_weight() * kPi * std::sqrt(std::max(0.0, p.determinant()));
    }
    worst_area_share = std::max(worst_area_share, area / annulus);
    if (area > o.birth_max_area_share * annulus) {
      return CheckResult::fail(name, "the birth density is too diffuse to say where the target is: its components' "
                                     "mean 1-sigma area is " + std::to_string(100.0 * area / annulus) +
                                     "% of the annulus between min_range_m and max_range_m (at most " +
                                     std::to_string(100.0 * o.birth_max_area_share) + "% allowed) at " + describe(g));
    }
    if (best <= 13.816) {  // chi-square(2) 0.999 quantile
      ++covered;
    } else if (first_miss.empty()) {
      first_miss = describe(g) + " (closest component at squared distance " +
                   std::to_string(best) + ")";
    }
  }
  if (tested < o.geometries / 2) {
    std::ostringstream s;
    s << "only " << tested << " geometries could be used";
    if (outside > 0) {
      s << " (" << outside << " of " << drawn << " targets drawn at " << 2.0 * o.birth.min_range_m << "-"
        << 0.5 * o.birth.max_range_m << " m fell outside the declared measurement space: give the check birth "
        << "options whose ranges the sensor measures, SensorCheckOptions::birth)";
    }
    return CheckResult::fail(name, s.str());
  }
  const double share = static_cast<double>(covered) / tested;
  std::ostringstream s;
  s << "the truth inside a component's 99.9% ellipse in " << covered << " of " << tested << " geometries ("
    << 100.0 * share << "%, at least " << 100.0 * o.birth_coverage << "% required); components' mean 1-sigma area "
    << "at most " << 100.0 * worst_area_share << "% of the annulus (at most " << 100.0 * o.birth_max_area_share
    << "% allowed)";
  if (outside > 0) s << "; " << outside << " targets outside the measurement space not drawn";
  if (share < o.birth_coverage) return CheckResult::fail(name, s.str() + "; first miss: " + first_miss);
  return CheckResult::pass(name, s.str());
}

CheckResult check_sensor_degenerate_geometry(const SensorModel& sensor,
                                             const SensorCheckOptions& o) {
  const std::string name = "degenerate_geometry_is_reported";
  auto rng = make_keyed_generator(o.seed, 6);
  Geometry g = random_geometry(sensor, rng, 1000.0, 2000.0);
  const auto expect_error_or_finite = [&](const StateVector& x,
                                          const std::string& what) -> std::string {
    try {
      const MeasurementVector z = sensor.measure(x, g.pose, g.setting);
      const MeasurementJacobian j = sensor.jacobian(x, g.pose, g.setting);
      if (!z.allFinite() || !j.allFinite()) {
        return what + ": returned non-finite values instead of throwing DegenerateGeometryError";
      }
      // Finite values must be the measurement's limit there, not a stand-in
      // (atan2(0, 0) = 0): every nearby point must measure about the same.
      const double eps = 1e-3;  // m
      const double slope = std::max(j.norm(), 1e-12);
      for (int k = 0; k < 8; ++k) {
        StateVector near = x;
        near[kX] += eps * std::cos(kPi * k / 4.0);
        near[kY] += eps * std::sin(kPi * k / 4.0);
        const MeasurementVector d = sensor.residual(sensor.measure(near, g.pose, g.setting), z);
        if (d.norm() > 10.0 * slope * eps + 1e-12) {
          std::ostringstream m;
          m << what << ": measure() returned " << z.transpose() << " but 1 mm away it is "
            << (z + d).transpose() << "; where the measurement has no value, throw DegenerateGeometryError";
          return m.str();
        }
      }
    } catch (const DegenerateGeometryError&) {
    } catch (const std::exception& e) {
      return what + ": threw '" + e.what() + "', expected DegenerateGeometryError";
    }
    return {};
  };
  StateVector at_sensor = g.state;
  at_sensor[kX] = g.pose.position.x();
  at_sensor[kY] = g.pose.position.y();
  std::string problem = expect_error_or_finite(at_sensor, "target at the sensor position");
  if (problem.empty()) {
    StateVector nan_state = g.state;
    nan_state[kX] = std::numeric_limits<double>::quiet_NaN();
    try {
      sensor.measure(nan_state, g.pose, g.setting);
      problem = "NaN state: measure() did not throw DegenerateGeometryError";
    } catch (const DegenerateGeometryError&) {
    } catch (const std::exception& e) {
      problem = std::string("NaN state: threw '") + e.what() + "', expected DegenerateGeometryError";
    }
  }
  return problem.empty() ? CheckResult::pass(name) : CheckResult::fail(name, problem);
}

CheckResult check_sensor_scalar_linearisation(const SensorModel& sensor, const SensorCheckOptions& o) {
  const std::string name = "scalar_linearisation_matches_default";
  if (sensor.measurement_dimension() != 1) return CheckResult::pass(name, "not a scalar measurement");
  auto rng = make_keyed_generator(o.seed, 7);
  ScalarLinearisations own, reference;
  for (int k = 0; k < o.geometries; ++k) {
    const Geometry g = random_geometry(sensor, rng, 200.0, 20000.0);
    // Eleven states, so that a vectorised override runs both its vector
    // body and its remainder at any width up to 8: the geometry's, one at
    // the sensor, and others around the first.
    std::vector<StateVector> states(11, g.state);
    states[1][kX] = g.pose.position.x();
    states[1][kY] = g.pose.position.y();
    for (std::size_t i = 2; i < states.size(); ++i) {
      states[i][kX] += 400.0 * (uniform01(rng) - 0.5);
      states[i][kY] += 400.0 * (uniform01(rng) - 0.5);
    }
    try {
      sensor.linearise_scalar(states, g.pose, g.setting, own);
      sensor.SensorModel::linearise_scalar(states, g.pose, g.setting, reference);
    } catch (const std::exception& e) {
      return CheckResult::fail(name, std::string("linearise_scalar threw '") + e.what() + "' at " + describe(g));
    }
    if (own.size() != states.size()) {
      return CheckResult::fail(name, "linearise_scalar gave " + std::to_string(own.size()) + " entries for " +
                                         std::to_string(states.size()) + " states");
    }
    for (std::size_t i = 0; own.position_only && i < states.size(); ++i) {
      if (own.jacobian[kVx][i] != 0.0 || own.jacobian[kVy][i] != 0.0) {
        return CheckResult::fail(name, "linearise_scalar says position_only but state " + std::to_string(i) +
                                           " of the batch at " + describe(g) + " has velocity terms");
      }
    }
    for (std::size_t i = 0; i < states.size(); ++i) {
      double scale = 0.0;
      for (int c = 0; c < kStateDim; ++c) scale = std::max(scale, std::abs(reference.jacobian[static_cast<std::size_t>(c)][i]));
      double jacobian_error = 0.0;
      for (int c = 0; c < kStateDim; ++c) {
        const auto column = static_cast<std::size_t>(c);
        jacobian_error = std::max(jacobian_error, std::abs(own.jacobian[column][i] - reference.jacobian[column][i]));
      }
      const bool agrees = std::abs(own.detection[i] - reference.detection[i]) <= 1e-12 &&
                          jacobian_error <= 1e-9 * std::max(scale, 1e-300) &&
                          std::abs(own.variance[i] - reference.variance[i]) <= 1e-12 * reference.variance[i];
      if (!agrees) {
        std::ostringstream s;
        s << "state " << i << " of the batch at " << describe(g) << ": detection " << own.detection[i] << " vs "
          << reference.detection[i] << ", Jacobian off by " << jacobian_error << " (row scale " << scale
          << "), variance " << own.variance[i] << " vs " << reference.variance[i];
        return CheckResult::fail(name, s.str());
      }
    }
  }
  return CheckResult::pass(name, std::to_string(o.geometries) + " batches of 11 states");
}

CheckResult check_sensor_bearing_geometry(const SensorModel& sensor, const SensorCheckOptions& o) {
  const std::string name = "bearing_geometry_matches_measurement";
  auto rng = make_keyed_generator(o.seed, 8);
  int declared = 0;
  for (int k = 0; k < o.geometries; ++k) {
    const Geometry g = random_geometry(sensor, rng, 200.0, 20000.0);
    std::optional<BearingGeometry> bearing;
    try {
      bearing = sensor.bearing_geometry(g.pose, g.setting);
    } catch (const std::exception& e) {
      return CheckResult::fail(name, std::string("bearing_geometry threw '") + e.what() + "' at " + describe(g));
    }
    if (!bearing) continue;
    ++declared;
    if (sensor.measurement_dimension() != 1 || !sensor.measurement_space(g.pose, g.setting).components[0].is_angle) {
      return CheckResult::fail(name, "declares a bearing geometry but its measurement is not one angle");
    }
    if (!bearing->receiver.allFinite() || !(bearing->noise_std_rad > 0.0) || !std::isfinite(bearing->noise_std_rad)) {
      return CheckResult::fail(name, "declares a receiver that is not finite or a noise std that is not positive at " +
                                         describe(g));
    }
    // The bearing from the declared receiver, at the geometry's state and at
    // one elsewhere (a bearing's noise does not depend on the target).
    StateVector elsewhere = g.state;
    elsewhere[kX] += 3000.0 * (uniform01(rng) - 0.5);
    elsewhere[kY] += 3000.0 * (uniform01(rng) - 0.5);
    for (const StateVector& x : {g.state, elsewhere}) {
      const Vector2 d = position_of(x) - bearing->receiver;
      if (d.norm() < 1.0) continue;
      MeasurementVector expected(1);
      expected[0] = std::atan2(d.y(), d.x());
      double measured = 0.0, variance = 0.0;
      try {
        measured = sensor.residual(sensor.measure(x, g.pose, g.setting), expected)[0];
        variance = sensor.noise_covariance(x, g.pose, g.setting)(0, 0);
      } catch (const std::exception& e) {
        return CheckResult::fail(name, std::string("measure or noise_covariance threw '") + e.what() + "' at " +
                                           describe(g));
      }
      const double declared_variance = bearing->noise_std_rad * bearing->noise_std_rad;
      // Angles to a few ulps of pi; the variance to rounding.
      if (!(std::abs(measured) <= 1e-9) || !(std::abs(variance - declared_variance) <= 1e-12 * declared_variance)) {
        std::ostringstream s;
        s << "at " << describe(g) << " and target position [" << position_of(x).transpose()
          << "]: the measurement differs from the bearing from the declared receiver [" << bearing->receiver.transpose()
          << "] by " << measured << " rad, and its variance is " << variance << " against the declared "
          << declared_variance;
        return CheckResult::fail(name, s.str());
      }
    }
  }
  if (declared == 0) return CheckResult::pass(name, "declares no bearing geometry");
  return CheckResult::pass(name, std::to_string(declared) + " geometries, each at two target positions");
}

CheckReport check_sensor(const SensorModel& sensor, const SensorCheckOptions& o) {
  return {check_sensor_jacobian(sensor, o),       check_sensor_position_derivatives(sensor, o),
          check_sensor_residual(sensor, o),
          check_sensor_noise_and_detection(sensor, o), check_sensor_sampling(sensor, o),
          check_sensor_birth(sensor, o),          check_sensor_degenerate_geometry(sensor, o),
          check_sensor_scalar_linearisation(sensor, o), check_sensor_bearing_geometry(sensor, o)};
}

}  // namespace infosched::conformance
