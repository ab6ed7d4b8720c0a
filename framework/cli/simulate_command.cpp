// `infosched simulate CONFIG --out DIR`: the world alone, for one policy
// (app/world_simulation.hpp), and a scenario plot.

#include <iostream>

#include "commands.hpp"
#include "infosched/app/world_simulation.hpp"
#include "plot_script.hpp"

namespace infosched::cli {

namespace {

struct SimulateCommandOptions {
  app::SimulationOptions simulation;
  bool plot = true;
};

int simulate(const SimulateCommandOptions& o) {
  const app::SimulationReport report = app::simulate_world(o.simulation);
  std::cout << "simulated " << report.realisations << " realisation(s) of policy '" << report.policy << "': "
            << report.measurements << " measurements\n"
            << "wrote " << (report.out / "truth.csv").string() << ", platforms.csv, measurements.csv\n";
  if (o.plot) {
    const int status = run_plot_script({"scenario", report.out.string()});
    if (status != 0) {
      std::cerr << "infosched: warning: the scenario plot failed (exit " << status
                << "); the CSV files are complete\n";
    } else {
      std::cout << "plot: " << (report.out / "scenario.png").string() << "\n";
    }
  }
  return 0;
}

}  // namespace

void add_simulate_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand("simulate", "simulate targets, platforms and measurements for one policy");
  auto o = std::make_shared<SimulateCommandOptions>();
  app::SimulationOptions& s = o->simulation;
  cmd->add_option("CONFIG", s.config, "experiment config (YAML)")->required();
  cmd->add_option("--out", s.out, "output directory")->required();
  cmd->add_option("--policy", s.policy, "policy to fly (default: the first)");
  cmd->add_option("--runs", s.runs, "realisations to simulate")->check(CLI::Range(1, 100000));
  cmd->add_option("--threads", s.threads, "threads (default: the config's)")->check(CLI::Range(1, 256));
  cmd->add_option("--seed", s.seed, "seed (default: the config's; realisation r is run's realisation r)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", s.sets,
                  "key.path=value: a config value changed (as run --set; the changed config is written to "
                  "OUT/config.yaml)");
  cmd->add_flag("!--no-plot", o->plot, "skip the scenario plot");
  cmd->add_flag("--tracks", s.tracks, "run the tracker in the loop and write tracks.csv");
  cmd->add_flag("--stream", s.stream,
                "with the tracker in the loop, write each realisation as the stream `infosched serve` reads and "
                "the actions the run took (streams/rNNNNNN.jsonl, rNNNNNN_actions.jsonl; docs/serve.md)");
  cmd->callback([&selected, o] { selected = [o] { return simulate(*o); }; });
}

}  // namespace infosched::cli
