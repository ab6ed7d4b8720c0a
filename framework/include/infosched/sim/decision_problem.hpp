#pragma once
// What a decision of a policy is made of at time t, built one way wherever a
// decision is made (the engine's loop, the benchmarks): each platform at t
// (its pose, and its scripted future and path if the policy does not steer
// it, its sensors), its action space under the policy (a controlled
// platform's velocity grid, less the velocities that would break the
// stand-off), and the context a search reads.

#include <span>
#include <vector>

#include "infosched/belief/belief_view.hpp"
#include "infosched/model/platform_motion.hpp"
#include "infosched/policy/policy.hpp"
#include "infosched/search/action_space.hpp"
#include "infosched/search/decision_context.hpp"
#include "infosched/sim/scenario.hpp"

namespace infosched {

struct DecisionProblem {
  double time_s = 0.0;
  std::vector<PlatformAtDecision> platforms;
  std::vector<PlatformActionSpace> spaces;  // one per platform
  // Per platform, the grid velocities a controlled platform may fly (after
  // the stand-off); empty for a platform without a grid.
  std::vector<std::vector<Vector2>> allowed;
  // Whether the policy's stand-off applies (it has one and a belief was
  // given), and what it keeps away from.
  bool stand_off = false;
  std::vector<StandOffTarget> stand_off_targets;

  // Copies the spaces.
  ActionSpace space() const;
  // The context of a search on `belief` (which must outlive it, as must
  // this problem), after `previous_plan`.
  DecisionContext context(const Policy& policy, const BeliefView& belief, std::span<const double> previous_plan) const;
};

// `motions[p]` is platform p's motion with the velocities commanded so far;
// `belief` (may be null) is the belief at t + T, for the stand-off.
DecisionProblem decision_problem(const Scenario& scenario, std::span<const PlatformMotion> motions,
                                 const Policy& policy, double t, const BeliefView* belief);

}  // namespace infosched
