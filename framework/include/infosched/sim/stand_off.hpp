#pragma once
// The stand-off of a policy: a controlled platform keeps at least a distance
// D at t_k + T (where the rewards place it) from every target position the
// belief holds — the weighted mean position of each (hypothesis, target) the
// belief view retains, so every plausible target is avoided, not only the
// most probable. Two parts, so that it holds for any search:
// - discrete searches see only the velocities that keep it (if none does,
//   the one that comes farthest from the nearest target);
// - a search's result whose velocity would break it (a continuous search,
//   or blending) is replaced by the allowed discrete velocity nearest to it.

#include <vector>

#include "infosched/math/types.hpp"
#include "infosched/belief/belief_view.hpp"
#include "infosched/search/decision_context.hpp"

namespace infosched {

// The targets' weighted mean positions and velocities at belief.time_s: one
// per (hypothesis, target).
std::vector<StandOffTarget> stand_off_tracks(const BeliefView& belief);
// Their positions only.
std::vector<Vector2> stand_off_targets(const BeliefView& belief);

// Distance at t + T from `targets` of a platform at `position` flying `velocity`.
double nearest_target_distance(const Vector2& position, const Vector2& velocity, double lookahead_s,
                               const std::vector<Vector2>& targets);

// The velocities of `candidates` that keep `stand_off_m`; never empty when
// `candidates` is not (the farthest one when none keeps it).
std::vector<Vector2> velocities_keeping_stand_off(const std::vector<Vector2>& candidates, const Vector2& position,
                                                  double lookahead_s, const std::vector<Vector2>& targets,
                                                  double stand_off_m);

}  // namespace infosched
