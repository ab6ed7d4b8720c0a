// The reward conformance checks can fail: a small correct reward passes them
// all, and each deliberately broken variant fails the check that names its
// defect.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <set>

#include "infosched/conformance/checks.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "support/check_report_expectations.hpp"

namespace infosched {
namespace {

enum class Defect {
  kNone,
  kNegative,         // finite_and_nonnegative
  kOffset,           // uninformative_measurement_gives_zero
  kGrowsWithNoise,   // monotone_in_noise
  kNoisy,            // deterministic (declared, but not)
  kSumNotMean,       // separable_when_declared
  kIgnoresDetection, // detection_probability_scales_a_measurement
  kTotalOverTargets  // value_is_per_target
};

// value = sum_c w_c (1/m) sum_j P_D 1/2 log(1 + tr(R^-1 H P H')): follows the
// contract of reward.hpp unless a defect is chosen.
class ToyReward final : public Reward {
 public:
  explicit ToyReward(Defect d) : defect_(d) {}
  RewardProperties properties() const override { return {.separable = true, .deterministic = true}; }
  RewardEstimate evaluate(const BeliefView& belief, std::span<const PlannedMeasurement> plan,
                          RandomGenerator& rng) const override {
    double total = 0.0;
    std::set<std::pair<int, int>> targets;
    for (const auto& c : belief.components) {
      targets.insert({c.hypothesis, c.target});
      for (const auto& m : plan) {
        const MeasurementJacobian h = m.model->jacobian(c.mean, m.pose, m.setting);
        MeasurementMatrix r = m.model->noise_covariance(c.mean, m.pose, m.setting);
        if (defect_ == Defect::kGrowsWithNoise) r = MeasurementMatrix(r.inverse());
        const double psi = (r.inverse() * h * c.covariance * h.transpose()).trace();
        const double pd = defect_ == Defect::kIgnoresDetection ? 1.0 : m.model->detection_probability(c.mean, m.pose, m.setting);
        total += c.weight * pd * 0.5 * std::log1p(psi);
      }
    }
    if (defect_ != Defect::kSumNotMean) total /= static_cast<double>(plan.size());
    if (defect_ == Defect::kTotalOverTargets) total *= static_cast<double>(targets.size());
    if (defect_ == Defect::kNegative) total = -total;
    if (defect_ == Defect::kOffset) total += 0.1;
    if (defect_ == Defect::kNoisy) total += 1e-9 * uniform01(rng);
    return {total, 0.0};
  }

 private:
  Defect defect_;
};

TEST(RewardConformanceChecks, ACorrectRewardPassesEveryCheck) {
  conformance::RewardCheckOptions o;
  o.beliefs = 10;
  test::expect_all_pass(conformance::check_reward(ToyReward(Defect::kNone), o), "reward");
}

TEST(RewardConformanceChecks, EachBrokenRewardFailsItsCheck) {
  conformance::RewardCheckOptions o;
  o.beliefs = 10;
  const std::vector<std::pair<Defect, std::string>> cases{
      {Defect::kNegative, "finite_and_nonnegative"},
      {Defect::kOffset, "uninformative_measurement_gives_zero"},
      {Defect::kGrowsWithNoise, "monotone_in_noise"},
      {Defect::kNoisy, "deterministic"},
      {Defect::kSumNotMean, "separable_when_declared"},
      {Defect::kIgnoresDetection, "detection_probability_scales_a_measurement"},
      {Defect::kTotalOverTargets, "value_is_per_target"}};
  for (const auto& [defect, check] : cases) {
    test::expect_check_fails(conformance::check_reward(ToyReward(defect), o), check, "reward");
  }
}

}  // namespace
}  // namespace infosched
