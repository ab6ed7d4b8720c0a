// Reward kernels and whole scheduling decisions:
// - closed-form component-action evaluations per second (renyi, kl; separable
//   and joint), on a belief of many components and a bearings plan;
// - one decision of scenario A (S2: grid over type and 8 orientations) and of
//   scenario B (coordinate grid, weighted-best, NLopt), on a belief taken from
//   the tracker mid-run;
// - the Monte Carlo reward on the same decision at about 1% standard error.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "infosched/config/experiment_config.hpp"
#include "infosched/conformance/load_plugin.hpp"
#include "infosched/policy/reward_objective.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/sim/decision_problem.hpp"
#include "infosched/sim/engine.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace {

using namespace infosched;

const std::string kPlugins = INFOSCHED_BUILTIN_PLUGIN_DIR;

BeliefView many_components(int n) {
  BeliefView b;
  b.hypothesis_probabilities = {1.0};
  for (int i = 0; i < n; ++i) {
    BeliefComponent c;
    c.weight = 1.0 / n;
    c.mean << 1000.0 + 10.0 * i, 5.0, 2000.0 - 7.0 * i, -3.0;
    c.covariance = StateMatrix::Identity() * 100.0;
    c.covariance(kX, kX) = c.covariance(kY, kY) = 400.0 + i;
    b.components.push_back(c);
  }
  return b;
}

void BM_ClosedFormComponentEvaluations(benchmark::State& state, const char* reward_name, const char* mode,
                                       int planned, double detection_probability) {
  const auto reward = conformance::load_reward_plugin(kPlugins + "/infosched_reward_" + reward_name + ".so",
                                                      reward_name, {{"mode", std::string(mode)}});
  const auto aoa = conformance::load_sensor_plugin(kPlugins + "/infosched_sensor_aoa.so", "aoa",
                                                   {{"detection_probability", detection_probability}});
  const BeliefView belief = many_components(256);
  std::vector<PlannedMeasurement> plan(static_cast<std::size_t>(planned));
  for (int j = 0; j < planned; ++j) {
    plan[static_cast<std::size_t>(j)].model = aoa.get();
    plan[static_cast<std::size_t>(j)].pose.position = {300.0 * (j % 2), 500.0 * j};
  }
  auto rng = make_keyed_generator(1);
  for (auto _ : state) {
    plan[0].pose.position.x() += 1e-6;
    benchmark::DoNotOptimize(reward->evaluate(belief, plan, rng).value);
  }
  // One component-action pair: one component scored for one planned sensor.
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(belief.components.size() * plan.size()));
}
// Two bearings that always arrive (the paper's), then the joint reward's
// expectation over which of 2 and 4 bearings arrive (P_D 0.85: 4 and 16 patterns).
BENCHMARK_CAPTURE(BM_ClosedFormComponentEvaluations, renyi_separable, "renyi", "separable", 2, 1.0);
BENCHMARK_CAPTURE(BM_ClosedFormComponentEvaluations, renyi_joint, "renyi", "joint", 2, 1.0);
BENCHMARK_CAPTURE(BM_ClosedFormComponentEvaluations, kl_separable, "kl", "separable", 2, 1.0);
BENCHMARK_CAPTURE(BM_ClosedFormComponentEvaluations, kl_joint, "kl", "joint", 2, 1.0);
BENCHMARK_CAPTURE(BM_ClosedFormComponentEvaluations, renyi_joint_pd_2, "renyi", "joint", 2, 0.85);
BENCHMARK_CAPTURE(BM_ClosedFormComponentEvaluations, renyi_separable_pd_4, "renyi", "separable", 4, 0.85);
BENCHMARK_CAPTURE(BM_ClosedFormComponentEvaluations, renyi_joint_pd_4, "renyi", "joint", 4, 0.85);
BENCHMARK_CAPTURE(BM_ClosedFormComponentEvaluations, kl_joint_pd_4, "kl", "joint", 4, 0.85);

// The state of a decision mid-run: the tracker after `until_s` of the
// policy's measurements, and the platforms there. With `belief_config`, the
// tracker is instead the one that config's run of the same policy has then
// (same targets and tracker, other platforms): one belief for every team.
struct Decision {
  ExperimentConfig config;
  Scenario scenario;
  std::vector<Policy> policies;
  std::unique_ptr<MultiBernoulliMixtureTracker> tracker;
  double time_s = 0.0;
  // The platforms' motions with the run's commands up to time_s.
  std::vector<PlatformMotion> motions;
};

std::unique_ptr<Decision> decision_at(const char* config_name, const char* policy, double until_s,
                                      const char* belief_config = nullptr) {
  auto d = std::make_unique<Decision>();
  PluginRegistry registry = PluginRegistry::with_default_paths();
  d->config = load_experiment_config(std::string(INFOSCHED_SOURCE_DIR) + "/configs/" + config_name, registry);
  d->scenario = d->config.scenario;
  d->policies = build_policies(d->config);
  const Policy* p = nullptr;
  for (const auto& candidate : d->policies)
    if (candidate.name == policy) p = &candidate;
  const Truth truth(d->scenario, 1, 0);
  d->tracker = std::make_unique<MultiBernoulliMixtureTracker>(d->config.tracker);
  const RunRecord record = run_policy(d->scenario, truth, *p, d->tracker.get(), Probe{});
  // Replay into a fresh tracker up to the decision time.
  d->tracker = std::make_unique<MultiBernoulliMixtureTracker>(d->config.tracker);
  for (const auto& m : record.measurements) {
    if (m.time_s > until_s) break;
    const auto& sensor = d->scenario.platforms[static_cast<std::size_t>(m.platform)].sensors[static_cast<std::size_t>(m.sensor)];
    d->tracker->update(m, *sensor.model, sensor.false_alarm_rate_hz);
    d->time_s = m.time_s;
  }
  d->motions = platform_motions(d->scenario, record.decisions, d->time_s);
  if (belief_config != nullptr) {
    const auto source = decision_at(belief_config, policy, until_s);
    d->tracker = std::move(source->tracker);
  }
  return d;
}

// One decision of `policy_name` on the belief `belief_policy`'s run has at
// `until_s` (the same belief for every search compared on it).
void BM_DecisionOn(benchmark::State& state, const char* config_name, const char* belief_policy,
                   const char* policy_name, double until_s, const char* belief_config = nullptr) {
  const auto d = decision_at(config_name, belief_policy, until_s, belief_config);
  const Policy* p = nullptr;
  for (const auto& candidate : d->policies)
    if (candidate.name == policy_name) p = &candidate;
  // The search starts, as in a run, from the platforms flying as commanded
  // (each with its first sensor choice).
  const BeliefView first = d->tracker->belief(d->time_s + p->lookahead_s);
  const DecisionProblem start = decision_problem(d->scenario, d->motions, *p, d->time_s, &first);
  const ActionSpace start_space = start.space();
  JointAction previous;
  for (int j = 0; j < start_space.platform_count(); ++j) {
    previous.push_back(start_space.platform(j).action(0));
    const PlatformAtDecision& at = start.platforms[static_cast<std::size_t>(j)];
    if (at.controlled) previous.back().velocity = at.now.velocity;
  }
  auto rng = make_keyed_generator(2);
  double evaluations = 0.0;
  std::vector<double> times_us;
  // A planner's previous plan, as at every decision of a run after the first
  // (its shifted copy is one of the starts). Each decision is built as the
  // engine builds it (sim/decision_problem.hpp), in the time measured.
  std::vector<double> previous_plan;
  const auto decide = [&] {
    const BeliefView belief = d->tracker->belief(d->time_s + p->lookahead_s);
    const DecisionProblem problem = decision_problem(d->scenario, d->motions, *p, d->time_s, &belief);
    const DecisionContext context = problem.context(*p, belief, previous_plan);
    const RewardObjective objective(*p->reward, belief, problem.platforms, p->lookahead_s, rng, &context);
    return p->search->search(objective, problem.space(), previous, rng);
  };
  for (int warm = 0; warm < 2; ++warm) previous_plan = decide().plan;
  for (auto _ : state) {
    const auto started = std::chrono::steady_clock::now();
    const SearchResult r = decide();
    benchmark::DoNotOptimize(r.reward);
    times_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count());
    evaluations += r.evaluations;
  }
  std::sort(times_us.begin(), times_us.end());
  const auto quantile = [&](double q) {
    return times_us.empty() ? 0.0 : times_us[static_cast<std::size_t>(q * static_cast<double>(times_us.size() - 1))];
  };
  state.counters["evaluations"] = times_us.empty() ? 0.0 : evaluations / static_cast<double>(times_us.size());
  state.counters["p50_us"] = quantile(0.5);
  state.counters["p99_us"] = quantile(0.99);
  state.counters["belief_components"] =
      static_cast<double>(d->tracker->belief(d->time_s + p->lookahead_s).components.size());
}

void BM_Decision(benchmark::State& state, const char* config_name, const char* policy_name, double until_s,
                 const char* belief_config = nullptr) {
  BM_DecisionOn(state, config_name, policy_name, policy_name, until_s, belief_config);
}
BENCHMARK_CAPTURE(BM_Decision, scenario_a_S2, "paper/type_orientation.yaml", "S2", 30.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Decision, scenario_b_coordinate, "paper/trajectory.yaml", "scheduled", 30.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Decision, scenario_b_weighted_best, "paper/trajectory.yaml", "weighted_best", 30.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Decision, scenario_b_nlopt, "paper/trajectory.yaml", "nlopt", 30.0)->Unit(benchmark::kMicrosecond);
// A controlled platform choosing its sensor while it moves, four measuring
// platforms at P_D 0.85 (configs/stress/moving_sensor_choice.yaml): the joint
// reward's coordinate search (16 detection patterns) against the separable one.
BENCHMARK_CAPTURE(BM_Decision, moving_sensor_choice_joint, "stress/moving_sensor_choice.yaml", "renyi", 40.0)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Decision, moving_sensor_choice_separable, "stress/moving_sensor_choice.yaml", "renyi_separable",
                  40.0)
    ->Unit(benchmark::kMicrosecond);
// One coordinate-search decision for teams of m platforms on the same 8
// targets and grid (configs/scale/team_mNN.yaml), all on one belief (the
// 32-platform team's at 30 s), so that only the team size changes; the
// team_scaling study (scripts/studies.yaml) fits the log-log slope of its
// median against m.
BENCHMARK_CAPTURE(BM_Decision, team_m02, "scale/team_m02.yaml", "renyi", 30.0, "scale/team_m32.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Decision, team_m04, "scale/team_m04.yaml", "renyi", 30.0, "scale/team_m32.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Decision, team_m08, "scale/team_m08.yaml", "renyi", 30.0, "scale/team_m32.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Decision, team_m16, "scale/team_m16.yaml", "renyi", 30.0, "scale/team_m32.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Decision, team_m32, "scale/team_m32.yaml", "renyi", 30.0, "scale/team_m32.yaml")
    ->Unit(benchmark::kMicrosecond);
// A dense scene (configs/dense/dense.yaml: six emitters, four receivers,
// clutter) at 40 s: the planner and the joint reward's coordinate search on
// the coordinate policy's belief.
BENCHMARK_CAPTURE(BM_DecisionOn, dense_horizon_h3, "dense/dense.yaml", "renyi", "horizon3", 40.0)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DecisionOn, dense_coordinate_joint, "dense/dense.yaml", "renyi", "renyi", 40.0)
    ->Unit(benchmark::kMicrosecond);
// The planner on the coordinate policy's belief at 30 s (two controlled
// platforms, the scripted one measuring too), and the grid on the same.
BENCHMARK_CAPTURE(BM_DecisionOn, scenario_b_planner_belief_coordinate, "horizon/paper_b_planner.yaml", "scheduled",
                  "scheduled", 30.0)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DecisionOn, scenario_b_planner_belief_horizon_h3, "horizon/paper_b_planner.yaml", "scheduled",
                  "horizon3", 30.0)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DecisionOn, scenario_b_planner_belief_horizon_h5, "horizon/paper_b_planner.yaml", "scheduled",
                  "horizon5", 30.0)
    ->Unit(benchmark::kMicrosecond);

// The Monte Carlo reward against renyi on one scenario A plan (S1 with TDOA at
// 127 deg, S2 AOA), with enough samples for about 1% standard error.
void BM_RewardOnADecision(benchmark::State& state, const char* reward_name, std::int64_t samples) {
  const auto d = decision_at("paper/type_orientation.yaml", "S2", 30.0);
  std::map<std::string, ParameterValue> params;
  if (samples > 0) params = {{"samples", samples}, {"inner_samples", std::int64_t{200}}};
  const auto reward =
      conformance::load_reward_plugin(kPlugins + "/infosched_reward_" + reward_name + ".so", reward_name, params);
  const BeliefView belief = d->tracker->belief(d->time_s + 2.0);
  const DecisionProblem problem = decision_problem(d->scenario, d->motions, d->policies.front(), d->time_s, &belief);
  std::vector<PlannedMeasurement> plan(2);
  for (std::size_t j = 0; j < 2; ++j) {
    plan[j].platform = static_cast<int>(j);
    plan[j].sensor = j == 0 ? 1 : 0;
    plan[j].model = problem.platforms[j].sensors[static_cast<std::size_t>(plan[j].sensor)];
    plan[j].setting = j == 0 ? SensorSetting{127.0} : SensorSetting{};
    plan[j].pose = problem.platforms[j].scripted_future;
  }
  auto rng = make_keyed_generator(3);
  RewardEstimate e;
  for (auto _ : state) {
    e = reward->evaluate(belief, plan, rng);
    benchmark::DoNotOptimize(e.value);
  }
  state.counters["value"] = e.value;
  state.counters["relative_std_error"] = e.value != 0.0 ? e.std_error / e.value : 0.0;
}
BENCHMARK_CAPTURE(BM_RewardOnADecision, renyi, "renyi", 0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_RewardOnADecision, montecarlo, "montecarlo", 6000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
