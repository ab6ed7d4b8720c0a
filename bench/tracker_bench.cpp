// Tracker updates per second with the paper settings: the measurements of one
// realisation of scenario A (1 target, baseline) and B (2 targets, random
// velocities), replayed into a fresh tracker per iteration.
#include <benchmark/benchmark.h>

#include "infosched/config/experiment_config.hpp"
#include "infosched/sim/engine.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace {

using namespace infosched;

void BM_TrackerUpdates(benchmark::State& state, const char* config_name) {
  PluginRegistry registry = PluginRegistry::with_default_paths();
  const ExperimentConfig config = load_experiment_config(
      std::string(INFOSCHED_SOURCE_DIR) + "/configs/paper/" + config_name, registry);
  const Scenario scenario = config.scenario;
  const auto policies = build_policies(config);
  const Truth truth(scenario, 1, 0);
  const RunRecord record = run_policy(scenario, truth, policies.front(), nullptr);
  std::size_t hypotheses = 0, components = 0;
  for (auto _ : state) {
    MultiBernoulliMixtureTracker tracker(config.tracker);
    for (const auto& m : record.measurements) {
      const auto& sensor = scenario.platforms[static_cast<std::size_t>(m.platform)].sensors[static_cast<std::size_t>(m.sensor)];
      tracker.update(m, *sensor.model, sensor.false_alarm_rate_hz);
    }
    hypotheses = tracker.hypotheses().size();
    components = tracker.belief(tracker.time_s()).components.size();
    benchmark::DoNotOptimize(tracker.best_probability());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * record.measurements.size()));
  state.counters["hypotheses_at_end"] = static_cast<double>(hypotheses);
  state.counters["components_at_end"] = static_cast<double>(components);
}

BENCHMARK_CAPTURE(BM_TrackerUpdates, one_target_scenario_a, "type_orientation.yaml")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrackerUpdates, two_targets_scenario_b, "trajectory.yaml")->Unit(benchmark::kMillisecond);

}  // namespace
