#pragma once
// What a decision is made of, for searches that need more than the
// objective's values: a planner that looks several steps ahead predicts the
// belief along its plan and differentiates the reward's closed form, and a
// continuous search keeps the stand-off as a constraint. The framework builds
// one per decision (Objective::context()).

#include <span>
#include <vector>

#include "infosched/model/platform_pose.hpp"
#include "infosched/belief/belief_view.hpp"
#include "infosched/reward/reward.hpp"

namespace infosched {

class SensorModel;

// The longest plan the framework prepares scripted poses for.
inline constexpr int kMaxPlanSteps = 10;

struct PlatformAtDecision {
  PlatformPose now;               // pose at t_k
  PlatformPose scripted_future;   // pose at t_k + T if the platform is not controlled
  // Poses at t_k + n T, n = 1..kMaxPlanSteps, if the platform is not
  // controlled (scripted_path[0] == scripted_future); empty otherwise.
  std::vector<PlatformPose> scripted_path;
  bool controlled = false;
  std::vector<const SensorModel*> sensors;  // by index on the platform
};

// A position the stand-off keeps away from: one (hypothesis, target) of the
// belief, its weighted mean at belief.time_s and its mean velocity (to place
// it further along a plan).
struct StandOffTarget {
  Vector2 position = Vector2::Zero();
  Vector2 velocity = Vector2::Zero();
};

struct DecisionContext {
  const BeliefView* belief = nullptr;  // predicted to t_k + T
  const Reward* reward = nullptr;
  std::span<const PlatformAtDecision> platforms;
  double step_s = 0.0;  // T: the look-ahead, one step of a plan
  // Each controlled platform keeps at least stand_off_m (0: off) from every
  // target of `stand_off_targets` at every planned position.
  double stand_off_m = 0.0;
  std::vector<StandOffTarget> stand_off_targets;
  // The objective is reward(belief's tracks) + undetected_weight x
  // reward(belief's undetected cells, each weighted by its expected number
  // of targets): the second term is the information the first detections of
  // targets not yet tracked would bring, taken as the same closed form of a
  // cell-sized Gaussian at each cell (BeliefView::undetected). 0: off.
  double undetected_weight = 0.0;
  // The search's SearchResult::plan from this run's previous decision (empty
  // at the first).
  std::span<const double> previous_plan;
};

}  // namespace infosched
