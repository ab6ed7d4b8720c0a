#pragma once
// The parameters the closed-form divergence rewards share: the mode
// (separable or joint), the linearisation (Jacobian or unscented) and the
// marginal scored (whole state, position or velocity). Each is a typed
// handle, put in the schema as it is and read back with the function below it.

#include "infosched/parameters/parameter.hpp"
#include "infosched/reward/closed_form_reward.hpp"

namespace infosched {

inline const Parameter<std::string>& reward_mode_parameter() {
  static const Parameter<std::string> mode =
      Parameter<std::string>("mode",
                             "joint: the planned sensors' measurements stacked per component, in expectation "
                             "over which arrive (redundant sensors are worth less together); separable: the "
                             "paper's mean over sensors, each scored alone (needed by the horizon planner)")
          .defaults_to("joint")
          .one_of({"separable", "joint"});
  return mode;
}

inline RewardMode reward_mode(const ParameterSet& p) {
  return p[reward_mode_parameter()] == "joint" ? RewardMode::kJoint : RewardMode::kSeparable;
}

inline const Parameter<std::string>& linearisation_parameter() {
  static const Parameter<std::string> linearisation =
      Parameter<std::string>("linearisation",
                             "jacobian: Psi from the Jacobian at the component mean (the paper); unscented: "
                             "from the unscented transform of the component (bounded at short range)")
          .defaults_to("jacobian")
          .one_of({"jacobian", "unscented"});
  return linearisation;
}

inline Linearisation linearisation(const ParameterSet& p) {
  return p[linearisation_parameter()] == "unscented" ? Linearisation::kUnscented : Linearisation::kJacobian;
}

inline const Parameter<std::string>& marginal_parameter() {
  static const Parameter<std::string> marginal =
      Parameter<std::string>("marginal",
                             "state: the divergence of the whole state (the paper); position or velocity: of "
                             "that marginal only (needs linearisation jacobian; not for the horizon planner)")
          .defaults_to("state")
          .one_of({"state", "position", "velocity"});
  return marginal;
}

inline Marginal marginal(const ParameterSet& p) {
  const std::string& m = p[marginal_parameter()];
  return m == "position" ? Marginal::kPosition : m == "velocity" ? Marginal::kVelocity : Marginal::kState;
}

}  // namespace infosched
