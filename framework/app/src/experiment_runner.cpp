#include "infosched/app/experiment_runner.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <mutex>
#include <sstream>

#include "infosched/app/changed_config.hpp"
#include "infosched/app/distributed_run.hpp"
#include "infosched/app/loaded_experiment.hpp"
#include "infosched/app/process_group.hpp"
#include "infosched/config/experiment_config.hpp"
#include "infosched/evaluation/evaluate_policy.hpp"
#include "infosched/io/atomic_file.hpp"
#include "infosched/io/realisation_record.hpp"
#include "infosched/io/run_fingerprint.hpp"
#include "infosched/io/run_outputs.hpp"
#include "infosched/sim/parallel_runner.hpp"

namespace infosched::app {

namespace {

// The process's peak resident memory so far (getrusage: kilobytes on Linux).
double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

// Everything a run aggregates or streams as realisations finish, in
// realisation order, so memory does not grow with their number: each
// policy's figures, its paired comparisons against the first policy and, if
// one is named "random" and is not the first, against it too (the
// scheduling gain is quoted against random), and the files written per
// realisation.
class RunAggregation {
 public:
  RunAggregation(const ExperimentConfig& config, const Scenario& scenario, const std::vector<std::string>& names,
                 const std::vector<double>& times, std::size_t runs, const std::filesystem::path& out,
                 std::uint64_t seed)
      : out_(out),
        random_at_(static_cast<std::size_t>(std::find(names.begin(), names.end(), "random") - names.begin())),
        actions_(scenario, names, times, runs),
        runs_csv_(out / "runs.csv", names, times, config.metrics.average_from_s),
        paths_csv_(out / "paths.csv", scenario, names, times, seed) {
    std::vector<ComparisonWindow> windows{{"all", config.metrics.average_from_s, scenario.duration_s}};
    windows.insert(windows.end(), config.metrics.windows.begin(), config.metrics.windows.end());
    const bool random_too = random_at_ > 0 && random_at_ < names.size();
    paired_.resize(names.size());
    paired_random_.resize(names.size());
    for (std::size_t p = 0; p < names.size(); ++p) {
      accumulators_.emplace_back(names[p], times, runs, config.metrics.average_from_s, config.metrics.ospa_order);
      for (const auto& w : windows) {
        paired_[p].emplace_back(w.name, w.from_s, w.to_s, times);
        if (random_too) paired_random_[p].emplace_back(w.name, w.from_s, w.to_s, times);
      }
    }
  }

  void add(std::size_t r, const std::vector<PolicyEvaluation>& realisation) {
    for (std::size_t p = 0; p < accumulators_.size(); ++p) {
      accumulators_[p].add(realisation[p]);
      for (auto& c : paired_[p]) c.add(realisation[p], realisation[0]);
      for (auto& c : paired_random_[p]) c.add(realisation[p], realisation[random_at_]);
    }
    actions_.add(realisation);
    runs_csv_.add(r, realisation);
    paths_csv_.add(r, realisation);
  }

  std::vector<PolicySummary> summaries() const {
    std::vector<PolicySummary> out;
    for (std::size_t p = 0; p < accumulators_.size(); ++p) {
      out.push_back(accumulators_[p].summary());
      for (const auto& c : paired_[p]) out[p].comparisons.push_back(c.result());
      for (const auto& c : paired_random_[p]) out[p].comparisons_vs_random.push_back(c.result());
    }
    return out;
  }

  // Every output file, each atomically.
  void write(const RunDescription& description, const std::vector<PolicySummary>& summaries) {
    write_file_atomically(out_ / "summary.json", summary_json(description, summaries));
    write_file_atomically(out_ / "timeseries.csv", timeseries_csv(summaries));
    runs_csv_.commit();
    write_file_atomically(out_ / "actions.csv", actions_.csv());
    paths_csv_.commit();
  }

 private:
  std::filesystem::path out_;
  std::size_t random_at_;
  std::vector<PolicyAccumulator> accumulators_;
  std::vector<std::vector<PairedAccumulator>> paired_, paired_random_;
  ActionTable actions_;
  RunsCsv runs_csv_;
  PathsCsv paths_csv_;
};

// The config's policies, or those `o` names, in its order.
std::vector<Policy> chosen_policies(std::vector<Policy> all, const RunOptions& o) {
  if (o.policies.empty()) return all;
  std::vector<Policy> chosen;
  for (const auto& wanted : o.policies) chosen.push_back(find_policy(all, wanted, o.config));
  return chosen;
}

}  // namespace

RunReport run_experiment(const RunOptions& o) {
  if (!o.sets.empty()) {
    // Run from the changed config, written to OUT/config.yaml: the records'
    // fingerprint is that file's text, so --resume with the same --set
    // carries on.
    const PrivateConfigDir private_dir(ProcessGroup::world().rank());
    RunOptions changed = o;
    changed.sets.clear();
    changed.config = config_to_read(o.config, o.sets, o.out, private_dir, "run");
    return run_experiment(changed);
  }
  const auto wall_start = std::chrono::steady_clock::now();
  LoadedExperiment loaded(o.config);
  const ExperimentConfig& config = loaded.config;
  const Scenario& scenario = loaded.scenario;
  const std::vector<Policy> policies = chosen_policies(std::move(loaded.policies), o);
  const auto runs = static_cast<std::size_t>(o.runs > 0 ? o.runs : config.experiment.realisations);
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(config.experiment.threads);
  const std::uint64_t seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : config.experiment.seed;
  const std::filesystem::path out = o.out.empty() ? config.experiment.output_dir : std::filesystem::path(o.out);
  RunReport report;
  report.out = out;
  report.realisations = runs;
  report.threads = threads;
  const std::vector<double> times = config.metrics.times(scenario.duration_s);

  std::vector<std::string> names;
  for (const auto& p : policies) names.push_back(p.name);
  const std::string print = run_fingerprint(read_text(o.config), seed, names, config);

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
    report.ranks = group.size();
    if (group.rank() != 0) {
      report.wrote_outputs = false;
      return report;
    }
  }

  RunAggregation aggregation(config, scenario, names, times, runs, out, seed);

  std::size_t done = 0;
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
        aggregation.add(r, realisation);
        if (o.progress) o.progress(++done, runs);
      });
  report.resumed = resumed;
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  report.summaries = aggregation.summaries();
  aggregation.write(RunDescription{o.config, runs, seed, threads, report.wall_s, config.metrics.average_from_s,
                                   peak_memory_mb()},
                    report.summaries);
  return report;
}


}  // namespace infosched::app
