#pragma once
// What a search maximises: the reward of a joint action. Built by the
// framework for each decision from the policy's reward and the belief.

#include <span>

#include "infosched/search/platform_action.hpp"

namespace infosched {

struct DecisionContext;

class Objective {
 public:
  virtual ~Objective();

  // Number of platforms a joint action must cover.
  virtual int platform_count() const = 0;

  // Reward of `joint` (one action per platform). Finite.
  virtual double evaluate(std::span<const PlatformAction> joint) const = 0;

  // Rewards of replacing platform `platform`'s action in `base` by each of
  // `candidates`, written to `rewards` (same size as candidates). The default
  // calls evaluate() once per candidate; implementations may vectorise.
  virtual void evaluate_platform(int platform, std::span<const PlatformAction> base,
                                 std::span<const PlatformAction> candidates,
                                 std::span<double> rewards) const;

  // What the objective is made of, for searches that plan several steps
  // ahead or keep the stand-off themselves (search/decision_context.hpp);
  // null for objectives that are not a reward of the belief.
  virtual const DecisionContext* context() const;
};

}  // namespace infosched
