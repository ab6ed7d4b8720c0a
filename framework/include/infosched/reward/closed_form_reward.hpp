#pragma once
// The closed-form expected-divergence reward behind the `renyi` and `kl`
// plugins (make_closed_form_reward, closed_form.hpp, says what it computes).
// Inside the framework: plugins reach it through the factory.
//
// With a Marginal, the divergence is of the position's or the velocity's
// marginal instead of the whole state's.

#include <array>
#include <functional>

#include "infosched/math/unscented_transform.hpp"
#include "infosched/reward/closed_form.hpp"

namespace infosched {

// The stacked Psi of a plan for one component and where each sensor's rows
// sit in it, with its detection probability.
struct StackedPsi {
  struct Block {
    int row = 0;
    int rows = 0;
    double pd = 1.0;
  };
  StackedMatrix psi;
  std::array<Block, kMaxStackedDim> block{};
  int blocks = 0;
};

class ClosedFormReward : public Reward {
 public:
  // `divergence(psi)` for a stacked Psi; `scalar(psi)` for 1-D (the hot path).
  // A marginal other than the whole state needs the Jacobian linearisation
  // (ParameterError otherwise) and offers planners no divergence form.
  ClosedFormReward(RewardMode mode, std::function<double(const StackedMatrix&)> divergence,
                   std::function<double(double)> scalar, Linearisation linearisation = Linearisation::kJacobian,
                   std::optional<DivergenceForm> form = std::nullopt, Marginal marginal = Marginal::kState);

  RewardProperties properties() const override;
  // `form` as given, its `separable` set from the mode.
  std::optional<DivergenceForm> divergence_form() const override;
  RewardEstimate evaluate(const BeliefView& belief, std::span<const PlannedMeasurement> plan,
                          RandomGenerator& rng) const override;
  // Joint mode with scalar measurements: the unchanged entries' linearisations,
  // Psi entries and detection patterns once, then per candidate only the
  // patterns it is in (detection_patterns.hpp). Otherwise the default.
  void evaluate_alternatives(const BeliefView& belief, std::span<const PlannedMeasurement> plan,
                             std::size_t changing, std::span<const PlannedMeasurement> candidates,
                             RandomGenerator& rng, std::span<RewardEstimate> out) const override;

 private:
  double separable(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const;
  // The separable reward's hot path, for a scalar measurement with the
  // Jacobian linearisation of the whole state: the belief gathered once into
  // arrays (gather), then each planned sensor's sum over the components from
  // the sensor's linearise_scalar, vectorised (scalar_kernel). The loop over
  // components in separable() remains for 2-D measurements, the unscented
  // linearisation and the marginals.
  void gather(const BeliefView& belief) const;
  double scalar_kernel(const PlannedMeasurement& m) const;
  double joint(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const;
  // The joint reward's hot path: up to kMaxPatternMeasurements scalar
  // measurements, Jacobian linearisation of the whole state. Psi's entries
  // as arrays over the components from the sensors' linearise_scalar, then
  // each component's exact expectation over the detection patterns
  // (detection_patterns.hpp).
  bool joint_in_arrays(std::span<const PlannedMeasurement> plan) const;
  // Two such measurements in closed form over which of them detect.
  double joint_pair_kernel(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const;
  // Any plan, component by component (2-D measurements, the unscented
  // linearisation, the marginals).
  double joint_per_component(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const;
  double joint_scalar_kernel(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const;
  // evaluate_alternatives' hot path, for a plan joint_in_arrays accepts and
  // scalar candidates.
  void joint_alternatives(const BeliefView& belief, std::span<const PlannedMeasurement> plan, std::size_t changing,
                          std::span<const PlannedMeasurement> candidates, std::span<RewardEstimate> out) const;
  // Psi of `plan` (stacked, P_D not applied) for one component by the
  // unscented transform; no blocks if no planned sensor can measure it.
  StackedPsi unscented_psi(const BeliefComponent& c, std::span<const PlannedMeasurement> plan) const;

  RewardMode mode_;
  Linearisation linearisation_;
  Marginal marginal_;
  UnscentedTransform ut_;
  std::function<double(const StackedMatrix&)> divergence_;
  std::function<double(double)> scalar_;
  std::optional<DivergenceForm> form_;
};

}  // namespace infosched
