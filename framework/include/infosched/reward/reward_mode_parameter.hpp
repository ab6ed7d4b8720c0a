#pragma once
// The `mode` parameter the divergence rewards share: separable or joint.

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

inline RewardMode reward_mode(const ParameterSet& p) {
  return p.string("mode") == "joint" ? RewardMode::kJoint : RewardMode::kSeparable;
}

}  // namespace infosched
