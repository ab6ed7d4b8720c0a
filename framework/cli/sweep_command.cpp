// `infosched sweep CONFIG --set key.path=v1,v2,... [--set ...] --out DIR`:
// the config run once per combination of the swept values, each point in its
// own folder (DIR/point_NN, with the config it ran), every point validated
// before any runs; DIR/sweep.csv holds every point's headline metrics per
// policy with 95% intervals, and DIR/sweep_<metric>.png plots one against the
// first swept value. `--variant NAME:key=v;key=v` names a set of changes made
// together (a study's "without splitting", "every piece"); the points are
// every variant crossed with every combination of the swept values, and a
// variant's folder is its name. `--resume` resumes every point from its
// records; under `mpirun -n K` each point's realisations are spread over the
// ranks.

#include <iostream>

#include "commands.hpp"
#include "infosched/app/process_group.hpp"
#include "infosched/app/sweep_runner.hpp"
#include "plot_script.hpp"

namespace infosched::cli {

namespace {

struct SweepCommandOptions {
  app::SweepOptions sweep;
  std::string metric = "rms_position_m";
  bool plot = true;
};

int sweep(const SweepCommandOptions& o) {
  const bool lead = app::ProcessGroup::world().rank() == 0;
  const app::SweepReport report = app::run_sweep(
      o.sweep,
      [lead](const app::SweepPoint& point) {
        if (!lead) return;
        std::cout << "== " << point.name << ":";
        for (const auto& p : point.changes) std::cout << " " << p.path << "=" << p.value;
        std::cout << "\n" << std::flush;
      },
      [lead, resume = o.sweep.resume](const app::SweepPoint&, const app::RunReport& run) {
        if (lead && run.wrote_outputs) print_run_report(run, resume);
      });
  if (!report.problems.empty()) {
    if (!lead) return 2;
    for (const auto& p : report.problems) std::cerr << "infosched: error: sweep " << p << "\n";
    std::cerr << "infosched: error: " << report.problems.size() << " of " << report.points.size()
              << " sweep points are invalid; nothing was run\n";
    return 2;
  }
  if (!report.wrote_outputs) return 0;
  std::cout << report.points.size() << " sweep points; table in " << report.table.string() << "\n";
  if (o.plot && !report.points.front().swept.empty()) {
    const std::string swept = report.points.front().swept.front().path;
    const std::filesystem::path plot = report.table.parent_path() / ("sweep_" + o.metric + ".png");
    const int status = run_plot_script({"sweep", report.table.string(), swept, o.metric, plot.string()});
    if (status != 0) std::cerr << "infosched: warning: plotting failed (exit " << status << "); the table is complete\n";
  }
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand(
      "sweep", "run a config once per combination of swept values, with a table and a plot of the metrics");
  auto o = std::make_shared<SweepCommandOptions>();
  app::SweepOptions& s = o->sweep;
  cmd->add_option("CONFIG", s.config, "experiment config (YAML)")->required();
  cmd->add_option("--set", s.sets,
                  "key.path=v1,v2,...: values of one config entry (lists by [name] or [index], e.g. "
                  "policies[S2].reward.params.alpha=0.1,0.5); repeatable, the points are every combination");
  cmd->add_option("--variant", s.variants,
                  "NAME:key.path=value;key.path=value: changes made together, run as one point in DIR/NAME "
                  "(nothing after ':' is the config as it is); repeatable, crossed with the --set combinations");
  cmd->add_option("--policy", s.policies, "run only this policy (repeatable; default: all)");
  cmd->add_option("--out", s.out, "output directory: one folder per point, sweep.csv, the plot")->required();
  cmd->add_option("--runs", s.runs, "realisations per point (default: the config's)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--threads", s.threads, "threads (default: the config's)")->check(CLI::Range(1, 256));
  cmd->add_option("--seed", s.seed, "seed (default: the config's)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--metric", o->metric, "sweep.csv column to plot against the first swept value (no --set: no plot)")
      ->check(CLI::IsMember({"rms_position_m", "gospa_m", "nees_mean", "final_cardinality_correct",
                             "rms_over_pcrlb_paired"}));
  cmd->add_flag("!--no-plot", o->plot, "skip the plot");
  cmd->add_flag("--resume", s.resume, "reuse each point's realisations already recorded under its folder's records");
  cmd->callback([&selected, o] { selected = [o] { return sweep(*o); }; });
}

}  // namespace infosched::cli
