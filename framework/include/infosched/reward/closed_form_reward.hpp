#pragma once
// The closed-form expected-divergence reward shared by the `renyi` and `kl`
// plugins: sums over (hypothesis, target, component) with the belief's weights
// P(theta) w / r(theta) and the detection probability.
//   separable: the paper's sum over the m planned sensors, each with P(j) = 1/m
//              and its own scalar or 2-D Psi;
//   joint:     all planned sensors' measurements of a component stacked into one
//              (block-diagonal R, stacked H), P_D as an information reduction
//              factor on each sensor's block; not separable.
// Psi comes from the sensor's Jacobian at the component mean (the paper's
// linearisation), or, with Linearisation::kUnscented, from the unscented
// transform's predicted measurement covariance of the component (statistical
// linearisation: it stays bounded where the Jacobian's grows without limit,
// e.g. a bearing at short range).
// A component a sensor cannot measure (degenerate geometry) contributes 0.

#include <functional>

#include "infosched/math/unscented_transform.hpp"
#include "infosched/reward/expected_divergence.hpp"
#include "infosched/reward/reward.hpp"

namespace infosched {

enum class RewardMode { kSeparable, kJoint };
enum class Linearisation { kJacobian, kUnscented };

class ClosedFormReward : public Reward {
 public:
  // `divergence(psi)` for a stacked Psi; `scalar(psi)` for 1-D (the hot path).
  ClosedFormReward(RewardMode mode, std::function<double(const StackedMatrix&)> divergence,
                   std::function<double(double)> scalar, Linearisation linearisation = Linearisation::kJacobian);

  RewardProperties properties() const override;
  RewardEstimate evaluate(const BeliefView& belief, std::span<const PlannedMeasurement> plan,
                          RandomGenerator& rng) const override;

 private:
  double separable(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const;
  double joint(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const;
  // Psi of `plan` (stacked) for one component by the unscented transform;
  // rows == 0 if no planned sensor can measure it.
  StackedMatrix unscented_psi(const BeliefComponent& c, std::span<const PlannedMeasurement> plan) const;

  RewardMode mode_;
  Linearisation linearisation_;
  UnscentedTransform ut_;
  std::function<double(const StackedMatrix&)> divergence_;
  std::function<double(double)> scalar_;
};

}  // namespace infosched
