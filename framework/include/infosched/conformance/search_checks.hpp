#pragma once
// The contract every action-search plugin must meet, checked on test action
// spaces and objectives with known optima.

#include <cstdint>

#include "infosched/conformance/check_result.hpp"
#include "infosched/search/action_search.hpp"

namespace infosched::conformance {

struct SearchCheckOptions {
  std::uint64_t seed = 20261213;
  int trials = 20;
};

// The result is inside the action space (several spaces, seeds, objectives).
CheckResult check_search_inside_space(const ActionSearch& search, const SearchCheckOptions& o = {});
// The same generator seed gives the same action.
CheckResult check_search_deterministic(const ActionSearch& search, const SearchCheckOptions& o = {});
// Exhaustive searches find the optimum of random discrete objectives; other
// optimising searches do at least as well as the median action of a smooth
// objective. Skipped for non-optimising baselines.
CheckResult check_search_finds_optimum(const ActionSearch& search, const SearchCheckOptions& o = {});
// A reported reward equals the objective at the returned action.
CheckResult check_search_reports_reward(const ActionSearch& search, const SearchCheckOptions& o = {});

// With a DecisionContext (Objective::context(): a belief of two targets seen
// by 2-D position sensors, the Renyi closed form, one controlled platform with
// continuous velocities and a scripted one, a 300 m stand-off from a target
// the unconstrained search would approach), the search's result is inside
// the space, the same for the same seed, its reported reward the objective's;
// its plan, handed back as the next decision's previous_plan, is accepted. A
// search that plans ahead (SearchCapabilities::plans_ahead) must also keep the
// stand-off itself.
CheckResult check_search_with_decision_context(const ActionSearch& search, const SearchCheckOptions& o = {});

CheckReport check_search(const ActionSearch& search, const SearchCheckOptions& o = {});

}  // namespace infosched::conformance
