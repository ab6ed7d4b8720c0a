// `infosched simulate CONFIG --out DIR`: the world alone, for one policy —
// truth, platform paths and measurements as CSV, and a scenario plot.

#include <cstdlib>
#include <iostream>

#include "changed_config.hpp"
#include "commands.hpp"
#include "infosched/config/experiment_config.hpp"
#include "infosched/io/atomic_file.hpp"
#include "infosched/io/simulation_csv.hpp"
#include "infosched/sim/parallel_runner.hpp"
#include "infosched/tracking/mht_tracker.hpp"
#include "infosched/util/suggest.hpp"
#include "plot_script.hpp"

namespace infosched::cli {

namespace {

struct SimulateOptions {
  std::string config;
  std::string out;
  std::string policy;
  int runs = 1;
  int threads = 0;  // 0: the config's
  long long seed = -1;  // -1: the config's
  std::vector<std::string> sets;
  bool plot = true;
  bool tracks = false;
};

int simulate(const SimulateOptions& o) {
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
        if (!o.tracks) {
          RunRecord record = run_policy(scenario, truth, *policy, nullptr);
          return SimulatedRealisation{r, std::move(truth), std::move(record), {}};
        }
        MhtTracker tracker(config.tracker);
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
  if (o.tracks) {
    std::vector<TrackSnapshot> all;
    for (const auto& r : runs) all.insert(all.end(), r.tracks.begin(), r.tracks.end());
    write_file_atomically(out / "tracks.csv", tracks_csv(all));
  }
  std::size_t measurements = 0;
  for (const auto& r : runs) measurements += r.record.measurements.size();
  std::cout << "simulated " << runs.size() << " realisation(s) of policy '" << policy->name << "': "
            << measurements << " measurements\n"
            << "wrote " << (out / "truth.csv").string() << ", platforms.csv, measurements.csv\n";
  if (o.plot) {
    const int status = run_plot_script({"scenario", out.string()});
    if (status != 0) {
      std::cerr << "infosched: warning: the scenario plot failed (exit " << status
                << "); the CSV files are complete\n";
    } else {
      std::cout << "plot: " << (out / "scenario.png").string() << "\n";
    }
  }
  return 0;
}

}  // namespace

void add_simulate_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand("simulate", "simulate targets, platforms and measurements for one policy");
  auto o = std::make_shared<SimulateOptions>();
  cmd->add_option("CONFIG", o->config, "experiment config (YAML)")->required();
  cmd->add_option("--out", o->out, "output directory")->required();
  cmd->add_option("--policy", o->policy, "policy to fly (default: the first)");
  cmd->add_option("--runs", o->runs, "realisations to simulate")->check(CLI::Range(1, 100000));
  cmd->add_option("--threads", o->threads, "threads (default: the config's)")->check(CLI::Range(1, 256));
  cmd->add_option("--seed", o->seed, "seed (default: the config's; realisation r is run's realisation r)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", o->sets,
                  "key.path=value: a config value changed (as run --set; the changed config is written to "
                  "OUT/config.yaml)");
  cmd->add_flag("!--no-plot", o->plot, "skip the scenario plot");
  cmd->add_flag("--tracks", o->tracks, "run the tracker in the loop and write tracks.csv");
  cmd->callback([&selected, o] { selected = [o] { return simulate(*o); }; });
}

}  // namespace infosched::cli
