#include "infosched/app/world_simulation.hpp"

#include <cstdio>

#include "infosched/app/changed_config.hpp"
#include "infosched/app/loaded_experiment.hpp"
#include "infosched/app/serve_stream.hpp"
#include "infosched/config/experiment_config.hpp"
#include "infosched/io/atomic_file.hpp"
#include "infosched/io/simulation_csv.hpp"
#include "infosched/sim/parallel_runner.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace infosched::app {

SimulationReport simulate_world(const SimulationOptions& o) {
  const PrivateConfigDir private_dir(0);
  const std::string config_file = config_to_read(o.config, o.sets, o.out, private_dir, "simulate");
  const LoadedExperiment loaded(config_file);
  const ExperimentConfig& config = loaded.config;
  const Scenario& scenario = loaded.scenario;
  const std::vector<Policy>& policies = loaded.policies;
  const Policy* policy = o.policy.empty() ? &policies.front() : &find_policy(policies, o.policy, o.config);
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(config.experiment.threads);
  const std::uint64_t seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : config.experiment.seed;
  const auto runs = run_realisations<SimulatedRealisation>(
      static_cast<std::size_t>(o.runs), threads, [&](std::size_t r) {
        Truth truth(scenario, seed, r);
        if (!o.tracks && !o.stream) {
          RunRecord record = run_policy(scenario, truth, *policy, nullptr);
          return SimulatedRealisation{r, std::move(truth), std::move(record), {}};
        }
        MultiBernoulliMixtureTracker tracker(config.tracker);
        std::vector<TrackSnapshot> snapshots;
        Probe probe;
        probe.times = config.metrics.times(scenario.duration_s);
        probe.at = [&](double t) { snapshots.push_back({r, t, tracker.estimates(t), tracker.best_probability()}); };
        RunRecord record = run_policy(scenario, truth, *policy, &tracker, probe);
        return SimulatedRealisation{r, std::move(truth), std::move(record), std::move(snapshots)};
      });
  const std::filesystem::path out = o.out;
  write_file_atomically(out / "truth.csv", truth_csv(scenario, runs));
  write_file_atomically(out / "platforms.csv", platforms_csv(scenario, runs));
  write_file_atomically(out / "measurements.csv", measurements_csv(scenario, runs));
  if (o.stream) {
    for (const auto& r : runs) {
      char name[32];
      std::snprintf(name, sizeof name, "r%06zu", r.realisation);
      write_file_atomically(out / "streams" / (std::string(name) + ".jsonl"), serve_stream(scenario, r.record));
      write_file_atomically(out / "streams" / (std::string(name) + "_actions.jsonl"),
                            served_actions(scenario, r.record));
    }
  }
  if (o.tracks || o.stream) {
    std::vector<TrackSnapshot> all;
    for (const auto& r : runs) all.insert(all.end(), r.tracks.begin(), r.tracks.end());
    write_file_atomically(out / "tracks.csv", tracks_csv(all));
  }
  SimulationReport report;
  report.out = out;
  report.policy = policy->name;
  report.realisations = runs.size();
  for (const auto& r : runs) report.measurements += r.record.measurements.size();
  return report;
}

}  // namespace infosched::app
