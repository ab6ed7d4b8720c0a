#include "infosched/conformance/checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "conformance/geometry_sampler.hpp"
#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/policy/reward_objective.hpp"
#include "infosched/reward/closed_form_reward.hpp"
#include "infosched/search/decision_context.hpp"

namespace infosched::conformance {

using detail::uniform;

namespace {

// p directions x q speeds plus zero (paper §V-B).
std::vector<Vector2> velocity_set(int directions, int speeds, double v_max) {
  std::vector<Vector2> out{Vector2::Zero()};
  for (int i = 1; i <= directions; ++i)
    for (int j = 1; j <= speeds; ++j) {
      const double angle = 2.0 * kPi * i / directions;
      out.emplace_back(j * v_max / speeds * std::cos(angle), j * v_max / speeds * std::sin(angle));
    }
  return out;
}

// Test spaces: one platform; two platforms with sensor and setting choices;
// the same with continuous velocities.
std::vector<ActionSpace> test_spaces() {
  std::vector<ActionSpace> spaces;
  const SensorChoice plain{0, {SensorSetting{}}};
  const SensorChoice oriented{1, {SensorSetting{0.0}, SensorSetting{45.0}, SensorSetting{90.0}}};
  spaces.emplace_back(std::vector<PlatformActionSpace>{
      PlatformActionSpace({plain}, velocity_set(8, 3, 100.0))});
  spaces.emplace_back(std::vector<PlatformActionSpace>{
      PlatformActionSpace({plain, oriented}, {Vector2::Zero()}),
      PlatformActionSpace({plain}, velocity_set(4, 2, 50.0))});
  spaces.emplace_back(std::vector<PlatformActionSpace>{
      PlatformActionSpace({plain, oriented}, velocity_set(8, 3, 100.0), 100.0),
      PlatformActionSpace({plain}, velocity_set(8, 3, 100.0), 100.0)});
  return spaces;
}

JointAction first_actions(const ActionSpace& space) {
  JointAction a;
  for (const auto& p : space.platforms()) a.push_back(p.action(0));
  return a;
}

// A random score per discrete action, summed over platforms, plus an optional
// pairwise term; off-grid velocities score by their nearest grid velocity.
class TableObjective final : public Objective {
 public:
  TableObjective(const ActionSpace& space, RandomGenerator& rng, bool coupled)
      : space_(space), coupled_(coupled) {
    for (int p = 0; p < space.platform_count(); ++p) {
      std::vector<double> row;
      for (std::size_t i = 0; i < space.platform(p).size(); ++i) row.push_back(uniform01(rng));
      tables_.push_back(row);
    }
  }
  int platform_count() const override { return space_.platform_count(); }
  double evaluate(std::span<const PlatformAction> joint) const override {
    double total = 0.0;
    std::vector<std::size_t> idx;
    for (int p = 0; p < platform_count(); ++p) {
      idx.push_back(nearest(p, joint[p]));
      total += tables_[p][idx.back()];
    }
    if (coupled_ && idx.size() == 2) total += 0.5 * std::cos(static_cast<double>(idx[0] * 7 + idx[1] * 3));
    return total;
  }

 private:
  std::size_t nearest(int p, const PlatformAction& a) const {
    const auto& space = space_.platform(p);
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < space.size(); ++i) {
      const PlatformAction c = space.action(i);
      if (c.sensor != a.sensor || !(c.setting == a.setting)) continue;
      const double d = (c.velocity - a.velocity).norm();
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    return best;
  }
  const ActionSpace& space_;
  bool coupled_;
  std::vector<std::vector<double>> tables_;
};

// Smooth in velocity: peak at a velocity inside the disk, sensor 1 better.
class SmoothObjective final : public Objective {
 public:
  SmoothObjective(int platforms, Vector2 peak) : platforms_(platforms), peak_(std::move(peak)) {}
  int platform_count() const override { return platforms_; }
  double evaluate(std::span<const PlatformAction> joint) const override {
    double total = 0.0;
    for (const auto& a : joint) {
      total += std::exp(-(a.velocity - peak_).squaredNorm() / (2.0 * 60.0 * 60.0)) +
               0.1 * a.sensor;
    }
    return total;
  }

 private:
  int platforms_;
  Vector2 peak_;
};

double best_of_table(const Objective& f, const ActionSpace& space) {
  // Exhaustive over the product (test spaces are small).
  JointAction joint = first_actions(space);
  double best = -std::numeric_limits<double>::infinity();
  std::vector<std::size_t> idx(space.platform_count(), 0);
  while (true) {
    for (int p = 0; p < space.platform_count(); ++p) joint[p] = space.platform(p).action(idx[p]);
    best = std::max(best, f.evaluate(joint));
    int p = 0;
    while (p < space.platform_count() && ++idx[p] == space.platform(p).size()) idx[p++] = 0;
    if (p == space.platform_count()) break;
  }
  return best;
}

std::string run_checked(const ActionSearch& search, const Objective& f, const ActionSpace& space,
                        RandomGenerator& rng, SearchResult& out) {
  try {
    out = search.search(f, space, first_actions(space), rng);
  } catch (const std::exception& e) {
    return std::string("search threw: ") + e.what();
  }
  return {};
}

}  // namespace

CheckResult check_search_inside_space(const ActionSearch& search, const SearchCheckOptions& o) {
  const std::string name = "result_inside_action_space";
  auto rng = make_keyed_generator(o.seed, 21);
  const auto spaces = test_spaces();
  for (std::size_t s = 0; s < spaces.size(); ++s) {
    for (int t = 0; t < o.trials; ++t) {
      TableObjective f(spaces[s], rng, t % 2 == 1);
      SearchResult result;
      const std::string problem = run_checked(search, f, spaces[s], rng, result);
      if (!problem.empty()) return CheckResult::fail(name, "space " + std::to_string(s) + ": " + problem);
      std::string why;
      if (!spaces[s].contains(result.action, 1e-6, &why)) {
        return CheckResult::fail(name, "space " + std::to_string(s) + ": " + why);
      }
    }
  }
  return CheckResult::pass(name);
}

CheckResult check_search_deterministic(const ActionSearch& search, const SearchCheckOptions& o) {
  const std::string name = "deterministic_for_a_seed";
  auto table_rng = make_keyed_generator(o.seed, 22);
  const auto spaces = test_spaces();
  for (std::size_t s = 0; s < spaces.size(); ++s) {
    for (int t = 0; t < o.trials; ++t) {
      TableObjective f(spaces[s], table_rng, true);
      auto r1 = make_keyed_generator(o.seed, 23, s, static_cast<std::uint64_t>(t));
      auto r2 = make_keyed_generator(o.seed, 23, s, static_cast<std::uint64_t>(t));
      SearchResult a, b;
      std::string problem = run_checked(search, f, spaces[s], r1, a);
      if (problem.empty()) problem = run_checked(search, f, spaces[s], r2, b);
      if (!problem.empty()) return CheckResult::fail(name, problem);
      if (a.action != b.action) {
        return CheckResult::fail(name, "space " + std::to_string(s) +
                                           ": two runs with the same seed chose different actions");
      }
    }
  }
  return CheckResult::pass(name);
}

CheckResult check_search_finds_optimum(const ActionSearch& search, const SearchCheckOptions& o) {
  const std::string name = "finds_optimum";
  const SearchCapabilities caps = search.capabilities();
  if (!caps.optimises) return CheckResult::skip(name, "the search does not optimise (baseline)");
  auto rng = make_keyed_generator(o.seed, 24);
  const auto spaces = test_spaces();
  for (std::size_t s = 0; s < spaces.size(); ++s) {
    for (int t = 0; t < o.trials; ++t) {
      SearchResult result;
      if (caps.exhaustive) {
        TableObjective f(spaces[s], rng, t % 2 == 1);
        const std::string problem = run_checked(search, f, spaces[s], rng, result);
        if (!problem.empty()) return CheckResult::fail(name, problem);
        const double best = best_of_table(f, spaces[s]);
        const double got = f.evaluate(result.action);
        if (got < best - 1e-12) {
          return CheckResult::fail(name, "space " + std::to_string(s) + ": reached " +
                                             std::to_string(got) + ", the optimum is " +
                                             std::to_string(best));
        }
      } else {
        const Vector2 peak(uniform(rng, -70, 70), uniform(rng, -70, 70));
        SmoothObjective f(spaces[s].platform_count(), peak);
        const std::string problem = run_checked(search, f, spaces[s], rng, result);
        if (!problem.empty()) return CheckResult::fail(name, problem);
        std::vector<double> values;
        auto sample_rng = make_keyed_generator(o.seed, 25, s, static_cast<std::uint64_t>(t));
        for (int k = 0; k < 101; ++k) {
          JointAction a;
          for (const auto& p : spaces[s].platforms()) {
            a.push_back(p.action(static_cast<std::size_t>(uniform01(sample_rng) * p.size())));
          }
          values.push_back(f.evaluate(a));
        }
        std::nth_element(values.begin(), values.begin() + 50, values.end());
        // The objective is separable, so the best grid action is each
        // platform's best. A search that optimises must get within a quarter of
        // the way from the median action to it (a continuous search may do
        // better than the grid); weighted-best blending gets about 86% of the
        // way, returning the start (zero velocity) about a third.
        double grid_best = 0.0;
        for (int p = 0; p < spaces[s].platform_count(); ++p) {
          double best_p = -std::numeric_limits<double>::infinity();
          for (std::size_t i = 0; i < spaces[s].platform(p).size(); ++i) {
            JointAction one(1, spaces[s].platform(p).action(i));
            best_p = std::max(best_p, SmoothObjective(1, peak).evaluate(one));
          }
          grid_best += best_p;
        }
        const double got = f.evaluate(result.action);
        const double needed = grid_best - 0.25 * (grid_best - values[50]);
        if (got < needed) {
          return CheckResult::fail(name, "space " + std::to_string(s) + ": the result scores " + std::to_string(got) +
                                             "; the best grid action " + std::to_string(grid_best) +
                                             ", the median action " + std::to_string(values[50]) +
                                             " (at least " + std::to_string(needed) + " is required)");
        }
      }
    }
  }
  return CheckResult::pass(name);
}

CheckResult check_search_reports_reward(const ActionSearch& search, const SearchCheckOptions& o) {
  const std::string name = "reported_reward_matches_objective";
  auto rng = make_keyed_generator(o.seed, 26);
  const auto spaces = test_spaces();
  bool any = false;
  for (std::size_t s = 0; s < spaces.size(); ++s) {
    TableObjective f(spaces[s], rng, true);
    SearchResult result;
    const std::string problem = run_checked(search, f, spaces[s], rng, result);
    if (!problem.empty()) return CheckResult::fail(name, problem);
    if (!result.reward) continue;
    any = true;
    const double actual = f.evaluate(result.action);
    if (std::abs(*result.reward - actual) > 1e-9 * (1.0 + std::abs(actual))) {
      return CheckResult::fail(name, "reported " + std::to_string(*result.reward) +
                                         ", the objective at the action is " +
                                         std::to_string(actual));
    }
  }
  return any ? CheckResult::pass(name)
             : CheckResult::skip(name, "the search reports no reward");
}

CheckResult check_search_with_decision_context(const ActionSearch& search, const SearchCheckOptions& o) {
  const std::string name = "works_with_a_decision_context";
  const LinearPositionSensor sensor(25.0);
  const ClosedFormReward reward(
      RewardMode::kSeparable, [](const StackedMatrix& psi) { return expected_renyi(psi, 0.5); },
      [](double psi) { return expected_renyi(psi, 0.5); }, Linearisation::kJacobian,
      DivergenceForm{.kind = DivergenceForm::Kind::kRenyi, .alpha = 0.5});
  auto rng = make_keyed_generator(o.seed, 27);
  BeliefView belief;
  belief.time_s = 2.0;
  belief.process_noise_q = 0.5;
  belief.hypothesis_probabilities = {1.0};
  const Vector2 centres[2] = {{400.0, 0.0}, {-2000.0, 1500.0}};
  for (int t = 0; t < 2; ++t) {
    for (int i = 0; i < 3; ++i) {
      BeliefComponent c;
      c.weight = 1.0 / 6.0;
      c.target = t;
      c.mean << centres[t].x() + 50.0 * uniform(rng, -1.0, 1.0), 3.0, centres[t].y() + 50.0 * uniform(rng, -1.0, 1.0), -2.0;
      c.covariance = Eigen::Vector4d(900.0 * (1 + i), 25.0, 400.0 * (1 + i), 25.0).asDiagonal();
      belief.components.push_back(c);
    }
  }
  std::vector<PlatformAtDecision> platforms(2);
  platforms[0].controlled = true;
  platforms[0].sensors = {&sensor};
  platforms[1].now.position = {-500.0, -500.0};
  platforms[1].sensors = {&sensor};
  for (int n = 1; n <= kMaxPlanSteps; ++n) {
    PlatformPose pose;
    pose.position = Vector2(-500.0, -500.0) + Vector2(20.0, 0.0) * (2.0 * n);
    pose.time_s = 2.0 * n;
    platforms[1].scripted_path.push_back(pose);
  }
  platforms[1].scripted_future = platforms[1].scripted_path[0];
  DecisionContext context;
  context.belief = &belief;
  context.reward = &reward;
  context.platforms = platforms;
  context.step_s = 2.0;
  context.stand_off_m = 300.0;
  context.stand_off_targets = {{{400.0, 0.0}, {3.0, -2.0}}, {{-2000.0, 1500.0}, {3.0, -2.0}}};
  const ActionSpace space(std::vector<PlatformActionSpace>{
      PlatformActionSpace({{0, {SensorSetting{}}}}, velocity_set(8, 3, 100.0), 100.0),
      PlatformActionSpace({{0, {SensorSetting{}}}}, {Vector2(20.0, 0.0)})});
  auto run = [&](std::uint64_t seed, std::span<const double> previous_plan, SearchResult& out) {
    DecisionContext c = context;
    c.previous_plan = previous_plan;
    auto search_rng = make_keyed_generator(seed, 28);
    const RewardObjective objective(reward, belief, platforms, 2.0, search_rng, &c);
    const std::string problem = run_checked(search, objective, space, search_rng, out);
    if (!problem.empty()) return problem;
    std::string why;
    if (!space.contains(out.action, 1e-6, &why)) return "the result is outside the action space: " + why;
    if (out.reward) {
      const double actual = objective.evaluate(out.action);
      if (std::abs(*out.reward - actual) > 1e-9 * (1.0 + std::abs(actual))) {
        return "reported reward " + std::to_string(*out.reward) + ", the objective at the action is " +
               std::to_string(actual);
      }
    }
    return std::string();
  };
  SearchResult first, again, next;
  if (auto p = run(1, {}, first); !p.empty()) return CheckResult::fail(name, p);
  if (auto p = run(1, {}, again); !p.empty()) return CheckResult::fail(name, p);
  if (!(first.action == again.action)) return CheckResult::fail(name, "the same seed gave another action");
  if (auto p = run(2, first.plan, next); !p.empty()) {
    return CheckResult::fail(name, "with its own plan handed back as previous_plan: " + p);
  }
  if (search.capabilities().plans_ahead) {
    for (const SearchResult* r : {&first, &next}) {
      const Vector2 at = platforms[0].now.position + 2.0 * (*r).action[0].velocity;
      for (const auto& t : context.stand_off_targets) {
        if ((at - t.position).norm() < context.stand_off_m - 1e-6) {
          std::ostringstream s;
          s << "a search that plans ahead must keep the stand-off itself: the platform ends the step "
            << (at - t.position).norm() << " m from a target (stand-off 300 m)";
          return CheckResult::fail(name, s.str());
        }
      }
    }
  }
  return CheckResult::pass(name);
}

CheckReport check_search(const ActionSearch& search, const SearchCheckOptions& o) {
  return {check_search_inside_space(search, o), check_search_deterministic(search, o),
          check_search_finds_optimum(search, o), check_search_reports_reward(search, o),
          check_search_with_decision_context(search, o)};
}

}  // namespace infosched::conformance
