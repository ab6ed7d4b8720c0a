#pragma once
// One decision of a policy at time t, the one code path of the simulated loop
// (sim/engine.hpp) and of a live loop (`infosched serve`): the belief at
// t + lookahead (what the rewards score and the stand-off keeps away from),
// the policy's search over the platforms' action space from their current
// actions, and the stand-off enforced on what it returns.

#include <optional>
#include <span>
#include <vector>

#include "infosched/math/random.hpp"
#include "infosched/model/platform_motion.hpp"
#include "infosched/policy/policy.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/sim/scenario.hpp"
#include "infosched/tracking/estimator.hpp"

namespace infosched {

struct DecisionOutcome {
  JointAction action;
  std::optional<double> reward;  // unset where the stand-off moved the search's action
  std::vector<double> plan;      // the search's state for the next decision
  int stand_off_corrections = 0;
  // The policy's decision budget stopped the search: the action is the best
  // it had evaluated (the current one if none).
  bool budget_cut = false;
};

// `motions[p]`: platform p's motion with the velocities commanded so far;
// `estimator` may be null (no reward, no stand-off); `current`: each
// platform's action until now (empty: each platform's first action);
// `previous_plan`: the last decision's plan. Throws Error if the search
// returns an action outside the action space. `wall_clock`: whether the
// policy's wall-clock budget applies (a live loop; its evaluations budget
// always does).
DecisionOutcome decide(const Scenario& scenario, std::span<const PlatformMotion> motions, const Policy& policy,
                       const Estimator* estimator, double t, const JointAction& current,
                       std::span<const double> previous_plan, RandomGenerator& rng, bool wall_clock = false);

}  // namespace infosched
