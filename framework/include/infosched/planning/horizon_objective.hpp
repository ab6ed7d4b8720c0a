#pragma once
// The objective of a velocity plan h steps ahead (each step one look-ahead T)
// for every platform with continuous velocities, at once:
//
//   J(plan) = sum_{n=1..h} r_n(plan) - stand-off penalty,
//
// r_n the policy's reward (its closed form, Reward::divergence_form, with the
// Jacobian linearisation) of the measurements every platform takes at
// t_k + n T, scored on the belief as the plan leaves it: each component's
// covariance is propagated along the plan with the expected update of every
// planned measurement (information form: P+ = P - P H' (H P H' + R/P_D)^-1 H P,
// the Fisher information P_D H' R^-1 H of a measurement received with
// probability P_D), predicted between steps by the constant-velocity model;
// means are predicted, not updated (an update leaves them unchanged in
// expectation), and weights stay at their decision-time values. Each
// platform's sensor and setting at each step are the best for that step (the
// discrete part is not differentiated: J is piecewise smooth in the plan).
//
// The velocities are unconstrained parameters q in R^2 per platform and step,
// v = v_max tanh(|q|) q / |q|, so |v| < v_max without a constraint. The
// stand-off is an exterior penalty: weight ((D - d) / D)^2 per planned
// position at distance d < D from a target of the context (the step flown is
// then pushed out of any circle it still enters: first_action()).
//
// value() is J in plain numbers; gradient() adds dJ/dparameters by reverse
// mode, at a cost of a few values whatever the number of parameters. The
// class holds its implementation behind a pointer, so that work on the
// kernel leaves this interface, and the plugins built against it, as they are.

#include <memory>
#include <span>
#include <vector>

#include "infosched/search/action_space.hpp"
#include "infosched/search/decision_context.hpp"

namespace infosched {

struct HorizonOptions {
  int steps = 3;                  // h, 1..kMaxPlanSteps
  double stand_off_weight = 10.0;    // penalty of a planned position at a target
  // Plan on at most this many components (0: all): each (hypothesis, target)
  // of the belief is reduced by West's moment-preserving merge
  // (GaussianMixture::reduce) to a share of them in proportion to its size.
  int max_components = 0;
};

class HorizonPlan;

class HorizonObjective {
 public:
  // `base` gives the actions of platforms the plan does not steer (those
  // without continuous velocities) and is the default sensor choice. Throws
  // ParameterError if the context lacks what planning needs: a belief, a
  // reward with a separable closed form, a platform with continuous
  // velocities, or steps outside 1..kMaxPlanSteps. The context must outlive
  // the objective.
  HorizonObjective(const DecisionContext& context, const ActionSpace& space, std::span<const PlatformAction> base,
                   const HorizonOptions& options);
  ~HorizonObjective();
  HorizonObjective(HorizonObjective&&) noexcept;
  HorizonObjective& operator=(HorizonObjective&&) noexcept;

  int steps() const;
  // 2 per planned platform and step: [step][planned platform][x, y].
  int parameter_count() const;
  // The platforms the plan steers (indices into the joint action).
  const std::vector<int>& planned_platforms() const;

  // Parameters of the plan that flies `joint`'s velocities at every step.
  std::vector<double> parameters_holding(std::span<const PlatformAction> joint) const;
  // `previous` (a plan of this layout, maybe of other length) moved on by one
  // step, its last step repeated; empty if it does not fit.
  std::vector<double> parameters_shifted(std::span<const double> previous) const;

  // J at `parameters`. Chooses each step's sensors and remembers the choices
  // and linearisations for value() and gradient() at this point.
  double prepare(std::span<const double> parameters);
  // The first step of the plan prepared last: velocities and sensor choices.
  JointAction first_action() const;
  // While held, prepare() keeps each step's sensor choices from the last
  // prepare() before the hold instead of choosing them anew. J jumps where
  // a choice switches (the later steps see another update), so a line search
  // over free choices meets cliffs; with the choices held J is smooth.
  void hold_choices(bool hold);

  // J with the choices and linearisations of the last prepare() (equal to
  // its value at the prepared parameters).
  double value(std::span<const double> parameters) const;
  // The same, and dJ/dparameters into `gradient` (parameter_count() of
  // them): exact at the prepared parameters.
  double gradient(std::span<const double> parameters, std::span<double> gradient) const;

 private:
  std::unique_ptr<HorizonPlan> plan_;
};

// The squashing v = v_max tanh(|q|) q / |q| of a plan's parameters (smooth
// at q = 0), and its inverse (|v| < v_max; at v_max, just inside).
Vector2 squashed_velocity(double qx, double qy, double max_speed);
Vector2 unsquashed_velocity(const Vector2& velocity, double max_speed);

}  // namespace infosched
