#include "infosched/sim/stand_off.hpp"

#include <algorithm>
#include <limits>
#include <map>

namespace infosched {

std::vector<Vector2> stand_off_targets(const BeliefView& belief) {
  std::map<std::pair<int, int>, std::pair<Vector2, double>> sums;
  for (const auto& c : belief.components) {
    if (!(c.weight > 0.0)) continue;
    auto& [position, weight] = sums.try_emplace({c.hypothesis, c.target}, Vector2::Zero(), 0.0).first->second;
    position += c.weight * Vector2(c.mean[kX], c.mean[kY]);
    weight += c.weight;
  }
  std::vector<Vector2> out;
  for (const auto& [key, sum] : sums) out.push_back(sum.first / sum.second);
  return out;
}

double nearest_target_distance(const Vector2& position, const Vector2& velocity, double lookahead_s,
                               const std::vector<Vector2>& targets) {
  const Vector2 planned = position + velocity * lookahead_s;
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& t : targets) nearest = std::min(nearest, (planned - t).norm());
  return nearest;
}

std::vector<Vector2> velocities_keeping_stand_off(const std::vector<Vector2>& candidates, const Vector2& position,
                                                  double lookahead_s, const std::vector<Vector2>& targets,
                                                  double stand_off_m) {
  std::vector<Vector2> kept;
  double farthest = -1.0;
  Vector2 best = candidates.empty() ? Vector2::Zero() : candidates.front();
  for (const auto& v : candidates) {
    const double d = nearest_target_distance(position, v, lookahead_s, targets);
    if (d >= stand_off_m) kept.push_back(v);
    if (d > farthest) {
      farthest = d;
      best = v;
    }
  }
  if (kept.empty() && !candidates.empty()) kept.push_back(best);
  return kept;
}

}  // namespace infosched
