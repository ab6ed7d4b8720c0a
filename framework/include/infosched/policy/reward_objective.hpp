#pragma once
// The objective a search maximises at one decision: the policy's reward of the
// measurements a joint action would plan, each taken from the platform's pose
// at t_k + T (a controlled platform moves to rho + v T). With the context's
// undetected_weight w > 0, w times the reward of the same plan against the
// belief's undetected cells is added.

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "infosched/model/platform_pose.hpp"
#include "infosched/policy/decision_budget.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/search/decision_context.hpp"

namespace infosched {

class SensorModel;

class RewardObjective final : public Objective {
 public:
  // `belief` is predicted to t_k + T. All references must outlive the object.
  RewardObjective(const Reward& reward, const BeliefView& belief,
                  std::span<const PlatformAtDecision> platforms, double lookahead_s,
                  RandomGenerator& rng, const DecisionContext* context = nullptr);

  RewardObjective(const RewardObjective&) = delete;  // it may refer to its own member
  RewardObjective& operator=(const RewardObjective&) = delete;

  int platform_count() const override { return static_cast<int>(platforms_.size()); }
  double evaluate(std::span<const PlatformAction> joint) const override;
  // For a separable reward, the other platforms' terms are computed once and
  // each candidate costs one sensor's term; any other reward is asked for
  // all candidates at once (Reward::evaluate_alternatives).
  void evaluate_platform(int platform, std::span<const PlatformAction> base,
                         std::span<const PlatformAction> candidates,
                         std::span<double> rewards) const override;
  const DecisionContext* context() const override { return context_; }

  // Every later evaluation is first charged to `meter` (may be null: no
  // budget), which stops the search once it is spent.
  void charge_to(BudgetMeter* meter) { meter_ = meter; }
  // The best joint action evaluated so far and its value (none before the
  // first evaluation).
  const std::optional<std::pair<double, JointAction>>& best() const { return best_; }

 private:
  BudgetMeter* meter_ = nullptr;
  mutable std::optional<std::pair<double, JointAction>> best_;
  void remember(double value, std::span<const PlatformAction> joint) const;
  void evaluate_platform_unmetered(int platform, std::span<const PlatformAction> base,
                                   std::span<const PlatformAction> candidates, std::span<double> rewards) const;
  const Reward& reward_;
  BeliefView combined_;  // declared before belief_, which may refer to it
  const BeliefView& belief_;
  std::span<const PlatformAtDecision> platforms_;
  double lookahead_s_;
  RandomGenerator& rng_;
  const DecisionContext* context_;
  PlannedMeasurement planned(std::size_t platform, const PlatformAction& a) const;
  // `belief`, or with an undetected term the belief and the cells in one
  // (held in combined_).
  const BeliefView& with_undetected(const BeliefView& belief, const DecisionContext* context);
  // A separable reward's term of one platform's action, remembered for this
  // decision: searches revisit the same actions (coordinate passes, the joint
  // product), and each term is a sum over the whole belief.
  double single_term(std::size_t platform, const PlatformAction& a) const;
  bool separable_ = false;
  struct RememberedTerm {
    PlatformAction action;
    double value;
  };
  mutable std::vector<std::vector<RememberedTerm>> terms_;  // per platform
  mutable std::vector<PlannedMeasurement> plan_;  // reused: no allocation per evaluation
  mutable std::vector<PlannedMeasurement> candidates_;
  mutable std::vector<RewardEstimate> estimates_;
};

// For policies without a reward: every action scores zero.
class ZeroObjective final : public Objective {
 public:
  explicit ZeroObjective(int platforms) : platforms_(platforms) {}
  int platform_count() const override { return platforms_; }
  double evaluate(std::span<const PlatformAction>) const override { return 0.0; }

 private:
  int platforms_;
};

}  // namespace infosched
