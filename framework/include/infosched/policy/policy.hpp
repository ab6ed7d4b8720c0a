#pragma once
// A policy = reward + search + action space + look-ahead (paper §IV–V).

#include <memory>
#include <string>
#include <vector>

#include "infosched/policy/decision_budget.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/search/action_space.hpp"

namespace infosched {

// What one platform may choose under the policy.
struct PlatformChoices {
  std::vector<SensorChoice> sensors;  // non-empty
  // Velocity grid for controlled platforms: p directions x q speeds (paper §V-B),
  // v = (j v_max / q) [cos(2 pi i / p), sin(2 pi i / p)]. 0 directions: hold
  // the platform still (a controlled platform) or follow its script.
  int directions = 0;
  int speeds = 0;
  // Offer the whole disk |v| <= v_max to continuous searches.
  bool continuous_velocity = false;
};

struct Policy {
  std::string name;
  std::shared_ptr<const Reward> reward;  // null: baselines that ignore the belief
  std::shared_ptr<const ActionSearch> search;
  double lookahead_s = 2.0;  // T: rewards are evaluated at t_k + T
  // Each controlled platform keeps at least this distance (m) at t_k + T from
  // every target position the belief holds (each retained hypothesis' track
  // means); 0: off. See stand_off.hpp.
  double stand_off_m = 0.0;
  // The reward of the belief's undetected cells (BeliefView::undetected),
  // times this, is added to that of its tracks: what finding a target not
  // yet detected is worth; 0: off. See DecisionContext::undetected_weight.
  double undetected_weight = 0.0;
  // What one decision may spend (decision_budget.hpp); zeros: no limit.
  DecisionBudget decision_budget;
  std::vector<PlatformChoices> platforms;  // one per scenario platform
};

// The p x q velocity grid of paper §V-B.
std::vector<Vector2> velocity_grid(int directions, int speeds, double max_speed_mps);

}  // namespace infosched
