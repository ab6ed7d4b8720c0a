#pragma once
// The interface of a reward plugin (kind "reward").
//
// A reward scores a set of planned measurements (one per platform) against the
// belief: the larger, the more the measurements are expected to teach. The
// paper's reward is the expected Renyi divergence between posterior and prior.
// Implementations are immutable after construction and safe to call from
// several threads at once; randomness (Monte Carlo rewards) comes only from the
// generator passed in.

#include <span>

#include "infosched/math/random.hpp"
#include "infosched/reward/belief_view.hpp"
#include "infosched/reward/planned_measurement.hpp"

namespace infosched {

struct RewardEstimate {
  double value = 0.0;
  double std_error = 0.0;  // 0 for closed-form rewards
};

struct RewardProperties {
  // The value of a plan is the sum of the values of its single measurements,
  // so a search may score platforms independently.
  bool separable = false;
  // evaluate() ignores the generator: the same inputs give the same value.
  bool deterministic = true;
};

class Reward {
 public:
  virtual ~Reward();

  virtual RewardProperties properties() const = 0;

  // Expected reward of taking all of `plan` at belief.time_s. `plan` holds one
  // entry per platform that measures (its size is the m of SPEC section 3).
  // Returns a finite value; throws NumericalError on non-finite input and
  // DegenerateGeometryError if a sensor cannot measure a component.
  virtual RewardEstimate evaluate(const BeliefView& belief,
                                  std::span<const PlannedMeasurement> plan,
                                  RandomGenerator& rng) const = 0;
};

}  // namespace infosched
