#pragma once
// The conformance checks: the contract every sensor, reward and search plugin
// must meet, each check a plain function returning its outcome, so that
// `infosched plugins check` and the GoogleTest suites
// (conformance/gtest/conformance_suites.hpp) run the same code.

#include <cstdint>
#include <string>
#include <vector>

#include "infosched/reward/reward.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/sensing/birth_options.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched::conformance {

struct CheckResult {
  std::string name;      // e.g. "jacobian_matches_finite_differences"
  bool passed = false;
  bool skipped = false;  // not applicable to this plugin (passed is true then)
  std::string detail;    // what was measured; why it failed

  static CheckResult pass(std::string name, std::string detail = {}) {
    return {std::move(name), true, false, std::move(detail)};
  }
  static CheckResult fail(std::string name, std::string detail) {
    return {std::move(name), false, false, std::move(detail)};
  }
  static CheckResult skip(std::string name, std::string why) {
    return {std::move(name), true, true, std::move(why)};
  }
};

using CheckReport = std::vector<CheckResult>;

inline bool all_passed(const CheckReport& report) {
  for (const auto& r : report)
    if (!r.passed) return false;
  return true;
}

// The contract every sensor-model plugin must meet, as checks over random
// geometries with a fixed seed. False-alarm rates of the statistical checks are
// stated per check; with the fixed seed the outcome is deterministic.
struct SensorCheckOptions {
  std::uint64_t seed = 20261213;
  int geometries = 200;       // random (state, pose, setting) cases per check
  int samples = 4000;         // noisy draws per geometry in the sampling check
  int sampling_geometries = 5;
  // Relative tolerance of the Jacobian against central differences, per row.
  double jacobian_tolerance = 1e-5;
  BirthOptions birth{8, 100.0, 20000.0, 30.0};
  // The birth density must cover the truth in at least this share of cases.
  double birth_coverage = 0.95;
  // ... and say where it is: its components' mean 1-sigma position area at
  // most this share of the annulus [min_range_m, max_range_m].
  double birth_max_area_share = 0.02;
};

// Analytic Jacobian vs central finite differences of measure(): no geometry
// may differ by more than 1e-2 (relative, per row), and at most 2% by more than
// jacobian_tolerance (rounding near singular geometry).
CheckResult check_sensor_jacobian(const SensorModel& sensor, const SensorCheckOptions& o = {});
// A sensor's own position_derivatives() (if it offers them) agree with
// central differences of jacobian(), noise_covariance() and
// detection_probability() in the platform position, the same way: none off by
// more than 1e-2 (relative to the derivative's scale), at most 2% beyond
// jacobian_tolerance. Passes (saying so) for a sensor that offers none.
CheckResult check_sensor_position_derivatives(const SensorModel& sensor, const SensorCheckOptions& o = {});
// residual(z, z) = 0, angle components wrapped to (-pi, pi] (also across +-pi),
// linear components antisymmetric.
CheckResult check_sensor_residual(const SensorModel& sensor, const SensorCheckOptions& o = {});
// R symmetric positive definite with the declared dimension; P_D in [0, 1].
CheckResult check_sensor_noise_and_detection(const SensorModel& sensor,
                                             const SensorCheckOptions& o = {});
// Sample mean and variance of noisy measurements match h(x) and R: mean
// residual by a chi-square test, each variance by a normal approximation of
// the chi-square, each at a false-alarm rate of 1e-4 per geometry.
CheckResult check_sensor_sampling(const SensorModel& sensor, const SensorCheckOptions& o = {});
// The birth density from a noisy measurement of a target at a range inside
// [2 r_min, r_max / 2] has a component whose 99.9% position ellipse holds the
// truth, in at least birth_coverage of the geometries; targets whose
// measurement falls outside the sensor's declared space are not drawn (a
// short-range sensor is checked where it measures); weights are normalised,
// covariances SPD, and the components' mean 1-sigma area at most
// birth_max_area_share of the annulus (a birth diffuse enough covers anything).
CheckResult check_sensor_birth(const SensorModel& sensor, const SensorCheckOptions& o = {});
// Degenerate geometry (target at the sensor, NaN state) is reported as
// DegenerateGeometryError, not returned as NaN; a finite value there must be
// the measurement's limit (within 1 mm it changes as the Jacobian says).
CheckResult check_sensor_degenerate_geometry(const SensorModel& sensor,
                                             const SensorCheckOptions& o = {});

// For a scalar measurement, linearise_scalar() (the reward kernel's input)
// agrees with the default built on detection_probability(), jacobian() and
// noise_covariance(), on batches holding a random state, a state at the
// sensor (degenerate: detection 0, zero Jacobian, variance 1) and a state
// 100 m off: detection and variance to 1e-12, the Jacobian to 1e-9 of its
// row's scale. Passes (saying so) for a measurement of two components.
CheckResult check_sensor_scalar_linearisation(const SensorModel& sensor, const SensorCheckOptions& o = {});

// A declared bearing_geometry() is what the sensor measures: one angle
// component, a finite receiver and a positive noise std, and at random
// geometries (each at the geometry's target and at one up to 1.5 km away)
// measure() the bearing from the receiver to 1e-9 rad and noise_covariance()
// the declared variance to 1e-12 (relative). Passes (saying so) for a sensor
// that declares none.
CheckResult check_sensor_bearing_geometry(const SensorModel& sensor, const SensorCheckOptions& o = {});

// All of the above.
CheckReport check_sensor(const SensorModel& sensor, const SensorCheckOptions& o = {});

// The contract every reward plugin must meet, checked with a linear position
// sensor (conformance/linear_position_sensor.hpp) on random beliefs.
struct RewardCheckOptions {
  std::uint64_t seed = 20261213;
  int beliefs = 50;
};

// Finite and non-negative on random beliefs and plans.
CheckResult check_reward_finite_nonnegative(const Reward& reward, const RewardCheckOptions& o = {});
// Tends to zero for an uninformative measurement (noise 1e5 times the prior std).
CheckResult check_reward_uninformative(const Reward& reward, const RewardCheckOptions& o = {});
// Does not increase when the measurement noise grows.
CheckResult check_reward_monotone_in_noise(const Reward& reward, const RewardCheckOptions& o = {});
// Same inputs and generator state give the same value if it says it is deterministic.
CheckResult check_reward_deterministic(const Reward& reward, const RewardCheckOptions& o = {});
// If separable: the value of a two-platform plan is the mean of the values of
// its two measurements, each evaluated as a plan of one (reward.hpp).
CheckResult check_reward_separable(const Reward& reward, const RewardCheckOptions& o = {});
// evaluate_alternatives gives, for each candidate, what evaluate() gives for
// the plan with that candidate in place.
CheckResult check_reward_alternatives(const Reward& reward, const RewardCheckOptions& o = {});
// One measurement received with probability P_D is worth P_D times the same
// measurement received surely (a miss teaches nothing).
CheckResult check_reward_detection_probability(const Reward& reward, const RewardCheckOptions& o = {});
// The value is per target: every target split into two identical targets of
// half the weight leaves it unchanged (it does not grow with the number of
// targets).
CheckResult check_reward_per_target(const Reward& reward, const RewardCheckOptions& o = {});

CheckReport check_reward(const Reward& reward, const RewardCheckOptions& o = {});

// The contract every action-search plugin must meet, checked on test action
// spaces and objectives with known optima.
struct SearchCheckOptions {
  std::uint64_t seed = 20261213;
  int trials = 20;
};

// The result is inside the action space (several spaces, seeds, objectives).
CheckResult check_search_inside_space(const ActionSearch& search, const SearchCheckOptions& o = {});
// The same generator seed gives the same action.
CheckResult check_search_deterministic(const ActionSearch& search, const SearchCheckOptions& o = {});
// Exhaustive searches find the optimum of random discrete objectives; other
// optimising searches do at least as well as the median action of a smooth
// objective. Skipped for non-optimising baselines.
CheckResult check_search_finds_optimum(const ActionSearch& search, const SearchCheckOptions& o = {});
// A reported reward equals the objective at the returned action.
CheckResult check_search_reports_reward(const ActionSearch& search, const SearchCheckOptions& o = {});

// With a DecisionContext (Objective::context(): a belief of two targets seen
// by 2-D position sensors, the Renyi closed form, one controlled platform with
// continuous velocities and a scripted one, a 300 m stand-off from a target
// the unconstrained search would approach), the search's result is inside
// the space, the same for the same seed, its reported reward the objective's;
// its plan, handed back as the next decision's previous_plan, is accepted. A
// search that plans ahead (SearchCapabilities::plans_ahead) must also keep the
// stand-off itself.
CheckResult check_search_with_decision_context(const ActionSearch& search, const SearchCheckOptions& o = {});

CheckReport check_search(const ActionSearch& search, const SearchCheckOptions& o = {});

}  // namespace infosched::conformance
