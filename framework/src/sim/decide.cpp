#include "infosched/sim/decide.hpp"

#include <algorithm>
#include <optional>
#include <string>

#include "infosched/errors.hpp"
#include "infosched/policy/reward_objective.hpp"
#include "infosched/sim/decision_problem.hpp"
#include "infosched/sim/stand_off.hpp"

namespace infosched {

DecisionOutcome decide(const Scenario& scenario, std::span<const PlatformMotion> motions, const Policy& policy,
                       const Estimator* estimator, double t, const JointAction& current,
                       std::span<const double> previous_plan, RandomGenerator& rng, bool wall_clock) {
  const std::size_t n = motions.size();
  const bool uses_belief = policy.reward && estimator != nullptr;
  const bool stand_off = policy.stand_off_m > 0.0 && estimator != nullptr;
  BeliefView belief;
  if (uses_belief || stand_off) belief = estimator->belief(t + policy.lookahead_s);
  const DecisionProblem problem =
      decision_problem(scenario, motions, policy, t, uses_belief || stand_off ? &belief : nullptr);
  const std::vector<PlatformAtDecision>& at = problem.platforms;
  const std::vector<std::vector<Vector2>>& allowed = problem.allowed;
  std::vector<Vector2> targets;
  for (const auto& track : problem.stand_off_targets) targets.push_back(track.position);
  const ActionSpace space = problem.space();
  JointAction from = current;
  if (from.empty()) {
    for (std::size_t p = 0; p < n; ++p) from.push_back(space.platform(static_cast<int>(p)).action(0));
  }
  SearchResult result;
  DecisionOutcome out;
  if (uses_belief) {
    const DecisionContext context = problem.context(policy, belief, previous_plan);
    RewardObjective objective(*policy.reward, belief, at, policy.lookahead_s, rng, &context);
    const DecisionBudget& budget = policy.decision_budget;
    std::optional<BudgetMeter> meter;
    if (budget.evaluations > 0 || (wall_clock && budget.wall_ms > 0.0)) {
      meter.emplace(budget, wall_clock);
      objective.charge_to(&*meter);
    }
    try {
      result = policy.search->search(objective, space, from, rng);
    } catch (const BudgetSpent&) {
      // The best action the search had evaluated; the current one if none.
      out.budget_cut = true;
      result = SearchResult{};
      if (objective.best()) {
        result.action = objective.best()->second;
        result.reward = objective.best()->first;
      } else {
        result.action = from;
      }
    }
  } else {
    const ZeroObjective objective(static_cast<int>(n));
    result = policy.search->search(objective, space, from, rng);
  }
  std::string why;
  if (!space.contains(result.action, 1e-6, &why)) {
    throw Error("policy '" + policy.name +
                "': the search returned an action outside the action space at t = " + std::to_string(t) + " s: " + why);
  }
  // The stand-off holds whatever the search: a velocity off the allowed
  // grid that would break it becomes the allowed velocity nearest to it.
  for (std::size_t p = 0; p < n && !targets.empty(); ++p) {
    Vector2& v = result.action[p].velocity;
    if (allowed[p].empty() ||
        nearest_target_distance(at[p].now.position, v, policy.lookahead_s, targets) >= policy.stand_off_m) {
      continue;
    }
    const auto nearest = std::min_element(
        allowed[p].begin(), allowed[p].end(),
        [&](const Vector2& a, const Vector2& b) { return (a - v).squaredNorm() < (b - v).squaredNorm(); });
    v = *nearest;
    result.reward.reset();
    ++out.stand_off_corrections;
  }
  out.action = std::move(result.action);
  out.reward = result.reward;
  out.plan = std::move(result.plan);
  return out;
}

}  // namespace infosched
