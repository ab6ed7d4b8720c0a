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

CheckReport check_search(const ActionSearch& search, const SearchCheckOptions& o = {});

}  // namespace infosched::conformance
