#pragma once
// The parameters the closed-form divergence rewards share: the mode
// (separable or joint), the linearisation (Jacobian or unscented) and the
// marginal scored (whole state, position or velocity).

#include "infosched/plugin/parameter.hpp"
#include "infosched/reward/closed_form_reward.hpp"

namespace infosched {

inline ParameterSpec reward_mode_parameter() {
  return ParameterSpec::string("mode",
                               "separable: the paper's sum over sensors; joint: stacked measurements of all "
                               "planned sensors per component")
      .defaults_to(std::string("separable"))
      .one_of({"separable", "joint"});
}

inline ParameterSpec linearisation_parameter() {
  return ParameterSpec::string("linearisation",
                               "jacobian: Psi from the Jacobian at the component mean (the paper); unscented: "
                               "from the unscented transform of the component (bounded at short range)")
      .defaults_to(std::string("jacobian"))
      .one_of({"jacobian", "unscented"});
}

inline Linearisation linearisation(const ParameterSet& p) {
  return p.string("linearisation") == "unscented" ? Linearisation::kUnscented : Linearisation::kJacobian;
}

inline ParameterSpec marginal_parameter() {
  return ParameterSpec::string("marginal",
                               "state: the divergence of the whole state (the paper); position or velocity: of "
                               "that marginal only (needs linearisation jacobian; not for the horizon planner)")
      .defaults_to(std::string("state"))
      .one_of({"state", "position", "velocity"});
}

inline Marginal marginal(const ParameterSet& p) {
  const std::string& m = p.string("marginal");
  return m == "position" ? Marginal::kPosition : m == "velocity" ? Marginal::kVelocity : Marginal::kState;
}

inline RewardMode reward_mode(const ParameterSet& p) {
  return p.string("mode") == "joint" ? RewardMode::kJoint : RewardMode::kSeparable;
}

}  // namespace infosched
