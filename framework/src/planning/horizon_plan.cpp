#include "planning/horizon_plan.hpp"

#include <algorithm>
#include <limits>

#include "infosched/errors.hpp"
#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/model/constant_velocity.hpp"
#include "infosched/tracking/belief_reduction.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

namespace {

// The belief's components, each (hypothesis, target) reduced to its share of
// `max_components` (0: all), keeping its weight, mean and covariance.
std::vector<GaussianComponent> planning_components(const BeliefView& belief, int max_components) {
  BeliefView reduced;
  for (const auto& c : belief.components) {
    if (c.weight > 0.0) reduced.components.push_back(c);
  }
  reduce_belief(reduced, static_cast<std::size_t>(std::max(0, max_components)));
  std::vector<GaussianComponent> out;
  out.reserve(reduced.components.size());
  for (const auto& c : reduced.components) out.push_back({c.weight, c.mean, c.covariance});
  return out;
}

}  // namespace

HorizonPlan::HorizonPlan(const DecisionContext& context, const ActionSpace& space,
                                   std::span<const PlatformAction> base, const HorizonOptions& options)
    : context_(context),
      steps_(options.steps),
      stand_off_weight_(options.stand_off_weight),
      base_(base.begin(), base.end()) {
  if (steps_ < 1 || steps_ > kMaxPlanSteps) {
    throw ParameterError("a plan has 1 to " + std::to_string(kMaxPlanSteps) + " steps, not " + std::to_string(steps_));
  }
  if (context_.belief == nullptr || context_.reward == nullptr) {
    throw ParameterError("planning ahead needs the belief and the policy's reward (a policy without a reward has neither)");
  }
  const auto form = context_.reward->divergence_form();
  if (!form) {
    throw ParameterError("planning ahead differentiates the reward's closed form; this reward has none (use renyi or kl)");
  }
  if (!form->separable) {
    throw ParameterError("planning ahead supports separable rewards only (mode: separable); the joint reward's "
                         "expectation over detection patterns is not differentiated");
  }
  form_ = *form;
  if (!(context_.step_s > 0.0)) throw ParameterError("planning ahead needs a positive look-ahead T");
  const std::size_t n = context_.platforms.size();
  if (static_cast<int>(n) != space.platform_count() || base_.size() != n) {
    throw ParameterError("the decision context, action space and base action disagree on the number of platforms");
  }
  planned_index_.assign(n, -1);
  fixed_velocity_.assign(n, Vector2::Zero());
  choices_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const PlatformActionSpace& s = space.platform(static_cast<int>(k));
    const PlatformAtDecision& at = context_.platforms[k];
    for (const auto& sensor : s.sensors()) {
      for (const auto& setting : sensor.settings) choices_[k].push_back({sensor.sensor, setting});
    }
    if (at.controlled && s.continuous_velocity()) {
      planned_index_[k] = static_cast<int>(planned_.size());
      planned_.push_back(static_cast<int>(k));
      max_speed_.push_back(s.max_speed_mps());
    } else if (at.controlled) {
      fixed_velocity_[k] = base_[k].velocity;
    } else if (static_cast<int>(at.scripted_path.size()) < steps_) {
      throw ParameterError("platform " + std::to_string(k) + " has no scripted poses for " + std::to_string(steps_) +
                           " steps");
    }
  }
  if (planned_.empty()) {
    throw ParameterError("planning ahead steers platforms with continuous velocities; this action space has none "
                         "(give a velocity-controlled platform `velocities: {..., continuous: true}`)");
  }
  transition_ = cv_transition(context_.step_s);
  process_noise_ = cv_process_noise(context_.belief->process_noise_q, context_.step_s);
  const auto add = [&](double weight, const StateVector& start, const StateMatrix& covariance) {
    Component component;
    component.weight = weight;
    component.covariance = covariance;
    StateVector mean = start;
    for (int step = 0; step < steps_; ++step) {
      component.mean.push_back(mean);
      mean = transition_ * mean;
    }
    components_.push_back(std::move(component));
  };
  for (const GaussianComponent& c : planning_components(*context_.belief, options.max_components)) {
    add(c.weight, c.mean, c.covariance);
  }
  // The undetected cells are planned as further components, with their
  // weight in the objective (DecisionContext::undetected_weight).
  if (context_.undetected_weight > 0.0) {
    for (const BeliefComponent& c : context_.belief->undetected) {
      add(context_.undetected_weight * c.weight, c.mean, c.covariance);
    }
  }
  measured_.resize(static_cast<std::size_t>(steps_) * n);
  fixed_.resize(static_cast<std::size_t>(steps_) * n);
  for (int step = 0; step < steps_; ++step) {
    for (std::size_t k = 0; k < n; ++k) {
      if (planned_index_[k] < 0) fixed_[static_cast<std::size_t>(step) * n + k].resize(choices_[k].size());
    }
  }
}

std::vector<double> HorizonPlan::parameters_holding(std::span<const PlatformAction> joint) const {
  std::vector<double> out(static_cast<std::size_t>(parameter_count()));
  for (std::size_t i = 0; i < planned_.size(); ++i) {
    const Vector2 q =
        unsquashed_velocity(joint[static_cast<std::size_t>(planned_[i])].velocity, max_speed_[i]);
    for (int step = 0; step < steps_; ++step) {
      const std::size_t at = 2 * (static_cast<std::size_t>(step) * planned_.size() + i);
      out[at] = q.x();
      out[at + 1] = q.y();
    }
  }
  return out;
}

std::vector<double> HorizonPlan::parameters_shifted(std::span<const double> previous) const {
  const std::size_t per_step = 2 * planned_.size();
  if (previous.empty() || previous.size() % per_step != 0) return {};
  const std::size_t old_steps = previous.size() / per_step;
  std::vector<double> out;
  for (int step = 0; step < steps_; ++step) {
    const std::size_t from = std::min(static_cast<std::size_t>(step) + 1, old_steps - 1);
    out.insert(out.end(), previous.begin() + static_cast<std::ptrdiff_t>(from * per_step),
               previous.begin() + static_cast<std::ptrdiff_t>((from + 1) * per_step));
  }
  return out;
}

PlatformPose HorizonPlan::pose_at(int platform, int step, const Vector2& position) const {
  const PlatformAtDecision& at = context_.platforms[static_cast<std::size_t>(platform)];
  if (!at.controlled) return at.scripted_path[static_cast<std::size_t>(step)];
  PlatformPose pose;
  pose.position = position;
  pose.time_s = at.now.time_s + (step + 1) * context_.step_s;
  return pose;
}

double HorizonPlan::score(int platform, std::size_t index, const PlatformPose& pose, int step,
                               const std::vector<StateMatrix>& cov) {
  const Choice& choice = choices_[static_cast<std::size_t>(platform)][index];
  const SensorModel& sensor =
      *context_.platforms[static_cast<std::size_t>(platform)].sensors.at(static_cast<std::size_t>(choice.sensor));
  const bool fixed = planned_index_[static_cast<std::size_t>(platform)] < 0;
  FixedView* view = fixed ? &fixed_[static_cast<std::size_t>(step) * context_.platforms.size() +
                                    static_cast<std::size_t>(platform)][index]
                          : nullptr;
  // A planned platform's view moves with the plan: computed anew, not kept.
  FixedView fresh;
  FixedView& v = view != nullptr ? *view : fresh;
  if (!v.scored) {
    v.sensor.resize(components_.size());
    v.sensor_valid.assign(components_.size(), 0);
    for (std::size_t c = 0; c < components_.size(); ++c) {
      const StateVector& mean = components_[c].mean[static_cast<std::size_t>(step)];
      try {
        v.sensor[c] = {sensor.jacobian(mean, pose, choice.setting), sensor.noise_covariance(mean, pose, choice.setting),
                       sensor.detection_probability(mean, pose, choice.setting)};
        v.sensor_valid[c] = 1;
      } catch (const DegenerateGeometryError&) {
        // nothing to learn of this component from here
      }
    }
    v.scored = view != nullptr;
  }
  double total = 0.0;
  for (std::size_t c = 0; c < components_.size(); ++c) {
    if (v.sensor_valid[c]) total += components_[c].weight * gain(v.sensor[c], cov[c]);
  }
  return total;
}

void HorizonPlan::linearise(Measured& m, int platform, const PlatformPose& pose, int step) {
  const auto k = static_cast<std::size_t>(platform);
  const Choice& chosen = choices_[k][static_cast<std::size_t>(m.choice)];
  const bool fixed = planned_index_[k] < 0;
  if (fixed && m.linearised_choice == m.choice) return;
  FixedView* view = fixed ? &fixed_[static_cast<std::size_t>(step) * context_.platforms.size() + k]
                                   [static_cast<std::size_t>(m.choice)]
                          : nullptr;
  if (view == nullptr || !view->linearised) {
    const SensorModel& sensor = *context_.platforms[k].sensors.at(static_cast<std::size_t>(chosen.sensor));
    m.linearisation.resize(components_.size());
    m.valid.assign(components_.size(), 0);
    for (std::size_t c = 0; c < components_.size(); ++c) {
      try {
        m.linearisation[c] = linearise_with_position_derivatives(
            sensor, components_[c].mean[static_cast<std::size_t>(step)], pose, chosen.setting);
        m.valid[c] = 1;
      } catch (const DegenerateGeometryError&) {
        // the sensor cannot measure this component from here: it teaches nothing
      }
    }
    if (view != nullptr) {
      view->linearisation = m.linearisation;
      view->valid = m.valid;
      view->linearised = true;
    }
  } else {
    m.linearisation = view->linearisation;
    m.valid = view->valid;
  }
  m.linearised_choice = m.choice;
  std::array<bool, 4> used{};
  m.scalar = true;
  for (std::size_t c = 0; c < components_.size(); ++c) {
    if (!m.valid[c]) continue;
    const LinearisationAtPose& l = m.linearisation[c];
    m.scalar = m.scalar && l.jacobian.rows() == 1;
    for (int row = 0; row < l.jacobian.rows(); ++row) {
      for (int col = 0; col < 4; ++col) {
        used[static_cast<std::size_t>(col)] = used[static_cast<std::size_t>(col)] || l.jacobian(row, col) != 0.0 ||
                                              l.d_jacobian[0](row, col) != 0.0 || l.d_jacobian[1](row, col) != 0.0;
      }
    }
  }
  m.column_count = 0;
  for (int col = 0; col < 4; ++col) {
    if (used[static_cast<std::size_t>(col)]) m.columns[static_cast<std::size_t>(m.column_count++)] = col;
  }
}

double HorizonPlan::prepare(std::span<const double> parameters) {
  if (static_cast<int>(parameters.size()) != parameter_count()) {
    throw ParameterError("a plan of " + std::to_string(parameter_count()) + " parameters was expected, not " +
                         std::to_string(parameters.size()));
  }
  const std::size_t n = context_.platforms.size();
  bool choosing = false;
  for (const auto& c : choices_) choosing = choosing || c.size() > 1;
  choosing = choosing && !hold_choices_;
  std::vector<StateMatrix> cov;
  for (const auto& c : components_) cov.push_back(c.covariance);
  const Positions where = positions(parameters.data(), false);
  const Vector2 zero = Vector2::Zero();
  for (int step = 0; step < steps_; ++step) {
    std::vector<StateMatrix> next = cov;
    for (std::size_t k = 0; k < n; ++k) {
      const Vector2& at = where.at[static_cast<std::size_t>(step) * n + k];
      const PlatformPose pose = pose_at(static_cast<int>(k), step, at);
      Measured& m = measured_[static_cast<std::size_t>(step) * n + k];
      m.position = at;
      if (hold_choices_) {
        linearise(m, static_cast<int>(k), pose, step);
        continue;
      }
      m.choice = 0;
      if (choices_[k].size() > 1) {
        double best = -1.0;
        for (std::size_t i = 0; i < choices_[k].size(); ++i) {
          const double value = score(static_cast<int>(k), i, pose, step, cov);
          if (value > best) {
            best = value;
            m.choice = static_cast<int>(i);
          }
        }
      }
      linearise(m, static_cast<int>(k), pose, step);
      if (choosing) {
        for (std::size_t c = 0; c < components_.size(); ++c) {
          if (m.valid[c]) update(lifted(m.linearisation[c], zero), next[c]);
        }
      }
    }
    if (choosing) {
      for (auto& p : next) p = transition_ * p * transition_.transpose() + process_noise_;
      cov = std::move(next);
    }
  }
  return value(parameters.data(), nullptr);
}

bool HorizonPlan::keeps_stand_off(const Vector2& position) const {
  for (const auto& target : context_.stand_off_targets) {
    if ((position - target.position).norm() < context_.stand_off_m) return false;
  }
  return true;
}

Vector2 HorizonPlan::nearest_step_keeping_stand_off(const Vector2& from, const Vector2& to, double reach) const {
  if (keeps_stand_off(to)) return to;
  std::vector<Vector2> candidates;
  for (const auto& target : context_.stand_off_targets) {
    const Vector2 gap = to - target.position;
    const Vector2 out = gap.norm() > 0.0 ? Vector2(gap.normalized()) : Vector2(1.0, 0.0);
    candidates.push_back(target.position + context_.stand_off_m * (1.0 + 1e-9) * out);
  }
  constexpr int kHeadings = 144;
  for (int i = 0; i < kHeadings; ++i) {
    const double angle = 2.0 * 3.14159265358979323846 * i / kHeadings;
    for (double share : {1.0, 0.75, 0.5, 0.25}) {
      candidates.push_back(from + share * reach * Vector2(std::cos(angle), std::sin(angle)));
    }
  }
  candidates.push_back(from);
  Vector2 best = to;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const auto& c : candidates) {
    if ((c - from).norm() > reach * (1.0 + 1e-12) || !keeps_stand_off(c)) continue;
    const double d = (c - to).norm();
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;  // `to` itself if nothing within reach keeps it (the framework then falls back)
}

JointAction HorizonPlan::first_action() const {
  JointAction out = base_;
  const std::size_t n = context_.platforms.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Choice& chosen = choices_[k][static_cast<std::size_t>(measured_[k].choice)];
    out[k].sensor = chosen.sensor;
    out[k].setting = chosen.setting;
    if (planned_index_[k] >= 0) {
      const Vector2 from = context_.platforms[k].now.position;
      Vector2 to = measured_[k].position;
      // The penalty leaves a plan slightly inside a circle where the reward
      // pulls hard: fly instead the nearest step that keeps out of every
      // circle (the radial push, or else a fine polar set within reach).
      if (context_.stand_off_m > 0.0) {
        const double reach = max_speed_[static_cast<std::size_t>(planned_index_[k])] * context_.step_s;
        to = nearest_step_keeping_stand_off(from, to, reach);
      }
      out[k].velocity = (to - from) / context_.step_s;
    }
  }
  return out;
}

}  // namespace infosched
