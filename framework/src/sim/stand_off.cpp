#include "infosched/sim/stand_off.hpp"

#include <algorithm>
#include <limits>
#include <map>

namespace infosched {

std::vector<StandOffTarget> stand_off_tracks(const BeliefView& belief) {
  struct Sum {
    Vector2 position = Vector2::Zero();
    Vector2 velocity = Vector2::Zero();
    double weight = 0.0;
  };
  std::map<std::pair<int, int>, Sum> sums;
  for (const auto& c : belief.components) {
    if (!(c.weight > 0.0)) continue;
    Sum& sum = sums[{c.hypothesis, c.target}];
    sum.position += c.weight * position_of(c.mean);
    sum.velocity += c.weight * velocity_of(c.mean);
    sum.weight += c.weight;
  }
  std::vector<StandOffTarget> out;
  for (const auto& [key, sum] : sums) out.push_back({sum.position / sum.weight, sum.velocity / sum.weight});
  return out;
}

std::vector<Vector2> stand_off_targets(const BeliefView& belief) {
  std::vector<Vector2> out;
  for (const auto& t : stand_off_tracks(belief)) out.push_back(t.position);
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
