#pragma once
// An experiment run as the front-ends (`infosched run`, the Python module's
// run()) ask for it: every policy of a config over Monte Carlo realisations
// on common random numbers, with the tracker in the loop. Each realisation's
// record is written atomically as it finishes (--resume carries on from
// them), under MPI the realisations are spread over the ranks, and the
// outputs are aggregated in realisation order and written atomically:
// summary.json, timeseries.csv, runs.csv, actions.csv, paths.csv
// (docs/outputs.md). Printing and plotting are the front-end's.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "infosched/errors.hpp"
#include "infosched/metrics/aggregate.hpp"

namespace infosched::app {

struct RunOptions {
  std::string config;
  int runs = 0;     // 0: the config's
  int threads = 0;  // 0: the config's
  long long seed = -1;  // < 0: the config's
  std::string out;  // empty: the config's output_dir
  std::vector<std::string> policies;  // empty: all
  // key.path=value changes of the config (config_override.hpp); the changed
  // config is written to out/config.yaml and run from there, so `out` is
  // required with them.
  std::vector<std::string> sets;
  bool resume = false;
  // Asked before each realisation starts, from any thread; true stops the run
  // with RunInterrupted once the realisations under way have finished (their
  // records are written, so a resumed run carries on from there).
  std::function<bool()> stop_requested;
  // Told each time a realisation has been aggregated (in realisation order,
  // from one thread at a time): how many are done of how many.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct RunInterrupted : Error {
  using Error::Error;
};

struct RunReport {
  std::filesystem::path out;  // where the outputs are
  // False on an MPI rank other than 0, which writes nothing: the rest of
  // the report is then empty.
  bool wrote_outputs = true;
  std::size_t realisations = 0;
  std::size_t resumed = 0;  // realisations taken from records written before
  int ranks = 1;            // MPI ranks the realisations ran on
  int threads = 1;          // threads of each
  double wall_s = 0.0;
  std::vector<PolicySummary> summaries;  // one per policy run, in order
};

// Throws ConfigError / PluginError / ParameterError for bad input, Error for
// a realisation that failed (naming it), RunInterrupted when stopped.
RunReport run_experiment(const RunOptions& options);

}  // namespace infosched::app
