// Search plugin `nlopt`: continuous velocity inside the disk |v| <= v_max.
// Starts from the best grid action (a coordinate pass over the discrete set),
// then for each velocity-controlled platform in turn (others held) maximises
// the objective over (speed, heading) in [0, v_max] x [-pi, pi] with a
// derivative-free NLopt algorithm. A result below the grid's is discarded, so
// it never scores below the best grid action. With a stand-off (the
// decision context's), the distance to each target is an inequality
// constraint: COBYLA takes it directly, any other algorithm runs inside
// NLopt's augmented Lagrangian (AUGLAG); a result that still breaks it is
// discarded like one that scores below the grid.

#include <nlopt.hpp>

#include <cmath>
#include <map>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/plugin/manifest.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/search/coordinate_step.hpp"
#include "infosched/search/decision_context.hpp"

namespace {

using namespace infosched;

const std::map<std::string, nlopt::algorithm>& algorithms() {
  static const std::map<std::string, nlopt::algorithm> table{
      {"LN_BOBYQA", nlopt::LN_BOBYQA},   {"LN_COBYLA", nlopt::LN_COBYLA}, {"LN_NELDERMEAD", nlopt::LN_NELDERMEAD},
      {"LN_SBPLX", nlopt::LN_SBPLX},     {"LN_PRAXIS", nlopt::LN_PRAXIS}, {"GN_DIRECT_L", nlopt::GN_DIRECT_L},
      {"GN_CRS2_LM", nlopt::GN_CRS2_LM},
  };
  return table;
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const auto& [name, unused] : algorithms()) names.push_back(name);
  return names;
}

const Parameter<std::string>& algorithm_parameter() {
  static const Parameter<std::string> algorithm = Parameter<std::string>("algorithm", "derivative-free NLopt algorithm")
                                                      .defaults_to("LN_BOBYQA")
                                                      .one_of(algorithm_names());
  return algorithm;
}
const Parameter<double> kXtolRel =
    Parameter<double>("xtol_rel", "", "relative tolerance on (speed, heading)").defaults_to(1e-3).greater_than(0.0);
const Parameter<std::int64_t> kMaxEvaluations =
    Parameter<std::int64_t>("max_evaluations", "", "objective evaluations per platform").defaults_to(60).at_least(1);

struct PlatformProblem {
  const Objective* objective;
  JointAction* joint;
  std::size_t platform;
  int evaluations = 0;
};

// D - |rho + v(x) T - target| <= 0: the platform keeps the stand-off.
struct StandOffConstraint {
  Vector2 position;
  double step_s;
  Vector2 target;
  double stand_off_m;
};

double stand_off_constraint(unsigned, const double* x, double*, void* data) {
  const auto* c = static_cast<const StandOffConstraint*>(data);
  const Vector2 v(x[0] * std::cos(x[1]), x[0] * std::sin(x[1]));
  return c->stand_off_m - (c->position + c->step_s * v - c->target).norm();
}

double polar_objective(unsigned, const double* x, double*, void* data) {
  auto* p = static_cast<PlatformProblem*>(data);
  (*p->joint)[p->platform].velocity = {x[0] * std::cos(x[1]), x[0] * std::sin(x[1])};
  ++p->evaluations;
  return p->objective->evaluate(*p->joint);
}

class NloptSearch final : public ActionSearch {
 public:
  explicit NloptSearch(const ParameterSet& p)
      : ActionSearch({.optimises = true, .exhaustive = false, .continuous_velocity = true}),
        algorithm_(algorithms().at(p[algorithm_parameter()])),
        xtol_rel_(p[kXtolRel]),
        max_evaluations_(static_cast<int>(p[kMaxEvaluations])) {}

  SearchResult search(const Objective& objective, const ActionSpace& space,
                      std::span<const PlatformAction> previous, RandomGenerator&) const override {
    SearchResult r;
    r.action = starting_point(space, previous);
    coordinate_pass(objective, space, r.action, r.evaluations);
    double best = objective.evaluate(r.action);
    ++r.evaluations;
    for (int p = 0; p < space.platform_count(); ++p) {
      const PlatformActionSpace& s = space.platform(p);
      if (!s.continuous_velocity()) continue;
      JointAction trial = r.action;
      PlatformProblem problem{&objective, &trial, static_cast<std::size_t>(p)};
      const Vector2 v0 = r.action[static_cast<std::size_t>(p)].velocity;
      std::vector<double> x{std::min(v0.norm(), s.max_speed_mps()), v0.norm() > 0 ? std::atan2(v0.y(), v0.x()) : 0.0};
      const std::vector<double> start = x;
      // The stand-off constraints of this platform (none without a context).
      std::vector<StandOffConstraint> constraints;
      const DecisionContext* context = objective.context();
      if (context != nullptr && context->stand_off_m > 0.0) {
        for (const auto& t : context->stand_off_targets) {
          constraints.push_back({context->platforms[static_cast<std::size_t>(p)].now.position, context->step_s,
                                 t.position, context->stand_off_m});
        }
      }
      try {
        const bool wrapped = !constraints.empty() && algorithm_ != nlopt::LN_COBYLA;
        nlopt::opt opt(wrapped ? nlopt::AUGLAG : algorithm_, 2);
        if (wrapped) {
          nlopt::opt local(algorithm_, 2);
          local.set_xtol_rel(xtol_rel_);
          local.set_maxeval(max_evaluations_);
          opt.set_local_optimizer(local);
        }
        for (auto& c : constraints) opt.add_inequality_constraint(stand_off_constraint, &c, 1e-6);
        opt.set_lower_bounds({0.0, -kPi});
        opt.set_upper_bounds({s.max_speed_mps(), kPi});
        opt.set_max_objective(polar_objective, &problem);
        opt.set_xtol_rel(xtol_rel_);
        opt.set_maxeval(max_evaluations_);
        opt.set_initial_step({0.25 * s.max_speed_mps(), 0.5});
        double value = 0.0;
        opt.optimize(x, value);
        // Score the final point itself (the optimiser's value may be of another iterate).
        trial[static_cast<std::size_t>(p)].velocity = {x[0] * std::cos(x[1]), x[0] * std::sin(x[1])};
        value = objective.evaluate(trial);
        ++problem.evaluations;
        // A start that breaks the stand-off (a space the framework did not
        // filter) loses to any result that keeps it.
        bool keeps = true, start_keeps = true;
        for (auto& c : constraints) {
          keeps = keeps && stand_off_constraint(2, x.data(), nullptr, &c) <= 1e-6;
          start_keeps = start_keeps && stand_off_constraint(2, start.data(), nullptr, &c) <= 1e-6;
        }
        if (keeps && (value > best || !start_keeps)) {
          best = value;
          r.action = trial;
        }
      } catch (const Error&) {
        throw;  // the objective's own error (a reward or sensor plugin): never swallowed
      } catch (const nlopt::roundoff_limited&) {
        // Converged as far as roundoff allows: keep the better of grid and last point.
      } catch (const std::bad_alloc&) {
        throw;
      } catch (const std::runtime_error&) {
        // NLopt's generic failure for this platform: keep the grid's action.
      }
      r.evaluations += problem.evaluations;
    }
    r.reward = best;
    return r;
  }

 private:
  nlopt::algorithm algorithm_;
  double xtol_rel_;
  int max_evaluations_;
};

std::vector<PluginDescriptor> plugins() {
  return {search_plugin<NloptSearch>(
      "nlopt", "1.0.0", "Continuous velocity in |v| <= v_max by NLopt, from the best grid action",
      {algorithm_parameter(), kXtolRel, kMaxEvaluations})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
