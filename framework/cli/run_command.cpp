// `infosched run CONFIG [--runs N] [--threads T] [--seed S] [--out DIR] [--set k=v]`: every
// policy of the config over N realisations on common random numbers, with the
// tracker in the loop; summary.json, timeseries.csv and plots.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "infosched/app/process_group.hpp"
#include "plot_script.hpp"

namespace infosched::cli {

namespace {

// Progress on stderr: a bar with ETA on a terminal, a line per tenth otherwise.
class Progress {
 public:
  explicit Progress(bool shown) : tty_(isatty(STDERR_FILENO) != 0), shown_(shown) {}
  void step(std::size_t done, std::size_t total) {
    if (!shown_ || total == 0) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = done ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
    if (tty_) {
      const int width = 30;
      const int filled = static_cast<int>(width * done / total);
      std::fprintf(stderr, "\r[%s%s] %zu/%zu realisations, %.0f s elapsed, ETA %.0f s",
                   std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done, total, elapsed, eta);
      if (done == total) std::fprintf(stderr, "\n");
    } else if (done * 10 / total != (done - 1) * 10 / total || done == total) {
      std::fprintf(stderr, "%zu/%zu realisations done (%.1f s)\n", done, total, elapsed);
    }
  }

 private:
  bool tty_;
  bool shown_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

void print_run_report(const app::RunReport& report, bool resume) {
  if (resume) {
    std::printf("resumed %zu of %zu realisations from %s\n", report.resumed, report.realisations,
                (report.out / "records").string().c_str());
  }
  if (report.ranks > 1) std::printf("ran on %d MPI ranks of %d threads each\n", report.ranks, report.threads);
  std::printf("%-16s %10s %10s %10s %8s %9s %12s\n", "policy", "RMS (m)", "final (m)", "PCRLB (m)", "RMS/CRB",
              "card.err", "decision us");
  for (const auto& s : report.summaries) {
    std::printf("%-16s %10.2f %10.2f %10.2f %8.2f %9.3f %12.1f\n", s.name.c_str(), s.rms_position_m,
                s.rms_position_final_m, s.pcrlb_position_m, s.rms_position_m / s.pcrlb_position_m,
                s.cardinality_error, s.decision_time_median_us);
  }
  std::printf("%zu realisations in %.1f s; results in %s\n", report.realisations, report.wall_s,
              report.out.string().c_str());
  // Measurements that did not reach the tracker whole are reported, once per run.
  for (const auto& s : report.summaries) {
    if (s.tracker_counts.rejected_updates > 0 || s.degenerate_pulses > 0) {
      std::fprintf(stderr,
                   "infosched: warning: policy '%s': %lld component updates refused for numerical trouble (a sigma "
                   "point at the receiver, a covariance not positive definite) and %lld pulses not measured for "
                   "degenerate geometry, over all realisations (summary.json: tracker_counts.rejected_updates, degenerate_pulses)\n",
                   s.name.c_str(), static_cast<long long>(s.tracker_counts.rejected_updates),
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
}

int run_command(const RunCommandOptions& o) {
  Progress progress(!app::ProcessGroup::world().distributed());
  app::RunOptions run = o.run;
  run.progress = [&progress](std::size_t done, std::size_t total) { progress.step(done, total); };
  const app::RunReport report = app::run_experiment(run);
  if (!report.wrote_outputs) return 0;
  print_run_report(report, o.run.resume);
  if (o.plot) {
    const int status = run_plot_script({"run", report.out.string()});
    if (status != 0) {
      std::cerr << "infosched: warning: plotting failed (exit " << status << "); the results are complete\n";
    }
  }
  return 0;
}

void add_run_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand("run", "run every policy of a config over Monte Carlo realisations");
  auto o = std::make_shared<RunCommandOptions>();
  app::RunOptions& r = o->run;
  cmd->add_option("CONFIG", r.config, "experiment config (YAML)")->required();
  cmd->add_option("--runs", r.runs, "realisations (default: the config's)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--threads", r.threads, "threads (default: the config's)")->check(CLI::Range(1, 256));
  cmd->add_option("--seed", r.seed, "seed (default: the config's)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", r.out, "output directory (default: the config's output_dir)");
  cmd->add_option("--policy", r.policies, "run only this policy (repeatable; default: all)");
  cmd->add_option("--set", r.sets,
                  "key.path=value: a config value changed for this run (lists by [name] or [index], e.g. "
                  "tracker.scan_timing.take_back=false); repeatable; needs --out, where the changed config is "
                  "written as config.yaml");
  cmd->add_flag("!--no-plot", o->plot, "skip the plots");
  cmd->add_flag("--resume", r.resume, "reuse the realisations already recorded under OUT/records");
  cmd->callback([&selected, o] { selected = [o] { return run_command(*o); }; });
}

}  // namespace infosched::cli
