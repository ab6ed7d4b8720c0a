#include "infosched/search/coordinate_step.hpp"

#include <algorithm>

namespace infosched {

ScoredActions score_platform(const Objective& objective, const ActionSpace& space,
                             std::span<const PlatformAction> joint, int platform) {
  ScoredActions s;
  s.actions = space.platform(platform).enumerate();
  s.rewards.resize(s.actions.size());
  objective.evaluate_platform(platform, joint, s.actions, s.rewards);
  for (std::size_t i = 1; i < s.rewards.size(); ++i) {
    if (s.rewards[i] > s.rewards[s.best]) s.best = i;
  }
  return s;
}

bool coordinate_pass(const Objective& objective, const ActionSpace& space, JointAction& joint,
                     int& evaluations) {
  bool changed = false;
  for (int p = 0; p < space.platform_count(); ++p) {
    const ScoredActions s = score_platform(objective, space, joint, p);
    evaluations += static_cast<int>(s.actions.size());
    // Keep the current action unless another is strictly better (no cycling on ties).
    const auto current = static_cast<std::size_t>(
        std::find(s.actions.begin(), s.actions.end(), joint[static_cast<std::size_t>(p)]) - s.actions.begin());
    if (current < s.actions.size() && !(s.rewards[s.best] > s.rewards[current])) continue;
    if (!(joint[static_cast<std::size_t>(p)] == s.actions[s.best])) {
      joint[static_cast<std::size_t>(p)] = s.actions[s.best];
      changed = true;
    }
  }
  return changed;
}

JointAction starting_point(const ActionSpace& space, std::span<const PlatformAction> previous) {
  JointAction start;
  for (int p = 0; p < space.platform_count(); ++p) {
    const auto i = static_cast<std::size_t>(p);
    if (i < previous.size() && space.platform(p).contains(previous[i])) {
      start.push_back(previous[i]);
    } else {
      start.push_back(space.platform(p).action(0));
    }
  }
  return start;
}

}  // namespace infosched
