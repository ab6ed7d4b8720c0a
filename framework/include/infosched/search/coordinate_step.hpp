#pragma once
// The step every grid-based search shares: with the other platforms held at
// their current actions, score every discrete action of one platform (in one
// batch through Objective::evaluate_platform) and keep the best.

#include <vector>

#include "infosched/search/action_space.hpp"
#include "infosched/search/action_search.hpp"

namespace infosched {

struct ScoredActions {
  std::vector<PlatformAction> actions;  // the platform's discrete actions, in index order
  std::vector<double> rewards;          // of each, with the others held fixed
  std::size_t best = 0;                 // index of the best (the first of equals)
};

// Scores all discrete actions of `platform` with the rest of `joint` fixed.
ScoredActions score_platform(const Objective& objective, const ActionSpace& space,
                             std::span<const PlatformAction> joint, int platform);

// One pass over the platforms in order, each set to its best action given the
// others. Returns true if any platform changed. `evaluations` is increased by
// the number of objective evaluations.
bool coordinate_pass(const Objective& objective, const ActionSpace& space, JointAction& joint,
                     int& evaluations);

// `previous` if it lies in `space`, else each platform's first action.
JointAction starting_point(const ActionSpace& space, std::span<const PlatformAction> previous);

}  // namespace infosched
