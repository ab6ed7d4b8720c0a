#pragma once
// The closed-form expected-divergence reward shared by the `renyi` and `kl`
// plugins: sums over (hypothesis, target, component) with the belief's weights
// P(theta) w / r(theta) and the detection probability.
//   separable: the paper's sum over the m planned sensors, each with P(j) = 1/m
//              and its own scalar or 2-D Psi;
//   joint:     all planned sensors' measurements of a component stacked into one
//              (block-diagonal R, stacked H), P_D as an information reduction
//              factor on each sensor's block; not separable.
// A component a sensor cannot measure (degenerate geometry) contributes 0.

#include <functional>

#include "infosched/reward/expected_divergence.hpp"
#include "infosched/reward/reward.hpp"

namespace infosched {

enum class RewardMode { kSeparable, kJoint };

class ClosedFormReward : public Reward {
 public:
  // `divergence(psi)` for a stacked Psi; `scalar(psi)` for 1-D (the hot path).
  ClosedFormReward(RewardMode mode, std::function<double(const StackedMatrix&)> divergence,
                   std::function<double(double)> scalar);

  RewardProperties properties() const override;
  RewardEstimate evaluate(const BeliefView& belief, std::span<const PlannedMeasurement> plan,
                          RandomGenerator& rng) const override;

 private:
  double separable(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const;
  double joint(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const;

  RewardMode mode_;
  std::function<double(const StackedMatrix&)> divergence_;
  std::function<double(double)> scalar_;
};

}  // namespace infosched
