#pragma once
// The interface of a reward plugin (kind "reward").
//
// A reward scores a set of planned measurements (one per platform) against the
// belief: the larger, the more the measurements are expected to teach. The
// paper's reward is the expected Renyi divergence between posterior and prior.
// Implementations are immutable after construction and safe to call from
// several threads at once; randomness (Monte Carlo rewards) comes only from the
// generator passed in.
//
// The contract every reward follows (the conformance suite checks it):
// - Per target: the value is a sum over the belief's components of their
//   weights (BeliefComponent::weight, P(theta) w e / sum(e): in total 1) times
//   the component's term, so it is the expected gain of measuring one target
//   drawn from the belief, not a total over targets; it does not grow with
//   the number of targets. A policy that values finding targets not yet
//   detected appends the belief's undetected cells as further components
//   (weights undetected_weight x their expected number of targets, on top
//   of the tracks' 1): a reward scores them as any other component.
// - Detection: a planned measurement is received with its sensor's P_D at the
//   component; a miss teaches nothing. For one measurement the term is
//   P_D x (its term at P_D = 1); for several measured jointly, the expectation
//   over which of them are received.
// - Separable rewards: the value of a plan of m measurements is the mean
//   (the paper's P(j) = 1/m), not the sum, of the values of its single
//   measurements, so a search may score platforms one at a time.
// - A component a planned sensor cannot measure (DegenerateGeometryError from
//   the sensor: the platform at the target) gets nothing from that sensor; it
//   is not an error.

#include <optional>
#include <span>

#include "infosched/belief/belief_view.hpp"
#include "infosched/math/random.hpp"
#include "infosched/model/platform_pose.hpp"
#include "infosched/sensing/sensor_setting.hpp"

namespace infosched {

class SensorModel;

// One measurement a candidate action would take: which platform and sensor,
// with which setting, from where (the platform's pose at t_k + T).
struct PlannedMeasurement {
  int platform = 0;
  int sensor = 0;                        // index of the sensor on its platform
  const SensorModel* model = nullptr;    // not owned; outlives the evaluation
  SensorSetting setting;
  PlatformPose pose;                     // at the evaluation time t_k + T
};


struct RewardEstimate {
  double value = 0.0;
  double std_error = 0.0;  // 0 for closed-form rewards
};

struct RewardProperties {
  // The value of a plan is the mean of the values of its single measurements
  // (each evaluated as a plan of one), so a search may score platforms
  // independently.
  bool separable = false;
  // evaluate() ignores the generator: the same inputs give the same value.
  bool deterministic = true;
};

// The closed form a reward computes, for planners that differentiate it
// along a plan (Jacobian linearisation, paper §III).
struct DivergenceForm {
  enum class Kind { kRenyi, kKullbackLeibler };
  Kind kind = Kind::kRenyi;
  double alpha = 0.5;     // the Renyi order (unused for KL)
  bool separable = true;  // the mean over planned sensors (false: joint stacking)
};

class Reward {
 public:
  virtual ~Reward();

  virtual RewardProperties properties() const = 0;

  // Expected reward of taking all of `plan` at belief.time_s. `plan` holds one
  // entry per platform that measures (its size is the m of paper §III).
  // Returns a finite value >= 0; throws NumericalError on non-finite input.
  virtual RewardEstimate evaluate(const BeliefView& belief,
                                  std::span<const PlannedMeasurement> plan,
                                  RandomGenerator& rng) const = 0;

  // The closed form of evaluate() if it is one the framework knows, so that a
  // planner can differentiate it; empty (the default) otherwise.
  virtual std::optional<DivergenceForm> divergence_form() const;

  // evaluate() of `plan` with its entry `changing` replaced by each of
  // `candidates` in turn, into `out` (one per candidate): what a coordinate
  // step of a search asks. The default calls evaluate() once per candidate;
  // a reward that can compute the unchanged entries' part once overrides it,
  // and must return what evaluate() would (the conformance kit checks).
  virtual void evaluate_alternatives(const BeliefView& belief, std::span<const PlannedMeasurement> plan,
                                     std::size_t changing, std::span<const PlannedMeasurement> candidates,
                                     RandomGenerator& rng, std::span<RewardEstimate> out) const;
};

}  // namespace infosched
