#pragma once
// The closed-form expected-divergence rewards (paper §III), as the core offers
// them to reward plugins. A plugin gives the divergence as a function of the
// information matrix Psi = R^-1/2 H P H' R^-1/2 and the options; the core does
// the linearisation, the detection probabilities, the sum over the belief's
// components and the fast kernels, so work on those leaves plugins built
// against this header as they are. The contract is reward.hpp's:
//   separable: the paper's mean over the m planned sensors (P(j) = 1/m) of
//              P_D f(Psi_j), each with its own scalar or 2-D Psi;
//   joint:     the expectation over which planned sensors detect (each
//              independently with its P_D) of f of the detected sensors'
//              measurements stacked into one (block-diagonal R, stacked H);
//              not separable. With every P_D = 1: f of the whole stack.
// A component a sensor cannot measure (degenerate geometry) contributes 0.

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "infosched/parameters/parameter.hpp"
#include "infosched/reward/expected_divergence.hpp"
#include "infosched/reward/reward.hpp"

namespace infosched {

enum class RewardMode { kSeparable, kJoint };

// Psi from the sensor's Jacobian at the component mean (the paper's
// linearisation), or from the unscented transform's predicted measurement
// covariance of the component (statistical linearisation: it stays bounded
// where the Jacobian's grows without limit, e.g. a bearing at short range).
enum class Linearisation { kJacobian, kUnscented };

// Which part of the state the divergence is of: the whole state (the paper),
// or the marginal of the position or of the velocity. The whole state also
// rewards velocity information, which a user who scores positions may not
// want. A marginal's expected divergence is still closed form: with the
// marginal's prior and posterior covariances Pm and Pm+ = L L', it is the same
// function of Psi_m = L^-1 Pm L^-T - I (whose eigenvalues are those of
// Pm+^-1 Pm - I) as the whole state's is of Psi.
enum class Marginal { kState, kPosition, kVelocity };

// The divergence a closed-form reward scores.
struct ClosedFormDivergence {
  std::function<double(const StackedMatrix&)> of_matrix;  // f of a stacked Psi
  std::function<double(double)> of_scalar;                // f of a 1-D psi (the hot path)
  // What planners differentiate (the horizon planner knows Renyi's and KL's);
  // none: the reward offers planners no divergence form.
  std::optional<DivergenceForm> form;
};

struct ClosedFormOptions {
  RewardMode mode = RewardMode::kJoint;
  Linearisation linearisation = Linearisation::kJacobian;
  // A marginal other than the whole state needs the Jacobian linearisation
  // and offers planners no divergence form.
  Marginal marginal = Marginal::kState;
};

// The reward; throws ParameterError for options that do not go together.
std::unique_ptr<Reward> make_closed_form_reward(ClosedFormDivergence divergence, const ClosedFormOptions& options);

// The parameters the closed-form rewards share, each a typed handle to put in
// a plugin's schema as it is, and the options read back from them.
const Parameter<std::string>& reward_mode_parameter();
const Parameter<std::string>& linearisation_parameter();
const Parameter<std::string>& marginal_parameter();
// The options a plugin's parameters give; each handle the schema lacks keeps
// its default (mode: joint; linearisation: jacobian; marginal: state).
ClosedFormOptions closed_form_options(const ParameterSet& p);

}  // namespace infosched
