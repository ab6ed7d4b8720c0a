// `infosched run CONFIG [--runs N] [--threads T] [--seed S] [--out DIR] [--set k=v]`: every
// policy of the config over N realisations on common random numbers, with the
// tracker in the loop; summary.json, timeseries.csv and plots.

#include <algorithm>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

#include "changed_config.hpp"
#include "commands.hpp"
#include "distributed_run.hpp"
#include "infosched/config/experiment_config.hpp"
#include "infosched/errors.hpp"
#include "infosched/evaluation/evaluate_policy.hpp"
#include "infosched/io/atomic_file.hpp"
#include "infosched/io/realisation_record.hpp"
#include "infosched/io/run_fingerprint.hpp"
#include "infosched/io/run_outputs.hpp"
#include "infosched/metrics/aggregate.hpp"
#include "infosched/sim/parallel_runner.hpp"
#include "plot_script.hpp"

namespace infosched::cli {

namespace {

// Progress on stderr: a bar with ETA on a terminal, a line per tenth otherwise.
class Progress {
 public:
  Progress(std::size_t total, bool shown) : total_(total), tty_(isatty(STDERR_FILENO) != 0), shown_(shown) {}
  void step() {
    ++done_;
    if (!shown_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = done_ ? elapsed * static_cast<double>(total_ - done_) / static_cast<double>(done_) : 0.0;
    if (tty_) {
      const int width = 30;
      const int filled = static_cast<int>(width * done_ / total_);
      std::fprintf(stderr, "\r[%s%s] %zu/%zu realisations, %.0f s elapsed, ETA %.0f s",
                   std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done_, total_, elapsed, eta);
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else if (done_ * 10 / total_ != (done_ - 1) * 10 / total_ || done_ == total_) {
      std::fprintf(stderr, "%zu/%zu realisations done (%.1f s)\n", done_, total_, elapsed);
    }
  }

 private:
  std::size_t total_;
  std::size_t done_ = 0;
  bool tty_;
  bool shown_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// The process's peak resident memory so far (getrusage: kilobytes on Linux).
double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace

int run_experiment(const RunOptions& o, std::filesystem::path* written_to) {
  if (!o.sets.empty()) {
    // Run from the changed config, written to OUT/config.yaml: the records'
    // fingerprint is that file's text, so --resume with the same --set
    // carries on.
    const PrivateConfigDir private_dir(ProcessGroup::world().rank());
    RunOptions changed = o;
    changed.sets.clear();
    changed.config = config_to_read(o.config, o.sets, o.out, private_dir, "run");
    return run_experiment(changed, written_to);
  }
  const auto wall_start = std::chrono::steady_clock::now();
  LoadedExperiment loaded(o.config);
  const ExperimentConfig& config = loaded.config;
  const Scenario& scenario = loaded.scenario;
  std::vector<Policy> policies = std::move(loaded.policies);
  if (!o.policies.empty()) {
    std::vector<Policy> chosen;
    for (const auto& wanted : o.policies) chosen.push_back(find_policy(policies, wanted, o.config));
    policies = std::move(chosen);
  }
  const auto runs = static_cast<std::size_t>(o.runs > 0 ? o.runs : config.experiment.realisations);
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(config.experiment.threads);
  const std::uint64_t seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : config.experiment.seed;
  const std::filesystem::path out = o.out.empty() ? config.experiment.output_dir : std::filesystem::path(o.out);
  if (written_to) *written_to = out;
  const std::vector<double> times = config.metrics.times(scenario.duration_s);

  std::ifstream config_in(o.config);
  std::stringstream config_text;
  config_text << config_in.rdbuf();
  std::vector<std::string> policy_names;
  for (const auto& p : policies) policy_names.push_back(p.name);
  const std::string print = run_fingerprint(config_text.str(), seed, policy_names, config);

  // Under MPI the realisations run over the ranks first; rank 0 then
  // aggregates their records below exactly as a resumed run does.
  ProcessGroup& group = ProcessGroup::world();
  std::size_t resumed = 0;
  const auto compute = [&](std::size_t r) {
    const Truth truth(scenario, seed, r);
    std::vector<PolicyEvaluation> per_policy;
    for (const Policy& p : policies) {
      per_policy.push_back(evaluate_policy(scenario, truth, p, config.tracker, config.metrics));
    }
    return per_policy;
  };
  if (group.distributed()) {
    resumed = run_over_ranks(group, runs, o.resume, out, print, threads, compute);
    if (group.rank() != 0) return 0;
  }

  std::vector<std::string> names;
  for (const auto& p : policies) names.push_back(p.name);
  std::vector<ComparisonWindow> windows{{"all", config.metrics.average_from_s, scenario.duration_s}};
  windows.insert(windows.end(), config.metrics.windows.begin(), config.metrics.windows.end());
  // Everything is aggregated or streamed as realisations finish, in
  // realisation order: memory does not grow with the number of realisations.
  std::vector<PolicyAccumulator> accumulators;
  // Paired against the first policy and, if one is named "random" and is not
  // the first, against it too: the scheduling gain is quoted against random.
  std::vector<std::vector<PairedAccumulator>> paired(policies.size()), paired_random(policies.size());
  const auto random_at = static_cast<std::size_t>(std::find(names.begin(), names.end(), "random") - names.begin());
  const bool random_too = random_at > 0 && random_at < names.size();
  for (std::size_t p = 0; p < policies.size(); ++p) {
    accumulators.emplace_back(names[p], times, runs, config.metrics.average_from_s, config.metrics.ospa_order);
    for (const auto& w : windows) {
      paired[p].emplace_back(w.name, w.from_s, w.to_s, times);
      if (random_too) paired_random[p].emplace_back(w.name, w.from_s, w.to_s, times);
    }
  }
  ActionTable actions(scenario, names, times, runs);
  RunsCsv runs_csv(out / "runs.csv", names, times, config.metrics.average_from_s);
  PathsCsv paths_csv(out / "paths.csv", scenario, names, times, seed);

  Progress progress(runs, !group.distributed() && !o.quiet);
  std::mutex resumed_mutex;
  run_realisations_in_order<std::vector<PolicyEvaluation>>(
      runs, threads,
      [&](std::size_t r) {
        if (o.stop_requested && o.stop_requested()) throw RunInterrupted("run interrupted before realisation " + std::to_string(r));
        if (o.resume || group.distributed()) {
          if (auto record = read_record(out, r, print)) {
            if (record->policies.size() == policies.size()) {
              if (!group.distributed()) {
                std::lock_guard<std::mutex> lock(resumed_mutex);
                ++resumed;
              }
              return std::move(record->policies);
            }
          }
          if (group.distributed()) {
            throw Error("realisation " + std::to_string(r) + " has no record after the MPI ranks finished");
          }
        }
        std::vector<PolicyEvaluation> per_policy;
        try {
          per_policy = compute(r);
        } catch (const std::exception& e) {
          throw Error("realisation " + std::to_string(r) + ": " + e.what());
        }
        write_record(out, r, RealisationRecord{print, per_policy});
        return per_policy;
      },
      [&](std::size_t r, std::vector<PolicyEvaluation>&& realisation) {
        for (std::size_t p = 0; p < policies.size(); ++p) {
          accumulators[p].add(realisation[p]);
          for (auto& c : paired[p]) c.add(realisation[p], realisation[0]);
          for (auto& c : paired_random[p]) c.add(realisation[p], realisation[random_at]);
        }
        actions.add(realisation);
        runs_csv.add(r, realisation);
        paths_csv.add(r, realisation);
        progress.step();
      });
  if (o.resume) std::printf("resumed %zu of %zu realisations from %s\n", resumed, runs, (out / "records").string().c_str());
  if (group.distributed()) std::printf("ran on %d MPI ranks of %d threads each\n", group.size(), threads);

  std::vector<PolicySummary> summaries;
  for (std::size_t p = 0; p < policies.size(); ++p) {
    summaries.push_back(accumulators[p].summary());
    for (const auto& c : paired[p]) summaries[p].comparisons.push_back(c.result());
    for (const auto& c : paired_random[p]) summaries[p].comparisons_vs_random.push_back(c.result());
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  const RunDescription description{o.config, runs, seed, threads, wall_s, config.metrics.average_from_s,
                                    peak_memory_mb()};
  write_file_atomically(out / "summary.json", summary_json(description, summaries));
  write_file_atomically(out / "timeseries.csv", timeseries_csv(summaries));
  runs_csv.commit();
  write_file_atomically(out / "actions.csv", actions.csv());
  paths_csv.commit();

  if (!o.quiet) {
    std::printf("%-16s %10s %10s %10s %8s %9s %12s\n", "policy", "RMS (m)", "final (m)", "PCRLB (m)", "RMS/CRB",
                "card.err", "decision us");
    for (const auto& s : summaries) {
      std::printf("%-16s %10.2f %10.2f %10.2f %8.2f %9.3f %12.1f\n", s.name.c_str(), s.rms_position_m,
                  s.rms_position_final_m, s.pcrlb_position_m, s.rms_position_m / s.pcrlb_position_m,
                  s.cardinality_error, s.decision_time_median_us);
    }
    std::printf("%zu realisations in %.1f s; results in %s\n", runs, wall_s, out.string().c_str());
  }
  // Measurements that did not reach the tracker whole are reported, once per run.
  for (const auto& s : summaries) {
    if (s.rejected_updates > 0 || s.degenerate_pulses > 0) {
      std::fprintf(stderr,
                   "infosched: warning: policy '%s': %lld component updates refused for numerical trouble (a sigma "
                   "point at the receiver, a covariance not positive definite) and %lld pulses not measured for "
                   "degenerate geometry, over all realisations (summary.json: rejected_updates, degenerate_pulses)\n",
                   s.name.c_str(), static_cast<long long>(s.rejected_updates),
                   static_cast<long long>(s.degenerate_pulses));
    }
    if (s.nees_refused > 0 || s.tracker_counts.covariance_repairs > 0) {
      std::fprintf(stderr,
                   "infosched: warning: policy '%s': %lld component covariances repaired into the positive-definite "
                   "cone and %lld estimates left out of the NEES for a covariance that is not positive definite, "
                   "over all realisations (summary.json: tracker_counts.covariance_repairs, nees_refused)\n",
                   s.name.c_str(), static_cast<long long>(s.tracker_counts.covariance_repairs),
                   static_cast<long long>(s.nees_refused));
    }
  }
  if (o.plot) {
    const int status = run_plot_script({"run", out.string()});
    if (status != 0) {
      std::cerr << "infosched: warning: plotting failed (exit " << status << "); the results are complete\n";
    }
  }
  return 0;
}

void add_run_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand("run", "run every policy of a config over Monte Carlo realisations");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("CONFIG", o->config, "experiment config (YAML)")->required();
  cmd->add_option("--runs", o->runs, "realisations (default: the config's)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--threads", o->threads, "threads (default: the config's)")->check(CLI::Range(1, 256));
  cmd->add_option("--seed", o->seed, "seed (default: the config's)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", o->out, "output directory (default: the config's output_dir)");
  cmd->add_option("--policy", o->policies, "run only this policy (repeatable; default: all)");
  cmd->add_option("--set", o->sets,
                  "key.path=value: a config value changed for this run (lists by [name] or [index], e.g. "
                  "tracker.scan_timing.take_back=false); repeatable; needs --out, where the changed config is "
                  "written as config.yaml");
  cmd->add_flag("!--no-plot", o->plot, "skip the plots");
  cmd->add_flag("--resume", o->resume, "reuse the realisations already recorded under OUT/records");
  cmd->callback([&selected, o] { selected = [o] { return run_experiment(*o); }; });
}

}  // namespace infosched::cli
