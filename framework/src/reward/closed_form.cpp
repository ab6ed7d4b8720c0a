#include "infosched/reward/closed_form.hpp"

#include "infosched/reward/closed_form_reward.hpp"

namespace infosched {

std::unique_ptr<Reward> make_closed_form_reward(ClosedFormDivergence divergence, const ClosedFormOptions& options) {
  return std::make_unique<ClosedFormReward>(options.mode, std::move(divergence.of_matrix),
                                            std::move(divergence.of_scalar), options.linearisation, divergence.form,
                                            options.marginal);
}

const Parameter<std::string>& reward_mode_parameter() {
  static const Parameter<std::string> mode =
      Parameter<std::string>("mode",
                             "joint: the planned sensors' measurements stacked per component, in expectation "
                             "over which arrive (redundant sensors are worth less together); separable: the "
                             "paper's mean over sensors, each scored alone (needed by the horizon planner)")
          .defaults_to("joint")
          .one_of({"separable", "joint"});
  return mode;
}

const Parameter<std::string>& linearisation_parameter() {
  static const Parameter<std::string> linearisation =
      Parameter<std::string>("linearisation",
                             "jacobian: Psi from the Jacobian at the component mean (the paper); unscented: "
                             "from the unscented transform of the component (bounded at short range)")
          .defaults_to("jacobian")
          .one_of({"jacobian", "unscented"});
  return linearisation;
}

const Parameter<std::string>& marginal_parameter() {
  static const Parameter<std::string> marginal =
      Parameter<std::string>("marginal",
                             "state: the divergence of the whole state (the paper); position or velocity: of "
                             "that marginal only (needs linearisation jacobian; not for the horizon planner)")
          .defaults_to("state")
          .one_of({"state", "position", "velocity"});
  return marginal;
}

ClosedFormOptions closed_form_options(const ParameterSet& p) {
  ClosedFormOptions o;
  if (p.has(reward_mode_parameter().name())) {
    o.mode = p[reward_mode_parameter()] == "joint" ? RewardMode::kJoint : RewardMode::kSeparable;
  }
  if (p.has(linearisation_parameter().name())) {
    o.linearisation =
        p[linearisation_parameter()] == "unscented" ? Linearisation::kUnscented : Linearisation::kJacobian;
  }
  if (p.has(marginal_parameter().name())) {
    const std::string& m = p[marginal_parameter()];
    o.marginal = m == "position" ? Marginal::kPosition : m == "velocity" ? Marginal::kVelocity : Marginal::kState;
  }
  return o;
}

}  // namespace infosched
