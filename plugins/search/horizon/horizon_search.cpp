// Search plugin `horizon`: plans the velocities of every platform with
// continuous velocities h steps ahead (each step one look-ahead T) and flies
// the first step (receding horizon). The objective is HorizonObjective (the
// policy's closed-form reward summed along the plan, on a belief propagated
// with each planned measurement's expected update); it is maximised by
// ceres::GradientProblemSolver (L-BFGS) with the objective's own
// reverse-mode gradient, from several starts: the best grid action held
// over the horizon, the previous decision's plan moved on by one step, and
// optionally random plans. Without a decision context (an objective that is
// not a reward of the belief) it optimises the objective itself one step
// ahead, with central-difference gradients.

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "infosched/errors.hpp"
#include "infosched/planning/horizon_objective.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/search/coordinate_step.hpp"

namespace {

using namespace infosched;

const Parameter<std::int64_t> kSteps =
    Parameter<std::int64_t>("steps", "", "h: decision intervals planned ahead").defaults_to(3).at_least(1).at_most(kMaxPlanSteps);
const Parameter<std::int64_t> kMaxIterations =
    Parameter<std::int64_t>("max_iterations", "", "L-BFGS iterations per start").defaults_to(10).at_least(1);
const Parameter<std::int64_t> kRandomStarts =
    Parameter<std::int64_t>("random_starts", "", "random plans tried besides the grid's and the previous plan")
        .defaults_to(0)
        .at_least(0);
const Parameter<std::int64_t> kRefinedStarts =
    Parameter<std::int64_t>("refined_starts", "", "L-BFGS runs from this many of the starts, the best by their objective (0: all)")
        .defaults_to(0)
        .at_least(0);
const Parameter<double> kStandOffWeight =
    Parameter<double>("stand_off_weight", "", "penalty of a planned position at a target (stand-off on)")
        .defaults_to(10.0)
        .greater_than(0.0);
const Parameter<std::int64_t> kMaxComponents =
    Parameter<std::int64_t>("max_components", "", "plan on at most this many belief components, merged per target (0: all)")
        .defaults_to(16)
        .at_least(0);

// -J and its gradient for L-BFGS (which minimises).
class PlanCost final : public ceres::FirstOrderFunction {
 public:
  explicit PlanCost(HorizonObjective& f) : f_(f) {}
  int NumParameters() const override { return f_.parameter_count(); }
  bool Evaluate(const double* x, double* cost, double* gradient) const override {
    const int n = f_.parameter_count();
    const std::span<const double> plan(x, static_cast<std::size_t>(n));
    const double value = f_.prepare(plan);
    if (!std::isfinite(value)) return false;
    *cost = -value;
    if (gradient != nullptr) {
      f_.gradient(plan, std::span<double>(gradient, static_cast<std::size_t>(n)));
      for (int i = 0; i < n; ++i) {
        gradient[i] = -gradient[i];
        if (!std::isfinite(gradient[i])) return false;
      }
    }
    return true;
  }

 private:
  HorizonObjective& f_;
};

// One step on a plain objective: -objective(velocities squashed from the
// parameters), central differences.
class OneStepCost final : public ceres::FirstOrderFunction {
 public:
  OneStepCost(const Objective& objective, JointAction base, std::vector<int> platforms, std::vector<double> speeds)
      : objective_(objective), base_(std::move(base)), platforms_(std::move(platforms)), speeds_(std::move(speeds)) {}
  int NumParameters() const override { return 2 * static_cast<int>(platforms_.size()); }
  JointAction action(const double* x) const {
    JointAction a = base_;
    for (std::size_t i = 0; i < platforms_.size(); ++i) {
      a[static_cast<std::size_t>(platforms_[i])].velocity = squashed_velocity(x[2 * i], x[2 * i + 1], speeds_[i]);
    }
    return a;
  }
  bool Evaluate(const double* x, double* cost, double* gradient) const override {
    *cost = -objective_.evaluate(action(x));
    ++evaluations;
    if (gradient == nullptr) return std::isfinite(*cost);
    std::vector<double> y(x, x + NumParameters());
    for (int i = 0; i < NumParameters(); ++i) {
      const double h = 1e-5 * std::max(1.0, std::abs(x[i]));
      y[static_cast<std::size_t>(i)] = x[i] + h;
      const double plus = -objective_.evaluate(action(y.data()));
      y[static_cast<std::size_t>(i)] = x[i] - h;
      const double minus = -objective_.evaluate(action(y.data()));
      y[static_cast<std::size_t>(i)] = x[i];
      gradient[i] = (plus - minus) / (2.0 * h);
      evaluations += 2;
    }
    return std::isfinite(*cost);
  }
  mutable int evaluations = 0;

 private:
  const Objective& objective_;
  JointAction base_;
  std::vector<int> platforms_;
  std::vector<double> speeds_;
};

class HorizonSearch final : public ActionSearch {
 public:
  explicit HorizonSearch(const ParameterSet& p)
      : ActionSearch({.optimises = true, .exhaustive = false, .continuous_velocity = true, .plans_ahead = true}),
        options_{static_cast<int>(p[kSteps]), p[kStandOffWeight], static_cast<int>(p[kMaxComponents])},
        max_iterations_(static_cast<int>(p[kMaxIterations])),
        random_starts_(static_cast<int>(p[kRandomStarts])),
        refined_starts_(static_cast<int>(p[kRefinedStarts])) {}

  SearchResult search(const Objective& objective, const ActionSpace& space, std::span<const PlatformAction> previous,
                      RandomGenerator& rng) const override {
    SearchResult r;
    JointAction grid = starting_point(space, previous);
    coordinate_pass(objective, space, grid, r.evaluations);
    const DecisionContext* context = objective.context();
    if (context == nullptr) return one_step(objective, space, grid, r);

    HorizonObjective plan(*context, space, grid, options_);
    std::vector<std::vector<double>> starts{plan.parameters_holding(grid)};
    if (auto shifted = plan.parameters_shifted(context->previous_plan); !shifted.empty()) {
      starts.push_back(std::move(shifted));
    }
    for (int i = 0; i < random_starts_; ++i) {
      std::vector<double> x(static_cast<std::size_t>(plan.parameter_count()));
      for (auto& v : x) v = 1.5 * standard_normal(rng);
      starts.push_back(std::move(x));
    }
    // Each L-BFGS run costs tens of gradients: with refined_starts, only the
    // most promising starts are refined.
    std::vector<std::size_t> order(starts.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    if (refined_starts_ > 0 && static_cast<std::size_t>(refined_starts_) < starts.size()) {
      std::vector<double> cost(starts.size());
      for (std::size_t i = 0; i < starts.size(); ++i) {
        const double value = plan.prepare(starts[i]);
        ++r.evaluations;
        cost[i] = std::isfinite(value) ? -value : std::numeric_limits<double>::infinity();
      }
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] < cost[b]; });
      order.resize(static_cast<std::size_t>(refined_starts_));
    }
    std::vector<double> best;
    double best_value = -std::numeric_limits<double>::infinity();
    for (const std::size_t i : order) {
      std::vector<double>& x = starts[i];
      // The sensor choices are those of the start, held while L-BFGS runs
      // (the objective is smooth only while they hold), then chosen anew.
      plan.prepare(x);
      ++r.evaluations;
      plan.hold_choices(true);
      ceres::GradientProblem problem(new PlanCost(plan));
      ceres::GradientProblemSolver::Summary summary;
      ceres::Solve(solver_options(), problem, x.data(), &summary);
      plan.hold_choices(false);
      r.evaluations += summary.num_cost_evaluations + summary.num_gradient_evaluations;
      const double value = plan.prepare(x);
      ++r.evaluations;
      if (std::isfinite(value) && value > best_value) {
        best_value = value;
        best = x;
      }
    }
    if (best.empty()) throw NumericalError("horizon: no start gave a finite plan objective");
    plan.prepare(best);
    r.action = plan.first_action();
    r.reward = objective.evaluate(r.action);
    ++r.evaluations;
    r.plan = std::move(best);
    return r;
  }

 private:
  ceres::GradientProblemSolver::Options solver_options() const {
    ceres::GradientProblemSolver::Options o;
    o.line_search_direction_type = ceres::LBFGS;
    o.max_num_iterations = max_iterations_;
    o.logging_type = ceres::SILENT;
    o.minimizer_progress_to_stdout = false;
    // A relative change of 1e-6 in the reward sum, or of 1e-5 in the plan
    // (0.1% of v_max near full speed), is below what the belief can tell.
    o.function_tolerance = 1e-6;
    o.gradient_tolerance = 1e-8;
    o.parameter_tolerance = 1e-5;
    return o;
  }

  SearchResult one_step(const Objective& objective, const ActionSpace& space, JointAction grid,
                        SearchResult& r) const {
    std::vector<int> platforms;
    std::vector<double> speeds;
    std::vector<double> x;
    for (int p = 0; p < space.platform_count(); ++p) {
      const PlatformActionSpace& s = space.platform(p);
      if (!s.continuous_velocity()) continue;
      platforms.push_back(p);
      speeds.push_back(s.max_speed_mps());
      const Vector2 q = unsquashed_velocity(grid[static_cast<std::size_t>(p)].velocity, s.max_speed_mps());
      x.push_back(q.x());
      x.push_back(q.y());
    }
    const double grid_value = objective.evaluate(grid);
    ++r.evaluations;
    r.action = grid;
    r.reward = grid_value;
    if (platforms.empty()) return r;
    auto* cost = new OneStepCost(objective, grid, platforms, speeds);
    ceres::GradientProblem problem(cost);
    ceres::GradientProblemSolver::Summary summary;
    ceres::Solve(solver_options(), problem, x.data(), &summary);
    const JointAction refined = cost->action(x.data());
    const double value = objective.evaluate(refined);
    r.evaluations += cost->evaluations + 1;
    if (value > grid_value) {
      r.action = refined;
      r.reward = value;
    }
    return r;
  }

  HorizonOptions options_;
  int max_iterations_;
  int random_starts_;
  int refined_starts_;
};

std::vector<PluginDescriptor> plugins() {
  return {search_plugin<HorizonSearch>(
      "horizon", "1.2.0", "Velocity plan h steps ahead by Ceres L-BFGS on the reverse-mode gradient of the plan objective; flies the first step",
      {kSteps, kMaxIterations, kRandomStarts, kRefinedStarts, kStandOffWeight, kMaxComponents})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
