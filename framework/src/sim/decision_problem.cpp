#include "infosched/sim/decision_problem.hpp"

#include "infosched/errors.hpp"
#include "infosched/sim/stand_off.hpp"

namespace infosched {

ActionSpace DecisionProblem::space() const { return ActionSpace(spaces); }

DecisionContext DecisionProblem::context(const Policy& policy, const BeliefView& belief,
                                         std::span<const double> previous_plan) const {
  DecisionContext context;
  context.belief = &belief;
  context.reward = policy.reward.get();
  context.platforms = platforms;
  context.step_s = policy.lookahead_s;
  context.stand_off_m = stand_off ? policy.stand_off_m : 0.0;
  context.stand_off_targets = stand_off_targets;
  context.undetected_weight = policy.undetected_weight;
  context.previous_plan = previous_plan;
  return context;
}

DecisionProblem decision_problem(const Scenario& scenario, std::span<const PlatformMotion> motions,
                                 const Policy& policy, double t, const BeliefView* belief) {
  const std::size_t n = motions.size();
  if (policy.platforms.size() != n || scenario.platforms.size() != n) {
    throw ParameterError("policy '" + policy.name + "' has choices for " + std::to_string(policy.platforms.size()) +
                         " platforms; the decision has " + std::to_string(n) + " motions of " +
                         std::to_string(scenario.platforms.size()) + " platforms");
  }
  DecisionProblem d;
  d.time_s = t;
  d.stand_off = policy.stand_off_m > 0.0 && belief != nullptr;
  if (d.stand_off) d.stand_off_targets = stand_off_tracks(*belief);
  std::vector<Vector2> targets;
  for (const auto& track : d.stand_off_targets) targets.push_back(track.position);
  d.allowed.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const PlatformChoices& choices = policy.platforms[p];
    const PlatformMotion& motion = motions[p];
    PlatformAtDecision a;
    a.now = motion.pose(t);
    a.scripted_future = motion.pose(t + policy.lookahead_s);
    a.controlled = motion.controllable();
    if (!a.controlled) {
      for (int step = 1; step <= kMaxPlanSteps; ++step) a.scripted_path.push_back(motion.pose(t + step * policy.lookahead_s));
    }
    for (const auto& s : scenario.platforms[p].sensors) a.sensors.push_back(s.model.get());
    std::vector<Vector2> velocities;
    double continuous = 0.0;
    if (motion.controllable() && choices.directions > 0) {
      velocities = velocity_grid(choices.directions, choices.speeds, motion.max_speed_mps());
      if (!targets.empty()) {
        velocities = velocities_keeping_stand_off(velocities, a.now.position, policy.lookahead_s, targets,
                                                  policy.stand_off_m);
      }
      d.allowed[p] = velocities;
      if (choices.continuous_velocity) continuous = motion.max_speed_mps();
    } else {
      velocities = {motion.controllable() ? Vector2::Zero() : a.now.velocity};
    }
    d.spaces.emplace_back(choices.sensors, std::move(velocities), continuous);
    d.platforms.push_back(std::move(a));
  }
  return d;
}

}  // namespace infosched
