// The sensor and search conformance checks can fail: a correct test double
// passes them all, and each deliberately broken variant fails the check that
// names its defect (the reward checks: reward_conformance_test.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/conformance/checks.hpp"
#include "infosched/errors.hpp"
#include "support/check_report_expectations.hpp"

namespace infosched {
namespace {

using conformance::LinearPositionSensor;

enum class SensorDefect { kNone, kJacobian, kPositionDerivatives, kResidual, kNoise, kDetection, kSampling, kBirth, kNan };

// The linear position sensor with one thing wrong.
class BrokenSensor final : public SensorModel {
 public:
  explicit BrokenSensor(SensorDefect d) : d_(d), ok_(25.0) {}
  int measurement_dimension() const override { return ok_.measurement_dimension(); }
  std::span<const SettingSpec> settings() const override { return ok_.settings(); }
  MeasurementSpace measurement_space(const PlatformPose& p, const SensorSetting& s) const override {
    return ok_.measurement_space(p, s);
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose& p, const SensorSetting& s) const override {
    if (d_ == SensorDefect::kNan && !x.allFinite()) return MeasurementVector::Constant(2, std::nan(""));
    return ok_.measure(x, p, s);
  }
  MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& p, const SensorSetting& s) const override {
    MeasurementJacobian j = ok_.jacobian(x, p, s);
    if (d_ == SensorDefect::kJacobian) j(1, kY) = -1.0;
    return j;
  }
  MeasurementMatrix noise_covariance(const StateVector& x, const PlatformPose& p,
                                     const SensorSetting& s) const override {
    MeasurementMatrix r = ok_.noise_covariance(x, p, s);
    if (d_ == SensorDefect::kNoise) r(0, 1) = 2.0 * r(0, 0);  // not positive definite
    return r;
  }
  // The linear sensor's H and R do not depend on the platform position: all
  // derivatives are zero (the defect: one that is not).
  bool position_derivatives(const StateVector& x, const PlatformPose& p, const SensorSetting& s,
                            LinearisationAtPose& out) const override {
    out = conformance_zero_derivatives(jacobian(x, p, s), noise_covariance(x, p, s), detection_probability(x, p, s));
    if (d_ == SensorDefect::kPositionDerivatives) out.d_jacobian[1](0, kX) = 1e-3;
    return true;
  }
  static LinearisationAtPose conformance_zero_derivatives(const MeasurementJacobian& h, const MeasurementMatrix& r,
                                                          double pd) {
    LinearisationAtPose out;
    out.jacobian = h;
    out.noise = r;
    out.detection = pd;
    for (auto& d : out.d_jacobian) d = MeasurementJacobian::Zero(h.rows(), kStateDim);
    for (auto& d : out.d_noise) d = MeasurementMatrix::Zero(r.rows(), r.cols());
    return out;
  }
  MeasurementVector residual(const MeasurementVector& a, const MeasurementVector& b) const override {
    MeasurementVector r = ok_.residual(a, b);
    if (d_ == SensorDefect::kResidual) r[0] += 1e-3;
    return r;
  }
  double detection_probability(const StateVector& x, const PlatformPose& p, const SensorSetting& s) const override {
    return d_ == SensorDefect::kDetection ? 1.2 : ok_.detection_probability(x, p, s);
  }
  MeasurementVector sample(const StateVector& x, const PlatformPose& p, const SensorSetting& s,
                           RandomGenerator& rng) const override {
    MeasurementVector z = ok_.sample(x, p, s, rng);
    if (d_ == SensorDefect::kSampling) z = measure(x, p, s) + 2.0 * (z - measure(x, p, s));  // twice the std
    return z;
  }
  GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& p, const SensorSetting& s,
                                const BirthOptions& o) const override {
    GaussianMixture m = ok_.birth_density(z, p, s, o);
    if (d_ == SensorDefect::kBirth) m.components()[0].covariance *= 1e6;  // covers anything, says nothing
    return m;
  }

 private:
  SensorDefect d_;
  LinearPositionSensor ok_;
};

TEST(SensorConformanceChecks, EachBrokenSensorFailsItsCheck) {
  conformance::SensorCheckOptions o;
  o.geometries = 60;
  test::expect_all_pass(conformance::check_sensor(BrokenSensor(SensorDefect::kNone), o), "sensor");
  const std::vector<std::pair<SensorDefect, std::string>> cases{
      {SensorDefect::kJacobian, "jacobian_matches_finite_differences"},
      {SensorDefect::kPositionDerivatives, "position_derivatives_match_finite_differences"},
      {SensorDefect::kResidual, "residual_wraps_angles"},
      {SensorDefect::kNoise, "noise_spd_and_detection_probability"},
      {SensorDefect::kDetection, "noise_spd_and_detection_probability"},
      {SensorDefect::kSampling, "sampling_matches_noise_model"},
      {SensorDefect::kBirth, "birth_density_covers_truth"},
      {SensorDefect::kNan, "degenerate_geometry_is_reported"}};
  for (const auto& [defect, check] : cases) {
    test::expect_check_fails(conformance::check_sensor(BrokenSensor(defect), o), check, "sensor");
  }
}

enum class SearchDefect { kNone, kNondeterministic, kWrongReward, kIgnoresStandOff };

// Exhaustive over the grid (correct), or with one thing wrong.
class BrokenSearch final : public ActionSearch {
 public:
  explicit BrokenSearch(SearchDefect d)
      : ActionSearch({.optimises = true,
                      .exhaustive = true,
                      .continuous_velocity = false,
                      .plans_ahead = d == SearchDefect::kIgnoresStandOff}),
        d_(d) {}
  SearchResult search(const Objective& f, const ActionSpace& space, std::span<const PlatformAction>,
                      RandomGenerator& rng) const override {
    // Every joint action of the (small) test spaces.
    SearchResult best;
    double best_value = -std::numeric_limits<double>::infinity();
    std::vector<std::size_t> index(static_cast<std::size_t>(space.platform_count()), 0);
    while (true) {
      JointAction a;
      for (int p = 0; p < space.platform_count(); ++p) a.push_back(space.platform(p).action(index[static_cast<std::size_t>(p)]));
      const double v = f.evaluate(a);
      if (v > best_value) {
        best_value = v;
        best.action = a;
      }
      int p = 0;
      for (; p < space.platform_count(); ++p) {
        if (++index[static_cast<std::size_t>(p)] < space.platform(p).size()) break;
        index[static_cast<std::size_t>(p)] = 0;
      }
      if (p == space.platform_count()) break;
    }
    best.reward = best_value;
    if (d_ == SearchDefect::kWrongReward) best.reward = 2.0 * best_value + 1.0;
    static int calls = 0;  // state outside the generator: every other call answers differently
    if (d_ == SearchDefect::kNondeterministic && ++calls % 2 == 0) {
      best.action.clear();
      for (int p = 0; p < space.platform_count(); ++p) best.action.push_back(space.platform(p).action(0));
      best.reward = f.evaluate(best.action);
    }
    // Claims to plan ahead, but flies straight on whatever the stand-off.
    if (d_ == SearchDefect::kIgnoresStandOff && f.context() != nullptr && space.platform(0).continuous_velocity()) {
      best.action[0].velocity = {space.platform(0).max_speed_mps(), 0.0};
      best.reward = f.evaluate(best.action);
    }
    (void)rng;
    return best;
  }

 private:
  SearchDefect d_;
};

TEST(SearchConformanceChecks, EachBrokenSearchFailsItsCheck) {
  conformance::SearchCheckOptions o;
  test::expect_all_pass(conformance::check_search(BrokenSearch(SearchDefect::kNone), o), "search");
  const std::vector<std::pair<SearchDefect, std::string>> cases{
      {SearchDefect::kNondeterministic, "deterministic_for_a_seed"},
      {SearchDefect::kWrongReward, "reported_reward_matches_objective"},
      {SearchDefect::kIgnoresStandOff, "works_with_a_decision_context"}};
  for (const auto& [defect, check] : cases) {
    test::expect_check_fails(conformance::check_search(BrokenSearch(defect), o), check, "search");
  }
}

}  // namespace
}  // namespace infosched
